#include "zipit/unfold/bed_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "zipit/mesh/mesh.hpp"

#include <CGAL/convex_hull_2.h>

namespace zipit {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double slack = 1e-9; // mm: round-off allowed on a box side

std::vector<Eigen::Vector2d> hull_of(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Point_2> in, out;
  in.reserve(points.size());
  for (const auto& p : points) in.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  std::vector<Eigen::Vector2d> hull;
  for (const Point_2& p : out) hull.emplace_back(p.x(), p.y());
  return hull;
}

// Extents along u = (cos t, sin t) and v = (-sin t, cos t), with the hull points that span them.
struct Span {
  double w, h;
  int u_lo, u_hi, v_lo, v_hi;
};

Span span_at(const std::vector<Eigen::Vector2d>& hull, double t) {
  const double c = std::cos(t), s = std::sin(t);
  Span sp{0, 0, 0, 0, 0, 0};
  double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
  for (int i = 0; i < int(hull.size()); ++i) {
    const Eigen::Vector2d& p = hull[std::size_t(i)];
    const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
    if (u < ulo) ulo = u, sp.u_lo = i;
    if (u > uhi) uhi = u, sp.u_hi = i;
    if (v < vlo) vlo = v, sp.v_lo = i;
    if (v > vhi) vhi = v, sp.v_hi = i;
  }
  sp.w = uhi - ulo, sp.h = vhi - vlo;
  return sp;
}

// The turns t in [a, b] where d . (cos t, sin t) == limit (d's projection reaches the limit).
void roots(const Eigen::Vector2d& d, double limit, double a, double b, std::vector<double>& out) {
  const double len = d.norm();
  if (!(len > limit) || !std::isfinite(limit)) return;
  const double phi = std::atan2(d.y(), d.x()), alpha = std::acos(limit / len);
  for (double t0 : {phi - alpha, phi + alpha}) {
    for (int k = -2; k <= 2; ++k) {
      const double t = t0 + 2 * pi * k;
      if (t >= a && t <= b) out.push_back(t);
    }
  }
}

} // namespace

Eigen::Vector2d turned_extents(const std::vector<Eigen::Vector2d>& points, double rotation) {
  if (points.empty()) return {0, 0};
  const Span sp = span_at(points, -rotation); // turning the points by r is turning the frame by -r
  return {sp.w, sp.h};
}

std::optional<double> bed_fit_rotation(const std::vector<Eigen::Vector2d>& points, double width, double height) {
  if (points.empty()) return 0.0;
  const std::vector<Eigen::Vector2d> hull = points.size() < 3 ? points : hull_of(points);
  // Where a hull edge is parallel to a box side the spanning points change.
  std::vector<double> breaks{0, pi};
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
    if (e.squaredNorm() == 0) continue;
    for (double t : {std::atan2(e.y(), e.x()), std::atan2(e.y(), e.x()) + pi / 2}) {
      t = std::fmod(t, pi);
      if (t < 0) t += pi;
      breaks.push_back(t);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  std::optional<double> best;
  double best_area = 1e300;
  auto consider = [&](double t) {
    const Span sp = span_at(hull, t);
    if (sp.w <= width + slack && sp.h <= height + slack) {
      const double area = sp.w * sp.h;
      if (area < best_area) best_area = area, best = t;
    }
  };
  std::vector<double> cand;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    if (b - a < 1e-15) {
      consider(a);
      continue;
    }
    // Inside (a, b) the spanning points are fixed: width = (p_hi - p_lo) . u(t) and height =
    // (q_hi - q_lo) . v(t) = (q_hi - q_lo) turned by -pi/2 . u(t).
    const Span mid = span_at(hull, 0.5 * (a + b));
    const Eigen::Vector2d du = hull[std::size_t(mid.u_hi)] - hull[std::size_t(mid.u_lo)];
    const Eigen::Vector2d dv = hull[std::size_t(mid.v_hi)] - hull[std::size_t(mid.v_lo)];
    cand.assign({a, b});
    roots(du, width, a, b, cand);
    roots(Eigen::Vector2d(dv.y(), -dv.x()), height, a, b, cand);
    std::sort(cand.begin(), cand.end());
    for (std::size_t k = 0; k < cand.size(); ++k) {
      consider(cand[k]);
      if (k + 1 < cand.size()) consider(0.5 * (cand[k] + cand[k + 1]));
    }
  }
  if (!best) return std::nullopt;
  // The frame turned by t is the points turned by -t, or by pi - t: the same box.
  const double r = pi - *best;
  return r >= pi ? r - pi : r;
}

} // namespace zipit
