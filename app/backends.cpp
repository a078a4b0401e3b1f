#include "backends.h"

#include "errors.h"

namespace ro {

RenderResult Backends::render(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg) {
  RenderResult r;
  render(backend, scene, mode, angle_deg, r);
  return r;
}

void Backends::render(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg,
                      RenderResult& out) {
  if (backend == "cpu") return render_cpu(scene, mode, angle_deg, out);
  if (backend == "gpu") {
    if (!gpu_) {
      GpuOptions options;
      options.device = device_;
      gpu_ = std::make_unique<GpuRenderer>(options);
    }
    return gpu_->render(scene, mode, angle_deg, out);
  }
  input_error("--backend", "unknown backend '" + backend + "' (cpu or gpu)");
}

}  // namespace ro
