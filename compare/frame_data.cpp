#include "frame_data.h"

#include <cmath>

#include "errors.h"
#include "image_io.h"

namespace ro {

FrameData frame_from_render(const RenderResult& r) {
  const Framebuffer& fb = r.framebuffer;
  FrameData f{fb.width, fb.height, fb.colour, fb.depth, {}, {}};
  // A buffer the frame plan left out stays empty here too (compare asks for every buffer).
  f.winner.assign(fb.id.size(), -1);
  f.texel.assign(fb.texel.size(), -1);
  for (size_t i = 0; i < fb.texel.size(); ++i)
    if (fb.texel[i] != ID_NONE) f.texel[i] = fb.texel[i];
  for (size_t i = 0; i < fb.id.size(); ++i) {
    const std::uint32_t g = fb.id[i];
    if (const ObjectRange* o = object_of(r.objects, g)) f.winner[i] = std::int64_t(o->object_id) << 32 | (g - o->first);
  }
  return f;
}

FrameData frame_from_files(const std::string& png, const std::string& depth_pfm, const std::string& id_pfm) {
  DecodedImage colour = read_png(png);
  FrameData f{colour.width, colour.height, std::move(colour.rgba), {}, {}, {}};
  auto check_size = [&](const std::string& path, const DecodedImage& image, int channels) {
    if (image.width != f.width || image.height != f.height)
      input_error(path, "size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                            " differs from " + png + " (" + std::to_string(f.width) + "x" + std::to_string(f.height) + ")");
    if (image.channels != channels)
      input_error(path, "expected a " + std::to_string(channels) + "-channel PFM ('" + (channels == 3 ? "PF" : "Pf") + "')");
  };
  if (!depth_pfm.empty()) {
    DecodedImage depth = read_pfm(depth_pfm);
    check_size(depth_pfm, depth, 1);
    f.depth = std::move(depth.values);
  }
  if (!id_pfm.empty()) {
    const DecodedImage ids = read_pfm(id_pfm);
    check_size(id_pfm, ids, 3);
    const size_t n = size_t(f.width) * f.height;
    f.winner.assign(n, -1), f.texel.assign(n, -1);
    for (size_t i = 0; i < n; ++i) {
      const float object = ids.values[3 * i], triangle = ids.values[3 * i + 1], texel = ids.values[3 * i + 2];
      auto valid = [](float v) { return v == -1.0f || (v >= 0.0f && v < 16777216.0f && v == std::floor(v)); };
      if (!valid(object) || !valid(triangle) || !valid(texel) || (object < 0) != (triangle < 0))
        input_error(id_pfm, "pixel " + std::to_string(i % f.width) + "," + std::to_string(i / f.width) +
                                " holds no valid (object, triangle, texel) id");
      if (object >= 0) f.winner[i] = std::int64_t(object) << 32 | std::int64_t(triangle);
      f.texel[i] = std::int64_t(texel);
    }
  }
  return f;
}

}  // namespace ro
