// glibc's malloc, fixed for frame after frame: a renderer that frees a frame's big buffers and
// allocates them again must not make the heap shrink and the next frame fault its pages in
// again (docs/benchmarks.md, "raster bench"). Set once at start by every subcommand, so that
// `raster render --repeat`, `view`, `study` and `bench` time frames under the same allocator.
#pragma once

namespace ro {

// No trimming, and no mmap below 1 GiB: freed memory stays with the process for the next frame.
void steady_allocator();

}  // namespace ro
