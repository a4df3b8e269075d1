// Repair at intake: soups welded, slivers removed, orientation fixed, components kept or refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/repair.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

using Tri = std::array<std::size_t, 3>;

// The cube [0,1]^3 as 12 outward triangles over 8 corners (corner i has coordinates bits of i).
std::vector<Tri> cube_triangles() {
  return {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
          {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
}
Point_3 cube_corner(std::size_t i) { return Point_3(double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)); }

PolygonSoup indexed(const std::vector<Point_3>& points, const std::vector<Tri>& tris) {
  PolygonSoup s;
  s.points = points;
  for (const Tri& t : tris) s.polygons.push_back({t[0], t[1], t[2]});
  return s;
}

PolygonSoup cube_soup_indexed() {
  std::vector<Point_3> corners;
  for (std::size_t i = 0; i < 8; ++i) corners.push_back(cube_corner(i));
  return indexed(corners, cube_triangles());
}

// Every triangle with its own three corners, as an STL file stores them.
PolygonSoup cube_soup_unwelded() {
  PolygonSoup s;
  for (const Tri& t : cube_triangles()) {
    std::vector<std::size_t> p;
    for (std::size_t c : t) {
      p.push_back(s.points.size());
      s.points.push_back(cube_corner(c));
    }
    s.polygons.push_back(p);
  }
  return s;
}

bool mentions(const std::vector<std::string>& lines, const std::string& word) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(word) != std::string::npos; });
}

double smallest_area(const Mesh& m) {
  double a = HUGE_VAL;
  for (Face f : m.faces()) a = std::min(a, CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, m)));
  return a;
}

// A tetrahedron whose face (a, b, c) is split at m, a point near the middle of edge ab, with the
// sliver (a, b, m) closing the gap: the sliver has area `offset` * |ab| / 2.
PolygonSoup tetrahedron_with_sliver(double offset) {
  const Point_3 a(0, 0, 0), b(1, 0, 0), c(0.5, 1, 0), d(0.5, 0.4, 1);
  const Point_3 m(0.5, offset, 0);
  return indexed({a, b, c, d, m}, {{0, 4, 2}, {4, 1, 2}, {0, 1, 4}, {1, 0, 3}, {1, 3, 2}, {0, 2, 3}});
}

void check_closed_sphere(const Mesh& m) {
  const TopologySummary t = topology_summary(m);
  CHECK(t.euler_characteristic == 2);
  CHECK(t.boundary_loops == 0);
  CHECK(t.components == 1);
  CHECK(t.closed);
  CHECK(CGAL::Polygon_mesh_processing::is_outward_oriented(m));
}

} // namespace

TEST_CASE("repair: a triangle soup (STL) welds into a closed manifold", "[repair]") {
  // Unrepaired, the soup is twelve loose triangles.
  REQUIRE_THROWS_WITH(build_mesh(cube_soup_unwelded()), Contains("12 connected components"));
  const RepairedMesh r = repair_mesh(cube_soup_unwelded());
  CHECK(r.built.mesh.number_of_vertices() == 8);
  CHECK(r.built.mesh.number_of_faces() == 12);
  CHECK(r.built.mesh.number_of_edges() == 18);
  check_closed_sphere(r.built.mesh);
  REQUIRE(r.repairs.size() == 1);
  CHECK_THAT(r.repairs[0], Contains("welded 28 duplicated vertices"));
  CHECK(mentions(r.built.report.notes, "welded 28"));
}

TEST_CASE("repair: a mesh that needs nothing comes out unchanged and unreported", "[repair]") {
  const RepairedMesh r = repair_mesh(cube_soup_indexed());
  CHECK(r.repairs.empty());
  const BuiltMesh plain = build_mesh(cube_soup_indexed());
  REQUIRE(r.built.mesh.number_of_faces() == plain.mesh.number_of_faces());
  for (Vertex v : plain.mesh.vertices()) CHECK(r.built.mesh.point(v) == plain.mesh.point(v));
  for (Face f : plain.mesh.faces()) {
    CHECK(r.built.mesh.target(r.built.mesh.halfedge(f)) == plain.mesh.target(plain.mesh.halfedge(f)));
  }
}

TEST_CASE("repair: slivers and zero-length edges are removed", "[repair]") {
  SECTION("a sliver of area 5e-16 (a CAD export's), refused without repair") {
    REQUIRE_THROWS_WITH(build_mesh(tetrahedron_with_sliver(1e-15)), Contains("is degenerate"));
    const RepairedMesh r = repair_mesh(tetrahedron_with_sliver(1e-15));
    CHECK(mentions(r.repairs, "sliver"));
    CHECK(smallest_area(r.built.mesh) > 1e-3);
    check_closed_sphere(r.built.mesh);
  }
  SECTION("an exactly flat triangle") {
    const RepairedMesh r = repair_mesh(tetrahedron_with_sliver(0));
    CHECK(mentions(r.repairs, "sliver"));
    CHECK(smallest_area(r.built.mesh) > 1e-3);
    check_closed_sphere(r.built.mesh);
  }
  SECTION("a zero-length edge: two corners at one position") {
    PolygonSoup s = cube_soup_indexed();
    s.points.push_back(cube_corner(7)); // vertex 8 duplicates corner 7 ...
    s.polygons[2] = {4, 5, 8};          // ... and one face uses the copy
    s.polygons.push_back({7, 8, 6});    // a face with a zero-length edge (7, 8)
    const RepairedMesh r = repair_mesh(s);
    CHECK(mentions(r.repairs, "welded 1 duplicated vertex"));
    CHECK(mentions(r.repairs, "degenerate face"));
    CHECK(r.built.mesh.number_of_faces() == 12);
    check_closed_sphere(r.built.mesh);
  }
}

TEST_CASE("repair: a flipped face is turned, an inside-out surface turned outwards", "[repair]") {
  SECTION("one face flipped") {
    PolygonSoup s = cube_soup_indexed();
    std::swap(s.polygons[5][1], s.polygons[5][2]);
    const RepairedMesh r = repair_mesh(s);
    CHECK(mentions(r.repairs, "flipped 1 face"));
    check_closed_sphere(r.built.mesh);
    CHECK(CGAL::to_double(CGAL::Polygon_mesh_processing::volume(r.built.mesh)) == Approx(1.0));
  }
  SECTION("every face flipped") {
    PolygonSoup s = cube_soup_indexed();
    for (auto& p : s.polygons) std::swap(p[1], p[2]);
    const RepairedMesh r = repair_mesh(s);
    CHECK(mentions(r.repairs, "outwards"));
    check_closed_sphere(r.built.mesh);
  }
}

TEST_CASE("repair: several components are refused, or the largest kept when asked", "[repair]") {
  PolygonSoup s = cube_soup_indexed();
  // A tetrahedron away from the cube.
  const std::size_t o = s.points.size();
  for (const Point_3& p : {Point_3(5, 0, 0), Point_3(6, 0, 0), Point_3(5, 1, 0), Point_3(5, 0, 1)}) s.points.push_back(p);
  for (const Tri& t : std::vector<Tri>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}) {
    s.polygons.push_back({o + t[0], o + t[1], o + t[2]});
  }
  try {
    repair_mesh(s);
    FAIL("several components were accepted");
  } catch (const OptionError& e) {
    CHECK(e.option() == "repair.largest_component");
    CHECK_THAT(e.problem(), Contains("2 connected components (12, 4 faces)"));
  }
  RepairOptions keep;
  keep.largest_component = true;
  const RepairedMesh r = repair_mesh(s, keep);
  CHECK(r.built.mesh.number_of_faces() == 12);
  CHECK(r.built.mesh.number_of_vertices() == 8);
  CHECK(mentions(r.repairs, "kept the largest of 2 connected components (12 of 16 faces)"));
  check_closed_sphere(r.built.mesh);
}

TEST_CASE("repair: what cannot be repaired is refused with build_mesh's words", "[repair]") {
  PolygonSoup s = cube_soup_indexed();
  s.polygons[0][1] = 99;
  REQUIRE_THROWS_WITH(repair_mesh(s), Contains("face 0 refers to vertex 99"));
  PolygonSoup nan = cube_soup_indexed();
  nan.points[3] = Point_3(std::nan(""), 0, 0);
  REQUIRE_THROWS_WITH(repair_mesh(nan), Contains("vertex 3 has a non-finite coordinate"));
  RepairOptions bad;
  bad.sliver_area = -1;
  REQUIRE_THROWS_AS(repair_mesh(cube_soup_indexed(), bad), OptionError);
}
