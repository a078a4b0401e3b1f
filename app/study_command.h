#pragma once
#include <CLI/CLI.hpp>

namespace ro {
// Adds `raster study` (docs/study.md); the callback runs it and sets exit_status (0; input
// errors throw and exit 2).
void add_study_command(CLI::App& app, int& exit_status);
}
