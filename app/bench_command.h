#pragma once
#include <CLI/CLI.hpp>

namespace ro {
// Adds `raster bench` (docs/benchmarks.md, "raster bench"): every backend named, at each thread
// count, timed over a scene set in interleaved rounds, beside the llvmpipe GL anchor; a table on
// stdout and bench.json. The callback sets exit_status (0; input and device errors throw, exit 2).
void add_bench_command(CLI::App& app, int& exit_status);
}
