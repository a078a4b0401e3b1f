// Input errors: bad files, options or scenes. The message names the file (or option) and the
// problem; `raster` prints it and exits with status 2 before writing any output.
#pragma once
#include <stdexcept>
#include <string>

namespace ro {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// No usable device for a backend (no Vulkan device, a missing feature). Also exit status 2.
struct DeviceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void input_error(const std::string& where, const std::string& problem) {
  throw InputError(where + ": " + problem);
}

}  // namespace ro
