#include "zipit/spiral/spiral.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include <Eigen/Geometry>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/spiral/detail/curve_smoothing.hpp"
#include "zipit/spiral/detail/height_warp.hpp"
#include "zipit/spiral/detail/uv_locator.hpp"

namespace zipit {

namespace {

// One interface arc as seen from the cylinder the curve leaves ("from") and the one it enters.
// Stored per edge: where the arc passes a seam its copies jump by the period.
struct CrossingArc {
  int interface = -1;
  std::vector<std::array<Eigen::Vector2d, 2>> from, to; // per edge: both ends in each chart
  std::vector<double> s;                                // arc length before each edge, then the total
  Eigen::Vector2d at_from(double t) const { return at(from, t); }
  Eigen::Vector2d at_to(double t) const { return at(to, t); }

private:
  Eigen::Vector2d at(const std::vector<std::array<Eigen::Vector2d, 2>>& edges, double t) const {
    const double target = std::clamp(t, 0.0, 1.0) * s.back();
    std::size_t j = std::size_t(std::upper_bound(s.begin(), s.end() - 1, target) - s.begin());
    j = std::clamp<std::size_t>(j, 1, edges.size()) - 1;
    const double len = s[j + 1] - s[j];
    const double a = len > 0 ? std::clamp((target - s[j]) / len, 0.0, 1.0) : 0;
    return (1 - a) * edges[j][0] + a * edges[j][1];
  }
};

// The crossing from chart `from` to chart `to` over their longest shared interface.
CrossingArc crossing_arc(const CylinderAtlas& atlas, int from, int to) {
  const std::vector<AtlasInterface>& interfaces = atlas.interfaces();
  int best = -1;
  for (std::size_t i = 0; i < interfaces.size(); ++i) {
    const AtlasInterface& arc = interfaces[i];
    if (std::minmax(arc.chart_a, arc.chart_b) != std::minmax(from, to)) continue;
    if (best < 0 || arc.length > interfaces[std::size_t(best)].length) best = int(i);
  }
  const AtlasInterface& arc = interfaces[std::size_t(best)];
  const auto& uv_a = atlas.chart(arc.chart_a).uv;
  const auto& uv_b = atlas.chart(arc.chart_b).uv;
  CrossingArc c;
  c.interface = best;
  std::vector<std::array<Eigen::Vector2d, 2>> on_a, on_b;
  c.s.push_back(0);
  for (const InterfaceEdge& e : arc.edges) {
    on_a.push_back({uv_a[e.a[0].idx()], uv_a[e.a[1].idx()]});
    on_b.push_back({uv_b[e.b[0].idx()], uv_b[e.b[1].idx()]});
    // Arc length from A's domain (the same in B: Int keeps edge vectors up to sign).
    c.s.push_back(c.s.back() + (on_a.back()[1] - on_a.back()[0]).norm());
  }
  const bool forward = arc.chart_a == from;
  c.from = forward ? on_a : on_b;
  c.to = forward ? on_b : on_a;
  return c;
}

double fraction(double v) { return v - std::floor(v); }

// Every cylinder of the traversal but the first and the last gets a Fermat pair.
std::vector<char> fermat_cylinders(const std::vector<int>& order) {
  const std::size_t n = order.size();
  std::vector<char> fermat(n, 0);
  for (std::size_t k = 0; k < n; ++k) fermat[std::size_t(order[k])] = n > 1 && k > 0 && k < n - 1;
  return fermat;
}

std::vector<double> choose_windings(const CylinderAtlas& atlas, const SpiralOptions& options,
                                    const std::vector<char>& fermat) {
  std::vector<double> windings(atlas.size());
  for (int c = 0; c < int(atlas.size()); ++c) {
    const AtlasChart& chart = atlas.chart(c);
    const double given = options.windings.empty() ? 0 : options.windings[std::size_t(c)];
    windings[std::size_t(c)] =
        given > 0 ? given : windings_for_width(chart.period, chart.height, options.width, fermat[std::size_t(c)], c);
  }
  return windings;
}

// Passing points by dynamic programming over candidate positions (away from the junctions at
// the arc ends): each Fermat cylinder wants its exit half a period from its entry.
std::vector<double> balanced_passing(const std::vector<CrossingArc>& arcs, const std::vector<int>& order,
                                     const std::vector<double>& l) {
  const int K = 41;
  std::vector<double> cand(K);
  for (int i = 0; i < K; ++i) cand[std::size_t(i)] = 0.1 + 0.8 * i / (K - 1);
  const std::size_t m = arcs.size();
  std::vector<std::vector<double>> cost(m, std::vector<double>(K));
  std::vector<std::vector<int>> back(m, std::vector<int>(K, -1));
  auto centred = [](double t) { return 0.02 * (t - 0.5) * (t - 0.5); };
  for (int i = 0; i < K; ++i) cost[0][std::size_t(i)] = centred(cand[std::size_t(i)]);
  for (std::size_t k = 1; k < m; ++k) {
    const int c = order[k];
    for (int j = 0; j < K; ++j) {
      const double x_out = arcs[k].at_from(cand[std::size_t(j)]).x();
      double best = 1e300;
      for (int i = 0; i < K; ++i) {
        const double x_in = arcs[k - 1].at_to(cand[std::size_t(i)]).x();
        const double f = fraction((x_out - x_in) / l[std::size_t(c)]) - 0.5;
        const double v = cost[k - 1][std::size_t(i)] + f * f;
        if (v < best) best = v, back[k][std::size_t(j)] = i;
      }
      cost[k][std::size_t(j)] = best + centred(cand[std::size_t(j)]);
    }
  }
  std::vector<int> pick(m);
  pick[m - 1] = int(std::min_element(cost[m - 1].begin(), cost[m - 1].end()) - cost[m - 1].begin());
  for (std::size_t k = m - 1; k > 0; --k) pick[k - 1] = back[k][std::size_t(pick[k])];
  std::vector<double> passing;
  for (std::size_t k = 0; k < m; ++k) passing.push_back(cand[std::size_t(pick[k])]);
  return passing;
}

// The lines in unwrapped uv: one per end cylinder, a Fermat pair in between, or one helix on a
// lone tube.
std::vector<SpiralLine> lay_out_lines(const CylinderAtlas& atlas, const Spiral& sp, const std::vector<CrossingArc>& arcs) {
  const int n = int(atlas.size());
  std::vector<SpiralLine> lines;
  auto line = [&](int c, Eigen::Vector2d a, Eigen::Vector2d b) {
    lines.push_back({c, a, b, sp.windings[std::size_t(c)], 0, 0});
  };
  if (n == 1) {
    const AtlasChart& chart = atlas.chart(0);
    const Eigen::Vector2d s = chart.uv[chart.open_loop[0].idx()];
    line(0, s, s + Eigen::Vector2d(sp.windings[0] * chart.period, chart.height));
    return lines;
  }
  double dx_prev = 0;
  for (int k = 0; k < n; ++k) {
    const int c = sp.order[std::size_t(k)];
    const double span = sp.windings[std::size_t(c)] * sp.period[std::size_t(c)], hc = atlas.chart(c).height;
    if (k == 0) {
      const Eigen::Vector2d e = arcs[0].at_from(sp.passing[0]);
      line(c, e - Eigen::Vector2d(span, hc), e);
      dx_prev = span;
      continue;
    }
    // Entering through the interface turns the direction by pi; keep the x sense so the
    // kink stays small.
    const double sx = dx_prev > 0 ? -1.0 : 1.0;
    const Eigen::Vector2d in = arcs[std::size_t(k - 1)].at_to(sp.passing[std::size_t(k - 1)]);
    line(c, in, in + Eigen::Vector2d(sx * span, -hc));
    if (k < n - 1) {
      const Eigen::Vector2d out = arcs[std::size_t(k)].at_from(sp.passing[std::size_t(k)]);
      // The second line is the first moved by out - in. Its windings fall halfway between the
      // first's only when that move is half a period in x; where the interfaces leave the exit
      // elsewhere (a short interface between junctions), the two would alternate thin and wide
      // strips all the way down. So the line runs half a period from the first and bends in its
      // last winding (at most half the line) to reach the exit.
      const double l = sp.period[std::size_t(c)], w = sp.windings[std::size_t(c)];
      double e = 0.5 - fraction((out.x() - in.x()) / l);
      if (e > 0.5) e -= 1;
      e *= l;
      const Eigen::Vector2d up(-sx * span, hc); // along the unbent line, bottom to top
      const bool bent = std::abs(e) > 0.02 * l && w > 0; // else close enough: straight to the exit
      const Eigen::Vector2d shift(bent ? e : 0, 0);
      line(c, out + shift - up, out);
      if (bent) {
        SpiralLine& second = lines.back();
        second.bend = out + shift - up * (std::min(1.0, 0.5 * w) / w);
        second.windings = std::abs(second.end.x() - second.start.x()) / l;
      }
      dx_prev = -sx * span;
    }
  }
  return lines;
}

// Samples the lines on a common x grid per chart and lifts them through the inverse map.
class LineSampler {
public:
  LineSampler(const CylinderAtlas& atlas, const SpiralOptions& options, Spiral& sp) : sp_(sp) {
    const std::size_t n = atlas.size();
    sp.grid_step.resize(n);
    columns_.resize(n);
    locators_.resize(n);
    warps_.resize(n);
    const double spacing = options.sample_spacing > 0 ? options.sample_spacing : options.width / 4;
    for (std::size_t c = 0; c < n; ++c) {
      const double l = sp.period[c];
      const double want = spacing > 0 ? spacing : l / 64;
      columns_[c] = std::max(12, int(std::ceil(l / want)));
      sp.grid_step[c] = l / columns_[c];
      locators_[c] = std::make_unique<detail::UvLocator>(atlas.chart(int(c)).mesh, atlas.chart(int(c)).uv, l);
    }
    if (options.heights == SpiralHeights::surface) {
      for (std::size_t c = 0; c < n; ++c) {
        warps_[c] = std::make_unique<detail::HeightWarp>(atlas.chart(int(c)), *locators_[c], sp.grid_step[c], columns_[c]);
      }
    }
  }

  const detail::UvLocator& locator(int cylinder) const { return *locators_[std::size_t(cylinder)]; }

  void sample(std::size_t li) {
    SpiralLine& ln = sp_.lines[li];
    const int c = ln.cylinder;
    const double step = sp_.grid_step[std::size_t(c)];
    const int m = columns_[std::size_t(c)];
    const bool shared_start = li > 0 && sp_.lines[li - 1].cylinder != c; // crossing point, already added
    ln.first = shared_start ? sp_.points.size() - 1 : sp_.points.size();
    if (!shared_start) add_point(int(li), ln.start, -1);
    const double x0 = ln.start.x(), x1 = ln.end.x();
    const double dir = x1 > x0 ? 1 : -1;
    const double eps = 1e-9 * step;
    // Grid columns strictly inside the line, in its direction.
    long j = dir > 0 ? long(std::floor((x0 + eps) / step)) + 1 : long(std::ceil((x0 - eps) / step)) - 1;
    for (;; j += long(dir)) {
      const double x = double(j) * step;
      if (dir * (x1 - x) <= eps) break;
      add_point(int(li), at_x(ln, x), int(((j % m) + m) % m));
    }
    add_point(int(li), ln.end, -1);
    ln.last = sp_.points.size() - 1;
  }

private:
  // The line's point at unwrapped x (between its ends), through its bend if it has one.
  static Eigen::Vector2d at_x(const SpiralLine& ln, double x) {
    auto between = [x](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return Eigen::Vector2d(a + (x - a.x()) / (b.x() - a.x()) * (b - a));
    };
    if (std::isnan(ln.bend.x())) return between(ln.start, ln.end);
    const bool first_part = (x - ln.bend.x()) * (ln.start.x() - ln.bend.x()) > 0;
    return first_part ? between(ln.start, ln.bend) : between(ln.bend, ln.end);
  }

  void add_point(int line_index, Eigen::Vector2d unwrapped, int column) {
    const SpiralLine& ln = sp_.lines[std::size_t(line_index)];
    const auto& warp = warps_[std::size_t(ln.cylinder)];
    if (column >= 0 && warp) unwrapped.y() = warp->parameter_height(column, unwrapped.y());
    const auto where = locators_[std::size_t(ln.cylinder)]->locate(unwrapped);
    if (!where) {
      throw std::logic_error("spiral: a curve point left the domain of cylinder " + std::to_string(ln.cylinder));
    }
    SpiralPoint p;
    p.cylinder = ln.cylinder;
    p.line = line_index;
    p.uv = where->uv;
    p.position = where->position;
    p.column = column;
    sp_.points.push_back(p);
  }

  Spiral& sp_;
  std::vector<int> columns_;
  std::vector<std::unique_ptr<detail::UvLocator>> locators_;
  std::vector<std::unique_ptr<detail::HeightWarp>> warps_;
};

// Arc length in 3D, turns excluded (they run along an open loop and are not zipped).
void measure_arc_length(Spiral& sp) {
  for (std::size_t i = 1; i < sp.points.size(); ++i) {
    const double seg = sp.is_turn(i - 1) ? 0 : (sp.points[i].position - sp.points[i - 1].position).norm();
    sp.points[i].arc_length = sp.points[i - 1].arc_length + seg;
  }
  sp.length = sp.points.empty() ? 0 : sp.points.back().arc_length;
}

// Rulings: vertically adjacent samples of one column; their spread.
void find_rulings(Spiral& sp, int cylinders) {
  for (int c = 0; c < cylinders; ++c) {
    std::map<int, std::vector<std::pair<double, std::size_t>>> by_column;
    for (std::size_t i = 0; i < sp.points.size(); ++i) {
      if (sp.points[i].cylinder == c && sp.points[i].column >= 0) {
        by_column[sp.points[i].column].push_back({sp.points[i].uv.y(), i});
      }
    }
    for (auto& [col, pts] : by_column) {
      std::sort(pts.begin(), pts.end());
      for (std::size_t k = 1; k < pts.size(); ++k) sp.rulings.push_back({pts[k - 1].second, pts[k].second});
    }
  }
  std::vector<double> lengths;
  for (const auto& r : sp.rulings) lengths.push_back((sp.points[r.upper].position - sp.points[r.lower].position).norm());
  detail::mean_and_cv(lengths, sp.spacing_mean, sp.spacing_cv);
}

// The angle between the 3D tangents where the curve crosses an interface.
void measure_kinks(Spiral& sp) {
  for (std::size_t li = 1; li < sp.lines.size(); ++li) {
    if (sp.lines[li].cylinder == sp.lines[li - 1].cylinder) continue;
    const std::size_t p = sp.lines[li].first;
    if (p == 0 || p + 1 >= sp.points.size()) continue;
    const Eigen::Vector3d a = sp.points[p].position - sp.points[p - 1].position;
    const Eigen::Vector3d b = sp.points[p + 1].position - sp.points[p].position;
    const double cosine = std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0);
    sp.kink_degrees.push_back(std::acos(cosine) * 180 / M_PI);
  }
}

// The line's unwrapped uv direction where it leaves its start (at_start) or reaches its end.
Eigen::Vector2d line_direction(const SpiralLine& ln, bool at_start) {
  const bool bent = !std::isnan(ln.bend.x());
  const Eigen::Vector2d d = at_start ? (bent ? ln.bend : ln.end) - ln.start : ln.end - (bent ? ln.bend : ln.start);
  return d.normalized();
}

// The 3D tangent of a line's direction `d` at uv `q` of chart `c` (the triangle's Jacobian
// applied to d), and that triangle's unit normal. False where q is not in the domain.
bool tangent_in_chart(const CylinderAtlas& atlas, const detail::UvLocator& locator, int c, const Eigen::Vector2d& q,
                      const Eigen::Vector2d& d, Eigen::Vector3d& tangent, Eigen::Vector3d& normal) {
  const auto where = locator.locate(q);
  if (!where) return false;
  const AtlasChart& chart = atlas.chart(c);
  std::array<Eigen::Vector3d, 3> x;
  std::array<Eigen::Vector2d, 3> u;
  int k = 0;
  for (Vertex v : CGAL::vertices_around_face(chart.mesh.halfedge(where->face), chart.mesh)) {
    const Point_3& p = chart.mesh.point(v);
    x[std::size_t(k)] = Eigen::Vector3d(p.x(), p.y(), p.z());
    u[std::size_t(k)] = chart.uv[v.idx()];
    ++k;
  }
  Eigen::Matrix<double, 3, 2> dx;
  Eigen::Matrix2d du;
  dx << x[1] - x[0], x[2] - x[0];
  du << u[1] - u[0], u[2] - u[0];
  if (!(std::abs(du.determinant()) > 0)) return false;
  tangent = dx * du.inverse() * d;
  normal = (x[1] - x[0]).cross(x[2] - x[0]);
  if (!(tangent.norm() > 0 && normal.norm() > 0)) return false;
  tangent.normalize();
  normal.normalize();
  return true;
}

// The turn within the surface at every crossing (Spiral::crossing_turn_degrees): the tangents
// just before and after the interface, the one after rotated by the hinge taking its
// triangle's normal to the other's (for triangles sharing an edge, the rotation about it).
void measure_crossing_turns(const CylinderAtlas& atlas, const LineSampler& sampler, Spiral& sp) {
  for (std::size_t li = 1; li < sp.lines.size(); ++li) {
    const SpiralLine& a = sp.lines[li - 1];
    const SpiralLine& b = sp.lines[li];
    if (a.cylinder == b.cylinder) continue;
    const Eigen::Vector2d da = line_direction(a, false), db = line_direction(b, true);
    // Just inside each domain, so each side's own triangle is found.
    const double inside = 1e-3 * std::min(sp.grid_step[std::size_t(a.cylinder)], sp.grid_step[std::size_t(b.cylinder)]);
    Eigen::Vector3d ta, na, tb, nb;
    if (!tangent_in_chart(atlas, sampler.locator(a.cylinder), a.cylinder, a.end - inside * da, da, ta, na) ||
        !tangent_in_chart(atlas, sampler.locator(b.cylinder), b.cylinder, b.start + inside * db, db, tb, nb)) {
      sp.crossing_turn_degrees.push_back(std::nan(""));
      continue;
    }
    const Eigen::Vector3d hinged = Eigen::Quaterniond::FromTwoVectors(nb, na) * tb;
    const double cosine = std::clamp(ta.dot(hinged), -1.0, 1.0);
    sp.crossing_turn_degrees.push_back(std::acos(cosine) * 180 / M_PI);
  }
}

} // namespace

bool Spiral::is_turn(std::size_t i) const {
  if (i + 1 >= points.size()) return false;
  const int a = points[i].line, b = points[i + 1].line;
  return a + 1 == b && lines[std::size_t(a)].cylinder == lines[std::size_t(b)].cylinder;
}

Spiral make_spiral(const CylinderAtlas& atlas, const SpiralOptions& options) {
  options.validate(atlas);
  const int n = int(atlas.size());
  Spiral sp;
  sp.order = options.order.empty() ? default_order(atlas) : options.order;
  if (n == 1 && !atlas.chart(0).far_loop_open) throw Error("a single cylinder needs two open loops");

  for (const AtlasChart& chart : atlas.charts()) sp.period.push_back(chart.period);
  sp.windings = choose_windings(atlas, options, fermat_cylinders(sp.order));
  std::vector<CrossingArc> arcs;
  for (int k = 0; k + 1 < n; ++k) {
    arcs.push_back(crossing_arc(atlas, sp.order[std::size_t(k)], sp.order[std::size_t(k + 1)]));
    sp.crossing_interface.push_back(arcs.back().interface);
  }
  if (!options.passing.empty()) {
    sp.passing = options.passing;
  } else if (n > 1) {
    sp.passing = balanced_passing(arcs, sp.order, sp.period);
  }
  sp.lines = lay_out_lines(atlas, sp, arcs);

  sp.heights = options.heights;
  LineSampler sampler(atlas, options, sp);
  for (std::size_t li = 0; li < sp.lines.size(); ++li) sampler.sample(li);
  measure_crossing_turns(atlas, sampler, sp);
  find_rulings(sp, n);
  if (options.smoothing_steps > 0) {
    detail::smooth_curve_on_surface(atlas, sp, options.smoothing_steps, sp.spacing_mean, options.smoothing_shift);
    sp.rulings.clear();
    find_rulings(sp, n);
  }
  measure_arc_length(sp);
  measure_kinks(sp);
  return sp;
}

} // namespace zipit
