// `raster devices`: index, name, type and API version of every Vulkan physical device, and
// whether the gpu backend can use it. Exit status 2 when there is none it can use.
#include "devices_command.h"

#include <iostream>

#include "gpu_context.h"

namespace ro {

void add_devices_command(CLI::App& app, int& exit_status) {
  CLI::App* devices = app.add_subcommand("devices", "List the Vulkan devices the gpu backend can use");
  devices->callback([&exit_status] {
    const auto list = gpu::list_devices();
    bool usable = false;
    if (list.empty()) std::cout << "no Vulkan physical device found\n";
    for (const gpu::DeviceInfo& d : list) {
      std::cout << d.index << ": " << d.name << " (" << d.type << ", Vulkan " << gpu::api_version_string(d.api_version)
                << ")" << (d.unsuitable.empty() ? "" : " unsuitable: " + d.unsuitable) << "\n";
      usable |= d.unsuitable.empty();
    }
    exit_status = usable ? 0 : 2;
  });
}

}  // namespace ro
