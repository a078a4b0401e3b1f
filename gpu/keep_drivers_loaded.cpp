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
