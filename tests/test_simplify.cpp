#include <catch2/catch.hpp>

#include <cmath>

#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/simplify.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

double area(const Mesh& m) { return CGAL::to_double(PMP::area(m)); }

} // namespace

TEST_CASE("simplify: a fine capsule keeps its shape and topology with a tenth of its faces", "[simplify]") {
  const Mesh fine = make_capsule({1.0, 2.0, 96});
  const std::size_t target = fine.number_of_faces() / 10;
  Mesh coarse = fine;
  const SimplifyResult r = simplify_mesh(coarse, target);
  CHECK(r.faces_before == fine.number_of_faces());
  CHECK(r.faces_after == coarse.number_of_faces());
  CHECK(r.faces_after <= target + 2);
  CHECK(r.faces_after > target / 2);
  CHECK_THAT(r.note, Catch::Matchers::Contains("simplified from " + std::to_string(r.faces_before) + " to " +
                                               std::to_string(r.faces_after) + " faces"));
  // Still one closed sphere-like surface, close to the original.
  const TopologySummary t = topology_summary(coarse);
  CHECK(t.closed);
  CHECK(t.genus == 0);
  CHECK(t.components == 1);
  CHECK(area(coarse) == Approx(area(fine)).epsilon(0.02));
  const double distance = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
      coarse, fine, CGAL::parameters::number_of_points_per_area_unit(200));
  CHECK(distance < 0.02); // 1% of the capsule's 2 across
}

TEST_CASE("simplify: a mesh at or below the target is left as it is", "[simplify]") {
  Mesh tube = make_tube({1.0, 4.0, 16});
  const std::size_t faces = tube.number_of_faces();
  const SimplifyResult r = simplify_mesh(tube, faces);
  CHECK(r.faces_after == faces);
  CHECK(r.note.empty());
  CHECK(tube.number_of_faces() == faces);
}

TEST_CASE("simplify: an open tube keeps its two boundary loops", "[simplify]") {
  Mesh tube = make_tube({1.0, 4.0, 64});
  simplify_mesh(tube, tube.number_of_faces() / 8);
  const TopologySummary t = topology_summary(tube);
  CHECK(t.boundary_loops == 2);
  CHECK(t.genus == 0);
}

TEST_CASE("simplify: a target below a tetrahedron is refused by name", "[simplify][errors]") {
  Mesh tube = make_tube({1.0, 4.0, 16});
  REQUIRE_THROWS_AS(simplify_mesh(tube, 3), OptionError);
  REQUIRE_THROWS_WITH(simplify_mesh(tube, 3), Catch::Matchers::Contains("simplify_faces"));
}
