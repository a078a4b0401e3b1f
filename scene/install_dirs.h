// Where an installed `raster` finds its data: <prefix>/share/raster-oracle/{assets,spirv}, found
// from the running executable (<prefix>/bin/raster), so the install works from any folder and
// after being moved. The environment (RASTER_ASSETS, RASTER_SPIRV_DIR) overrides it, and the
// build tree's folders (compile definitions) are the fallback.
#pragma once
#include <string>

namespace ro {

// <dir of /proc/self/exe>/<RASTER_INSTALL_DATA_REL>/<what> when that folder exists, else "".
std::string installed_data_dir(const std::string& what);

}  // namespace ro
