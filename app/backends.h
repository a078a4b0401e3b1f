// The backends by name, so render and compare can pick them from the command line. The GPU
// device is opened on first use and kept for the rest of the run.
#pragma once
#include <memory>
#include <string>

#include "gpu_renderer.h"
#include "vk_raster.h"
#include "renderer.h"

namespace ro {

class Backends {
 public:
  explicit Backends(int device = -1, std::string numeric = "fixed8") : device_(device), numeric_(std::move(numeric)) {}

  // "cpu", "gpu" or "vk-raster" (the driver's own rasterizer, docs/vk-raster.md), optionally with a numeric variant, "cpu:float32" (numeric_variant.h; the
  // default is the contract, fixed8; the gpu backend runs only that so far). Throws InputError
  // for an unknown name and DeviceError when the backend cannot run here.
  RenderResult render(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg);
  // The same into `out`, reusing its buffers (for animation).
  void render(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg, RenderResult& out);
  // The gpu backend's device, "" until it has rendered.
  std::string gpu_device_name() const { return gpu_ ? gpu_->device_name() : ""; }
  // The vk-raster device, its subPixelPrecisionBits and line mode; "" until it has rendered.
  std::string vk_raster_description() const { return vk_raster_ ? vk_raster_->describe() : ""; }

 private:
  int device_;  // for gpu: physical device index, < 0 for RASTER_DEVICE or the first suitable
  std::string numeric_;  // the variant of a backend named without one (--numeric)
  std::unique_ptr<GpuRenderer> gpu_;
  std::unique_ptr<VkRasterRenderer> vk_raster_;
};

}  // namespace ro
