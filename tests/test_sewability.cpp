#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "option_checks.hpp"
#include "ribbon_support.hpp"
#include "zipit/plan/sewability.hpp"

using namespace zipit;
using Eigen::Vector2d;

namespace {

// An arc of `radius` over `angle` radians, a point every `step` mm.
std::vector<Vector2d> arc(double radius, double angle, double step) {
  std::vector<Vector2d> p;
  const int n = int(std::ceil(radius * angle / step));
  for (int i = 0; i <= n; ++i) {
    const double a = angle * i / n;
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return p;
}

// A straight line 40 mm long, a point every 0.5 mm, with a V-notch `depth` deep and 1 mm wide in
// its middle.
std::vector<Vector2d> notched_line(double depth) {
  std::vector<Vector2d> p;
  for (int i = 0; i <= 80; ++i) p.emplace_back(0.5 * i, i == 40 ? -depth : 0.0);
  return p;
}

double smallest(const std::vector<double>& v) {
  double m = HUGE_VAL;
  for (double x : v) m = std::min(m, x);
  return m;
}

// A closed hairpin: two legs 60 mm long, `gap` mm apart, 10 mm wide each, joined at one end.
std::vector<Vector2d> hairpin(double gap) {
  const double w = 10, l = 60;
  return {{0, 0}, {l, 0}, {l, 2 * w + gap}, {0, 2 * w + gap}, {0, w + gap}, {l - w, w + gap}, {l - w, w}, {0, w}};
}

} // namespace

TEST_CASE("sewability: a smooth arc is measured at its radius, densely or coarsely sampled", "[sewability]") {
  for (double step : {0.05, 0.5, 4.0}) {
    INFO("step " << step);
    const std::vector<Vector2d> p = arc(30, 2.0, step);
    CHECK(smallest(turn_radii(p, 1, 0)) == Approx(30).epsilon(0.01));
    CHECK(tight_turns(p, 1, 0, 25, 5).empty());
    const std::size_t reports = tight_turns(p, 1, 0, 35, 5).size(); // every vertex too tight: a report per 5 mm
    CHECK(reports >= 6);
    CHECK(reports <= 13); // 60 mm of arc
  }
}

TEST_CASE("sewability: a V-notch is a tight turn where it is, a straight line is none", "[sewability]") {
  CHECK(tight_turns(notched_line(0), 1, 0, 5, 5).empty());
  for (double depth : {0.3, 1.0, 3.0}) {
    INFO("depth " << depth);
    const std::vector<TightTurn> turns = tight_turns(notched_line(depth), 1, 0, 5, 5);
    REQUIRE(!turns.empty());
    CHECK(turns.front().vertex == 40);
    CHECK(turns.front().radius < 2);
  }
  // Within the guard of the ends a turn is not measured.
  CHECK(tight_turns(notched_line(1), 1, 25, 5, 5).empty());
}

TEST_CASE("sewability: an outline that comes back close to itself is found, a wide one is not", "[sewability]") {
  const std::vector<SelfApproach> close = self_approaches(hairpin(0.5), 2, 10);
  REQUIRE(!close.empty());
  for (const SelfApproach& a : close) { // all along the slot between the legs
    CHECK(a.distance == Approx(0.5));
    CHECK(a.position.y() == Approx(10.25));
  }
  CHECK(self_approaches(hairpin(3), 2, 10).empty());
  // A rectangle's corners are neighbours along it, not approaches.
  CHECK(self_approaches({{0, 0}, {100, 0}, {100, 10}, {0, 10}}, 2, 10).empty());
  // An exemption (the zipper's pairing) excuses the pair.
  CHECK(self_approaches(hairpin(0.5), 2, 10, [](std::size_t, std::size_t) { return true; }).empty());
}

TEST_CASE("sewability: a wide strip passes, a short stub is a sliver", "[sewability]") {
  auto strip = [](int n) {
    RibbonBoundary b = test::strip_boundary(
        n, [](int i) { return Eigen::Vector3d(10 * i, 0, 0); }, [](int i) { return Eigen::Vector3d(10 * i, 10, 0); });
    for (RibbonVertex& v : b.cycle) v.arc_length *= 10;
    return triangulate_ribbon(b);
  };
  const Ribbon long_strip = strip(31), stub = strip(2);
  const Sewability ok = check_sewability(long_strip, unfold(long_strip), 10);
  CHECK(ok.violations.empty());
  CHECK(ok.bounds.min_turn_radius == Approx(2.5)); // 0.25 of the width by default
  const Sewability bad = check_sewability(stub, unfold(stub), 10);
  REQUIRE(bad.violations.size() == 1);
  CHECK(bad.violations[0].kind == "sliver");
  CHECK(bad.violations[0].piece == 1);
  CHECK(bad.violations[0].value == Approx(10)); // 10 mm of zipper < 2 widths
}

TEST_CASE("sewability: a thin piece zipped on both sides is a sliver, a taper into the open boundary at its widest",
          "[sewability]") {
  // 300 mm long for a 10 mm ribbon; its right side `wide(i)` mm from the left, a zipper or the
  // open boundary (the ribbon where the zipper runs into it at START).
  auto strip = [](const std::function<double(int)>& wide, bool open_side) {
    RibbonBoundary b = test::strip_boundary(
        31, [](int i) { return Eigen::Vector3d(10 * i, 0, 0); }, [&](int i) { return Eigen::Vector3d(10 * i, wide(i), 0); });
    for (RibbonVertex& v : b.cycle) {
      v.arc_length *= 10;
      if (open_side && v.side == RibbonSide::right) v.side = RibbonSide::open, v.curve_point = -1;
    }
    return triangulate_ribbon(b);
  };
  const auto three = [](int) { return 3.0; };
  // Tapers from 2 mm (no closer to itself than the 2 mm clearance).
  const auto rising = [](int i) { return 2 + 4 * i / 30.0; };     // 2 -> 6 mm
  const auto rising_thin = [](int i) { return 2 + i / 30.0; };    // 2 -> 3 mm
  // Zipped on both sides, 3 mm wide all along: thinner than half a width.
  const Ribbon zipped = strip(three, false);
  const Sewability bad = check_sewability(zipped, unfold(zipped), 10);
  REQUIRE(bad.violations.size() == 1);
  CHECK(bad.violations[0].kind == "sliver");
  CHECK(bad.violations[0].value == Approx(3).epsilon(0.05)); // 2 area / perimeter
  CHECK(bad.violations[0].bound == Approx(5));
  // A taper wider than half a width at one end: thin on average (2 area / perimeter 3.9 < 5),
  // not a sliver.
  const Ribbon taper = strip(rising, true);
  const Sewability ok = check_sewability(taper, unfold(taper), 10);
  CHECK(ok.violations.empty());
  // A taper that never gets wider than 3 mm is one.
  const Ribbon thin_taper = strip(rising_thin, true);
  const Sewability scrap = check_sewability(thin_taper, unfold(thin_taper), 10);
  REQUIRE(scrap.violations.size() == 1);
  CHECK(scrap.violations[0].kind == "sliver");
  CHECK(scrap.violations[0].value == Approx(3).epsilon(0.05)); // its longest ruling
}

TEST_CASE("sewability: a kink of the zipper is reported on its side, at its arc length", "[sewability]") {
  // A strip 10 mm wide and 300 mm long, a point every 2 mm, whose left side juts out 2 mm at
  // 150 mm along it.
  RibbonBoundary b = test::strip_boundary(
      151, [](int i) { return Eigen::Vector3d(2 * i, i == 75 ? -2 : 0, 0); },
      [](int i) { return Eigen::Vector3d(2 * i, 10, 0); });
  for (RibbonVertex& v : b.cycle) v.arc_length *= 2;
  const Ribbon ribbon = triangulate_ribbon(b);
  const Sewability s = check_sewability(ribbon, unfold(ribbon), 10);
  REQUIRE(s.violations.size() == 1);
  const SewabilityViolation& v = s.violations[0];
  CHECK(v.kind == "turn_radius");
  CHECK(v.edge == "zipper left");
  CHECK(v.arc == Approx(150));
  CHECK(v.value < v.bound);
  // A sliver names no edge and no arc.
  const Ribbon stub = triangulate_ribbon(test::strip_boundary(
      2, [](int i) { return Eigen::Vector3d(10 * i, 0, 0); }, [](int i) { return Eigen::Vector3d(10 * i, 10, 0); }));
  const Sewability short_one = check_sewability(stub, unfold(stub), 10);
  REQUIRE(short_one.violations.size() == 1);
  CHECK(short_one.violations[0].kind == "sliver");
  CHECK(short_one.violations[0].edge.empty());
  CHECK(std::isnan(short_one.violations[0].arc));
}

TEST_CASE("sewability: bad bounds are named by their field", "[sewability]") {
  test::check_rejected<SewabilityBounds>({
      {[](SewabilityBounds& b) { b.min_turn_radius = -1; }, "sewability.min_turn_radius"},
      {[](SewabilityBounds& b) { b.turn_window = 0; }, "sewability.turn_window"},
      {[](SewabilityBounds& b) { b.min_self_distance = std::nan(""); }, "sewability.min_self_distance"},
      {[](SewabilityBounds& b) { b.sliver_widths = -2; }, "sewability.sliver_widths"},
  });
}
