#include <catch2/catch.hpp>

#include <cmath>

#include "ribbon_support.hpp"
#include "zipit/plan/zipper_metrics.hpp"

using namespace zipit;

namespace {

// A flat ring sector as a ribbon: the left side is the inner arc (radius r), the right side the
// outer one (radius r + w), curve point i at angle i * step on both, rulings radial. It unfolds
// to itself, so its zipper figures are those of the two arcs.
Eigen::Vector3d on_circle(double radius, double angle) {
  return {radius * std::cos(angle), radius * std::sin(angle), 0};
}

Ribbon ring_sector(double r, double w, int n, double step) {
  return triangulate_ribbon(test::strip_boundary(
      n, [&](int i) { return on_circle(r, i * step); }, [&](int i) { return on_circle(r + w, i * step); }));
}

// The figures of a ribbon that unfolds into one piece on a 1 m bed.
ZipperMetrics one_piece_zipper(const Ribbon& ribbon) {
  UnfoldOptions bed;
  bed.bed_width = bed.bed_height = 1000;
  const Layout layout = unfold(ribbon, bed);
  REQUIRE(layout.pieces.size() == 1);
  return measure_zipper(ribbon, layout);
}

} // namespace

TEST_CASE("zipper metrics: a ring sector's sides differ by the width times the angle", "[zipper]") {
  const double r = 100, w = 20, step = 0.05;
  const int n = 21;
  const ZipperMetrics m = one_piece_zipper(ring_sector(r, w, n, step));
  // n - 1 chords on each side, 2 R sin(step / 2) long.
  const double chord = 2 * std::sin(step / 2);
  CHECK(m.zipped_length == Approx((n - 1) * r * chord).epsilon(1e-9));
  CHECK(m.side_mismatch == Approx((n - 1) * w * chord).epsilon(1e-9));
  // Three consecutive points of the inner arc lie on its circle.
  CHECK(m.min_turn_radius == Approx(r).epsilon(1e-9));
}

TEST_CASE("zipper metrics: a straight strip has equal sides and no turn", "[zipper]") {
  const int n = 12;
  const Ribbon ribbon = triangulate_ribbon(test::strip_boundary(
      n, [](int i) { return Eigen::Vector3d(i, 0, 0); }, [](int i) { return Eigen::Vector3d(i, 1, 0); }));
  const ZipperMetrics m = measure_zipper(ribbon, unfold(ribbon));
  CHECK(m.side_mismatch < 1e-12);
  CHECK(m.zipped_length == Approx(n - 1).epsilon(1e-12));
  // Straight sides: no circle through three points, or (round-off) one kilometres wide.
  CHECK((m.min_turn_radius == 0 || m.min_turn_radius > 1e6));
}

TEST_CASE("zipper metrics: a turn ends a span, so the sides are compared span by span", "[zipper]") {
  // The ring sector with an open-boundary point between curve points 10 and 11 of the left
  // side, as at a Fermat turn: the left copy of that step is no outline edge, so spans 0-10
  // and 11-40 are zipped apart and only the longer one's mismatch counts.
  const double r = 100, w = 20, step = 0.05;
  const int n = 41, turn = 10;
  RibbonBoundary b;
  std::vector<std::size_t> left_at;
  for (int i = 0; i < n; ++i) {
    left_at.push_back(b.cycle.size());
    b.cycle.push_back({on_circle(r, i * step), RibbonSide::left, i, double(i)});
    if (i == turn) b.cycle.push_back({on_circle(r - 1, (i + 0.5) * step), RibbonSide::open, -1, 0});
  }
  for (int i = n; i-- > 0;) b.cycle.push_back({on_circle(r + w, i * step), RibbonSide::right, i, double(i)});
  const std::size_t last = b.cycle.size() - 1;
  for (int i = 1; i + 1 < n; ++i) b.rulings.push_back({left_at[std::size_t(i)], last - std::size_t(i)});
  const ZipperMetrics m = one_piece_zipper(triangulate_ribbon(b));
  const double chord = 2 * std::sin(step / 2);
  CHECK(m.zipped_length == Approx((n - 2) * r * chord).epsilon(1e-9));
  CHECK(m.side_mismatch == Approx((n - 2 - turn) * w * chord).epsilon(1e-9));
}
