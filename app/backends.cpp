#include "backends.h"

#include "errors.h"
#include "variant_renderer.h"

namespace ro {

void set_gpu_numeric(GpuRenderer& gpu, const NumericVariant& v) {
  const bool fixed = v.kind == NumericKind::fixed || v.kind == NumericKind::fixed_i32;
  gpu.set_numeric(fixed ? v.subpixel_bits : SUBPIXEL_BITS, fixed ? v.guard_band_pixels() : GUARD_BAND_PIXELS,
                  v.kind == NumericKind::fixed_i32,
                  v.kind == NumericKind::float32               ? 1u
                  : v.kind == NumericKind::float32_incremental ? 2u
                  : v.kind == NumericKind::float64             ? 3u
                  : v.kind == NumericKind::homogeneous         ? 4u
                                                               : 0u);
}

RenderResult Backends::render(const std::string& backend, const LoadedScene& scene, Mode mode, float angle_deg,
                              const FrameOutputs& outputs) {
  RenderResult r;
  render(backend, scene, mode, angle_deg, r, outputs);
  return r;
}

void Backends::render(const std::string& spec, const LoadedScene& scene, Mode mode, float angle_deg,
                      RenderResult& out, const FrameOutputs& outputs) {
  const size_t colon = spec.find(':');
  std::string backend = spec.substr(0, colon);
  FrameRequest request{outputs, full_, threads_};
  if (backend.size() > 5 && backend.ends_with("-full")) backend.resize(backend.size() - 5), request.full = true;
  const std::string numeric = colon == std::string::npos ? numeric_ : spec.substr(colon + 1);
  const std::optional<NumericVariant> variant = parse_numeric(numeric);
  if (!variant) input_error("--numeric", "unknown numeric variant '" + numeric + "' (" + numeric_names() + ")");
  if (backend == "cpu") {
    render_cpu_numeric(scene, mode, angle_deg, *variant, out, request);
    if (request.full && !full_) out.stats.backend = "cpu-full";
    return;
  }
  if (backend == "gpu") {
    if (variant->kind == NumericKind::exact)
      input_error("--numeric", "exact is cpu only: it is the reference the others are measured against (docs/study.md)");
    if (!gpu_) {
      GpuOptions options;
      options.device = device_;
      gpu_ = std::make_unique<GpuRenderer>(options);
    }
    variant->check_frame(scene.scene);
    set_gpu_numeric(*gpu_, *variant);
    gpu_->render(scene, mode, angle_deg, out, request);
    if (request.full && !full_) out.stats.backend = "gpu-full";
    if (!variant->is_contract()) out.stats.backend += ":" + variant->name;
    return;
  }
  if (backend == "vk-raster") {
    if (!variant->is_contract())
      input_error("--numeric", "vk-raster is the driver's own rasterizer: it has no numeric variants (give it fixed8)");
    if (!vk_raster_) {
      VkRasterOptions options;
      options.device = device_;
      vk_raster_ = std::make_unique<VkRasterRenderer>(options);
    }
    vk_raster_->render(scene, mode, angle_deg, out);
    return;
  }
  input_error("--backend", "unknown backend '" + backend + "' (cpu, gpu, vk-raster, cpu-full or gpu-full)");
}

RuleParameters Backends::rule_parameters(const std::string& spec) {
  RuleParameters p;
  const size_t colon = spec.find(':');
  const std::string backend = spec.substr(0, colon);
  if (backend == "vk-raster") {
    if (!vk_raster_) {
      VkRasterOptions options;
      options.device = device_;
      vk_raster_ = std::make_unique<VkRasterRenderer>(options);
    }
    p.subpixel_bits = int(vk_raster_->sub_pixel_precision_bits());
    p.subtexel_bits = int(vk_raster_->sub_texel_precision_bits());
    return p;
  }
  const std::optional<NumericVariant> variant = parse_numeric(colon == std::string::npos ? numeric_ : spec.substr(colon + 1));
  if (variant && (variant->kind == NumericKind::fixed || variant->kind == NumericKind::fixed_i32)) p.subpixel_bits = variant->subpixel_bits;
  return p;
}

}  // namespace ro
