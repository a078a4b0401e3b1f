// The CPU renderer under a numeric variant (numeric_variant.h): the same vertex stage, culls,
// depth test and shading as render_cpu, with coverage and interpolation weights decided by the
// variant's arithmetic. fixed8 is the contract: render_cpu itself.
#pragma once
#include "numeric_variant.h"
#include "renderer.h"

namespace ro {

// `request` applies to fixed8 (render_cpu and its frame plan); the other variants run whole.
void render_cpu_numeric(const LoadedScene& scene, Mode mode, float angle_deg, const NumericVariant& variant,
                        RenderResult& out, const FrameRequest& request = {});
RenderResult render_cpu_numeric(const LoadedScene& scene, Mode mode, float angle_deg, const NumericVariant& variant);

// The generic fixed-point path at any N, also at N = 8 (render_cpu_numeric sends fixed8 to
// render_cpu; this one exists so a test can check the two agree bit for bit).
// The float variants' pixel box of a triangle's window coordinates (also variant_coverage.cpp).
template <class T>
void float_variant_box(const T x[3], const T y[3], int width, int height, int& x0, int& x1, int& y0, int& y1);

void render_cpu_fixed_generic(const LoadedScene& scene, Mode mode, float angle_deg, int subpixel_bits,
                              RenderResult& out);

}  // namespace ro
