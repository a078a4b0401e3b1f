// The CPU renderer under a numeric variant (numeric_variant.h): the same vertex stage, culls,
// depth test and shading as render_cpu, with coverage and interpolation weights decided by the
// variant's arithmetic. fixed8 is the contract: render_cpu itself.
#pragma once
#include "numeric_variant.h"
#include "renderer.h"

namespace ro {

// The fixed-point variants (NumericKind::fixed) run through render_cpu on their own grid, with
// `request` and the frame plan as fixed8; the others (32-bit wrapping, float, exact) through the
// generic variant renderer below, whole and on one thread.
void render_cpu_numeric(const LoadedScene& scene, Mode mode, float angle_deg, const NumericVariant& variant,
                        RenderResult& out, const FrameRequest& request = {});
RenderResult render_cpu_numeric(const LoadedScene& scene, Mode mode, float angle_deg, const NumericVariant& variant);

// The generic fixed-point path at any N (render_cpu_numeric sends the fixed variants to
// render_cpu; this one is the independent simple loop a test checks render_cpu against, bit for
// bit, at every N).
// The float variants' pixel box of a triangle's window coordinates (also variant_coverage.cpp).
template <class T>
void float_variant_box(const T x[3], const T y[3], int width, int height, int& x0, int& x1, int& y0, int& y1);

void render_cpu_fixed_generic(const LoadedScene& scene, Mode mode, float angle_deg, int subpixel_bits,
                              RenderResult& out);

}  // namespace ro
