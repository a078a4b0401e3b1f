// The study's watertightness measurement of one frame (cpu/watertight.h counts it; the study
// report prints it).
#pragma once
#include <cstddef>

namespace ro {

struct WatertightCounts {
  std::size_t shared_edges = 0;  // pairs checked: both face the camera, exactly, and keep a
                                 // positive area in the variant's own (snapped) geometry
  std::size_t holes = 0;
  std::size_t double_hits = 0;
};

}  // namespace ro
