#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/plan/sewability.hpp"
#include "zipit/spiral/detail/curve_smoothing.hpp"
#include "zipit/spiral/spiral.hpp"

using namespace zipit;

namespace {

// An exactly developable tube (rings aligned) as one cylinder with two open ends, and a helix on it.
struct Helix {
  TubeOptions tube{1.3, 3.7, 64, 24, false};
  CylinderAtlas atlas;
  Spiral spiral;
};

Helix helix(int smoothing_steps, double sample_spacing = 0.1) {
  Helix h;
  const Mesh mesh = make_tube(h.tube);
  const Decomposition d = decompose(mesh, std::vector<int>(mesh.number_of_faces(), 0));
  ParamOptions po;
  po.relative_tolerance = 1e-12;
  h.atlas = cylinder_atlas_from_param(mesh, d, parameterize(mesh, d, po));
  SpiralOptions so;
  so.windings = {5};
  so.sample_spacing = sample_spacing;
  so.smoothing_steps = smoothing_steps;
  h.spiral = make_spiral(h.atlas, so);
  return h;
}

// The curve's turn at sample i within the tube's tangent plane (the radial direction is the
// normal), radians: the geodesic turn, which is what the flat ribbon's outline turns by.
double tangent_turn(const Spiral& s, std::size_t i) {
  const Eigen::Vector3d& p = s.points[i].position;
  const Eigen::Vector3d nrm = Eigen::Vector3d(p.x(), p.y(), 0).normalized();
  Eigen::Vector3d a = p - s.points[i - 1].position, b = s.points[i + 1].position - p;
  a -= a.dot(nrm) * nrm, b -= b.dot(nrm) * nrm;
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
}

double spacing_of(const Spiral& s) { return s.spacing_mean; }

// Samples first..last of a curve on the tube of `radius`, developed into the plane (arc around
// the axis, height): lengths and in-surface turns as on the surface.
std::vector<Eigen::Vector2d> developed(const Spiral& s, std::size_t first, std::size_t last, double radius) {
  std::vector<Eigen::Vector2d> out;
  double around = 0;
  for (std::size_t i = first; i <= last; ++i) {
    const Eigen::Vector3d& p = s.points[i].position;
    if (i > first) {
      const Eigen::Vector3d& q = s.points[i - 1].position;
      around += std::remainder(std::atan2(p.y(), p.x()) - std::atan2(q.y(), q.x()), 2 * 3.14159265358979323846);
    }
    out.emplace_back(radius * around, p.z());
  }
  return out;
}

double tightest(const std::vector<double>& radii) { return *std::min_element(radii.begin(), radii.end()); }

} // namespace

TEST_CASE("curve smoothing: a kink pushed into a helix is smoothed out on the surface, within the shift bound",
          "[spiral]") {
  Helix h = helix(0);
  Spiral& s = h.spiral;
  REQUIRE(s.points.size() > 100);
  const double spacing = spacing_of(s), shift = 0.15;
  // Push one sample along the axis (across the curve, staying on the tube's face): a kink.
  const std::size_t k = s.points.size() / 2;
  s.points[k].position.z() += 0.2 * spacing;
  const double before = tangent_turn(s, k);
  REQUIRE(before > 0.5); // a turn tighter than 0.35 spacing: the samples are 0.1 apart
  const Spiral kinked = s;
  detail::smooth_curve_on_surface(h.atlas, s, 8, spacing, shift);
  CHECK(tangent_turn(s, k) < before / 3);
  // Every sample on the tube (the polygon's faces sit at most R (1 - cos(pi / 64)) inside),
  // none further than the bound from where it was, the line's ends exactly where they were.
  const double sagitta = h.tube.radius * (1 - std::cos(3.14159265358979323846 / 64));
  double largest_move = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Eigen::Vector3d& q = s.points[i].position;
    REQUIRE(std::hypot(q.x(), q.y()) <= h.tube.radius + 1e-9);
    REQUIRE(std::hypot(q.x(), q.y()) >= h.tube.radius - sagitta - 1e-9);
    largest_move = std::max(largest_move, (q - kinked.points[i].position).norm());
  }
  CHECK(largest_move > 0);
  CHECK(largest_move <= 1.5 * shift * spacing + 1e-9);
  CHECK(s.points.front().position == kinked.points.front().position);
  CHECK(s.points.back().position == kinked.points.back().position);
  // Far from the kink the curve is untouched (smoothing acts only near kinks).
  CHECK(s.points[k / 2].position == kinked.points[k / 2].position);
}


TEST_CASE("curve smoothing: corners on a densely sampled curve open up to a zipper's turn radius", "[spiral]") {
  // Near a tip the windings crowd and samples come a small fraction of a width apart; a kink
  // there is a corner over one sample, which neighbour averaging would round over one or two.
  Helix h = helix(0, 0.01);
  Spiral& s = h.spiral;
  const double spacing = spacing_of(s), step = (s.points[1].position - s.points[0].position).norm();
  REQUIRE(step < 0.02 * spacing);
  // A tent across the curve, 20 samples up and down at 10 degrees: corners of 10, 20, 10 degrees.
  const std::size_t k = s.points.size() / 2, m = 20;
  const double rise = step * std::tan(10 * 3.14159265358979323846 / 180);
  for (std::size_t i = k - m; i <= k + m; ++i) {
    s.points[i].position.z() += rise * double(m - (i > k ? i - k : k - i));
  }
  const double window = 0.5 * step, bound = 0.25 * spacing; // the sewability bound is 0.25 width
  const double before = tightest(turn_radii(developed(s, k - 3 * m, k + 3 * m, h.tube.radius), window, 0));
  REQUIRE(before < 0.2 * bound);
  detail::smooth_curve_on_surface(h.atlas, s, 8, spacing, 0.15);
  const double after = tightest(turn_radii(developed(s, k - 3 * m, k + 3 * m, h.tube.radius), window, 0));
  CHECK(after > bound);
}

TEST_CASE("curve smoothing: a curve without kinks is left exactly as lifted", "[spiral]") {
  const Helix raw = helix(0), smoothed = helix(8);
  REQUIRE(raw.spiral.points.size() == smoothed.spiral.points.size());
  for (std::size_t i = 0; i < raw.spiral.points.size(); ++i) {
    REQUIRE(raw.spiral.points[i].position == smoothed.spiral.points[i].position);
  }
}

TEST_CASE("curve smoothing: impossible smoothing options are refused by name", "[spiral]") {
  Helix h = helix(0);
  SpiralOptions so;
  so.windings = {5};
  so.smoothing_shift = 0.6;
  REQUIRE_THROWS_WITH(make_spiral(h.atlas, so), Catch::Contains("spiral.smoothing_shift"));
  so.smoothing_shift = 0.15;
  so.smoothing_steps = -1;
  REQUIRE_THROWS_WITH(make_spiral(h.atlas, so), Catch::Contains("spiral.smoothing_steps"));
}

TEST_CASE("curve smoothing: on the T the crossings keep their kinks and the windings their spacing", "[spiral]") {
  TShapeOptions o;
  o.resolution = 10;
  const TShape t = make_t_shape(o);
  const Decomposition d = decompose(t.mesh, t.labels);
  const CylinderAtlas atlas = cylinder_atlas_from_param(t.mesh, d, parameterize(t.mesh, d));
  SpiralOptions so;
  so.width = 0.5;
  so.smoothing_steps = 0;
  const Spiral raw = make_spiral(atlas, so);
  so.smoothing_steps = 8;
  const Spiral smoothed = make_spiral(atlas, so);
  REQUIRE(raw.points.size() == smoothed.points.size());
  REQUIRE(raw.kink_degrees.size() == smoothed.kink_degrees.size());
  REQUIRE(!raw.kink_degrees.empty());
  for (std::size_t k = 0; k < raw.kink_degrees.size(); ++k) {
    CHECK(smoothed.kink_degrees[k] == Approx(raw.kink_degrees[k]).margin(1e-9));
  }
  for (std::size_t i = 0; i < raw.points.size(); ++i) {
    REQUIRE((smoothed.points[i].position - raw.points[i].position).norm() <=
            1.5 * so.smoothing_shift * raw.spacing_mean + 1e-9);
    REQUIRE(smoothed.points[i].cylinder == raw.points[i].cylinder);
  }
  CHECK(smoothed.spacing_cv <= raw.spacing_cv + 0.01);
}
