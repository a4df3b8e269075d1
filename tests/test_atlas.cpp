// The CylinderAtlas hand-off: both factories accept valid charts, refuse each broken invariant
// naming the chart and the vertex, and the stages after it run on a caller's own chart.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <CGAL/boost/graph/iterator.h>

#include "../examples/tube_chart.hpp"
#include "zipit/atlas/cylinder_atlas.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/decompose/labels.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/spiral/spiral.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Parameterized {
  Mesh mesh;
  Decomposition d;
  Parameterization param;
};

Parameterized parameterized(Mesh mesh, const std::vector<int>& labels) {
  Parameterized p{std::move(mesh), {}, {}};
  p.d = decompose(p.mesh, labels);
  p.param = parameterize(p.mesh, p.d);
  return p;
}

Parameterized tee() {
  TShapeOptions o;
  o.resolution = 6;
  TShape t = make_t_shape(o);
  return parameterized(std::move(t.mesh), t.labels);
}

Parameterized torus() {
  const std::string dir = std::string(ZIPIT_SOURCE_DIR) + "/data/";
  Mesh mesh = read_mesh(dir + "torus.off").mesh;
  const FaceLabels labels = read_labels(dir + "torus.labels", mesh.number_of_faces());
  return parameterized(std::move(mesh), labels);
}

Parameterized tube() {
  Mesh mesh = make_tube({1.0, 3.0, 32, 0, true});
  const std::size_t faces = mesh.number_of_faces();
  return parameterized(std::move(mesh), std::vector<int>(faces, 0));
}

CylinderAtlas atlas_of(const Parameterized& p) { return cylinder_atlas_from_param(p.mesh, p.d, p.param); }

AtlasParts one_chart(AtlasChart chart) {
  AtlasParts parts;
  parts.charts.push_back(std::move(chart));
  return parts;
}

// `p` with one uv of cylinder c moved by d.
Parameterized moved(Parameterized p, int c, Vertex v, const Eigen::Vector2d& d) {
  p.param.cylinders[std::size_t(c)].uv[v.idx()] += d;
  return p;
}

std::string vertex_text(Vertex v) { return "vertex " + std::to_string(v.idx()); }

// What make_cylinder_atlas() derives, rechecked from the decomposition.
void require_matches_decomposition(const Parameterized& p, const CylinderAtlas& atlas) {
  REQUIRE(atlas.size() == p.d.cylinders.size());
  CHECK(atlas.adjacency() == p.d.adjacency);
  CHECK(atlas.source() == "solver " + p.param.solver);
  for (std::size_t c = 0; c < atlas.size(); ++c) {
    const AtlasChart& chart = atlas.chart(int(c));
    CHECK(chart.period == p.param.cylinders[c].width);
    CHECK(chart.height == p.param.cylinders[c].height);
    CHECK(chart.far_loop_open == (p.d.cylinders[c].far_loop.kind == LoopKind::open));
  }
  REQUIRE(atlas.interfaces().size() == p.d.interfaces.size());
  for (std::size_t i = 0; i < atlas.interfaces().size(); ++i) {
    const AtlasInterface& arc = atlas.interfaces()[i];
    const Interface& in = p.d.interfaces[i];
    CHECK(arc.chart_a == in.cylinder_a);
    CHECK(arc.chart_b == in.cylinder_b);
    REQUIRE(arc.edges.size() == in.halfedges.size());
    CHECK(arc.length == Approx(in.length).epsilon(1e-12));
    CHECK(arc.points.size() == in.vertices.size());
    const AtlasChart &A = atlas.chart(arc.chart_a), &B = atlas.chart(arc.chart_b);
    for (std::size_t e = 0; e < arc.edges.size(); ++e) {
      // Both copies of the edge are copies of the same surface halfedge, in its direction.
      const Halfedge h = in.halfedges[e];
      for (int k = 0; k < 2; ++k) {
        const Vertex surface = k == 0 ? p.mesh.source(h) : p.mesh.target(h);
        CHECK(A.surface_vertex[arc.edges[e].a[std::size_t(k)].idx()] == surface);
        CHECK(B.surface_vertex[arc.edges[e].b[std::size_t(k)].idx()] == surface);
      }
    }
  }
  std::size_t copies = 0;
  for (const AtlasJunction& j : atlas.junctions()) copies += j.copies.size();
  CHECK(atlas.junctions().size() == p.d.junctions.size());
  CHECK(copies >= 3 * p.d.junctions.size()); // a copy in every chart that meets there
}

} // namespace

TEST_CASE("atlas: the factory from a decomposition accepts the T, the torus and the tube", "[atlas]") {
  for (const auto& make : {tee, torus, tube}) {
    const Parameterized p = make();
    const CylinderAtlas atlas = atlas_of(p);
    require_matches_decomposition(p, atlas);
  }
}

TEST_CASE("atlas: each broken invariant is refused naming the chart and the vertex", "[atlas][errors]") {
  const Parameterized p = tee();
  const int c = 1;
  const Cylinder& cyl = p.d.cylinders[std::size_t(c)];
  const double l = p.param.cylinders[std::size_t(c)].width;

  SECTION("a seam copy moved") {
    const Vertex a = cyl.cut.seam_a[cyl.cut.seam_a.size() / 2];
    REQUIRE_THROWS_WITH(atlas_of(moved(p, c, a, {0, 1e-3 * l})),
                        Contains("chart 1: " + vertex_text(a) + " (seam point") && Contains("not by the period"));
  }
  SECTION("a loop tilted") {
    const Vertex v = cyl.cut.open_loop[cyl.cut.open_loop.size() / 2];
    REQUIRE_THROWS_WITH(atlas_of(moved(p, c, v, {0, 1e-3 * l})),
                        Contains("chart 1: " + vertex_text(v) + " on the open loop") && Contains("horizontal"));
  }
  SECTION("the rotation by pi broken") {
    const CylinderAtlas atlas = atlas_of(p);
    const AtlasInterface& arc = atlas.interfaces()[0];
    const InterfaceEdge& e = arc.edges[arc.edges.size() / 2];
    const AtlasChart& B = atlas.chart(arc.chart_b);
    REQUIRE(e.b[1] != B.seam_a.back());
    REQUIRE(e.b[1] != B.seam_b.back());
    // Along the loop, so it stays horizontal; by far less than an edge, so nothing flips.
    const Parameterized q = moved(p, arc.chart_b, e.b[1], {1e-4 * l, 0});
    const std::string copy = "chart " + std::to_string(arc.chart_b) + "'s vertex " + std::to_string(e.b[0].idx()) +
                             " -> " + std::to_string(e.b[1].idx()) + " runs";
    REQUIRE_THROWS_WITH(atlas_of(q), Contains("interface 0 (charts ") && Contains(copy) && Contains("turned by pi"));
  }
  SECTION("a triangle flipped") {
    Parameterized q = p;
    std::vector<Eigen::Vector2d>& uv = q.param.cylinders[std::size_t(c)].uv;
    const Mesh& m = cyl.cut.mesh;
    Vertex inner;
    for (Vertex v : m.vertices()) {
      if (!m.is_border(v)) inner = v;
    }
    // Across a neighbour: the triangles between them turn over.
    const Vertex next = m.source(m.halfedge(inner)); // halfedge(v) points at v
    uv[inner.idx()] = 2 * uv[next.idx()] - uv[inner.idx()];
    Face first;
    for (Face f : m.faces()) {
      std::vector<Eigen::Vector2d> t;
      for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) t.push_back(uv[v.idx()]);
      const Eigen::Vector2d e1 = t[1] - t[0], e2 = t[2] - t[0];
      if (!(e1.x() * e2.y() - e1.y() * e2.x() > 0)) {
        first = f;
        break;
      }
    }
    REQUIRE(first != Face());
    std::string corners;
    for (Vertex v : CGAL::vertices_around_face(m.halfedge(first), m)) {
      corners += (corners.empty() ? "" : ", ") + std::to_string(v.idx());
    }
    REQUIRE_THROWS_WITH(atlas_of(q), Contains("chart 1: triangle " + std::to_string(first.idx()) + " (vertices " +
                                              corners + ") is flipped"));
  }
  SECTION("sizes and values") {
    Parameterized fewer = p;
    fewer.param.cylinders.pop_back();
    CHECK_THROWS_WITH(atlas_of(fewer), Contains("2 cylinders") && Contains("decomposition 3"));
    Parameterized short_uv = p;
    short_uv.param.cylinders[1].uv.pop_back();
    CHECK_THROWS_WITH(atlas_of(short_uv), Contains("chart 1: ") && Contains("uv for"));
    Parameterized nan_uv = p;
    nan_uv.param.cylinders[2].uv[0].x() = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(atlas_of(nan_uv), Contains("chart 2: vertex 0 has a uv that is not finite"));
  }
}

TEST_CASE("atlas: the chart factory checks a caller's own charts", "[atlas][errors]") {
  const AtlasChart good = zipit_example::tube_chart(1.0, 2.0, 16, 4);
  CHECK_NOTHROW(make_cylinder_atlas(one_chart(good)));

  AtlasParts reversed = one_chart(good);
  std::reverse(reversed.charts[0].open_loop.begin(), reversed.charts[0].open_loop.end());
  CHECK_THROWS_WITH(make_cylinder_atlas(reversed), Contains("chart 0: the loops must run"));

  AtlasParts wrong_period = one_chart(good);
  wrong_period.charts[0].period *= 1.01;
  CHECK_THROWS_WITH(make_cylinder_atlas(wrong_period), Contains("chart 0: vertex ") && Contains("not by the period"));

  AtlasParts dangling = one_chart(good);
  dangling.interfaces.emplace_back();
  dangling.interfaces[0].chart_b = 1; // there is no chart 1
  CHECK_THROWS_WITH(make_cylinder_atlas(dangling), Contains("interface 0 (charts 0-1)") && Contains("two charts"));

  // Within the tolerance, relative to the chart's size: a scaled-up tube takes the same error.
  AtlasParts rough = one_chart(zipit_example::tube_chart(1000.0, 2000.0, 16, 4));
  rough.charts[0].uv[rough.charts[0].seam_a[1].idx()].y() += 1e-4; // 1e-7 of the chart
  CHECK_NOTHROW(make_cylinder_atlas(rough));
  AtlasOptions strict;
  strict.relative_tolerance = 1e-9;
  CHECK_THROWS_WITH(make_cylinder_atlas(rough, strict), Contains("not by the period"));
  strict.relative_tolerance = -1;
  CHECK_THROWS_WITH(make_cylinder_atlas(rough, strict), Contains("atlas.relative_tolerance: "));
}

TEST_CASE("atlas: an analytic tube chart gives the helix, with no decomposition", "[atlas][spiral]") {
  const double r = 2, h = 5, w = 3;
  const int segments = 64;
  const CylinderAtlas atlas = make_cylinder_atlas(one_chart(zipit_example::tube_chart(r, h, segments, 10)));
  REQUIRE(atlas.adjacency() == std::vector<std::vector<int>>{{}});
  SpiralOptions so;
  so.windings = {w};
  so.sample_spacing = atlas.chart(0).period / segments * (1 + 1e-9); // samples on the facet edges
  const Spiral s = make_spiral(atlas, so);
  REQUIRE(s.lines.size() == 1);
  // On the facets uv x is stretched by the chord factor, exactly: the polyline through samples
  // on the facet edges is the curve, sqrt((w n chord)^2 + h^2) long.
  const double chord = 2 * r * std::sin(pi / segments);
  CHECK(s.length == Approx(std::hypot(w * segments * chord, h)).epsilon(1e-12));
  CHECK(s.length == Approx(std::hypot(w * 2 * pi * r, h)).epsilon(1e-3)); // the smooth helix
  for (const SpiralPoint& q : s.points) CHECK(std::hypot(q.position.x(), q.position.y()) <= r * (1 + 1e-12));
}
