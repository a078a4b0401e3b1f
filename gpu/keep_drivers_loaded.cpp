#include "keep_drivers_loaded.h"

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>

namespace ro::gpu {

void keep_drivers_loaded() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        if (info->dlpi_name && *info->dlpi_name) static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name);
        return 0;
      },
      &names);
  // RTLD_NOLOAD: never loads anything, only promotes the flags of what is loaded (glibc
  // dlopen(3)); the handle is not closed, so the reference it adds lasts, as NODELETE says.
  for (const std::string& name : names) dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
}

}  // namespace ro::gpu

#ifdef RASTER_SANITIZED
// LeakSanitizer's suppressions for every sanitizer-built process that opens Vulkan (defined in
// this file because every such process links it: create_instance calls keep_drivers_loaded).
// Each line names a module that is not the project's, for a leak measured inside it; the
// project's own leaks are still reported (gpu.asan.deliberate_leak_is_caught), and a Vulkan
// object the project forgets is reported by the validation layer at vkDestroyDevice.
//   Khronos validation layer 1.3.239 with synchronization validation on: 5-12 KB of indirect
//   leaks of its own state per process (seen in compare --backends gpu-full,gpu and the window
//   test; with the layer unloaded at exit they used to show as "<unknown module>").
extern "C" const char* __lsan_default_suppressions() { return "leak:libVkLayer_khronos_validation.so\n"; }
// Without the "Suppressions used" table LeakSanitizer prints at exit when one matched: tests read
// stderr for validation messages (the table names the validation layer).
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif
