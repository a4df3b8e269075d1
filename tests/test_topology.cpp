#include <catch2/catch.hpp>

#include <cmath>

#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;

TEST_CASE("topology: a tube has two boundary loops of the circumference's length", "[topology]") {
  const int segments = 40;
  const double radius = 1.5;
  const Mesh tube = make_tube({radius, 5.0, segments});
  const auto loops = boundary_loops(tube);
  REQUIRE(loops.size() == 2);
  const double polygon_perimeter = 2 * segments * radius * std::sin(3.14159265358979323846 / segments);
  for (const BoundaryLoop& loop : loops) {
    CHECK(loop.vertices.size() == std::size_t(segments));
    CHECK(loop.length == Approx(polygon_perimeter).epsilon(1e-12));
    for (std::size_t i = 0; i < loop.halfedges.size(); ++i) {
      REQUIRE(tube.is_border(loop.halfedges[i]));
      REQUIRE(tube.target(loop.halfedges[i]) == loop.vertices[(i + 1) % loop.vertices.size()]);
    }
  }
  CHECK(euler_characteristic(tube) == 0);
  CHECK(genus(tube) == 0);
}

TEST_CASE("topology: genus follows from V - E + F for closed shapes", "[topology]") {
  CHECK(genus(make_capsule()) == 0);
  CHECK(euler_characteristic(make_capsule()) == 2);
  CHECK(genus(make_torus()) == 1);
  CHECK(euler_characteristic(make_torus()) == 0);
}
