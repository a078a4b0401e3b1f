#pragma once
#include <CLI/CLI.hpp>

namespace ro {
// Adds `raster compare`; the callback runs it and sets exit_status (0, 1 over thresholds).
void add_compare_command(CLI::App& app, int& exit_status);
}
