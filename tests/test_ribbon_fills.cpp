// The ribbon's fills and the flat outline they make: no degenerate triangle, no notch.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <Eigen/Geometry>

#include "zipit/mesh/shapes.hpp"
#include "zipit/pipeline/pipeline.hpp"
#include "zipit/ribbon/detail/outline_flips.hpp"
#include "zipit/ribbon/detail/polygon_fill.hpp"
#include "zipit/ribbon/ribbon.hpp"

using namespace zipit;

namespace {

bool flat(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return (b - a).cross(c - a).norm() <= 1e-6 * longest || std::min({(b - a).norm(), (c - b).norm(), (a - c).norm()}) < 1e-9;
}

// Each triangle's corners are polygon indices in increasing order, and together the triangles
// tile the polygon: k - 2 of them, every polygon edge used once, every diagonal twice.
void check_tiling(const std::vector<std::array<int, 3>>& tris, int k) {
  REQUIRE(int(tris.size()) == k - 2);
  std::multiset<std::pair<int, int>> edges;
  for (const auto& t : tris) {
    CHECK(t[0] < t[1]);
    CHECK(t[1] < t[2]);
    for (int i = 0; i < 3; ++i) {
      const int a = t[std::size_t(i)], b = t[std::size_t((i + 1) % 3)];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  for (const auto& e : edges) {
    const bool side = e.second - e.first == 1 || (e.first == 0 && e.second == k - 1);
    CHECK(edges.count(e) == (side ? 1u : 2u));
  }
}

// The flat turn at each boundary vertex of a ribbon (pi minus its triangles' angles), degrees.
std::vector<double> flat_turns(const Ribbon& r) {
  const Mesh& m = r.mesh();
  std::vector<double> turn(m.number_of_vertices(), 180.0);
  for (Face f : m.faces()) {
    const auto c = r.corners(f);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d v = r.position(c[std::size_t(i)]);
      const Eigen::Vector3d a = r.position(c[std::size_t((i + 1) % 3)]) - v, b = r.position(c[std::size_t((i + 2) % 3)]) - v;
      turn[c[std::size_t(i)].idx()] -= std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
    }
  }
  return turn;
}

// The largest flat turn at a zipper vertex that only fills decide (no ruling at it) and that is
// not a corner of the outline by design (both its boundary neighbours are the next samples of
// its side).
double largest_fill_turn(const Ribbon& r) {
  const Mesh& m = r.mesh();
  const std::vector<double> turn = flat_turns(r);
  double worst = 0;
  for (Vertex v : m.vertices()) {
    if (r.side(v) == RibbonSide::open) continue;
    bool corner = false, ruling = false;
    for (Halfedge h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      const Vertex u = m.source(h);
      ruling = ruling || r.is_ruling(m.edge(h));
      if (m.is_border(m.edge(h)) && (r.side(u) != r.side(v) || std::abs(r.curve_point(u) - r.curve_point(v)) != 1)) corner = true;
    }
    if (!corner && !ruling) worst = std::max(worst, std::abs(turn[v.idx()]));
  }
  return worst;
}

PipelineResult t_ribbon(const std::vector<double>& windings) {
  TShapeOptions t;
  t.resolution = 10; // the bundled data/t_shape.off
  const TShape tee = make_t_shape(t);
  PipelineOptions o;
  o.labels = tee.labels;
  o.spiral.windings = windings;
  o.limits.max_spacing_fraction = 1; // 0.15 windings hardly wind: refused unless lifted
  o.stop_after = PipelineStage::ribbon;
  return run_pipeline(tee.mesh, o);
}

} // namespace

TEST_CASE("ribbon fills: two copies of one point and collinear corners make no degenerate triangle", "[ribbon]") {
  // A strip's end as at a short winding: the two copies of the last sample (indices 2 and 6) at
  // one point, the open loop (3-5) between them, three collinear points on the loop.
  const std::vector<Eigen::Vector3d> poly{{0, 0, 0}, {10, 0, 0}, {20, 5, 0},  {25, 10, 1},
                                          {25, 15, 2}, {25, 20, 3}, {20, 5, 0}, {10, 12, 0}};
  for (bool with_surface : {false, true}) {
    detail::SegmentDeviation deviation;
    if (with_surface) deviation = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::abs(a.z() - b.z()); };
    const auto tris = detail::optimal_polygon_fill(poly, deviation);
    check_tiling(tris, int(poly.size()));
    for (const auto& t : tris) {
      INFO(t[0] << " " << t[1] << " " << t[2]);
      CHECK_FALSE(flat(poly[std::size_t(t[0])], poly[std::size_t(t[1])], poly[std::size_t(t[2])]));
    }
  }
  // The predicate itself: a zero-length edge and three collinear corners are degenerate.
  CHECK(detail::degenerate_triangle(poly[2], poly[3], poly[6]));
  CHECK(detail::degenerate_triangle({0, 0, 0}, {1, 1, 1}, {3, 3, 3}));
  CHECK_FALSE(detail::degenerate_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
}

TEST_CASE("ribbon fills: the cheapest triangulation keeps its diagonals on the surface", "[ribbon]") {
  // A hexagon folded along its long diagonal 0-3: the other diagonals leave the fold's planes.
  const std::vector<Eigen::Vector3d> poly{{0, 0, 0}, {1, -1, 2}, {2, -1, 2}, {3, 0, 0}, {2, 1, 2}, {1, 1, 2}};
  const auto off_fold = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const bool same_side = (a.y() >= 0) == (b.y() >= 0) || a.y() == 0 || b.y() == 0;
    return same_side ? 0.0 : 100.0;
  };
  const auto tris = detail::optimal_polygon_fill(poly, off_fold);
  check_tiling(tris, 6);
  bool has_fold = false;
  for (const auto& t : tris) has_fold = has_fold || (t[0] == 0 && (t[1] == 3 || t[2] == 3));
  CHECK(has_fold);
}

TEST_CASE("ribbon: windings 1,1,0.15 on the T make no zero-length edge and no zero-area triangle", "[ribbon]") {
  const PipelineResult r = t_ribbon({1, 1, 0.15});
  const Ribbon& rb = r.ribbon;
  const Mesh& m = rb.mesh();
  REQUIRE(m.number_of_faces() > 0);
  for (Edge e : m.edges()) {
    const Halfedge h = m.halfedge(e);
    CHECK((rb.position(m.source(h)) - rb.position(m.target(h))).norm() > 1e-6);
  }
  for (Face f : m.faces()) {
    const auto c = rb.corners(f);
    CHECK_FALSE(flat(rb.position(c[0]), rb.position(c[1]), rb.position(c[2])));
  }
  // Still developable: every vertex on the one boundary loop.
  CHECK(m.number_of_faces() == m.number_of_vertices() - 2);
  for (Vertex v : m.vertices()) CHECK(m.is_border(v, false));
}

TEST_CASE("ribbon: the T's outline turns smoothly at its fills, without a V-notch", "[ribbon]") {
  // Before the fills were chosen for the outline, a zipper vertex next to the junction of the
  // T with windings 1,1,0.15 turned by 117 degrees (a fan of 11 fill triangles at it).
  for (const std::vector<double>& windings : {std::vector<double>{}, std::vector<double>{1, 1, 0.15}}) {
    const PipelineResult r = t_ribbon(windings);
    INFO("windings " << (windings.empty() ? "default" : "1,1,0.15"));
    CHECK(largest_fill_turn(r.ribbon) < 60);
    // The flips keep each region's rulings as edges.
    CHECK(r.ribbon.rulings().size() > 0);
    for (Halfedge h : r.ribbon.rulings()) CHECK(r.ribbon.is_ruling(r.ribbon.mesh().edge(h)));
  }
}

TEST_CASE("ribbon: outline flips lower the flat outline's curvature and keep rulings", "[ribbon]") {
  // A strip over a ridge: left side 0..3, right side 4..7 back; rulings 0-7 and 3-4 at its ends.
  std::vector<Eigen::Vector3d> P{{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0},
                                 {30, 10, 0}, {20, 10, 4}, {10, 10, 4}, {0, 10, 0}};
  // A fan from vertex 0 piles the turn onto it and onto 7.
  std::vector<std::array<int, 3>> tris{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 6}, {0, 6, 7}};
  const std::vector<std::array<std::size_t, 2>> rulings{{0, 7}, {3, 4}};
  auto curvature = [&](const std::vector<std::array<int, 3>>& t) {
    std::vector<double> sum(P.size(), 0.0);
    for (const auto& c : t) {
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d v = P[std::size_t(c[std::size_t(i)])];
        const Eigen::Vector3d a = P[std::size_t(c[std::size_t((i + 1) % 3)])] - v, b = P[std::size_t(c[std::size_t((i + 2) % 3)])] - v;
        sum[std::size_t(c[std::size_t(i)])] += std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
      }
    }
    double e = 0;
    for (double s : sum) e += (M_PI - s) * (M_PI - s) / 100;
    return e;
  };
  const double before = curvature(tris);
  const std::size_t flips = detail::flip_for_smooth_outline(P, tris, rulings, std::vector<char>(P.size(), 0));
  CHECK(flips > 0);
  CHECK(curvature(tris) < before);
  check_tiling(tris, int(P.size()));
  std::set<std::pair<int, int>> edges;
  for (const auto& t : tris) {
    for (int i = 0; i < 3; ++i) edges.insert({std::min(t[std::size_t(i)], t[std::size_t((i + 1) % 3)]), std::max(t[std::size_t(i)], t[std::size_t((i + 1) % 3)])});
  }
  CHECK(edges.count({0, 7}) == 1);
  CHECK(edges.count({3, 4}) == 1);
}
