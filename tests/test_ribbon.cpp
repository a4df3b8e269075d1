#include <catch2/catch.hpp>

#include <algorithm>

#include <cmath>
#include <map>

#include "option_checks.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/ribbon/ribbon_boundary.hpp"
#include "zipit/ribbon/ribbon.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/spiral/spiral.hpp"
#include "zipit/unfold/unfold.hpp"

using namespace zipit;

namespace {

struct Pipeline {
  Mesh mesh;
  Decomposition decomposition;
  Parameterization param;
  Spiral spiral;
  Ribbon ribbon;
};

Pipeline run(Mesh mesh, const std::vector<int>& labels, const SpiralOptions& so, const ParamOptions& po = {}) {
  Pipeline p{std::move(mesh), {}, {}, {}, {}};
  p.decomposition = decompose(p.mesh, labels);
  p.param = parameterize(p.mesh, p.decomposition, po);
  p.spiral = make_spiral(p.mesh, p.decomposition, p.param, so);
  p.ribbon = make_ribbon(p.mesh, p.decomposition, p.param, p.spiral);
  return p;
}

// Both copies of every zipped span of the curve, summed edge by edge in the flat layout; the
// largest difference over all spans. Spans end at turns and at piece cuts (where a copy jumps).
double flat_side_mismatch(const Ribbon& r, const Layout& layout, double& zipped_length) {
  // Flat length of each ribbon boundary edge between two consecutive copies of one side.
  std::map<std::pair<int, int>, double> flat; // (curve point, side) -> length to the next point
  for (const FlatPiece& piece : layout.pieces) {
    for (std::size_t i = 0; i < piece.outline.size(); ++i) {
      const int a = piece.outline[i], b = piece.outline[(i + 1) % piece.outline.size()];
      const RibbonVertex &va = r.vertices[std::size_t(piece.vertices[std::size_t(a)])],
                         &vb = r.vertices[std::size_t(piece.vertices[std::size_t(b)])];
      if (va.side == RibbonSide::open || va.side != vb.side) continue;
      const int lo = std::min(va.curve_point, vb.curve_point);
      if (std::abs(va.curve_point - vb.curve_point) != 1) continue;
      flat[{lo, int(va.side)}] = (piece.positions[std::size_t(a)] - piece.positions[std::size_t(b)]).norm();
    }
  }
  double worst = 0, left = 0, right = 0;
  zipped_length = 0;
  int last = -2;
  auto close = [&] {
    worst = std::max(worst, std::abs(left - right));
    left = right = 0;
  };
  for (const auto& [key, len] : flat) {
    if (key.second != 1) continue;
    auto other = flat.find({key.first, -1});
    if (other == flat.end()) continue;
    if (key.first != last + 1) close();
    left += len;
    right += other->second;
    zipped_length += len;
    last = key.first;
  }
  close();
  return worst;
}

void check_ribbon(const Ribbon& r) {
  const RibbonMetrics m = measure_ribbon(r, r.mesh(), 100);
  CHECK(m.interior_vertices == 0);
  CHECK(r.triangles.size() == r.vertices.size() - 2);
  // Each curve sample appears once per side, at one position.
  std::map<int, int> copies;
  for (const auto& v : r.vertices) if (v.side != RibbonSide::open) copies[v.curve_point] += int(v.side);
  for (const auto& [point, sum] : copies) REQUIRE(sum == 0);
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - a - t * ab).norm();
}

// Smallest distance between the outlines of two pieces (they do not cross: then it is the
// smallest vertex-to-edge distance either way).
double outline_distance(const FlatPiece& p, const FlatPiece& q) {
  double best = HUGE_VAL;
  for (const auto& [from, to] : {std::pair{&p, &q}, std::pair{&q, &p}}) {
    const std::size_t n = to->outline.size();
    for (int v : from->outline) {
      for (std::size_t k = 0; k < n; ++k) {
        best = std::min(best, point_segment_distance(from->positions[std::size_t(v)],
                                                     to->positions[std::size_t(to->outline[k])],
                                                     to->positions[std::size_t(to->outline[(k + 1) % n])]));
      }
    }
  }
  return best;
}

void check_layout(const Ribbon& r, const Layout& layout, const UnfoldOptions& uo) {
  CHECK(layout.flipped == 0);
  double longest = 0;
  for (const auto& t : r.triangles) longest = std::max(longest, (r.vertices[std::size_t(t[0])].position - r.vertices[std::size_t(t[1])].position).norm());
  CHECK(layout.max_edge_error <= 1e-9 * longest);
  std::size_t triangles = 0;
  for (const FlatPiece& piece : layout.pieces) {
    triangles += piece.triangles.size();
    // Inside the bed, with its margin.
    for (const auto& p : piece.positions) {
      REQUIRE(p.x() >= uo.margin - 1e-9);
      REQUIRE(p.y() >= uo.margin - 1e-9);
      REQUIRE(p.x() <= uo.bed_width - uo.margin + 1e-9);
      REQUIRE(p.y() <= uo.bed_height - uo.margin + 1e-9);
    }
    // No two triangles of a piece overlap (all pairs: the test meshes are small).
    for (std::size_t i = 0; i < piece.local_triangles.size(); ++i) {
      std::array<Eigen::Vector2d, 3> a;
      for (int k = 0; k < 3; ++k) a[std::size_t(k)] = piece.positions[std::size_t(piece.local_triangles[i][std::size_t(k)])];
      for (std::size_t j = i + 1; j < piece.local_triangles.size(); ++j) {
        std::array<Eigen::Vector2d, 3> b;
        for (int k = 0; k < 3; ++k) b[std::size_t(k)] = piece.positions[std::size_t(piece.local_triangles[j][std::size_t(k)])];
        REQUIRE_FALSE(triangles_overlap(a, b));
      }
    }
  }
  CHECK(triangles == r.triangles.size());
  // Pieces on one sheet keep the margin between them (the gap a laser and a seam allowance need).
  for (std::size_t a = 0; a < layout.pieces.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      const FlatPiece &p = layout.pieces[a], &q = layout.pieces[b];
      if (p.sheet != q.sheet) continue;
      INFO("pieces " << a << " and " << b << " on sheet " << p.sheet);
      CHECK(outline_distance(p, q) >= uo.margin * (1 - 1e-9));
    }
  }
  double zipped = 0;
  CHECK(flat_side_mismatch(r, layout, zipped) < 1e-6);
  CHECK(zipped > 0);
}

} // namespace

TEST_CASE("ribbon: exact overlap predicate", "[ribbon]") {
  using T = std::array<Eigen::Vector2d, 3>;
  const T a{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  CHECK(triangles_overlap(a, T{Eigen::Vector2d(0.2, 0.2), Eigen::Vector2d(2, 0.2), Eigen::Vector2d(0.2, 2)}));
  CHECK_FALSE(triangles_overlap(a, T{Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1)})); // shared edge
  CHECK_FALSE(triangles_overlap(a, T{Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 1)})); // shared corner
  CHECK_FALSE(triangles_overlap(a, T{Eigen::Vector2d(3, 3), Eigen::Vector2d(4, 3), Eigen::Vector2d(3, 4)}));
}

TEST_CASE("ribbon: a helix on a tube unfolds to one straight strip of the pitch's width", "[ribbon]") {
  TubeOptions o{30.0, 120.0, 64, 24, false}; // mm
  Mesh tube = make_tube(o);
  const std::size_t faces = tube.number_of_faces();
  SpiralOptions so;
  so.windings = {4};
  // One sample column per facet column: every quad between two rulings then lies in one planar
  // facet and the strip develops exactly (finer or offset samples cut chords through the facets).
  so.sample_spacing = 2 * o.radius * std::sin(3.14159265358979 / o.segments) * (1 + 1e-9);
  ParamOptions exact; // the samples must sit on the facet edges, not a micrometre off
  exact.relative_tolerance = 1e-14;
  const Pipeline p = run(std::move(tube), std::vector<int>(faces, 0), so, exact);
  check_ribbon(p.ribbon);
  CHECK(p.ribbon.fill_regions == 2); // the two open ends
  UnfoldOptions uo;
  uo.bed_width = 2000;
  uo.bed_height = 2000;
  const Layout layout = unfold(p.ribbon, uo);
  REQUIRE(layout.pieces.size() == 1);
  check_layout(p.ribbon, layout, uo);
  // A developable tube rolls out to a straight strip: each side of the curve is a straight line
  // in the plane, and the two are parallel at distance pitch * cos(helix angle).
  const FlatPiece& piece = layout.pieces[0];
  std::vector<Eigen::Vector2d> left, right;
  for (std::size_t i = 0; i < piece.vertices.size(); ++i) {
    const RibbonVertex& v = p.ribbon.vertices[std::size_t(piece.vertices[i])];
    // Away from the two ends, whose fills take chords of the polygonal tube.
    const int n = int(p.spiral.points.size());
    if (v.curve_point < n / 6 || v.curve_point > n - n / 6) continue;
    if (v.side == RibbonSide::left) left.push_back(piece.positions[i]);
    if (v.side == RibbonSide::right) right.push_back(piece.positions[i]);
  }
  auto line_fit = [](const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& origin, Eigen::Vector2d& dir) {
    origin = pts.front();
    dir = (pts.back() - pts.front()).normalized();
    double worst = 0;
    for (const auto& q : pts) worst = std::max(worst, std::abs((q - origin).x() * dir.y() - (q - origin).y() * dir.x()));
    return worst;
  };
  Eigen::Vector2d o1, d1, o2, d2;
  const double circumference = p.param.cylinders[0].width, pitch = o.length / 4;
  const double strip = (left.back() - left.front()).norm();
  CHECK(strip > 2 * circumference);
  // Straight and parallel to 1e-5 (micrometres over the strip: the parameterization is an
  // isometry to its solver tolerance, so the samples sit that close to the facet edges).
  CHECK(line_fit(left, o1, d1) < 1e-5 * strip);
  CHECK(line_fit(right, o2, d2) < 1e-5 * strip);
  CHECK(std::abs(d1.x() * d2.y() - d1.y() * d2.x()) < 1e-5);
  const double gap = std::abs((o2 - o1).x() * d1.y() - (o2 - o1).y() * d1.x());
  const double helix_angle = std::atan2(pitch, circumference);
  CHECK(gap == Approx(pitch * std::cos(helix_angle)).epsilon(1e-4));
  // The rulings are the pitch long: straight segments along the axis.
  const RibbonMetrics m = measure_ribbon(p.ribbon, p.mesh);
  CHECK(m.width_mean == Approx(pitch).epsilon(1e-9));
  CHECK(m.width_cv < 1e-9);
  CHECK(m.hausdorff < 0.01 * m.bbox_diagonal);
}

TEST_CASE("ribbon: the T's ribbon is developable, unfolds exactly and fits the bed", "[ribbon]") {
  TShapeOptions to;
  to.resolution = 10;
  to.arm_radius = 50; // mm
  TShape t = make_t_shape(to);
  SpiralOptions so;
  so.width = 25;
  const Pipeline p = run(std::move(t.mesh), t.labels, so);
  check_ribbon(p.ribbon);
  CHECK(p.ribbon.fill_regions >= 3);
  // Fills inside one cylinder or across one interface are CDTs in a flat uv chart; only those
  // around the T's two junctions (cone points: no flat chart) are filled in 3D.
  INFO(p.ribbon.fill_regions << " fills, " << p.ribbon.fill_regions_uv << " in uv");
  CHECK(p.ribbon.fill_regions - p.ribbon.fill_regions_uv <= 2);
  for (double bed : {600.0, 250.0}) {
    UnfoldOptions uo;
    uo.bed_width = bed;
    uo.bed_height = bed * 2 / 3;
    const Layout layout = unfold(p.ribbon, uo);
    INFO("bed " << bed << ": " << layout.pieces.size() << " pieces on " << layout.sheets << " sheets");
    check_layout(p.ribbon, layout, uo);
    CHECK(layout.utilization > 0);
    CHECK(layout.utilization <= 1);
    for (const PieceCut& c : layout.cuts) CHECK(c.piece_a != c.piece_b);
  }
  UnfoldOptions tiny;
  tiny.bed_width = 12;
  tiny.bed_height = 12;
  tiny.margin = 1;
  CHECK_THROWS_WITH(unfold(p.ribbon, tiny), Catch::Contains("smaller than one triangle"));
  std::string option = "none thrown";
  try {
    unfold(p.ribbon, tiny);
  } catch (const OptionError& e) {
    option = e.option();
    CHECK_THAT(e.problem(), !Catch::Contains("--"));
  }
  CHECK(option == "unfold.bed_width");
}

TEST_CASE("ribbon: a user's own two-sided curve becomes a ribbon without the pipeline", "[ribbon]") {
  // A zig-zag strip: two sides of a straight cut, joined at the ends, rulings straight across.
  RibbonBoundary b;
  const int n = 10;
  for (int i = 0; i < n; ++i) b.cycle.push_back({Eigen::Vector3d(i, 0, 0.1 * i * i), RibbonSide::left, i, double(i)});
  for (int i = n; i-- > 0;) b.cycle.push_back({Eigen::Vector3d(i, 1, 0.1 * i * i), RibbonSide::right, i, double(i)});
  for (int i = 1; i + 1 < n; ++i) b.rulings.push_back({std::size_t(i), std::size_t(2 * n - 1 - i)});
  const Ribbon r = triangulate_ribbon(b);
  CHECK(r.quads == std::size_t(n - 3));
  CHECK(r.triangles.size() == std::size_t(2 * n - 2));
  check_ribbon(r);
  const Layout layout = unfold(r);
  CHECK(layout.pieces.size() == 1);
  CHECK(layout.max_edge_error < 1e-12);
  // Crossing rulings are refused.
  b.rulings = {{1, 15}, {2, 18}};
  CHECK_THROWS_WITH(triangulate_ribbon(b), Catch::Contains("cross"));
}

TEST_CASE("ribbon: bad unfold options are named by their field, not by a command-line flag", "[ribbon]") {
  test::check_rejected<UnfoldOptions>({
      {[](UnfoldOptions& o) { o.bed_width = -1; }, "unfold.bed_width"},
      {[](UnfoldOptions& o) { o.bed_height = std::nan(""); }, "unfold.bed_height"},
      {[](UnfoldOptions& o) { o.margin = -1; }, "unfold.margin"},
      {[](UnfoldOptions& o) { o.margin = 250; }, "unfold.bed_height"}, // 400 mm less 2 x 250 mm
      {[](UnfoldOptions& o) { o.ruling_search = -1; }, "unfold.ruling_search"},
      {[](UnfoldOptions& o) { o.piece_height = 1.5; }, "unfold.piece_height"},
  });
}
