#include <catch2/catch.hpp>

#include <atomic>

#include "zipit/param/detail/openmp_inline.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/mesh/shapes.hpp"

// libgomp's entry point for `#pragma omp parallel`, which zipit defines when it inlines regions.
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned num_threads, unsigned flags);

namespace {

std::atomic<int> runs{0};
void count_run(void*) { runs.fetch_add(1); }

} // namespace

TEST_CASE("openmp inlining: regions run once on the caller inside the guard, as a team outside", "[openmp]") {
  if (!zipit::detail::openmp_inlining_built()) {
    WARN("built without CHOLMOD or with ZIPIT_INLINE_OPENMP_REGIONS off: nothing to check");
    return;
  }
  runs = 0;
  GOMP_parallel(count_run, nullptr, 2, 0); // forwarded to the runtime: a team of two
  CHECK(runs == 2);

  const std::size_t before = zipit::detail::inlined_openmp_regions();
  runs = 0;
  {
    const zipit::detail::InlineOpenMPRegions guard;
    {
      const zipit::detail::InlineOpenMPRegions nested;
      GOMP_parallel(count_run, nullptr, 2, 0);
    }
    GOMP_parallel(count_run, nullptr, 2, 0); // still inside the outer guard
  }
  CHECK(runs == 2);
  CHECK(zipit::detail::inlined_openmp_regions() == before + 2);

  runs = 0;
  GOMP_parallel(count_run, nullptr, 2, 0); // the guard is gone: a team again
  CHECK(runs == 2);
}

TEST_CASE("openmp inlining: CHOLMOD's factorizations run their regions inline", "[openmp][param]") {
  if (!zipit::detail::openmp_inlining_built()) {
    WARN("built without CHOLMOD or with ZIPIT_INLINE_OPENMP_REGIONS off: nothing to check");
    return;
  }
  zipit::TubeOptions o;
  o.segments = 24;
  const zipit::Mesh tube = zipit::make_tube(o);
  const zipit::Decomposition d = zipit::decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
  const std::size_t before = zipit::detail::inlined_openmp_regions();
  const zipit::Parameterization p = zipit::parameterize(tube, d);
  REQUIRE(p.linear_solver == "cholmod");
  // If the program's GOMP_parallel were libgomp's (the definition not linked in, or not exported
  // to CHOLMOD), the count would not move.
  CHECK(zipit::detail::inlined_openmp_regions() > before);
  CHECK(p.energy == Approx(4).epsilon(1e-6));
}
