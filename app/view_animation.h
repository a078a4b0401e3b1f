// Time in `raster view`: the model turns by elapsed seconds x each object's rotation_speed_deg_s
// (not by frames), the light by LIGHT_SPEED_DEG_S about the y axis. Only time spent rotating
// counts, so R or L pauses and resumes where it stopped. Pure, unit-tested.
#pragma once
#include "scene.h"
#include "viewer_state.h"

namespace ro {

inline constexpr float LIGHT_SPEED_DEG_S = 45.0f;

struct AnimationClock {
  double spin_s = 0.0;   // seconds the model has rotated
  double light_s = 0.0;  // seconds the light has rotated
  void advance(double dt_s, const ViewerState& state);
};

// `base` as it is at this time: every object's angle_deg advanced by spin_s x its speed, the
// first object's axis set to the state's (it is "the model"; other objects keep their own), the
// light's position turned about y by light_s x LIGHT_SPEED_DEG_S, and the framebuffer (and so
// the aspect ratio of l and r) width x height.
LoadedScene animated_scene(const LoadedScene& base, const ViewerState& state, const AnimationClock& clock, int width,
                           int height);

}  // namespace ro
