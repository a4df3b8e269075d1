#include "zipit/detail/openmp_inline.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>

#if defined(ZIPIT_INLINE_OPENMP_REGIONS) && defined(__GLIBC__)
#define ZIPIT_DEFINE_GOMP_PARALLEL 1
#include <dlfcn.h>
#endif

// Debian's CHOLMOD wraps every supernode's update in `#pragma omp parallel for ... if (...)`.
// Even when such a region runs on one thread (the `if` fails, or regions are inactive), libgomp
// builds a team for it and ends it with a barrier that makes a futex system call. That is about
// 13k system calls per factorization of the 33k-face T's Hessian, 40% of its time (42 -> 25 ms
// with the regions inlined). GCC compiles every such region to a call of GOMP_parallel, so
// zipit defines that entry point: it runs the region's body directly while an
// InlineOpenMPRegions is alive on the thread (CHOLMOD runs under zipit's lock, one call at a
// time) and otherwise hands the call to the OpenMP runtime unchanged.
//
// A body run directly sees omp_get_num_threads() == 1 and omp_get_thread_num() == 0, as on a
// one-thread team, so a worksharing loop inside it covers the whole range; barriers and
// `single` blocks outside a team are no-ops in libgomp. Inside a user's parallel region the
// runtime's answers would be the outer team's, so there the call is always forwarded.

namespace {

thread_local bool inline_regions = false;
std::atomic<std::size_t> inlined{0};

#ifdef ZIPIT_DEFINE_GOMP_PARALLEL
using ParallelEntry = void (*)(void (*)(void*), void*, unsigned, unsigned);

ParallelEntry runtime_parallel() {
  static const ParallelEntry entry = [] {
    void* f = dlvsym(RTLD_NEXT, "GOMP_parallel", "GOMP_4.0");
    if (!f) f = dlsym(RTLD_NEXT, "GOMP_parallel");
    return reinterpret_cast<ParallelEntry>(f);
  }();
  return entry;
}

int openmp_level() {
  static const auto level = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_level"));
  return level ? level() : 0;
}

#endif

} // namespace

#ifdef ZIPIT_DEFINE_GOMP_PARALLEL
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned num_threads, unsigned flags) {
  if (inline_regions && openmp_level() == 0) {
    inlined.fetch_add(1, std::memory_order_relaxed);
    body(data);
    return;
  }
  const ParallelEntry runtime = runtime_parallel();
  if (!runtime) {
    std::fputs("zipit: GOMP_parallel called but no OpenMP runtime is loaded\n", stderr);
    std::abort();
  }
  runtime(body, data, num_threads, flags);
}
#endif

namespace zipit::detail {

InlineOpenMPRegions::InlineOpenMPRegions() : previous_(inline_regions) { inline_regions = true; }
InlineOpenMPRegions::~InlineOpenMPRegions() { inline_regions = previous_; }

std::size_t inlined_openmp_regions() { return inlined.load(std::memory_order_relaxed); }

bool openmp_inlining_built() {
#ifdef ZIPIT_DEFINE_GOMP_PARALLEL
  return true;
#else
  return false;
#endif
}

} // namespace zipit::detail
