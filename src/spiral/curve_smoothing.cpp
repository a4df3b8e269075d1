#include "zipit/spiral/detail/curve_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

namespace zipit::detail {

namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Eigen::Vector3d vec(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

// Closest-point projection onto one chart, with the uv of the point found.
class ChartProjector {
public:
  explicit ChartProjector(const AtlasChart& chart)
      : chart_(chart), tree_(faces(chart.mesh).first, faces(chart.mesh).second, chart.mesh) {
    tree_.accelerate_distance_queries();
  }

  // The unit normal of the chart's triangle closest to q.
  Eigen::Vector3d normal(const Eigen::Vector3d& q) const {
    const Face f = tree_.closest_point_and_primitive(Point_3(q.x(), q.y(), q.z())).second;
    const Mesh& m = chart_.mesh;
    const Halfedge h = m.halfedge(f);
    const Eigen::Vector3d a = vec(m.point(m.source(h))), b = vec(m.point(m.target(h))),
                          c = vec(m.point(m.target(m.next(h))));
    const Eigen::Vector3d nrm = (b - a).cross(c - a);
    return nrm.norm() > 0 ? Eigen::Vector3d(nrm.normalized()) : Eigen::Vector3d::Zero();
  }

  void project(const Eigen::Vector3d& q, Eigen::Vector3d& position, Eigen::Vector2d& uv) const {
    const auto [p, f] = tree_.closest_point_and_primitive(Point_3(q.x(), q.y(), q.z()));
    position = vec(p);
    const Mesh& m = chart_.mesh;
    const Halfedge h = m.halfedge(f);
    const Vertex v[3] = {m.source(h), m.target(h), m.target(m.next(h))};
    const Eigen::Vector3d a = vec(m.point(v[0])), b = vec(m.point(v[1])), c = vec(m.point(v[2]));
    // Barycentric coordinates of the closest point (it lies in the triangle).
    const Eigen::Vector3d e0 = b - a, e1 = c - a, e2 = position - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = e2.dot(e0), d21 = e2.dot(e1);
    const double den = d00 * d11 - d01 * d01;
    double wb = 1.0 / 3, wc = 1.0 / 3;
    if (den > 0) wb = (d11 * d20 - d01 * d21) / den, wc = (d00 * d21 - d01 * d20) / den;
    const double wa = 1 - wb - wc;
    uv = wa * chart_.uv[v[0].idx()] + wb * chart_.uv[v[1].idx()] + wc * chart_.uv[v[2].idx()];
  }

private:
  const AtlasChart& chart_;
  Tree tree_;
};

// uv distance with x taken modulo the period (the domain is periodic in x).
double periodic_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double period) {
  double dx = a.x() - b.x();
  if (period > 0) dx -= period * std::round(dx / period);
  return std::hypot(dx, a.y() - b.y());
}

// Per sample whether it lies within `reach` samples or `arc_reach` along the curve of a kink: a
// sample where the curve turns within the surface's tangent plane (geodesically: the surface's
// own bending is not counted) tighter than `radius`. Elsewhere the lifted curve is left exactly
// as it was.
std::vector<char> kink_mask(const Spiral& sp, const std::vector<std::unique_ptr<ChartProjector>>& projectors,
                            const std::vector<char>& fixed, double radius, int reach, double arc_reach) {
  const std::size_t n = sp.points.size();
  std::vector<char> mask(n, 0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (fixed[i] || !projectors[std::size_t(sp.points[i].cylinder)]) continue;
    const Eigen::Vector3d nrm = projectors[std::size_t(sp.points[i].cylinder)]->normal(sp.points[i].position);
    Eigen::Vector3d a = sp.points[i].position - sp.points[i - 1].position;
    Eigen::Vector3d b = sp.points[i + 1].position - sp.points[i].position;
    const double length = 0.5 * (a.norm() + b.norm());
    a -= a.dot(nrm) * nrm, b -= b.dot(nrm) * nrm;
    if (!(a.norm() > 0 && b.norm() > 0)) continue;
    const double turn = std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
    if (!(turn * radius > length)) continue;
    mask[i] = 1;
    double back = 0, ahead = 0;
    for (std::size_t j = i; j > 0; --j) {
      back += (sp.points[j].position - sp.points[j - 1].position).norm();
      if (i - j >= std::size_t(reach) && back > arc_reach) break;
      mask[j - 1] = 1;
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      ahead += (sp.points[j].position - sp.points[j - 1].position).norm();
      if (j - i > std::size_t(reach) && ahead > arc_reach) break;
      mask[j] = 1;
    }
  }
  return mask;
}

} // namespace

void smooth_curve_on_surface(const CylinderAtlas& atlas, Spiral& sp, int steps, double spacing, double shift) {
  const std::size_t n = sp.points.size();
  const double max_shift = shift * spacing;
  if (steps <= 0 || n < 3 || !(max_shift > 0)) return;
  std::vector<char> fixed(n, 0);
  for (const SpiralLine& ln : sp.lines) fixed[ln.first] = fixed[ln.last] = 1;
  // Where the curve crosses an interface its direction on either side is set by the two
  // domains; moving the samples next to the crossing would only sharpen the kink at it.
  for (std::size_t li = 1; li < sp.lines.size(); ++li) {
    if (sp.lines[li].cylinder == sp.lines[li - 1].cylinder) continue;
    const std::size_t p = sp.lines[li].first;
    if (p > 0) fixed[p - 1] = 1;
    if (p + 1 < n) fixed[p + 1] = 1;
  }
  std::vector<std::unique_ptr<ChartProjector>> projectors(atlas.size());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (fixed[i]) continue;
    auto& pr = projectors[std::size_t(sp.points[i].cylinder)];
    if (!pr) pr = std::make_unique<ChartProjector>(atlas.chart(sp.points[i].cylinder));
  }
  // Kinks: a turn tighter than 0.35 of the windings' spacing (the sewability bound is 0.25 of
  // the width; a smooth parameterization, as the T's, has none and keeps its curve exactly).
  const double kink_radius = 0.35;
  // Two smoothers, each where the other is weak. Where samples are dense (near a tip the
  // windings are short and the columns crowd), a kink spans a few tenths of a millimetre and
  // neighbour-averaging rounds it only over the next sample or two: a Gaussian in arc length,
  // sigma = 0.1 spacing, rounds a corner of angle phi to a radius of about 2.5 sigma / phi
  // (corners up to 55 degrees end wider than the sewability bound, 0.25 width) and moves the
  // curve sideways only about sigma phi / 5 (0.15 spacing drew the T's curve so far into its
  // junction that a fill there turned by 89 degrees). Its `steps` passes take sigma /
  // sqrt(steps) each (they add up to sigma) and project back onto the surface in between.
  // Where samples are sparser than that, the Gaussian sees no neighbour, and Taubin's lambda/mu
  // pairs (a shrink step and an inflate step, so long windings keep their place) smooth sample
  // by sample.
  // Both reach six samples or four sigma (whichever is further) either side of a kink.
  const double sigma = 0.1 * spacing;
  const double pass_sigma = sigma / std::sqrt(double(steps));
  const std::vector<char> mask = kink_mask(sp, projectors, fixed, kink_radius * spacing, 6, 4 * sigma);
  std::vector<Eigen::Vector3d> sampled(n);
  std::vector<Eigen::Vector2d> sampled_uv(n);
  for (std::size_t i = 0; i < n; ++i) sampled[i] = sp.points[i].position, sampled_uv[i] = sp.points[i].uv;

  // Moves sample i towards q: within max_shift of where it was sampled, back on its chart,
  // and not at all where the projection lands far from it.
  auto move = [&](std::size_t i, const Eigen::Vector3d& target) {
    SpiralPoint& p = sp.points[i];
    Eigen::Vector3d q = target;
    const Eigen::Vector3d off = q - sampled[i];
    if (off.norm() > max_shift) q = sampled[i] + off * (max_shift / off.norm());
    Eigen::Vector3d position;
    Eigen::Vector2d uv;
    projectors[std::size_t(p.cylinder)]->project(q, position, uv);
    // A projection far from the sample in the domain went through a thin part to its other
    // side: keep the sample where it is.
    const double period = sp.period[std::size_t(p.cylinder)];
    // The domain's scale near the sample (uv per mesh unit along the curve as lifted): near a
    // cone point the domain is stretched, and a short move on the surface is a long one in uv.
    const double along3 = (sampled[i + 1] - sampled[i - 1]).norm();
    const double scale = along3 > 0 ? periodic_distance(sampled_uv[i + 1], sampled_uv[i - 1], period) / along3 : 1;
    if (periodic_distance(uv, sampled_uv[i], period) > 3 * max_shift * std::max(1.0, scale)) return;
    if ((position - sampled[i]).norm() > 1.5 * max_shift) return;
    p.position = position;
    p.uv = uv;
  };
  // d without its component along the chord from i - 1 to i + 1: samples move across the
  // curve only and keep their place along it (so the rulings stay where they are).
  auto across = [&](std::size_t i, Eigen::Vector3d d) {
    const Eigen::Vector3d chord = sp.points[i + 1].position - sp.points[i - 1].position;
    if (!(chord.norm() > 0)) return Eigen::Vector3d(Eigen::Vector3d::Zero());
    const Eigen::Vector3d t = chord.normalized();
    return Eigen::Vector3d(d - d.dot(t) * t);
  };
  auto movable = [&](std::size_t i) { return i > 0 && i + 1 < n && !fixed[i] && mask[i] != 0; };

  // Per sample the distance along its line to the nearest fixed sample, as lifted.
  std::vector<double> fixed_distance(n, std::numeric_limits<double>::infinity());
  for (const SpiralLine& ln : sp.lines) {
    double run = 0;
    for (std::size_t i = ln.first; i <= ln.last; ++i) {
      if (i > ln.first) run += (sampled[i] - sampled[i - 1]).norm();
      if (fixed[i]) run = 0;
      fixed_distance[i] = run;
    }
    run = 0;
    for (std::size_t i = ln.last + 1; i-- > ln.first;) {
      if (i < ln.last) run += (sampled[i + 1] - sampled[i]).norm();
      if (fixed[i]) run = 0;
      fixed_distance[i] = std::min(fixed_distance[i], run);
    }
  }
  std::vector<Eigen::Vector3d> target(n);
  // Arc length along each line; a line's first sample may be the previous line's last, so a
  // line's values carry an offset, and only differences within one line are read.
  std::vector<double> s(n, 0.0);
  for (int step = 0; step < steps; ++step) {
    for (const SpiralLine& ln : sp.lines) {
      for (std::size_t i = ln.first + 1; i <= ln.last; ++i) {
        s[i] = s[i - 1] + (sp.points[i].position - sp.points[i - 1].position).norm();
      }
    }
    for (const SpiralLine& ln : sp.lines) {
      for (std::size_t i = ln.first; i <= ln.last; ++i) {
        target[i] = sp.points[i].position;
        if (!movable(i)) continue; // a line's ends are fixed
        // The samples' mean weighted by the Gaussian and by the arc each stands for, so a
        // densely sampled stretch does not outweigh a sparse one.
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double total = 0;
        auto take = [&](std::size_t j) {
          const double ds = s[j] - s[i];
          const double arc = 0.5 * (s[std::min(j + 1, ln.last)] - s[std::max(j, ln.first + 1) - 1]);
          const double w = std::exp(-0.5 * ds * ds / (pass_sigma * pass_sigma)) * arc;
          sum += w * sp.points[j].position;
          total += w;
        };
        for (std::size_t j = i; s[i] - s[j] <= 3 * pass_sigma; --j) {
          take(j);
          if (j == ln.first) break;
        }
        for (std::size_t j = i + 1; j <= ln.last && s[j] - s[i] <= 3 * pass_sigma; ++j) take(j);
        if (!(total > 0)) continue;
        // Next to a fixed sample (a line's end, a crossing) the move fades out over two
        // sigmas, so smoothing does not turn the curve sharply at the sample it cannot move.
        const double fade = std::min(1.0, fixed_distance[i] / (2 * sigma));
        target[i] += fade * fade * (3 - 2 * fade) * across(i, sum / total - sp.points[i].position);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (movable(i) && target[i] != sp.points[i].position) move(i, target[i]);
    }
  }

  // Taubin's pair: lambda shrinks, mu (slightly larger, negative) inflates back.
  const double lambda = 0.5, mu = -0.53;
  for (int step = 0; step < 2 * steps; ++step) {
    const double w = step % 2 == 0 ? lambda : mu;
    for (std::size_t i = 0; i < n; ++i) {
      target[i] = sp.points[i].position;
      if (!movable(i)) continue;
      const Eigen::Vector3d mid = 0.5 * (sp.points[i - 1].position + sp.points[i + 1].position);
      target[i] += across(i, w * (mid - sp.points[i].position));
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (movable(i)) move(i, target[i]);
    }
  }
}

} // namespace zipit::detail
