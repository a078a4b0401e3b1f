// FrameData from a render in this process, or from files written by any renderer.
#pragma once
#include <string>

#include "diff.h"
#include "frame_result.h"

namespace ro {

FrameData frame_from_render(const RenderResult& result);

// A PNG with optional depth (one-channel PFM) and id (three-channel PFM, docs/formats.md)
// buffers; "" skips one. Throws InputError when a file is unreadable or the sizes differ.
FrameData frame_from_files(const std::string& png, const std::string& depth_pfm, const std::string& id_pfm);

}  // namespace ro
