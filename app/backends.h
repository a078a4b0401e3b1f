// The backends by name, so render and compare can pick one from the command line.
#pragma once
#include <string>

#include "renderer.h"

namespace ro {

// "cpu" or "gpu". Throws DeviceError when the backend cannot run here.
RenderResult render_with_backend(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg);

}  // namespace ro
