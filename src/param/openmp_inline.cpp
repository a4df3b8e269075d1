#include "zipit/param/detail/openmp_inline.hpp"

#include <atomic>

// The guard and the counter live in the library; the GOMP_parallel definition that reads them
// lives in openmp_inline_hook.cpp, which only zipit's own programs link (see there). Without
// the hook the guard is a flag nobody reads.

namespace {

thread_local bool inline_regions = false;
std::atomic<std::size_t> inlined{0};

} // namespace

// Defined by openmp_inline_hook.cpp when a program links it; a weak reference, so the
// library links and runs without it.
extern "C" __attribute__((weak)) int zipit_openmp_hook_linked();

namespace zipit::detail {

InlineOpenMPRegions::InlineOpenMPRegions() : previous_(inline_regions) { inline_regions = true; }
InlineOpenMPRegions::~InlineOpenMPRegions() { inline_regions = previous_; }

bool openmp_regions_inlined_here() { return inline_regions; }
void count_inlined_openmp_region() { inlined.fetch_add(1, std::memory_order_relaxed); }

std::size_t inlined_openmp_regions() { return inlined.load(std::memory_order_relaxed); }

bool openmp_inlining_built() { return zipit_openmp_hook_linked != nullptr && zipit_openmp_hook_linked() != 0; }

} // namespace zipit::detail
