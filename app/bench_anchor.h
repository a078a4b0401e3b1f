// The anchor of `raster bench` (docs/benchmarks.md): Mesa's llvmpipe OpenGL drawing each case's
// frame, the rasterizer a user would pick instead. It runs the gl-raster adapter
// (examples/gl-raster) through the exec protocol (docs/external.md) with its timing mode,
// `--time N`, under LP_NUM_THREADS=K: one process per case and thread count, N timed frames.
#pragma once
#include <filesystem>
#include <string>

#include "bench_report.h"
#include "mode.h"
#include "scene.h"

namespace ro {

class BenchAnchor {
 public:
  // `choice`: "auto" (the gl-raster this raster's build tree holds), "none", or a command line
  // that speaks the exec protocol and takes --time N. Throws InputError where that command
  // cannot be run at all or is badly quoted; "auto" without gl-raster is not an error but an
  // anchor that is not available (unavailable() says why).
  BenchAnchor(const std::string& choice, double timeout_s, std::filesystem::path work_dir);
  bool asked() const { return asked_; }
  const std::string& unavailable() const { return unavailable_; }
  // What the report names: the command, "none", or "not available: WHY".
  std::string description() const;
  // One case with LP_NUM_THREADS=threads, `frames` timed frames: their ms, or why not. `renderer`
  // gets the adapter's GL_RENDERER where it says.
  BenchCell run(const LoadedScene& scene, Mode mode, float angle_deg, int threads, int frames,
                const std::string& case_name, std::string& renderer) const;

 private:
  bool asked_ = true;
  std::string command_;  // the command line, without --time and the exec arguments
  std::string shown_;    // the same for the report: the path where it is "auto"
  std::string unavailable_;
  double timeout_s_;
  std::filesystem::path work_dir_;
};

}  // namespace ro
