// Fewest pieces and nesting: the bed test at any angle, greedy cuts against a brute-force
// minimum, slivers, pieces that never overlap and stay on the bed or roll.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "ribbon_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/unfold/bed_fit.hpp"
#include "zipit/unfold/detail/nesting.hpp"
#include "zipit/plan/sewability.hpp"
#include "zipit/unfold/unfold.hpp"

using namespace zipit;

namespace {

constexpr double pi = 3.14159265358979323846;
const double inf = std::numeric_limits<double>::infinity();

std::vector<Eigen::Vector2d> rectangle(double w, double h, double turn) {
  std::vector<Eigen::Vector2d> r;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
    r.emplace_back(std::cos(turn) * p.x() - std::sin(turn) * p.y(), std::sin(turn) * p.x() + std::cos(turn) * p.y());
  }
  return r;
}

// A strip winding `turns` times around the z axis between radii r and r + w, rising slowly:
// laid flat it comes back over itself after about one turn.
Ribbon coil(int n, double turns, double r, double w) {
  const double step = 2 * pi * turns / (n - 1);
  auto at = [&](double radius, int i) {
    return Eigen::Vector3d(radius * std::cos(step * i), radius * std::sin(step * i), 0.05 * r * step * i);
  };
  return triangulate_ribbon(test::strip_boundary(n, [&](int i) { return at(r + w, i); }, [&](int i) { return at(r, i); }));
}

// A straight flat strip n - 1 long and w wide.
Ribbon straight(int n, double w) {
  return triangulate_ribbon(test::strip_boundary(
      n, [&](int i) { return Eigen::Vector3d(i, 0, 0); }, [&](int i) { return Eigen::Vector3d(i, w, 0); }));
}

// Whether the spine's triangles [from, to) laid flat one after the other keep clear of each
// other and fit width x height in some rotation: the test's own unfolding, pair by pair.
bool run_fits(const Ribbon& ribbon, const std::vector<Face>& spine, int from, int to, double width, double height) {
  std::map<std::size_t, Eigen::Vector2d> at;
  std::vector<std::array<Eigen::Vector2d, 3>> tris;
  for (int k = from; k < to; ++k) {
    const auto c = ribbon.corners(spine[std::size_t(k)]);
    auto len = [&](int a, int b) { return (ribbon.position(c[std::size_t(a)]) - ribbon.position(c[std::size_t(b)])).norm(); };
    if (k == from) {
      at[c[0].idx()] = {0, 0};
      at[c[1].idx()] = {len(0, 1), 0};
    }
    int fresh = -1;
    for (int i = 0; i < 3; ++i) {
      if (!at.count(c[std::size_t(i)].idx())) fresh = i;
    }
    REQUIRE(fresh >= 0);
    // Corners are counter-clockwise: the fresh one lies on the left of the edge from the next
    // corner to the one after.
    const int a = (fresh + 1) % 3, b = (fresh + 2) % 3;
    const Eigen::Vector2d pa = at[c[std::size_t(a)].idx()], pb = at[c[std::size_t(b)].idx()];
    const double d = (pb - pa).norm(), ra = len(a, fresh), rb = len(b, fresh);
    const double along = (ra * ra - rb * rb + d * d) / (2 * d), across = std::sqrt(std::max(0.0, ra * ra - along * along));
    const Eigen::Vector2d u = (pb - pa) / d;
    at[c[std::size_t(fresh)].idx()] = pa + along * u + across * Eigen::Vector2d(-u.y(), u.x());
    tris.push_back({at[c[0].idx()], at[c[1].idx()], at[c[2].idx()]});
  }
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (triangles_overlap(tris[i], tris[j])) return false;
  std::vector<Eigen::Vector2d> points;
  for (const auto& [v, p] : at) points.push_back(p);
  return bool(bed_fit_rotation(points, width, height));
}

// The fewest pieces cut at rulings, by dynamic programming over all cut positions.
int fewest_pieces(const Ribbon& ribbon, double width, double height) {
  const std::vector<Face> spine = detail::ribbon_spine(ribbon);
  const int n = int(spine.size());
  std::vector<int> cuts{0};
  for (int t = 1; t < n; ++t) {
    for (Halfedge h : CGAL::halfedges_around_face(ribbon.mesh().halfedge(spine[std::size_t(t)]), ribbon.mesh())) {
      if (ribbon.mesh().face(ribbon.mesh().opposite(h)) == spine[std::size_t(t - 1)] && ribbon.is_ruling(ribbon.mesh().edge(h))) {
        cuts.push_back(t);
      }
    }
  }
  cuts.push_back(n);
  std::vector<int> best(cuts.size(), 1 << 20);
  best[0] = 0;
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    for (std::size_t t = s + 1; t < cuts.size(); ++t) {
      if (!run_fits(ribbon, spine, cuts[s], cuts[t], width, height)) break; // longer runs do not fit either
      best[t] = std::min(best[t], best[s] + 1);
    }
  }
  return best.back();
}

double piece_length(const Ribbon& ribbon, const FlatPiece& p) {
  double lo = inf, hi = -inf;
  for (Vertex v : p.mesh().vertices()) {
    lo = std::min(lo, ribbon.arc_length(p.ribbon_vertex(v)));
    hi = std::max(hi, ribbon.arc_length(p.ribbon_vertex(v)));
  }
  return hi - lo;
}

std::array<Eigen::Vector2d, 3> placed(const FlatPiece& p, Face f) {
  const auto c = p.corners(f);
  return {p.position(c[0]), p.position(c[1]), p.position(c[2])};
}

// Every piece inside the sheet (its margin kept), edge lengths as in 3D, and no two pieces on
// a sheet overlapping (triangle against triangle, exact predicates).
void check_placed(const Ribbon& ribbon, const Layout& layout, const UnfoldOptions& uo) {
  const double W = layout.sheet_width, H = layout.sheet_height;
  for (const FlatPiece& p : layout.pieces) {
    for (Vertex v : p.mesh().vertices()) {
      const Eigen::Vector2d q = p.position(v);
      REQUIRE(q.x() >= uo.margin - 1e-9);
      REQUIRE(q.y() >= uo.margin - 1e-9);
      REQUIRE(q.x() <= W - uo.margin + 1e-9);
      REQUIRE(q.y() <= H - uo.margin + 1e-9);
    }
    for (Edge e : p.mesh().edges()) {
      const Vertex a = p.mesh().vertex(e, 0), b = p.mesh().vertex(e, 1);
      const double flat = (p.position(a) - p.position(b)).norm();
      const double edge = (ribbon.position(p.ribbon_vertex(a)) - ribbon.position(p.ribbon_vertex(b))).norm();
      REQUIRE(flat == Approx(edge).margin(1e-9));
    }
  }
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const FlatPiece &p = layout.pieces[i], &q = layout.pieces[j];
      if (p.sheet != q.sheet) continue;
      for (Face f : p.mesh().faces()) {
        const auto t = placed(p, f);
        const Eigen::Vector2d lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
        for (Face g : q.mesh().faces()) {
          const auto s = placed(q, g);
          const Eigen::Vector2d slo = s[0].cwiseMin(s[1]).cwiseMin(s[2]), shi = s[0].cwiseMax(s[1]).cwiseMax(s[2]);
          if ((slo.array() > hi.array()).any() || (shi.array() < lo.array()).any()) continue;
          INFO("pieces " << i << " and " << j << " on sheet " << p.sheet);
          REQUIRE_FALSE(triangles_overlap(t, s));
        }
      }
    }
  }
}

// The greedy pass alone on a 30 x 2.5 bed (the sliver tests' 31 x 3.5 less their 0.5 margins).
detail::Growth greedy_on_30_by_2_5(const Ribbon& ribbon) {
  detail::GrowthPlan plan;
  plan.spine = detail::ribbon_spine(ribbon);
  plan.width = 30, plan.height = 2.5;
  return detail::grow_greedy(ribbon, plan);
}

// The shortest of a pass's pieces, by the zipper arc lengths it spans.
double shortest_draft(const Ribbon& ribbon, const detail::Growth& g) {
  double shortest = inf;
  for (const detail::PieceDraft& d : g.pieces) {
    double lo = inf, hi = -inf;
    for (Vertex v : d.vertices) lo = std::min(lo, ribbon.arc_length(v)), hi = std::max(hi, ribbon.arc_length(v));
    shortest = std::min(shortest, hi - lo);
  }
  return shortest;
}

} // namespace

TEST_CASE("unfold: the bed test finds rotations at any angle, not only quarter turns", "[unfold]") {
  // 540 x 10 fits 400 x 400 only near the diagonal; 600 x 10 is longer than the diagonal.
  const auto strip = rectangle(540, 10, 0.3);
  const auto r = bed_fit_rotation(strip, 400, 400);
  REQUIRE(r);
  const Eigen::Vector2d e = turned_extents(strip, *r);
  CHECK(e.x() <= 400 + 1e-9);
  CHECK(e.y() <= 400 + 1e-9);
  for (int q = 0; q < 4; ++q) CHECK(turned_extents(strip, -0.3 + q * pi / 2).maxCoeff() > 400); // no quarter turn fits
  CHECK_FALSE(bed_fit_rotation(rectangle(600, 10, 1.1), 400, 400));
  // The smallest box among those that fit: a rectangle goes back to its own sides.
  const auto box = rectangle(300, 100, 0.7);
  const auto rb = bed_fit_rotation(box, 350, 350);
  REQUIRE(rb);
  const Eigen::Vector2d eb = turned_extents(box, *rb);
  CHECK(eb.x() * eb.y() == Approx(300 * 100).epsilon(1e-9));
  // A tall bed takes a long piece upright; an unbounded side takes anything that is narrow.
  const auto up = bed_fit_rotation(rectangle(300, 20, 0.2), 30, 310);
  REQUIRE(up);
  CHECK(turned_extents(rectangle(300, 20, 0.2), *up).y() > 290);
  CHECK(bed_fit_rotation(rectangle(5000, 20, 2.0), 30, inf));
  CHECK_FALSE(bed_fit_rotation(rectangle(5000, 40, 2.0), 30, inf));
}

TEST_CASE("unfold: the greedy cuts give as few pieces as a search over all ruling cuts", "[unfold]") {
  const Ribbon ribbon = coil(70, 1.8, 20, 3);
  REQUIRE(detail::ribbon_spine(ribbon).size() == ribbon.mesh().number_of_faces()); // a plain strip
  for (const auto& [w, h] : {std::pair<double, double>{60, 40}, {35, 25}, {20, 20}, {inf, inf}}) {
    UnfoldOptions uo;
    uo.margin = 1;
    uo.bed_width = w + 2, uo.bed_height = h + 2;
    const int fewest = fewest_pieces(ribbon, w, h);
    if (std::isinf(w)) {
      const Layout any = unfold(ribbon, UnfoldOptions{});
      CHECK(any.pieces_unbounded_bed == fewest);
      CHECK(fewest >= 2); // the coil comes back over itself
      continue;
    }
    const Layout layout = unfold(ribbon, uo);
    INFO("bed " << w << " x " << h << ": " << layout.pieces.size() << " pieces, fewest " << fewest);
    CHECK(int(layout.pieces.size()) == fewest);
    CHECK(layout.pieces_unbounded_bed <= fewest);
    for (const PieceCut& c : layout.cuts) CHECK(c.ruling);
    check_placed(ribbon, layout, uo);
  }
}

TEST_CASE("unfold: a piece shorter than two ribbon widths is avoided by moving a cut", "[unfold]") {
  // 92 long, 2 wide, pieces at most about 30 long: the greedy alone ends with a 2 long sliver.
  const Ribbon ribbon = straight(93, 2);
  UnfoldOptions uo;
  uo.margin = 0.5;
  uo.bed_width = 31, uo.bed_height = 3.5;
  const detail::Growth greedy = greedy_on_30_by_2_5(ribbon);
  const double shortest_greedy = shortest_draft(ribbon, greedy);
  CHECK(shortest_greedy < 4);
  const Layout layout = unfold(ribbon, uo);
  CHECK(layout.pieces.size() == greedy.pieces.size());
  CHECK(int(layout.pieces.size()) == fewest_pieces(ribbon, 30, 2.5));
  for (const FlatPiece& p : layout.pieces) CHECK(piece_length(ribbon, p) >= 4 - 1e-9);
  check_placed(ribbon, layout, uo);
}

TEST_CASE("unfold: a piece never comes closer to itself than the clearance; 0 cuts only overlaps", "[unfold]") {
  // A flat hairpin, 10 wide: two legs 60 long joined by a half turn, their inner sides 1 apart.
  // Laid flat it overlaps nowhere, but a laser's kerf would burn through the slot between them.
  const double w = 10, R = 5.5, L = 60;
  std::vector<Eigen::Vector2d> centre, inward;
  for (int i = 0; i <= 60; ++i) centre.emplace_back(i, 0), inward.emplace_back(0, 1);
  for (int k = 1; k < 17; ++k) {
    const double a = -pi / 2 + pi * k / 17;
    centre.emplace_back(L + R * std::cos(a), R + R * std::sin(a)), inward.emplace_back(-std::cos(a), -std::sin(a));
  }
  for (int i = 60; i >= 0; --i) centre.emplace_back(i, 2 * R), inward.emplace_back(0, -1);
  auto side = [&](int i, double offset) {
    const Eigen::Vector2d p = centre[std::size_t(i)] + offset * inward[std::size_t(i)];
    return Eigen::Vector3d(p.x(), p.y(), 0);
  };
  const Ribbon ribbon = triangulate_ribbon(test::strip_boundary(
      int(centre.size()), [&](int i) { return side(i, w / 2); }, [&](int i) { return side(i, -w / 2); }));
  UnfoldOptions uo;
  uo.bed_width = uo.bed_height = 1000;
  uo.clearance = 0;
  const Layout loose = unfold(ribbon, uo);
  CHECK(loose.pieces.size() == 1);
  CHECK(loose.pieces_unbounded_bed == 1);
  SewabilityBounds bounds;
  bounds.min_self_distance = 2;
  auto approaches = [&](const Layout& layout) {
    int n = 0;
    for (const SewabilityViolation& v : check_sewability(ribbon, layout, w, bounds).violations) n += v.kind == "self_approach";
    return n;
  };
  CHECK(approaches(loose) > 0);
  uo.clearance = 2;
  const Layout kept = unfold(ribbon, uo);
  CHECK(kept.pieces.size() == 2);
  CHECK(kept.pieces_unbounded_bed == 2);
  CHECK(approaches(kept) == 0);
  check_placed(ribbon, kept, uo);
  // A slot wider than the clearance is left alone, and the plan's check, told nothing, measures
  // against the clearance the layout was cut with (2 mm for one cut with none).
  uo.clearance = 0.5;
  const Layout narrow = unfold(ribbon, uo);
  CHECK(narrow.pieces.size() == 1);
  const Sewability by_layout = check_sewability(ribbon, narrow, w);
  CHECK(by_layout.bounds.min_self_distance == 0.5);
  for (const SewabilityViolation& v : by_layout.violations) CHECK(v.kind != "self_approach");
  CHECK(check_sewability(ribbon, loose, w).bounds.min_self_distance == 2);
  uo.clearance = -1;
  CHECK_THROWS_AS(unfold(ribbon, uo), OptionError);
}

TEST_CASE("unfold: P1 holds the zipper's start and lies on sheet 1; pieces never overlap", "[unfold]") {
  const Ribbon ribbon = coil(160, 4, 20, 3);
  UnfoldOptions uo;
  uo.margin = 1;
  uo.bed_width = 50, uo.bed_height = 40;
  const Layout layout = unfold(ribbon, uo);
  REQUIRE(layout.pieces.size() >= 4);
  CHECK(layout.sheets >= 2);
  CHECK(layout.pieces[0].sheet == 0);
  double first = inf;
  for (Vertex v : layout.pieces[0].mesh().vertices()) first = std::min(first, ribbon.arc_length(layout.pieces[0].ribbon_vertex(v)));
  CHECK(first == 0);
  CHECK(layout.utilization > 0);
  CHECK(layout.utilization <= 1);
  check_placed(ribbon, layout, uo);
}

TEST_CASE("unfold: on a roll, pieces stay within its width and the length used is reported", "[unfold]") {
  const Ribbon ribbon = coil(160, 4, 20, 3);
  UnfoldOptions uo;
  uo.margin = 1;
  uo.roll_width = 45;
  const Layout layout = unfold(ribbon, uo);
  CHECK(layout.sheets == 1);
  double top = 0, area = 0;
  for (const FlatPiece& p : layout.pieces) {
    for (Vertex v : p.mesh().vertices()) top = std::max(top, p.position(v).y());
    area += p.area;
  }
  CHECK(layout.roll_length == Approx(top + uo.margin).margin(1e-9));
  CHECK(layout.sheet_width == 45);
  CHECK(layout.sheet_height == layout.roll_length);
  CHECK(layout.utilization == Approx(area / (45 * layout.roll_length)));
  // A roll has no length limit: the pieces are those of a 43 mm wide strip of any length.
  CHECK(int(layout.pieces.size()) == fewest_pieces(ribbon, 43, inf));
  check_placed(ribbon, layout, uo);
}

namespace {

// A w x h rectangle as a piece draft of two triangles, lower-left at the origin, unturned.
detail::PieceDraft rectangle_draft(double w, double h) {
  detail::PieceDraft d;
  d.positions = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  d.vertices.assign(4, Vertex());
  d.faces.assign(2, Face());
  d.triangles = {{0, 1, 2}, {0, 2, 3}};
  d.area = w * h;
  return d;
}

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  auto to_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const Eigen::Vector2d e = r - q;
    const double t = e.squaredNorm() > 0 ? std::clamp((p - q).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    return (q + t * e - p).norm();
  };
  return std::min({to_segment(a, c, d), to_segment(b, c, d), to_segment(c, a, b), to_segment(d, a, b)});
}

} // namespace

TEST_CASE("unfold: strips longer than the bed's sides nest at any angle, side by side, the margin apart", "[unfold]") {
  // 230 x 10 on a 200 x 200 bed (198 inside a 1 mm margin) fits only turned near 45 degrees,
  // where k side by side take (230 + 10 k + gaps) / sqrt(2): four would fit, so three a sheet
  // at least. A nester of quarter turns of the given frame places none of them.
  std::vector<detail::PieceDraft> strips(6, rectangle_draft(230, 10));
  UnfoldOptions uo;
  uo.bed_width = uo.bed_height = 200;
  uo.margin = 1;
  double roll_length = -1;
  const int sheets = detail::nest_pieces(strips, uo, roll_length);
  CHECK(sheets <= 2);
  CHECK(roll_length == 0);
  CHECK(strips[0].sheet == 0);
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const auto& p = strips[i].positions;
    // Still the same rectangle (turned and moved only).
    CHECK((p[1] - p[0]).norm() == Approx(230).margin(1e-9));
    CHECK((p[2] - p[1]).norm() == Approx(10).margin(1e-9));
    CHECK((p[1] - p[0]).dot(p[2] - p[1]) == Approx(0).margin(1e-9));
    const double turn = std::atan2((p[1] - p[0]).y(), (p[1] - p[0]).x());
    CHECK(std::remainder(turn - strips[i].rotation, 2 * pi) == Approx(0).margin(1e-9));
    for (const auto& q : p) {
      CHECK(q.x() >= uo.margin - 1e-9);
      CHECK(q.y() >= uo.margin - 1e-9);
      CHECK(q.x() <= uo.bed_width - uo.margin + 1e-9);
      CHECK(q.y() <= uo.bed_height - uo.margin + 1e-9);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (strips[i].sheet != strips[j].sheet) continue;
      const auto& q = strips[j].positions;
      double gap = inf;
      for (int e = 0; e < 4; ++e)
        for (int f = 0; f < 4; ++f) gap = std::min(gap, segment_distance(p[std::size_t(e)], p[std::size_t((e + 1) % 4)], q[std::size_t(f)], q[std::size_t((f + 1) % 4)]));
      INFO("strips " << i << " and " << j);
      CHECK(gap >= uo.margin - 1e-9); // and the outlines do not cross (a distance > 0)
      // Nor does one lie inside the other.
      CHECK_FALSE(triangles_overlap({p[0], p[1], p[2]}, {q[0], q[1], q[2]}));
      CHECK_FALSE(triangles_overlap({p[0], p[2], p[3]}, {q[0], q[2], q[3]}));
    }
  }
}

TEST_CASE("unfold: utilization is the pieces' area over the sheets' area, pieces measured from their outlines", "[unfold]") {
  const Ribbon ribbon = coil(160, 4, 20, 3);
  UnfoldOptions uo;
  uo.margin = 1;
  uo.bed_width = 50, uo.bed_height = 40;
  const Layout layout = unfold(ribbon, uo);
  double area = 0;
  for (const FlatPiece& p : layout.pieces) {
    double twice = 0; // shoelace over the outline, counter-clockwise
    const std::vector<Halfedge> outline = p.outline();
    for (Halfedge h : outline) {
      const Eigen::Vector2d a = p.position(p.mesh().source(h)), b = p.position(p.mesh().target(h));
      twice += a.x() * b.y() - a.y() * b.x();
    }
    CHECK(0.5 * twice == Approx(p.area).epsilon(1e-9));
    area += 0.5 * twice;
  }
  CHECK(layout.utilization == Approx(area / (layout.sheets * 50.0 * 40.0)).epsilon(1e-9));
  check_placed(ribbon, layout, uo);
}

TEST_CASE("unfold: --pieces packed cuts more, shorter pieces where that saves sheets; fewest keeps the fewest", "[unfold]") {
  // 560 x 10 on 130 x 90 (128 x 88 inside the margin): the fewest pieces are 4, each about 140
  // long, longer than the bed, so each lies across the diagonal and takes a sheet of its own
  // (two side by side need a 128 x 98 box); five pieces of at most 128 lie flat, in rows, on one.
  const Ribbon ribbon = straight(561, 10);
  UnfoldOptions uo;
  uo.margin = 1;
  uo.bed_width = 130, uo.bed_height = 90;
  const Layout fewest = unfold(ribbon, uo);
  CHECK(fewest.goal == PieceGoal::fewest);
  // The fewest: a 10 wide strip fits 128 x 88 only up to about 146 long, so 560 needs 4.
  CHECK(fewest.pieces.size() == 4);
  CHECK(fewest.sheets >= 2);
  check_placed(ribbon, fewest, uo);
  uo.pieces = PieceGoal::packed;
  const Layout packed = unfold(ribbon, uo);
  CHECK(packed.goal == PieceGoal::packed);
  CHECK(packed.sheets == 1);
  CHECK(packed.pieces.size() > fewest.pieces.size());
  CHECK(packed.utilization > fewest.utilization);
  for (const PieceCut& c : packed.cuts) CHECK(c.ruling);
  check_placed(ribbon, packed, uo);
}

TEST_CASE("unfold: a run without rulings at the ribbon's end is cut where it leaves no sliver", "[unfold]") {
  // 62 long, 2 wide, rulings across the first 30 only: the rest is one fill, as around a cap's
  // last winding. Pieces at most about 30 long: the second piece holds no ruling, so the
  // greedy cuts it at the step that leaves the bed, and the ribbon's end comes off as a sliver.
  const int n = 63;
  RibbonBoundary b = test::strip_boundary(
      n, [](int i) { return Eigen::Vector3d(i, 0, 0); }, [](int i) { return Eigen::Vector3d(i, 2, 0); });
  b.rulings.erase(std::remove_if(b.rulings.begin(), b.rulings.end(), [](const auto& r) { return r[0] > 30; }),
                  b.rulings.end());
  const Ribbon ribbon = triangulate_ribbon(b);
  UnfoldOptions uo;
  uo.margin = 0.5;
  uo.bed_width = 31, uo.bed_height = 3.5;
  const detail::Growth greedy = greedy_on_30_by_2_5(ribbon);
  const double shortest_greedy = shortest_draft(ribbon, greedy);
  const bool off_ruling = std::any_of(greedy.cuts.begin(), greedy.cuts.end(), [](const PieceCut& c) { return !c.ruling; });
  INFO("greedy: " << greedy.pieces.size() << " pieces, shortest " << shortest_greedy);
  CHECK(off_ruling);
  CHECK(shortest_greedy < 4);
  const Layout layout = unfold(ribbon, uo);
  CHECK(layout.pieces.size() == greedy.pieces.size());
  for (const FlatPiece& p : layout.pieces) CHECK(piece_length(ribbon, p) >= 4 - 1e-9);
  check_placed(ribbon, layout, uo);
}
