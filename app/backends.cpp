#include "backends.h"

#include "errors.h"

namespace ro {

RenderResult render_with_backend(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg) {
  if (backend == "cpu") return render_cpu(scene, mode, angle_deg);
  if (backend == "gpu") throw DeviceError("the gpu backend is not built yet (use --backend cpu)");
  input_error("--backend", "unknown backend '" + backend + "' (cpu or gpu)");
}

}  // namespace ro
