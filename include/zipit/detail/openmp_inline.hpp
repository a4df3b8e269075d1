#pragma once
// Running CHOLMOD's OpenMP regions as plain calls on the calling thread (see openmp_inline.cpp).

#include <cstddef>

namespace zipit::detail {

/// While one of these lives on a thread, the OpenMP parallel regions that thread opens outside
/// any other region run as plain function calls on it: no team, no barrier, no system call.
/// Regions opened inside a user's own parallel region still go to the OpenMP runtime.
class InlineOpenMPRegions {
public:
  InlineOpenMPRegions();
  ~InlineOpenMPRegions();
  InlineOpenMPRegions(const InlineOpenMPRegions&) = delete;
  InlineOpenMPRegions& operator=(const InlineOpenMPRegions&) = delete;

private:
  bool previous_;
};

/// How many regions have run inline so far, process-wide (for tests and benchmarks).
std::size_t inlined_openmp_regions();

/// Whether this build defines the inlining entry point (CHOLMOD found, the CMake option
/// ZIPIT_INLINE_OPENMP_REGIONS on, and glibc). Without it, InlineOpenMPRegions changes nothing.
bool openmp_inlining_built();

} // namespace zipit::detail
