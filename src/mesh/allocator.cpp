#include "zipit/mesh/allocator.hpp"

#include <cstdlib> // defines __GLIBC__ where glibc is the C library

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace zipit {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  // Blocks up to 1 GiB come from the heap (not separate mappings), and the heap is trimmed only
  // when more than 1 GiB lies free at its top.
  const int limit = 1 << 30;
  return mallopt(M_MMAP_THRESHOLD, limit) == 1 && mallopt(M_TRIM_THRESHOLD, limit) == 1;
#else
  return false;
#endif
}

} // namespace zipit
