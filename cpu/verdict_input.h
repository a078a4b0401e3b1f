// The frame after the vertex stage for compare's verdicts (frame/frame_geometry.h): the
// contract's vertex stage, each triangle unsnapped (perspective: near-clipped and divided), and
// the wireframe's outlines as the contract draws them.
#pragma once
#include "frame_geometry.h"
#include "scene.h"

namespace ro {

// `loaded` must outlive the result (triangles point at its textures).
FrameGeometry build_frame_geometry(const LoadedScene& loaded, Mode mode, float angle_deg);

}  // namespace ro
