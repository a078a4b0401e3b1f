// `raster`: one command with git-style subcommands. Exit status 2 is for usage, input and device
// errors (1 is kept for "compare found differences over the thresholds").
#include <CLI/CLI.hpp>

#include <iostream>

#include "bench_command.h"
#include "devices_command.h"
#include "errors.h"
#include "compare_command.h"
#include "render_command.h"
#include "steady_allocator.h"
#include "study_command.h"
#include "view_command.h"

int main(int argc, char** argv) {
  ro::steady_allocator();  // every subcommand times and renders frames under the same allocator
  CLI::App app{"raster-oracle: a CPU reference and a Vulkan compute rasterizer that cross-check each other"};
  app.require_subcommand(1);
  int exit_status = 0;
  ro::add_devices_command(app, exit_status);
  ro::add_render_command(app, exit_status);
  ro::add_compare_command(app, exit_status);
  ro::add_view_command(app, exit_status);
  ro::add_study_command(app, exit_status);
  ro::add_bench_command(app, exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const ro::InputError& e) {
    std::cerr << "raster: error: " << e.what() << "\n";
    return 2;
  } catch (const ro::DeviceError& e) {
    std::cerr << "raster: device error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "raster: error: " << e.what() << "\n";
    return 2;
  }
  return exit_status;
}
