#pragma once
#include <CLI/CLI.hpp>

namespace ro {
// Adds `raster devices`: the Vulkan physical devices, for `raster render --backend gpu --device N`.
void add_devices_command(CLI::App& app, int& exit_status);
}
