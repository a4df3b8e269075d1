#include <catch2/catch.hpp>

#include <cmath>

#include "test_support.hpp"
#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/decompose/open_loops.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;

TEST_CASE("open_loops: a tube's two ends are open ends of radius 1", "[open_loops]") {
  const Mesh tube = make_tube({1.0, 4.0, 48});
  const Decomposition d = decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
  const std::vector<OpenLoopSummary> loops = open_loops(tube, d);
  REQUIRE(loops.size() == 2);
  for (const OpenLoopSummary& l : loops) {
    CHECK_FALSE(l.punched);
    CHECK(l.removed_faces == 0);
    CHECK(l.perimeter == Approx(2 * 3.14159265358979).epsilon(0.01)); // a 48-gon of radius 1
    CHECK(l.diameter == Approx(2.0).epsilon(0.001));
    CHECK(std::hypot(l.centre.x(), l.centre.y()) < 1e-9); // on the axis
  }
  CHECK(std::abs(loops[0].centre.z() - loops[1].centre.z()) == Approx(4.0).epsilon(1e-9));
}

TEST_CASE("open_loops: a capsule in two has a punched hole at each cap", "[open_loops]") {
  const Mesh capsule = make_capsule({1.0, 3.0, 32});
  const AutoDecomposition a = auto_decompose(capsule, 2);
  const std::vector<OpenLoopSummary> loops = open_loops(capsule, a.decomposition);
  REQUIRE(loops.size() == 2);
  REQUIRE(a.extremities.size() == 2);
  std::size_t removed = 0;
  for (const int f : a.labels) removed += f < 0;
  std::size_t counted = 0;
  for (const OpenLoopSummary& l : loops) {
    CHECK(l.punched);
    CHECK(l.removed_faces > 0);
    counted += l.removed_faces;
    CHECK(l.perimeter > 2 * l.diameter); // a closed loop around the hole
    CHECK(l.perimeter < 3.5 * l.diameter);
    // The rim surrounds one of the picked extremities, at less than its diameter.
    double nearest = HUGE_VAL;
    for (Vertex v : a.extremities) nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(capsule.point(v), l.centre)));
    CHECK(nearest < l.diameter);
  }
  CHECK(counted == removed); // every removed face belongs to one hole
}
