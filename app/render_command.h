#pragma once
#include <CLI/CLI.hpp>

namespace ro {
// Adds `raster render` to the command line; the callback runs it and sets exit_status.
void add_render_command(CLI::App& app, int& exit_status);
}
