#include "steady_allocator.h"

#include <malloc.h>

#include <limits>

namespace ro {

void steady_allocator() {
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
}

}  // namespace ro
