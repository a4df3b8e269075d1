// Remeshing at intake: sharp edges kept, coarse meshes refined, fine ones left alone, and a
// 12-face cube zipped end to end.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_build.hpp"
#include "zipit/mesh/remesh.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/topology.hpp"
#include "zipit/pipeline/detail/intake_remesh.hpp"
#include "zipit/pipeline/pipeline.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

// The cube [-h, h]^3 as 12 triangles.
Mesh cube(double h) {
  PolygonSoup s;
  for (int i = 0; i < 8; ++i) s.points.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  s.polygons = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return build_mesh(s).mesh;
}

// How far p is from the surface of the cube [-h, h]^3 (p is inside or on it).
double distance_to_cube(const Point_3& p, double h) {
  return h - std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
}

} // namespace

TEST_CASE("remesh: a cube stays a cube, its 12 edges and 8 corners kept", "[remesh]") {
  const double h = 1, edge = 0.2, eps = 1e-9;
  const RemeshResult r = remesh_isotropic(cube(h), edge);
  const Mesh& m = r.mesh;
  CHECK(r.sharp_edges == 12);
  CHECK(r.corners == 8);
  CHECK(m.number_of_faces() > 300);
  const TopologySummary t = topology_summary(m);
  CHECK(t.closed);
  CHECK(t.euler_characteristic == 2);

  double farthest = 0;
  int corners = 0;
  std::array<int, 12> on_edge{};
  for (Vertex v : m.vertices()) {
    const Point_3& p = m.point(v);
    farthest = std::max(farthest, std::abs(distance_to_cube(p, h)));
    const std::array<bool, 3> at_side = {std::abs(std::abs(p.x()) - h) < eps, std::abs(std::abs(p.y()) - h) < eps,
                                         std::abs(std::abs(p.z()) - h) < eps};
    const int sides = at_side[0] + at_side[1] + at_side[2];
    if (sides == 3) ++corners;
    if (sides == 2) { // on the cube edge along the free axis: index it by axis and the two signs
      const int axis = !at_side[0] ? 0 : !at_side[1] ? 1 : 2;
      const double a = axis == 0 ? p.y() : p.x(), b = axis == 2 ? p.y() : p.z();
      ++on_edge[std::size_t(4 * axis + 2 * (a > 0) + (b > 0))];
    }
  }
  CHECK(farthest < eps);
  CHECK(corners == 8);
  // Each edge of length 2 is split into pieces of about 0.2 (the remesher keeps them between 4/5
  // and 4/3 of the target): at least 2 / (4/3 0.2) - 1 = 6 vertices inside it.
  for (int count : on_edge) CHECK(count >= 6);
  // Flat faces stay flat, so the area is the cube's.
  CHECK(CGAL::to_double(CGAL::Polygon_mesh_processing::area(m)) == Approx(24 * h * h).epsilon(1e-9));
}

TEST_CASE("remesh: only meshes too coarse or uneven for the ribbon are remeshed", "[remesh]") {
  const WorkLimits limits;
  SECTION("a 12-face cube is too coarse for 6 cylinders") {
    const Mesh m = cube(250);
    const double area = 6 * 500.0 * 500.0;
    const RemeshDecision d = remesh_need(m, detail::ribbon_needs(area, 6, 0, limits));
    CHECK_THAT(d.reason, Contains("too coarse"));
    CHECK(d.edge_length > 0);
    CHECK(d.edge_length <= 0.25 * area / 10000);
  }
  SECTION("a fine capsule is left alone") {
    Mesh m = make_capsule({1.0, 2.0, 64});
    scale_mesh(m, 125); // 500 mm long
    const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(m));
    const RemeshDecision d = remesh_need(m, detail::ribbon_needs(area, 6, 0, limits));
    CHECK(d.reason.empty());
    PipelineOptions o;
    o.auto_k = 6;
    const RemeshReport report = detail::remesh_at_intake(m, o);
    CHECK_FALSE(report.remeshed);
    CHECK(report.faces_after == report.faces_before);
  }
  SECTION("long edges on a mesh with enough faces make it uneven") {
    const Mesh m = cube(250);
    RemeshNeeds needs;
    needs.min_faces = 10;
    needs.max_edge = 100;
    needs.edge_length = 50;
    CHECK_THAT(remesh_need(m, needs).reason, Contains("uneven"));
  }
  SECTION("labels name the input's faces: an explicit edge length is refused with them") {
    Mesh m = cube(250);
    PipelineOptions o;
    o.labels.assign(12, 0);
    o.remesh.mode = RemeshMode::edge_length;
    o.remesh.edge_length = 20;
    REQUIRE_THROWS_AS(detail::remesh_at_intake(m, o), OptionError);
    o.remesh.mode = RemeshMode::automatic;
    CHECK_FALSE(detail::remesh_at_intake(m, o).remeshed);
  }
  SECTION("an edge length that makes too many faces is refused before the work") {
    RemeshOptions o;
    o.max_faces = 1000;
    REQUIRE_THROWS_WITH(remesh_isotropic(cube(1), 0.01, o), Contains("more than 1000"));
  }
}

TEST_CASE("remesh: a 12-face cube zips end to end", "[remesh][pipeline]") {
  // The default width on a cube (150 mm at 500 mm) remeshes it to about 2500 faces: low resolution.
  PipelineOptions o;
  o.auto_k = 6;
  const PipelineResult r = run_pipeline(cube(1), o);
  CHECK(r.remesh.remeshed);
  CHECK(r.remesh.faces_before == 12);
  CHECK(r.remesh.faces_after >= 2000);
  CHECK(r.remesh.sharp_edges == 12);
  CHECK(r.decomposition.cylinders.size() == 6);
  CHECK(r.ribbon_metrics.interior_vertices == 0);
  // The default ribbon (150 mm on a 500 mm cube) cuts across corners; remeshing keeps it near.
  CHECK(r.ribbon_metrics.hausdorff / r.ribbon_metrics.bbox_diagonal < 0.15);
  CHECK(r.layout.pieces.size() >= 1);
}

TEST_CASE("remesh: on a cube the curve crosses its interface straight though the 3D chords bend over an edge",
          "[remesh][spiral]") {
  // K from the shape: two cylinders, one crossing, on a cube edge's neighbourhood. The chords to
  // the samples either side bend by the dihedral angle; within the surface the curve goes on.
  PipelineOptions o;
  o.auto_k = -1;
  o.stop_after = PipelineStage::spiral;
  const PipelineResult r = run_pipeline(cube(1), o);
  REQUIRE(r.spiral.kink_degrees.size() >= 1);
  REQUIRE(r.spiral.crossing_turn_degrees.size() == r.spiral.kink_degrees.size());
  const double chords = *std::max_element(r.spiral.kink_degrees.begin(), r.spiral.kink_degrees.end());
  const double turn = *std::max_element(r.spiral.crossing_turn_degrees.begin(), r.spiral.crossing_turn_degrees.end());
  INFO("3D chord angle " << chords << ", turn within the surface " << turn);
  CHECK(chords > 30);
  CHECK(turn < 5);
}
