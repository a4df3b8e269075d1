#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <vector>

#include "zipit/param/detail/openmp_inline.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/param/sparse_cholesky.hpp"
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

TEST_CASE("openmp inlining: SparseCholesky used alone runs CHOLMOD's regions inline", "[openmp][optimizer]") {
  if (!zipit::detail::openmp_inlining_built()) {
    WARN("built without CHOLMOD or with ZIPIT_INLINE_OPENMP_REGIONS off: nothing to check");
    return;
  }
  // A grid Laplacian plus the identity (lower triangle): large enough for supernodes.
  const int side = 60;
  std::vector<Eigen::Triplet<double>> lower;
  auto at = [](int i, int j) { return Eigen::Index(i + side * j); };
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      lower.emplace_back(at(i, j), at(i, j), 5.0);
      if (i + 1 < side) lower.emplace_back(at(i + 1, j), at(i, j), -1.0);
      if (j + 1 < side) lower.emplace_back(at(i, j + 1), at(i, j), -1.0);
    }
  }
  Eigen::SparseMatrix<double> A(side * side, side * side);
  A.setFromTriplets(lower.begin(), lower.end());
  zipit::SparseCholesky cholesky;
  REQUIRE(std::string(zipit::SparseCholesky::backend()) == "cholmod");
  const std::size_t before = zipit::detail::inlined_openmp_regions();
  cholesky.analyze(A);
  REQUIRE(cholesky.factorize(A));
  CHECK(zipit::detail::inlined_openmp_regions() > before);
}
