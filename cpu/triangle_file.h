// The triangle file (docs/external.md): a frame after the vertex stage, for an external
// rasterizer to draw alone. A JSON header and a binary file of fixed-size records beside it.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "frame_result.h"

namespace ro {

using OutputFiles = std::vector<std::pair<std::string, std::vector<std::uint8_t>>>;

// The files of `header_path` (JSON): it, the records beside it (its name with .bin) and each
// textured object's texture as PNG beside them (texture-K.png, K the object's id), for the
// caller to write with write_files_atomically (image_io.h) among its others.
OutputFiles triangle_files(const LoadedScene& scene, Mode mode, float angle_deg, const std::string& header_path);

}  // namespace ro
