#include "zipit/spiral/spiral.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>

#include "zipit/decompose/detail/far_loop.hpp"
#include "zipit/spiral/detail/uv_locator.hpp"
#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {


namespace {

std::string graph_text(const Decomposition& d) {
  std::ostringstream s;
  for (std::size_t i = 0; i < d.adjacency.size(); ++i) {
    s << (i ? "; " : "") << i << ":";
    for (int j : d.adjacency[i]) s << " " << j;
  }
  return s.str();
}

bool adjacent(const Decomposition& d, int a, int b) {
  const auto& n = d.adjacency[std::size_t(a)];
  return std::binary_search(n.begin(), n.end(), b);
}

// One interface arc as seen from the cylinder the curve leaves ("from") and the one it enters.
// Stored per edge: where the arc passes a seam its copies jump by the period.
struct CrossingArc {
  int interface = -1;
  std::vector<std::array<Eigen::Vector2d, 2>> from, to; // per edge: both ends in each cut domain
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

CrossingArc crossing_arc(const Mesh& mesh, const Decomposition& d, const Parameterization& param, int from,
                         int to) {
  int best = -1;
  for (std::size_t i = 0; i < d.interfaces.size(); ++i) {
    const Interface& arc = d.interfaces[i];
    if (std::minmax(arc.cylinder_a, arc.cylinder_b) != std::minmax(from, to)) continue;
    if (best < 0 || arc.length > d.interfaces[std::size_t(best)].length) best = int(i);
  }
  const Interface& arc = d.interfaces[std::size_t(best)];
  const Cylinder &A = d.cylinders[std::size_t(arc.cylinder_a)], &B = d.cylinders[std::size_t(arc.cylinder_b)];
  const auto pos_a = detail::far_loop_positions(A), pos_b = detail::far_loop_positions(B);
  const auto& uv_a = param.cylinders[std::size_t(arc.cylinder_a)].uv;
  const auto& uv_b = param.cylinders[std::size_t(arc.cylinder_b)].uv;
  CrossingArc c;
  c.interface = best;
  std::vector<std::array<Eigen::Vector2d, 2>> on_a, on_b;
  c.s.push_back(0);
  for (Halfedge h : arc.halfedges) {
    const std::size_t ka = pos_a.at(h.idx()), kb = pos_b.at(mesh.opposite(h).idx());
    // In A the edge runs far_loop[ka] -> far_loop[ka + 1]; in B the other way round.
    on_a.push_back({uv_a[A.cut.far_loop[ka].idx()], uv_a[A.cut.far_loop[ka + 1].idx()]});
    on_b.push_back({uv_b[B.cut.far_loop[kb + 1].idx()], uv_b[B.cut.far_loop[kb].idx()]});
    // Arc length from A's domain (the same in B: Int keeps edge vectors up to sign).
    c.s.push_back(c.s.back() + (on_a.back()[1] - on_a.back()[0]).norm());
  }
  const bool forward = arc.cylinder_a == from;
  c.from = forward ? on_a : on_b;
  c.to = forward ? on_b : on_a;
  return c;
}

double fraction(double v) { return v - std::floor(v); }

} // namespace

bool Spiral::is_turn(std::size_t i) const {
  if (i + 1 >= points.size()) return false;
  const int a = points[i].line, b = points[i + 1].line;
  return a + 1 == b && lines[std::size_t(a)].cylinder == lines[std::size_t(b)].cylinder;
}

void SpiralOptions::validate(const Decomposition& d) const {
  const std::size_t n = d.cylinders.size();
  if (!(width >= 0) || !std::isfinite(width)) throw Error("the ribbon width must be a positive number of mm");
  if (!windings.empty() && windings.size() != n) {
    throw Error("--windings gives " + std::to_string(windings.size()) + " values, but the decomposition has " +
                std::to_string(n) + " cylinders");
  }
  for (std::size_t i = 0; i < windings.size(); ++i) {
    if (!std::isfinite(windings[i]) || windings[i] < 0 || (windings[i] == 0 && !(width > 0))) {
      throw Error("windings for cylinder " + std::to_string(i) + " must be positive (got " +
                  detail::short_number(windings[i]) + ")");
    }
  }
  bool all_windings = !windings.empty() && std::all_of(windings.begin(), windings.end(), [](double w) { return w > 0; });
  if (!all_windings && !(width > 0)) throw Error("the ribbon width must be positive (got " + detail::short_number(width) + ")");
  if (!order.empty()) {
    if (order.size() != n) {
      throw Error("--order names " + std::to_string(order.size()) + " cylinders, but there are " + std::to_string(n));
    }
    std::vector<char> seen(n, 0);
    for (int c : order) {
      if (c < 0 || std::size_t(c) >= n) {
        throw Error("--order names cylinder " + std::to_string(c) + ", which does not exist (cylinders are 0.." +
                    std::to_string(n - 1) + ")");
      }
      if (seen[std::size_t(c)]++) throw Error("--order names cylinder " + std::to_string(c) + " twice");
    }
    for (std::size_t k = 1; k < n; ++k) {
      if (!adjacent(d, order[k - 1], order[k])) {
        throw Error("--order goes from cylinder " + std::to_string(order[k - 1]) + " to cylinder " +
                    std::to_string(order[k]) + ", which do not touch (adjacency: " + graph_text(d) + ")");
      }
    }
  }
  if (!passing.empty()) {
    if (n < 2 || passing.size() != n - 1) {
      throw Error("passing points: need one per crossing (" + std::to_string(n ? n - 1 : 0) + "), got " +
                  std::to_string(passing.size()));
    }
    for (double t : passing) {
      if (!(t >= 0 && t <= 1)) throw Error("passing points are fractions of an interface, in [0, 1]");
    }
  }
  if (!(sample_spacing >= 0) || !std::isfinite(sample_spacing)) throw Error("the sample spacing must be positive");
}

std::vector<int> default_order(const Decomposition& d) {
  const int n = int(d.cylinders.size());
  if (n == 0) throw Error("the decomposition has no cylinders");
  std::vector<int> degree(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) degree[std::size_t(i)] = int(d.adjacency[std::size_t(i)].size());
  const int leaves = int(std::count(degree.begin(), degree.end(), 1));
  std::vector<int> starts(static_cast<std::size_t>(n));
  std::iota(starts.begin(), starts.end(), 0);
  std::stable_sort(starts.begin(), starts.end(), [&](int a, int b) { return degree[std::size_t(a)] < degree[std::size_t(b)]; });

  std::vector<int> path;
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  long budget = 2000000; // Hamiltonian path is NP-hard; cylinder graphs are small and sparse
  bool want_leaf_end = false;
  std::function<bool(int)> extend = [&](int v) -> bool {
    if (--budget < 0) return false;
    path.push_back(v);
    used[std::size_t(v)] = 1;
    if (int(path.size()) == n && (!want_leaf_end || degree[std::size_t(v)] <= 1)) return true;
    std::vector<int> next;
    for (int u : d.adjacency[std::size_t(v)]) if (!used[std::size_t(u)]) next.push_back(u);
    // Warnsdorff: go to the neighbour with the fewest free neighbours first.
    auto free_degree = [&](int u) {
      int k = 0;
      for (int w : d.adjacency[std::size_t(u)]) k += !used[std::size_t(w)];
      return k;
    };
    std::stable_sort(next.begin(), next.end(), [&](int a, int b) { return free_degree(a) < free_degree(b); });
    for (int u : next) if (extend(u)) return true;
    path.pop_back();
    used[std::size_t(v)] = 0;
    return false;
  };
  for (bool leaf_end : {true, false}) {
    if (leaf_end && leaves < 2) continue;
    want_leaf_end = leaf_end;
    for (int s : starts) {
      if (leaf_end && degree[std::size_t(s)] != 1) continue;
      if (extend(s)) return path;
    }
  }
  throw Error("no traversal visits every cylinder exactly once along shared interfaces (cylinder adjacency: " +
              graph_text(d) + "); change the decomposition, or merge cylinders");
}

double windings_for_width(double period, double height, double width, bool fermat, int cylinder) {
  // A line with w windings on a strip of width l and height h has adjacent windings
  // l h / sqrt((w l)^2 + h^2) apart; a Fermat pair interleaves two lines, halving that.
  const double spacing = fermat ? 2 * width : width;
  if (!(spacing < period)) {
    std::ostringstream s;
    s << "the ribbon width " << width << " is too wide for cylinder " << cylinder << " (loop length " << period
      << (fermat ? ", which must exceed twice the width for its Fermat pair" : "") << "); choose a smaller --width";
    throw Error(s.str());
  }
  return height / spacing * std::sqrt(1 - (spacing / period) * (spacing / period));
}

namespace {

// SpiralHeights::surface: a height for every point of a cylinder that follows both
// loops, h d_open / (d_open + d_far) above the open loop, d the surface distance to each loop
// (Dijkstra over the cut mesh's edges, the seam copies joined). It is 0 on the open loop and h
// on the far loop, like the parameter height, so the lines still meet the loops and cross the
// interfaces where they did. Where a loop is straight in the domain but not equally far from
// the other loop on the surface (the T's arms: 3 to 4 radii), the parameter height squeezes
// adjacent windings together (to 0.46 of the mean spacing on the T); this one does not (0.64).
// Tabulated per sample column along the parameter height, made monotone, and inverted.
class HeightWarp {
public:
  HeightWarp(const Cylinder& c, const CylinderParam& p, const detail::UvLocator& locator, double step, int columns) {
    const Mesh& m = c.cut.mesh;
    const std::size_t nv = m.number_of_vertices();
    std::vector<std::vector<std::pair<std::size_t, double>>> nbr(nv);
    for (Edge e : m.edges()) {
      const Vertex a = m.vertex(e, 0), b = m.vertex(e, 1);
      const double len = std::sqrt(CGAL::squared_distance(m.point(a), m.point(b)));
      nbr[a.idx()].push_back({b.idx(), len});
      nbr[b.idx()].push_back({a.idx(), len});
    }
    for (std::size_t j = 0; j < c.cut.seam_a.size(); ++j) {
      nbr[c.cut.seam_a[j].idx()].push_back({c.cut.seam_b[j].idx(), 0.0});
      nbr[c.cut.seam_b[j].idx()].push_back({c.cut.seam_a[j].idx(), 0.0});
    }
    const std::vector<double> d_open = distances(nbr, c.cut.open_loop), d_far = distances(nbr, c.cut.far_loop);
    y0_ = p.uv[c.cut.open_loop[0].idx()].y();
    h_ = p.height;
    std::vector<double> phi(nv);
    for (std::size_t v = 0; v < nv; ++v) {
      const double sum = d_open[v] + d_far[v];
      phi[v] = y0_ + (sum > 0 ? h_ * d_open[v] / sum : 0);
    }
    tables_.resize(std::size_t(columns));
    for (int j = 0; j < columns; ++j) {
      std::vector<double>& t = tables_[std::size_t(j)];
      t.resize(samples_ + 1);
      for (int k = 0; k <= samples_; ++k) {
        const double y = y0_ + h_ * k / samples_;
        const auto where = locator.locate({j * step, y});
        double f = y;
        if (where) {
          f = 0;
          int corner = 0;
          for (Vertex v : CGAL::vertices_around_face(m.halfedge(where->face), m)) f += where->barycentric[corner++] * phi[v.idx()];
        }
        t[std::size_t(k)] = f;
      }
      t.front() = y0_;
      t.back() = y0_ + h_;
      for (int k = 1; k <= samples_; ++k) t[std::size_t(k)] = std::max(t[std::size_t(k)], t[std::size_t(k - 1)]);
    }
  }
  /// The parameter height in sample column `column` whose warped height is `target`.
  double parameter_height(int column, double target) const {
    const std::vector<double>& t = tables_[std::size_t(column)];
    if (target <= t.front()) return y0_;
    if (target >= t.back()) return y0_ + h_;
    const std::size_t k = std::size_t(std::upper_bound(t.begin(), t.end(), target) - t.begin());
    const double a = t[k] > t[k - 1] ? (target - t[k - 1]) / (t[k] - t[k - 1]) : 0;
    return y0_ + h_ * (double(k - 1) + a) / samples_;
  }

private:
  static std::vector<double> distances(const std::vector<std::vector<std::pair<std::size_t, double>>>& nbr,
                                       const std::vector<Vertex>& sources) {
    std::vector<double> d(nbr.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (Vertex v : sources) {
      d[v.idx()] = 0;
      queue.push({0.0, v.idx()});
    }
    while (!queue.empty()) {
      const auto [dv, v] = queue.top();
      queue.pop();
      if (dv > d[v]) continue;
      for (const auto& [w, len] : nbr[v]) {
        if (dv + len < d[w]) {
          d[w] = dv + len;
          queue.push({d[w], w});
        }
      }
    }
    return d;
  }
  static constexpr int samples_ = 256;
  double y0_ = 0, h_ = 0;
  std::vector<std::vector<double>> tables_;
};

} // namespace

Spiral make_spiral(const Mesh& mesh, const Decomposition& d, const Parameterization& param,
                   const SpiralOptions& options) {
  options.validate(d);
  const int n = int(d.cylinders.size());
  if (param.cylinders.size() != std::size_t(n)) {
    throw Error("the parameterization does not belong to this decomposition");
  }
  Spiral sp;
  sp.order = options.order.empty() ? default_order(d) : options.order;
  if (n == 1 && d.cylinders[0].far_loop.kind != LoopKind::open) {
    throw Error("a single cylinder needs two open loops");
  }

  // Per cylinder: period, height, the y of both loops, Fermat or not, windings.
  std::vector<double> l(static_cast<std::size_t>(n)), h(static_cast<std::size_t>(n)), y_open(static_cast<std::size_t>(n));
  std::vector<char> fermat(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) fermat[std::size_t(sp.order[std::size_t(k)])] = n > 1 && k > 0 && k < n - 1;
  sp.windings.resize(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    const CylinderParam& p = param.cylinders[std::size_t(c)];
    l[std::size_t(c)] = p.width;
    h[std::size_t(c)] = p.height;
    y_open[std::size_t(c)] = p.uv[d.cylinders[std::size_t(c)].cut.open_loop[0].idx()].y();
    if (!(p.width > 0) || !(p.height > 0)) throw Error("cylinder " + std::to_string(c) + " has an empty domain");
    const double given = options.windings.empty() ? 0 : options.windings[std::size_t(c)];
    sp.windings[std::size_t(c)] =
        given > 0 ? given : windings_for_width(p.width, p.height, options.width, fermat[std::size_t(c)], c);
    if (!(sp.windings[std::size_t(c)] > 0)) throw Error("cylinder " + std::to_string(c) + " gets no winding");
  }
  sp.period = l;

  // Crossings and passing points.
  std::vector<CrossingArc> arcs;
  for (int k = 0; k + 1 < n; ++k) {
    arcs.push_back(crossing_arc(mesh, d, param, sp.order[std::size_t(k)], sp.order[std::size_t(k + 1)]));
    sp.crossing_interface.push_back(arcs.back().interface);
  }
  if (!options.passing.empty()) {
    sp.passing = options.passing;
  } else if (n > 1) {
    // Dynamic programming over candidate positions (away from the junctions at the arc ends):
    // each Fermat cylinder wants its exit half a period from its entry.
    const int K = 41;
    std::vector<double> cand(K);
    for (int i = 0; i < K; ++i) cand[std::size_t(i)] = 0.1 + 0.8 * i / (K - 1);
    const std::size_t m = arcs.size();
    std::vector<std::vector<double>> cost(m, std::vector<double>(K));
    std::vector<std::vector<int>> back(m, std::vector<int>(K, -1));
    auto centred = [](double t) { return 0.02 * (t - 0.5) * (t - 0.5); };
    for (int i = 0; i < K; ++i) cost[0][std::size_t(i)] = centred(cand[std::size_t(i)]);
    for (std::size_t k = 1; k < m; ++k) {
      const int c = sp.order[k];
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
    for (std::size_t k = 0; k < m; ++k) sp.passing.push_back(cand[std::size_t(pick[k])]);
  }

  // The lines, in unwrapped domain coordinates.
  auto line = [&](int c, Eigen::Vector2d a, Eigen::Vector2d b) {
    sp.lines.push_back({c, a, b, sp.windings[std::size_t(c)], 0, 0});
  };
  if (n == 1) {
    const Eigen::Vector2d s = param.cylinders[0].uv[d.cylinders[0].cut.open_loop[0].idx()];
    line(0, s, s + Eigen::Vector2d(sp.windings[0] * l[0], h[0]));
  } else {
    double dx_prev = 0;
    for (int k = 0; k < n; ++k) {
      const int c = sp.order[std::size_t(k)];
      const double span = sp.windings[std::size_t(c)] * l[std::size_t(c)], hc = h[std::size_t(c)];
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
        line(c, out + Eigen::Vector2d(sx * span, -hc), out);
        dx_prev = -sx * span;
      }
    }
  }

  // Sampling on a common x grid per cylinder, lifted through the inverse map.
  sp.grid_step.resize(static_cast<std::size_t>(n));
  std::vector<int> columns(static_cast<std::size_t>(n));
  std::vector<std::unique_ptr<detail::UvLocator>> locators(static_cast<std::size_t>(n));
  const double spacing = options.sample_spacing > 0 ? options.sample_spacing : options.width / 4;
  for (int c = 0; c < n; ++c) {
    const double want = spacing > 0 ? spacing : l[std::size_t(c)] / 64;
    columns[std::size_t(c)] = std::max(12, int(std::ceil(l[std::size_t(c)] / want)));
    sp.grid_step[std::size_t(c)] = l[std::size_t(c)] / columns[std::size_t(c)];
    locators[std::size_t(c)] = std::make_unique<detail::UvLocator>(d.cylinders[std::size_t(c)].cut.mesh,
                                                                  param.cylinders[std::size_t(c)].uv, l[std::size_t(c)]);
  }
  std::vector<std::unique_ptr<HeightWarp>> warps(static_cast<std::size_t>(n));
  if (options.heights == SpiralHeights::surface) {
    for (int c = 0; c < n; ++c) {
      warps[std::size_t(c)] = std::make_unique<HeightWarp>(d.cylinders[std::size_t(c)], param.cylinders[std::size_t(c)],
                                                            *locators[std::size_t(c)], sp.grid_step[std::size_t(c)],
                                                            columns[std::size_t(c)]);
    }
  }
  sp.heights = options.heights;
  auto add_point = [&](int line_index, Eigen::Vector2d unwrapped, int column) {
    const SpiralLine& ln = sp.lines[std::size_t(line_index)];
    if (column >= 0 && warps[std::size_t(ln.cylinder)]) {
      unwrapped.y() = warps[std::size_t(ln.cylinder)]->parameter_height(column, unwrapped.y());
    }
    const auto where = locators[std::size_t(ln.cylinder)]->locate(unwrapped);
    if (!where) {
      throw std::logic_error("spiral: a curve point left the domain of cylinder " + std::to_string(ln.cylinder));
    }
    SpiralPoint p;
    p.cylinder = ln.cylinder;
    p.line = line_index;
    p.uv = where->uv;
    p.position = where->position;
    p.column = column;
    sp.points.push_back(p);
  };
  for (std::size_t li = 0; li < sp.lines.size(); ++li) {
    SpiralLine& ln = sp.lines[li];
    const int c = ln.cylinder;
    const double step = sp.grid_step[std::size_t(c)];
    const int m = columns[std::size_t(c)];
    const bool shared_start = li > 0 && sp.lines[li - 1].cylinder != c; // crossing point, already added
    ln.first = shared_start ? sp.points.size() - 1 : sp.points.size();
    if (!shared_start) add_point(int(li), ln.start, -1);
    const double x0 = ln.start.x(), x1 = ln.end.x();
    const double dir = x1 > x0 ? 1 : -1;
    const double eps = 1e-9 * step;
    // Grid columns strictly inside the line, in its direction.
    long j = dir > 0 ? long(std::floor((x0 + eps) / step)) + 1 : long(std::ceil((x0 - eps) / step)) - 1;
    for (;; j += long(dir)) {
      const double x = double(j) * step;
      if (dir * (x1 - x) <= eps) break;
      const double t = (x - x0) / (x1 - x0);
      const Eigen::Vector2d q = ln.start + t * (ln.end - ln.start);
      add_point(int(li), q, int(((j % m) + m) % m));
    }
    add_point(int(li), ln.end, -1);
    ln.last = sp.points.size() - 1;
  }
  // Arc length in 3D, turns excluded (they run along an open loop and are not zipped).
  for (std::size_t i = 1; i < sp.points.size(); ++i) {
    const double seg = sp.is_turn(i - 1) ? 0 : (sp.points[i].position - sp.points[i - 1].position).norm();
    sp.points[i].arc_length = sp.points[i - 1].arc_length + seg;
  }
  sp.length = sp.points.empty() ? 0 : sp.points.back().arc_length;

  // Rulings: vertically adjacent samples of one column.
  for (int c = 0; c < n; ++c) {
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
  // Kinks at the crossings.
  for (std::size_t li = 1; li < sp.lines.size(); ++li) {
    if (sp.lines[li].cylinder == sp.lines[li - 1].cylinder) continue;
    const std::size_t p = sp.lines[li].first;
    if (p == 0 || p + 1 >= sp.points.size()) continue;
    const Eigen::Vector3d a = sp.points[p].position - sp.points[p - 1].position;
    const Eigen::Vector3d b = sp.points[p + 1].position - sp.points[p].position;
    const double cosine = std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0);
    sp.kink_degrees.push_back(std::acos(cosine) * 180 / M_PI);
  }
  return sp;
}

} // namespace zipit
