#pragma once
// Running CHOLMOD's OpenMP regions as plain calls on the calling thread. The library only
// marks where that is safe; the GOMP_parallel that acts on the mark is in zipit_openmp_hook
// (openmp_inline_hook.cpp), which zipit's own programs link and the installed package omits.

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

/// Whether an InlineOpenMPRegions lives on this thread (read by the hook).
bool openmp_regions_inlined_here();
/// Counts one region the hook ran inline.
void count_inlined_openmp_region();

/// How many regions have run inline so far, process-wide (for tests and benchmarks).
std::size_t inlined_openmp_regions();

/// Whether this process runs with the hook's inlining entry point (the program linked
/// zipit_openmp_hook, CHOLMOD was found, ZIPIT_INLINE_OPENMP_REGIONS is on, and glibc).
/// Without it, InlineOpenMPRegions changes nothing.
bool openmp_inlining_built();

} // namespace zipit::detail
