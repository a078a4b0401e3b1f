#pragma once
#include <CLI/CLI.hpp>

namespace ro {
// Adds `raster view` (the interactive window, docs/view.md); the callback runs it and sets exit_status.
void add_view_command(CLI::App& app, int& exit_status);
}
