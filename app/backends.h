// The backends by name, so render and compare can pick them from the command line. The GPU
// device is opened on first use and kept for the rest of the run.
#pragma once
#include <memory>
#include <string>

#include "gpu_renderer.h"
#include "vk_raster.h"
#include "numeric_variant.h"
#include "renderer.h"
#include "verdict_rules.h"

namespace ro {

// The gpu's set_numeric for a variant (gpu_renderer.h's float_edges codes); not for exact.
void set_gpu_numeric(GpuRenderer& gpu, const NumericVariant& variant);

class Backends {
 public:
  // `full`: every backend runs the whole pipeline, leaving nothing out (--full). `threads`: the
  // cpu reference's render threads (--threads; 0: every core); the other backends ignore it.
  explicit Backends(int device = -1, std::string numeric = "fixed8", bool full = false, int threads = 0)
      : device_(device), numeric_(std::move(numeric)), full_(full), threads_(threads) {}

  // "cpu", "gpu" or "vk-raster" (the driver's own rasterizer, docs/vk-raster.md; it leaves
  // nothing out and has no variants); cpu and gpu optionally with "-full" (the whole pipeline, whatever --full says) and a
  // numeric variant, "cpu:float32" or "gpu-full:fixed4" (numeric_variant.h; the default is the
  // contract, fixed8). `outputs`: the buffers the caller reads besides colour; the others come
  // back empty. Throws InputError for an unknown name and DeviceError when the backend cannot
  // run here.
  RenderResult render(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg,
                      const FrameOutputs& outputs = FrameOutputs::all());
  // The same into `out`, reusing its buffers (for animation).
  void render(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg, RenderResult& out,
              const FrameOutputs& outputs = FrameOutputs::all());
  // The gpu backend's device, "" until it has rendered.
  std::string gpu_device_name() const { return gpu_ ? gpu_->device_name() : ""; }
  // The vk-raster device, its subPixelPrecisionBits and line mode; "" until it has rendered.
  std::string vk_raster_description() const { return vk_raster_ ? vk_raster_->describe() : ""; }
  // The parameters the `vulkan` rules read for `backend` as the test (docs/verdicts.md): the
  // driver's subpixel and sub-texel bits for vk-raster (opening its device), N for a fixedN
  // variant, the contract's 8 otherwise; exec: backends declare theirs (exec_backend.h).
  RuleParameters rule_parameters(const std::string& backend);
  // Short, for a plot: "llvmpipe (...), 8 subpixel bits"; "" until it has rendered.
  std::string vk_raster_label() const {
    return vk_raster_ ? vk_raster_->device_name() + ", " + std::to_string(vk_raster_->sub_pixel_precision_bits()) + " subpixel bits" : "";
  }

 private:
  int device_;  // for gpu: physical device index, < 0 for RASTER_DEVICE or the first suitable
  std::string numeric_;  // the variant of a backend named without one (--numeric)
  bool full_;
  int threads_;
  std::unique_ptr<GpuRenderer> gpu_;
  std::unique_ptr<VkRasterRenderer> vk_raster_;
};

}  // namespace ro
