#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;
namespace PMP = CGAL::Polygon_mesh_processing;
constexpr double pi = 3.14159265358979323846;

namespace {
void require_watertight(const Mesh& mesh) {
  REQUIRE(CGAL::is_closed(mesh));
  REQUIRE_FALSE(PMP::does_self_intersect(mesh));
  REQUIRE(PMP::does_bound_a_volume(mesh));
  REQUIRE(PMP::volume(mesh) > 0); // outward orientation
}
} // namespace

TEST_CASE("shapes: tube is open, genus 0, on its cylinder, facing outward", "[shapes]") {
  const TubeOptions o{1.25, 3.0, 24, 0};
  const Mesh tube = make_tube(o);
  const TopologySummary t = topology_summary(tube);
  CHECK_FALSE(t.closed);
  CHECK(t.boundary_loops == 2);
  CHECK(t.genus == 0);
  for (Vertex v : tube.vertices()) {
    const Point_3& p = tube.point(v);
    REQUIRE(std::hypot(p.x(), p.y()) == Approx(o.radius).epsilon(1e-12));
    REQUIRE(p.z() >= -1e-12);
    REQUIRE(p.z() <= o.length + 1e-12);
  }
  for (Face f : tube.faces()) {
    const Vector_3 n = PMP::compute_face_normal(f, tube);
    Point_3 c = CGAL::centroid(tube.point(tube.source(tube.halfedge(f))),
                               tube.point(tube.target(tube.halfedge(f))),
                               tube.point(tube.target(tube.next(tube.halfedge(f)))));
    REQUIRE(n * Vector_3(c.x(), c.y(), 0) > 0);
  }
  CHECK(make_tube({1.0, 4.0, 8, 5}).number_of_faces() == 2 * 8 * 4);
}

TEST_CASE("shapes: capsule and torus are watertight, of the right genus and volume", "[shapes]") {
  const CapsuleOptions c{0.8, 1.5, 48};
  const Mesh capsule = make_capsule(c);
  require_watertight(capsule);
  CHECK(genus(capsule) == 0);
  CHECK(PMP::volume(capsule) == Approx(pi * c.radius * c.radius * c.length + 4.0 / 3 * pi * std::pow(c.radius, 3)).epsilon(0.01));

  const TorusOptions r{2.0, 0.6, 64, 0};
  const Mesh torus = make_torus(r);
  require_watertight(torus);
  CHECK(genus(torus) == 1);
  CHECK(PMP::volume(torus) == Approx(2 * pi * pi * r.major_radius * r.minor_radius * r.minor_radius).epsilon(0.03));
}

TEST_CASE("shapes: open T has three open ends, genus 0, and the paper's three regions", "[shapes]") {
  TShapeOptions o;
  o.resolution = 8;
  const TShape tee = make_t_shape(o);
  const TopologySummary t = topology_summary(tee.mesh);
  CHECK(t.boundary_loops == 3);
  CHECK(t.genus == 0);
  CHECK(t.components == 1);
  CHECK_FALSE(PMP::does_self_intersect(tee.mesh));
  REQUIRE(tee.labels.size() == tee.mesh.number_of_faces());
  CHECK(std::set<int>(tee.labels.begin(), tee.labels.end()) == std::set<int>{0, 1, 2});
  // Left arm faces lie at x < 0, right arm at x > 0, the stem below the bar's axis.
  for (Face f : tee.mesh.faces()) {
    const Point_3 p = tee.mesh.point(tee.mesh.source(tee.mesh.halfedge(f)));
    const int label = tee.labels[f.idx()];
    if (label == 0) REQUIRE(p.x() < 0.1 * o.arm_radius);
    if (label == 1) REQUIRE(p.x() > -0.1 * o.arm_radius);
    if (label == 2) REQUIRE(p.y() < o.arm_radius);
  }
}

TEST_CASE("shapes: closed T is watertight genus 0 with a hole label at each arm end", "[shapes]") {
  TShapeOptions o;
  o.resolution = 8;
  o.closed = true;
  const TShape tee = make_t_shape(o);
  require_watertight(tee.mesh);
  CHECK(genus(tee.mesh) == 0);
  CHECK(std::set<int>(tee.labels.begin(), tee.labels.end()) == std::set<int>{-1, 0, 1, 2});
}

TEST_CASE("shapes: face counts grow with the square of the resolution", "[shapes]") {
  for (auto res : {8, 16, 32}) {
    TShapeOptions o;
    o.resolution = res;
    const double faces = double(make_t_shape(o).mesh.number_of_faces());
    CHECK(faces / (res * res) == Approx(42).epsilon(0.1));
    const double tube_faces = double(make_tube({1.0, 4.0, res * 4}).number_of_faces());
    CHECK(tube_faces / (16.0 * res * res) == Approx(1.47).epsilon(0.1));
  }
}
