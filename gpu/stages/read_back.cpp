// Read-back: the returned buffers copied into the caller's framebuffer; the colour not copied
// where the device works in host memory and the caller's buffer was the frame's (imported for
// the frame, released after it); the stage times from the timestamps.
#include <cstring>

#include "stages.h"

namespace ro::gpu {

ColourImport::ColourImport(GpuFrame& f, Framebuffer& fb) : b_(f.buffers) {
  if (!f.choices.leaving_out) return;  // --full keeps the renderer's own buffer and the copy
  b_.colour_import = import_host_range(f.context, fb.colour.data(), f.pixels * 4,
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  b_.colour_bytes = f.pixels * 4;
  f.choices.colour_in_place = bool(b_.colour_import);
  if (b_.colour_import) b_.changed = true;
  // The host fills its first half while the device fills the rest.
  f.host_filled = f.choices.prefilled() && b_.colour_import ? f.pixels / 2 : 0;
}

// The descriptors then point back at the renderer's own colour buffer, rewritten next frame.
ColourImport::~ColourImport() {
  if (b_.colour_import) release_host_import(b_.context->device(), b_.colour_import), b_.changed = true;
}

void read_back(GpuFrame& f, Framebuffer& fb) {
  const DeviceBuffers& b = f.buffers;
  if (!f.choices.colour_in_place) std::memcpy(fb.colour.data(), b.b[BINDING_COLOUR].mapped, f.pixels * 4);
  if (f.plan.write_depth) std::memcpy(fb.depth.data(), b.b[BINDING_DEPTH].mapped, f.pixels * 4);
  if (f.plan.write_ids) std::memcpy(fb.id.data(), b.b[BINDING_ID].mapped, f.pixels * 4);
  if (f.plan.write_texels) std::memcpy(fb.texel.data(), b.b[BINDING_TEXEL].mapped, f.pixels * 4);
}

std::vector<std::pair<std::string, double>> stage_times(GpuFrame& f) {
  CommandRecorder& r = f.recorder;
  if (!r.has_timestamps()) return {};
  auto d = [&](std::uint32_t a, std::uint32_t b) { return r.ms_between(a, b); };
  const GpuFrameChoices& c = f.choices;
  if (c.wireframe) return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"wireframe", d(4, 5)}, {"resolve", d(5, 6)}};
  if (c.split_tiles) return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"tiles", d(2, 3)}, {"raster", d(4, 5)}, {"resolve", d(5, 6)}};
  if (c.planned_binning)  // binning in setup
    return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"raster", d(4, 5)}, {"resolve", d(5, 6)}};
  return {{"vertex", d(0, 1)}, {"setup", d(1, 2)}, {"binning", d(2, 3)}, {"raster", d(4, 5)}, {"resolve", d(5, 6)}};
}

}  // namespace ro::gpu
