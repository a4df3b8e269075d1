#include <catch2/catch.hpp>

#include <limits>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_build.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

PolygonSoup tetrahedron() {
  PolygonSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.polygons = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return s;
}

PolygonSoup quad_cube() {
  PolygonSoup s;
  for (int i = 0; i < 8; ++i) s.points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  s.polygons = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return s;
}

// A strip of n quads (2n triangles) in the plane z = 0: a disk.
PolygonSoup strip(int n) {
  PolygonSoup s;
  for (int i = 0; i <= n; ++i) {
    s.points.emplace_back(i, 0, 0);
    s.points.emplace_back(i, 1, 0);
  }
  for (std::size_t i = 0; i < std::size_t(n); ++i) {
    s.polygons.push_back({2 * i, 2 * i + 2, 2 * i + 1});
    s.polygons.push_back({2 * i + 1, 2 * i + 2, 2 * i + 3});
  }
  return s;
}

} // namespace

TEST_CASE("mesh_build: a tetrahedron is a closed genus-0 surface", "[mesh_build]") {
  BuiltMesh m = build_mesh(tetrahedron());
  REQUIRE(m.mesh.number_of_faces() == 4);
  REQUIRE(m.mesh.number_of_vertices() == 4);
  REQUIRE(m.report.notes.empty());
  const TopologySummary t = topology_summary(m.mesh);
  CHECK(t.closed);
  CHECK(t.genus == 0);
  CHECK(t.euler_characteristic == 2);
}

TEST_CASE("mesh_build: quads are triangulated and the change is reported", "[mesh_build]") {
  BuiltMesh m = build_mesh(quad_cube());
  REQUIRE(m.mesh.number_of_faces() == 12);
  REQUIRE(m.report.triangulated_polygons == 6);
  REQUIRE_THAT(m.report.notes.at(0), Contains("split 6 faces"));
  CHECK(topology_summary(m.mesh).closed);
  CHECK(genus(m.mesh) == 0);
}

TEST_CASE("mesh_build: inconsistent orientation is repaired and reported", "[mesh_build]") {
  PolygonSoup s = tetrahedron();
  std::swap(s.polygons[2][0], s.polygons[2][1]);
  BuiltMesh m = build_mesh(s);
  REQUIRE(m.report.reoriented_faces == 1);
  REQUIRE_THAT(m.report.notes.at(0), Contains("flipped 1 faces"));
  CHECK(topology_summary(m.mesh).closed);
}

TEST_CASE("mesh_build: unused vertices are dropped and reported", "[mesh_build]") {
  PolygonSoup s = tetrahedron();
  s.points.emplace_back(5, 5, 5);
  BuiltMesh m = build_mesh(s);
  CHECK(m.mesh.number_of_vertices() == 4);
  CHECK(m.report.dropped_unused_vertices == 1);
}

TEST_CASE("mesh_build: each bad soup is refused with a message naming the problem", "[mesh_build][errors]") {
  SECTION("empty") {
    REQUIRE_THROWS_WITH(build_mesh(PolygonSoup{}), Contains("empty mesh"));
  }
  SECTION("non-finite coordinate") {
    PolygonSoup s = tetrahedron();
    s.points[2] = Point_3(0, std::numeric_limits<double>::quiet_NaN(), 0);
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("vertex 2 has a non-finite coordinate"));
    s.points[2] = Point_3(0, std::numeric_limits<double>::infinity(), 0);
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("vertex 2 has a non-finite coordinate"));
  }
  SECTION("index out of range") {
    PolygonSoup s = tetrahedron();
    s.polygons[3][1] = 9;
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("face 3 refers to vertex 9") && Contains("only 4 vertices"));
  }
  SECTION("too few corners") {
    PolygonSoup s = tetrahedron();
    s.polygons[1] = {0, 1};
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("face 1 has 2 corners"));
  }
  SECTION("repeated corner") {
    PolygonSoup s = tetrahedron();
    s.polygons[0] = {0, 2, 0};
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("face 0 is degenerate") && Contains("vertex 0 twice"));
  }
  SECTION("zero-area face") {
    PolygonSoup s = strip(2);
    s.points.emplace_back(0.5, 0, 0); // on the edge (0, 2)
    s.polygons.push_back({0, 6, 2});
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("face 4 is degenerate"));
  }
  SECTION("duplicate faces") {
    PolygonSoup s = strip(3);
    s.polygons.push_back({2, 4, 3});
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("face 2 and face 6 are duplicates"));
  }
  SECTION("non-manifold edge") {
    PolygonSoup s = strip(1);
    s.points.emplace_back(0.5, 0.5, 1); // a fin on the diagonal (1, 2)
    s.polygons.push_back({1, 2, 4});
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("non-manifold edge (1, 2)") && Contains("3 faces"));
  }
  SECTION("non-manifold vertex") {
    PolygonSoup s = tetrahedron();
    const std::size_t base = s.points.size();
    s.points.emplace_back(-1, 0, 0);
    s.points.emplace_back(0, -1, 0);
    s.points.emplace_back(0, 0, -1);
    s.polygons.push_back({0, base, base + 1}); // second tetrahedron touching at vertex 0
    s.polygons.push_back({0, base + 1, base + 2});
    s.polygons.push_back({0, base + 2, base});
    s.polygons.push_back({base, base + 2, base + 1});
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("non-manifold vertex 0"));
  }
  SECTION("several components") {
    PolygonSoup s = tetrahedron();
    for (const Point_3& p : tetrahedron().points) s.points.push_back(p + Vector_3(5, 0, 0));
    for (auto f : tetrahedron().polygons) {
      for (auto& v : f) v += 4;
      s.polygons.push_back(f);
    }
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("2 connected components") && Contains("4, 4 faces"));
    MeshCheckOptions allow;
    allow.allow_several_components = true;
    REQUIRE(topology_summary(build_mesh(s, allow).mesh).components == 2);
  }
  SECTION("non-orientable") {
    // Moebius strip: a strip of quads whose ends are glued with a half twist.
    PolygonSoup s;
    const int n = 8;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * 3.14159265358979 * i / n;
      for (double w : {-0.3, 0.3}) {
        s.points.emplace_back((1 + w * std::cos(t / 2)) * std::cos(t), (1 + w * std::cos(t / 2)) * std::sin(t),
                              w * std::sin(t / 2));
      }
    }
    for (std::size_t i = 0; i < std::size_t(n); ++i) {
      std::size_t a = 2 * i, b = 2 * i + 1, c = (2 * i + 2) % (2 * n), d = (2 * i + 3) % (2 * n);
      if (i == std::size_t(n - 1)) std::swap(c, d); // the half twist
      s.polygons.push_back({a, c, b});
      s.polygons.push_back({b, c, d});
    }
    REQUIRE_THROWS_WITH(build_mesh(s), Contains("not orientable"));
  }
}

TEST_CASE("mesh_build: coordinates too large or a mesh too small are named as such", "[mesh_build][errors]") {
  PolygonSoup huge = tetrahedron();
  for (Point_3& p : huge.points) p = Point_3(p.x() * 1e300, p.y() * 1e300, p.z() * 1e300);
  REQUIRE_THROWS_WITH(build_mesh(huge), Contains("vertex 2 has the coordinate 1e+300") && Contains("up to 1e+30") &&
                                            !Contains("degenerate"));
  PolygonSoup tiny = tetrahedron();
  for (Point_3& p : tiny.points) p = Point_3(p.x() * 1e-100, p.y() * 1e-100, p.z() * 1e-100);
  REQUIRE_THROWS_WITH(build_mesh(tiny), Contains("only 1e-100 across") && !Contains("degenerate"));
  // Within the bounds the same shape builds: the check does not refuse real models.
  for (double scale : {1e-25, 1e25}) {
    PolygonSoup scaled = tetrahedron();
    for (Point_3& p : scaled.points) p = Point_3(p.x() * scale, p.y() * scale, p.z() * scale);
    CHECK(build_mesh(scaled).mesh.number_of_faces() == 4);
  }
  // An unused far-away point is dropped, not refused.
  PolygonSoup stray = tetrahedron();
  stray.points.emplace_back(1e300, 0, 0);
  CHECK(build_mesh(stray).report.dropped_unused_vertices == 1);
}

TEST_CASE("mesh_build: the reader's notes come first in the report", "[mesh_build]") {
  PolygonSoup s = quad_cube();
  s.notes.push_back("skipped 2 'l' elements");
  const BuiltMesh m = build_mesh(s);
  REQUIRE(m.report.notes.size() == 2);
  CHECK(m.report.notes[0] == "skipped 2 'l' elements");
  CHECK_THAT(m.report.notes[1], Contains("split 6 faces"));
}
