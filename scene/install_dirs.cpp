#include "install_dirs.h"

#include <filesystem>
#include <system_error>

namespace ro {

std::string installed_data_dir(const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return "";
  // RASTER_INSTALL_DATA_REL: the data folder relative to the binary's folder (CMake's
  // GNUInstallDirs; "../share/raster-oracle" by default).
  const fs::path dir = (exe.parent_path() / RASTER_INSTALL_DATA_REL / what).lexically_normal();
  return fs::is_directory(dir, error) ? dir.string() : "";
}

}  // namespace ro
