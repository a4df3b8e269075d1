// zipit_openmp_hook: linked into zipit's own programs (the CLI, tests, benchmarks), never into
// the installed libraries, because it replaces a process-wide entry point of the OpenMP runtime.
//
// Debian's CHOLMOD wraps every supernode's update in `#pragma omp parallel for ... if (...)`.
// Even when such a region runs on one thread (the `if` fails, or regions are inactive), libgomp
// builds a team for it and ends it with a barrier that makes a futex system call. That is about
// 13k system calls per factorization of the 33k-face T's Hessian, 40% of its time (42 -> 25 ms
// with the regions inlined). GCC compiles every such region to a call of GOMP_parallel, so
// this file defines that entry point: it runs the region's body directly while an
// InlineOpenMPRegions is alive on the thread (CHOLMOD runs under zipit's lock, one call at a
// time) and otherwise hands the call to the OpenMP runtime unchanged.
//
// A body run directly sees omp_get_num_threads() == 1 and omp_get_thread_num() == 0, as on a
// one-thread team, so a worksharing loop inside it covers the whole range; barriers and
// `single` blocks outside a team are no-ops in libgomp. Inside a user's parallel region the
// runtime's answers would be the outer team's, so there the call is always forwarded.
#include "zipit/param/detail/openmp_inline.hpp"

#include <cstdio>
#include <cstdlib>

#if defined(ZIPIT_INLINE_OPENMP_REGIONS) && defined(__GLIBC__)
#define ZIPIT_DEFINE_GOMP_PARALLEL 1
#include <dlfcn.h>
#endif

#ifdef ZIPIT_DEFINE_GOMP_PARALLEL
namespace {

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

} // namespace

extern "C" int zipit_openmp_hook_linked() { return 1; }

extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned num_threads, unsigned flags) {
  if (zipit::detail::openmp_regions_inlined_here() && openmp_level() == 0) {
    zipit::detail::count_inlined_openmp_region();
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
#else
extern "C" int zipit_openmp_hook_linked() { return 0; }
#endif
