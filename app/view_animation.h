// Time in `raster view`: the model turns by elapsed seconds x each object's rotation_speed_deg_s
// (not by frames), the light by LIGHT_SPEED_DEG_S about the y axis. Only time spent rotating
// counts, so R or L pauses and resumes where it stopped. Pure, unit-tested.
#pragma once
#include "scene.h"
#include "viewer_state.h"

namespace ro {

inline constexpr float LIGHT_SPEED_DEG_S = 45.0f;

inline constexpr float DEFAULT_SPEED_DEG_S = 45.0f;  // ObjectDesc's rotation_speed_deg_s

struct AnimationClock {
  double spin_s = 0.0;   // seconds the model has rotated
  double light_s = 0.0;  // seconds the light has rotated
  void advance(double dt_s, const ViewerState& state);
  // What `raster render --angle` means at this time: spin_s x 45 degrees, reduced mod 360, in
  // float. An object turning at the default 45 degrees/s is drawn at its own angle plus exactly
  // this, so with the y axis and the light still, `raster render --angle A` draws the frame.
  float angle_deg() const;
};

// `base` as it is at this time: every object's angle_deg advanced by the clock's angle_deg()
// (objects at another speed: by spin_s x their speed, reduced mod 360), the
// first object's axis set to the state's (it is "the model"; other objects keep their own), the
// light's position turned about y by light_s x LIGHT_SPEED_DEG_S, and the framebuffer (and so
// the aspect ratio of l and r) width x height.
LoadedScene animated_scene(const LoadedScene& base, const ViewerState& state, const AnimationClock& clock, int width,
                           int height);

}  // namespace ro
