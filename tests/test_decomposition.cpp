#include <catch2/catch.hpp>

#include <queue>

#include "decomposition_checks.hpp"
#include "test_support.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/eigen_adapters.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/decompose/labels.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

// Labels by the height of each face's first corner.
std::vector<int> bands_by_z(const Mesh& mesh, const std::vector<double>& cuts) {
  std::vector<int> labels;
  for (Face f : mesh.faces()) {
    double z = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) z += mesh.point(v).z() / 3;
    int band = 0;
    while (band < int(cuts.size()) && z > cuts[band]) ++band;
    labels.push_back(band);
  }
  return labels;
}

// An n x n grid of unit squares, each split into two triangles; face 2 * (y * n + x) + {0, 1}.
Mesh grid(int n) {
  Eigen::MatrixXd V((n + 1) * (n + 1), 3);
  Eigen::MatrixXi F(2 * n * n, 3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) V.row(y * (n + 1) + x) << x, y, 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      F.row(2 * (y * n + x)) << a, b, d;
      F.row(2 * (y * n + x) + 1) << a, d, c;
    }
  return mesh_from_matrices(V, F).mesh;
}

} // namespace

TEST_CASE("decomposition: the paper's T gives three cylinders meeting at two junctions", "[decomposition]") {
  for (bool closed : {false, true}) {
    INFO((closed ? "closed T with holes" : "open T"));
    TShapeOptions o;
    o.resolution = 10;
    o.closed = closed;
    const TShape tee = make_t_shape(o);
    const Decomposition d = decompose(tee.mesh, tee.labels);
    REQUIRE(d.cylinders.size() == 3);
    REQUIRE(d.interfaces.size() == 3);
    REQUIRE(d.junctions.size() == 2);
    for (const Interface& i : d.interfaces) CHECK_FALSE(i.closed);
    for (const auto& neighbours : d.adjacency) CHECK(neighbours.size() == 2);
    test::require_valid_decomposition(tee.mesh, d);
  }
}

TEST_CASE("decomposition: an open tube with one label is one cylinder with two open loops", "[decomposition]") {
  const Mesh tube = make_tube({1.0, 4.0, 24});
  const Decomposition d = decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
  REQUIRE(d.cylinders.size() == 1);
  CHECK(d.interfaces.empty());
  CHECK(d.adjacency.at(0).empty());
  const Cylinder& c = d.cylinders[0];
  CHECK(c.open_loop.kind == LoopKind::open);
  CHECK(c.far_loop.kind == LoopKind::open);
  // The shortest path climbs the zigzag of near-equilateral triangles: rise ~sqrt(3)/2 per edge.
  CHECK(c.seam_length >= 4.0);
  CHECK(c.seam_length <= 1.2 * 4.0);
  test::require_valid_decomposition(tube, d);
}

TEST_CASE("decomposition: a tube cut in two gives one closed interface", "[decomposition]") {
  const Mesh tube = make_tube({1.0, 4.0, 24});
  const Decomposition d = decompose(tube, bands_by_z(tube, {2.0}));
  REQUIRE(d.cylinders.size() == 2);
  REQUIRE(d.interfaces.size() == 1);
  CHECK(d.interfaces[0].closed);
  CHECK(d.junctions.empty());
  test::require_valid_decomposition(tube, d);
}

TEST_CASE("decomposition: each invalid region is refused with what to do", "[decomposition][errors]") {
  SECTION("region in two parts") {
    const Mesh tube = make_tube({1.0, 4.0, 24});
    std::vector<int> labels = bands_by_z(tube, {1.0, 3.0});
    for (int& l : labels) l = l == 2 ? 0 : l;
    REQUIRE_THROWS_WITH(decompose(tube, labels), Contains("region 0 is split into separate parts"));
  }
  SECTION("disk with no hole") {
    const Mesh capsule = make_capsule();
    REQUIRE_THROWS_WITH(decompose(capsule, bands_by_z(capsule, {1.0})),
                        Contains("region 0 is a disk with no hole") && Contains("remove a few faces inside region 0"));
  }
  SECTION("closed region") {
    const Mesh capsule = make_capsule();
    REQUIRE_THROWS_WITH(decompose(capsule, std::vector<int>(capsule.number_of_faces(), 0)),
                        Contains("region 0 is closed"));
  }
  SECTION("handle") {
    const Mesh torus = make_torus();
    REQUIRE_THROWS_WITH(decompose(torus, std::vector<int>(torus.number_of_faces(), 0)),
                        Contains("region 0 has a handle") && Contains("genus 1"));
  }
  SECTION("three loops") {
    TShapeOptions o;
    o.resolution = 6;
    const TShape tee = make_t_shape(o);
    REQUIRE_THROWS_WITH(decompose(tee.mesh, std::vector<int>(tee.mesh.number_of_faces(), 0)),
                        Contains("region 0 has too many boundaries") && Contains("3 boundary loops: 3 open") &&
                            Contains("split region 0"));
  }
  SECTION("band with two transition loops") {
    const Mesh tube = make_tube({1.0, 4.0, 24});
    REQUIRE_THROWS_WITH(decompose(tube, bands_by_z(tube, {1.0, 3.0})),
                        Contains("region 1 has no open boundary") && Contains("2 transition"));
  }
  SECTION("two open loops beside other regions") {
    const Mesh tube = make_tube({1.0, 4.0, 24});
    std::vector<int> labels = bands_by_z(tube, {1.0, 1.5});
    for (int& l : labels) l = l == 1 ? -1 : (l == 2 ? 1 : 0);
    REQUIRE_THROWS_WITH(decompose(tube, labels), Contains("does not touch any other region"));
  }
  SECTION("open boundary touching a transition") {
    const Mesh tube = make_tube({1.0, 4.0, 24});
    std::vector<int> labels = bands_by_z(tube, {2.0});
    // Remove one face of region 0 that borders region 1.
    for (Face f : tube.faces()) {
      bool borders = false;
      for (Halfedge h : CGAL::halfedges_around_face(tube.halfedge(f), tube)) {
        Face n = tube.face(tube.opposite(h));
        borders = borders || (n != Mesh::null_face() && labels[n.idx()] == 1);
      }
      if (labels[f.idx()] == 0 && borders) {
        labels[f.idx()] = -1;
        break;
      }
    }
    REQUIRE_THROWS_WITH(decompose(tube, labels), Contains("partly open and partly shared"));
  }
  SECTION("region touching itself at a vertex") {
    const Mesh g = grid(5);
    std::vector<int> labels(g.number_of_faces(), 0);
    auto cell = [&](int x, int y, int label) { labels[2 * (y * 5 + x)] = labels[2 * (y * 5 + x) + 1] = label; };
    for (auto [x, y] : {std::pair{1, 1}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 2}}) cell(x, y, 1);
    cell(2, 1, 2);
    REQUIRE_THROWS_WITH(decompose(g, labels), Contains("region 1 touches itself at vertex 14"));
  }
  SECTION("labels that do not fit the mesh") {
    const Mesh tube = make_tube();
    REQUIRE_THROWS_AS(decompose(tube, std::vector<int>(3, 0)), Error);
  }
}

TEST_CASE("decomposition: knot (genus 1) decomposes with a labels file that cuts it open", "[decomposition][cgal]") {
  const std::optional<Mesh> found = test::cgal_test_mesh("knot");
  if (!found) return;
  const Mesh& knot = *found;
  // Remove a growing geodesic ball (edge-path distance) around vertex 0 until it wraps around
  // the knot's tube; what is left is one tube with two open ends.
  std::vector<double> dist(knot.number_of_vertices(), HUGE_VAL);
  std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t>>, std::greater<>> q;
  dist[0] = 0;
  q.push({0, 0});
  while (!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    for (Halfedge h : CGAL::halfedges_around_source(Vertex(Mesh::size_type(u)), knot)) {
      const std::size_t w = knot.target(h).idx();
      const double nd = d + std::sqrt(CGAL::squared_distance(knot.point(Vertex(Mesh::size_type(u))), knot.point(knot.target(h))));
      if (nd < dist[w]) q.push({dist[w] = nd, w});
    }
  }
  const double max_dist = *std::max_element(dist.begin(), dist.end());
  test::ScratchDir dir;
  bool decomposed = false;
  for (double radius = 0.01 * max_dist; radius < 0.3 * max_dist && !decomposed; radius *= 1.2) {
    std::vector<int> labels;
    for (Face f : knot.faces()) {
      bool inside = false;
      for (Vertex v : CGAL::vertices_around_face(knot.halfedge(f), knot)) inside = inside || dist[v.idx()] < radius;
      labels.push_back(inside ? -1 : 0);
    }
    write_labels(dir / "knot.labels", labels, "knot cut open by a band around vertex 0");
    const std::vector<int> read_back = read_labels(dir / "knot.labels", knot.number_of_faces());
    try {
      const Decomposition d = decompose(knot, read_back);
      REQUIRE(d.cylinders.size() == 1);
      test::require_valid_decomposition(knot, d);
      decomposed = true;
    } catch (const Error&) { // ball not yet wrapped around the tube: try a larger one
    }
  }
  REQUIRE(decomposed);
}

TEST_CASE("decomposition: a mesh with removed elements is a user error, not an internal one", "[decomposition][errors]") {
  Mesh tube = make_tube({1.0, 4.0, 12});
  const std::vector<int> labels(tube.number_of_faces(), 0);
  tube.remove_face(*tube.faces().begin()); // marked removed, not yet collected
  REQUIRE(tube.has_garbage());
  REQUIRE_THROWS_AS(decompose(tube, labels), Error);
  REQUIRE_THROWS_WITH(decompose(tube, labels), Contains("collect_garbage"));
}
