#include "zipit/plan/sewability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "zipit/mesh/error.hpp"
#include "zipit/unfold/detail/sliver_thickness.hpp"

namespace zipit {

using Eigen::Vector2d;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Circumradius of a, b, c; infinity when they are collinear.
double circumradius(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  const double twice_area = std::abs(cross(b - a, c - a));
  if (!(twice_area > 0)) return inf;
  return (b - a).norm() * (c - b).norm() * (c - a).norm() / (2 * twice_area);
}

std::vector<double> cumulative_length(const std::vector<Vector2d>& p, bool closed) {
  std::vector<double> s(p.size() + (closed ? 1 : 0), 0.0);
  for (std::size_t i = 1; i < s.size(); ++i) s[i] = s[i - 1] + (p[i % p.size()] - p[i - 1]).norm();
  return s;
}

// The closest points of segments pq and uv.
std::pair<Vector2d, Vector2d> closest_points(const Vector2d& p, const Vector2d& q, const Vector2d& u, const Vector2d& v) {
  const double o1 = cross(q - p, u - p), o2 = cross(q - p, v - p), o3 = cross(v - u, p - u), o4 = cross(v - u, q - u);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    const double t = o3 / (o3 - o4); // they cross
    const Vector2d x = p + t * (q - p);
    return {x, x};
  }
  auto onto = [](const Vector2d& x, const Vector2d& a, const Vector2d& b) {
    const Vector2d d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((x - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return Vector2d(a + t * d);
  };
  std::pair<Vector2d, Vector2d> best{p, onto(p, u, v)};
  auto consider = [&](const Vector2d& x, const Vector2d& y) {
    if ((x - y).squaredNorm() < (best.first - best.second).squaredNorm()) best = {x, y};
  };
  consider(q, onto(q, u, v));
  consider(onto(u, p, q), u);
  consider(onto(v, p, q), v);
  return best;
}

} // namespace

void SewabilityBounds::validate() const {
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!non_negative(min_turn_radius)) throw OptionError("sewability.min_turn_radius", "must be a number of mm >= 0");
  if (!(std::isfinite(turn_radius_per_width) && turn_radius_per_width > 0)) {
    throw OptionError("sewability.turn_radius_per_width", "must be a positive number");
  }
  if (!(std::isfinite(turn_window) && turn_window > 0)) throw OptionError("sewability.turn_window", "must be a positive number of mm");
  if (!non_negative(end_guard)) throw OptionError("sewability.end_guard", "must be a number of mm >= 0");
  if (!non_negative(min_self_distance)) throw OptionError("sewability.min_self_distance", "must be a number of mm >= 0");
  if (!non_negative(tip_guard)) throw OptionError("sewability.tip_guard", "must be a number of mm >= 0");
  if (!non_negative(self_neighbourhood)) throw OptionError("sewability.self_neighbourhood", "must be a number of mm >= 0");
  if (!non_negative(sliver_widths)) throw OptionError("sewability.sliver_widths", "must be a number >= 0");
}

std::vector<double> turn_radii(const std::vector<Vector2d>& p, double window, double guard) {
  const std::size_t n = p.size();
  std::vector<double> r(n, inf);
  if (n < 3) return r;
  const std::vector<double> s = cumulative_length(p, false);
  std::size_t a = 0, c = 0;
  for (std::size_t b = 1; b + 1 < n; ++b) {
    if (s[b] < guard || s[n - 1] - s[b] < guard) continue;
    // a: the last vertex at least `window` before b; c: the first at least `window` after it.
    while (a + 1 < b && s[b] - s[a + 1] >= window) ++a;
    if (s[b] - s[a] < window) continue;
    c = std::max(c, b + 1);
    while (c < n && s[c] - s[b] < window) ++c;
    if (c >= n) break;
    r[b] = circumradius(p[a], p[b], p[c]);
  }
  return r;
}

std::vector<TightTurn> tight_turns(const std::vector<Vector2d>& p, double window, double guard, double bound,
                                   double spacing) {
  const std::vector<double> r = turn_radii(p, window, guard);
  const std::vector<double> s = cumulative_length(p, false);
  std::vector<TightTurn> candidates;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] < bound) candidates.push_back({i, r[i]});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const TightTurn& x, const TightTurn& y) { return x.radius < y.radius; });
  std::vector<TightTurn> out;
  for (const TightTurn& t : candidates) {
    bool near = false;
    for (const TightTurn& kept : out) near = near || std::abs(s[kept.vertex] - s[t.vertex]) < spacing;
    if (!near) out.push_back(t);
  }
  return out;
}

std::vector<SelfApproach> self_approaches(const std::vector<Vector2d>& p, double bound, double neighbourhood,
                                          const std::function<bool(std::size_t, std::size_t)>& exempt) {
  const std::size_t n = p.size();
  if (n < 4 || !(bound > 0)) return {};
  const std::vector<double> s = cumulative_length(p, true);
  const double total = s[n];
  auto along = [&](double a, double b) { // outline distance between two arc coordinates
    const double d = std::abs(a - b);
    return std::min(d, total - d);
  };
  auto coordinate = [&](std::size_t edge, const Vector2d& x) { return s[edge] + (x - p[edge]).norm(); };
  // A grid of cells `bound` wide; each edge goes into every cell its box, grown by bound/2, meets,
  // so two edges closer than bound share a cell.
  const double cell = bound;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  auto key = [](std::int64_t x, std::int64_t y) { return (std::uint64_t(x) << 32) ^ std::uint64_t(std::uint32_t(y)); };
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d lo = p[i].cwiseMin(p[(i + 1) % n]).array() - bound / 2;
    const Vector2d hi = p[i].cwiseMax(p[(i + 1) % n]).array() + bound / 2;
    for (auto x = std::int64_t(std::floor(lo.x() / cell)); x <= std::int64_t(std::floor(hi.x() / cell)); ++x) {
      for (auto y = std::int64_t(std::floor(lo.y() / cell)); y <= std::int64_t(std::floor(hi.y() / cell)); ++y) {
        grid[key(x, y)].push_back(i);
      }
    }
  }
  std::vector<SelfApproach> candidates;
  std::unordered_set<std::uint64_t> seen;
  for (const auto& [k, edges] : grid) {
    for (std::size_t u = 0; u < edges.size(); ++u) {
      for (std::size_t v = u + 1; v < edges.size(); ++v) {
        const std::size_t i = std::min(edges[u], edges[v]), j = std::max(edges[u], edges[v]);
        if (i == j || !seen.insert(std::uint64_t(i) * n + j).second) continue;
        const auto [x, y] = closest_points(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]);
        const double d = (x - y).norm();
        if (d >= bound || along(coordinate(i, x), coordinate(j, y)) <= neighbourhood) continue;
        if (exempt && exempt(i, j)) continue;
        candidates.push_back({i, j, d, 0.5 * (x + y), coordinate(i, x), coordinate(j, y)});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const SelfApproach& a, const SelfApproach& b) {
    return a.distance != b.distance ? a.distance < b.distance
                                    : std::make_pair(a.edge_a, a.edge_b) < std::make_pair(b.edge_a, b.edge_b);
  });
  std::vector<SelfApproach> out;
  for (const SelfApproach& c : candidates) {
    bool near = false;
    for (const SelfApproach& kept : out) {
      near = near || (along(c.at_a, kept.at_a) <= neighbourhood && along(c.at_b, kept.at_b) <= neighbourhood) ||
             (along(c.at_a, kept.at_b) <= neighbourhood && along(c.at_b, kept.at_a) <= neighbourhood);
    }
    if (!near) out.push_back(c);
  }
  return out;
}

namespace {

enum class EdgeKind { zipper, open, cut };

// A piece's outline as the checks read it: points, per edge its kind and side, per vertex the
// zipper arc length of the curve copy it is (NaN off the zipper).
struct PieceOutline {
  std::vector<Vector2d> points;
  std::vector<EdgeKind> kind;
  std::vector<int> side;
  std::vector<double> arc;
};

PieceOutline read_outline(const Ribbon& ribbon, const FlatPiece& piece) {
  const Mesh& pm = piece.mesh();
  const Mesh& rm = ribbon.mesh();
  PieceOutline o;
  for (Halfedge h : piece.outline()) {
    const Vertex la = pm.source(h), lb = pm.target(h);
    const Vertex a = piece.ribbon_vertex(la), b = piece.ribbon_vertex(lb);
    o.points.push_back(piece.position(la));
    const Halfedge rh = rm.halfedge(a, b);
    const bool border = rh != Mesh::null_halfedge() && rm.is_border(rm.edge(rh));
    const RibbonSide sa = ribbon.side(a), sb = ribbon.side(b);
    const bool zipper = border && sa != RibbonSide::open && sa == sb &&
                        std::abs(ribbon.curve_point(a) - ribbon.curve_point(b)) == 1;
    o.kind.push_back(!border ? EdgeKind::cut : zipper ? EdgeKind::zipper : EdgeKind::open);
    o.side.push_back(zipper ? int(sa) : 0);
    o.arc.push_back(sa == RibbonSide::open ? std::nan("") : ribbon.arc_length(a));
  }
  return o;
}

// Runs of zipper edges of one side, and runs of open edges: [first edge, last edge] of each,
// indices modulo the outline's size.
std::vector<std::pair<std::size_t, std::size_t>> runs(const PieceOutline& o) {
  const std::size_t m = o.kind.size();
  auto same = [&](std::size_t i, std::size_t j) { return o.kind[i] == o.kind[j] && o.side[i] == o.side[j]; };
  std::size_t start = 0;
  while (start < m && same(start, (start + m - 1) % m)) ++start;
  if (start == m) start = 0; // one kind all round: read it from edge 0
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t k = 0; k < m;) {
    const std::size_t first = (start + k) % m;
    std::size_t len = 1;
    while (k + len < m && same(first, (start + k + len) % m)) ++len;
    if (o.kind[first] != EdgeKind::cut) out.push_back({first, first + len - 1});
    k += len;
  }
  return out;
}

void check_turns(const PieceOutline& o, const SewabilityBounds& b, double guard, int piece, int sheet, Sewability& out) {
  const std::size_t m = o.points.size();
  for (const auto& [first, last] : runs(o)) {
    std::vector<Vector2d> line;
    for (std::size_t e = first; e <= last + 1; ++e) line.push_back(o.points[e % m]);
    const std::vector<double> r = turn_radii(line, b.turn_window, guard);
    for (double x : r) {
      if (std::isfinite(x)) out.min_turn_radius = out.min_turn_radius > 0 ? std::min(out.min_turn_radius, x) : x;
    }
    const char* edge = o.kind[first] == EdgeKind::open          ? "open boundary"
                       : o.side[first] == int(RibbonSide::left) ? "zipper left"
                                                                : "zipper right";
    for (const TightTurn& t : tight_turns(line, b.turn_window, guard, b.min_turn_radius, 5 * b.min_turn_radius)) {
      SewabilityViolation v{"turn_radius", piece, sheet, line[t.vertex], t.radius, b.min_turn_radius, edge, std::nan("")};
      if (o.kind[first] == EdgeKind::zipper) v.arc = o.arc[(first + t.vertex) % m];
      out.violations.push_back(v);
    }
  }
}

// Per vertex the range of zipper arc lengths of the curve copies within `reach` along the
// outline: points near copies of the same stretch of curve are sewn together, not an approach.
std::vector<std::pair<double, double>> nearby_arcs(const PieceOutline& o, double reach) {
  const std::size_t m = o.points.size();
  const std::vector<double> s = cumulative_length(o.points, true);
  const double total = s[m];
  std::vector<std::pair<double, double>> out(m, {inf, -inf});
  for (std::size_t i = 0; i < m; ++i) {
    auto take = [&](std::size_t j) {
      if (std::isnan(o.arc[j])) return;
      out[i].first = std::min(out[i].first, o.arc[j]);
      out[i].second = std::max(out[i].second, o.arc[j]);
    };
    take(i);
    for (std::size_t k = 1; k < m; ++k) { // forwards
      const std::size_t j = (i + k) % m;
      const double d = j > i ? s[j] - s[i] : total - s[i] + s[j];
      if (d > reach) break;
      take(j);
    }
    for (std::size_t k = 1; k < m; ++k) { // backwards
      const std::size_t j = (i + m - k) % m;
      const double d = j < i ? s[i] - s[j] : total - s[j] + s[i];
      if (d > reach) break;
      take(j);
    }
  }
  return out;
}

// Per edge: whether it lies within `reach` along the outline of a point where a zipper edge
// meets an open-boundary edge.
std::vector<char> near_tip(const PieceOutline& o, double reach) {
  const std::size_t m = o.points.size();
  const std::vector<double> s = cumulative_length(o.points, true);
  const double total = s[m];
  std::vector<double> tips;
  for (std::size_t i = 0; i < m; ++i) {
    const EdgeKind before = o.kind[(i + m - 1) % m], after = o.kind[i];
    if ((before == EdgeKind::zipper && after == EdgeKind::open) || (before == EdgeKind::open && after == EdgeKind::zipper)) {
      tips.push_back(s[i]);
    }
  }
  std::vector<char> out(m, 0);
  for (std::size_t e = 0; e < m; ++e) {
    for (double t : tips) {
      for (double x : {s[e], s[e + 1]}) {
        const double d = std::abs(x - t);
        if (std::min(d, total - d) <= reach) out[e] = 1;
      }
    }
  }
  return out;
}

void check_self_distance(const PieceOutline& o, const SewabilityBounds& b, int piece, int sheet, Sewability& out) {
  const std::size_t m = o.points.size();
  const auto arcs = nearby_arcs(o, b.self_neighbourhood);
  auto range = [&](std::size_t e) {
    const auto& x = arcs[e];
    const auto& y = arcs[(e + 1) % m];
    return std::make_pair(std::min(x.first, y.first), std::max(x.second, y.second));
  };
  const std::vector<char> tip = near_tip(o, b.tip_guard);
  auto zipped_together = [&](std::size_t i, std::size_t j) {
    if (tip[i] && tip[j]) return true;
    const auto ri = range(i), rj = range(j);
    if (!(ri.first <= ri.second) || !(rj.first <= rj.second)) return false;
    return ri.first <= rj.second + b.self_neighbourhood && rj.first <= ri.second + b.self_neighbourhood;
  };
  // Measure the closest approach with a generous bound, report those under the real one.
  for (const SelfApproach& a : self_approaches(o.points, 4 * b.min_self_distance, b.self_neighbourhood, zipped_together)) {
    out.min_self_distance = out.min_self_distance > 0 ? std::min(out.min_self_distance, a.distance) : a.distance;
    if (a.distance < b.min_self_distance) {
      out.violations.push_back({"self_approach", piece, sheet, a.position, a.distance, b.min_self_distance, {}, std::nan("")});
    }
  }
}

// The longest ruling of a piece (the ribbon's width at its widest there), 0 if it has none.
double widest_ruling(const Ribbon& ribbon, const FlatPiece& piece) {
  const Mesh& pm = piece.mesh();
  const Mesh& rm = ribbon.mesh();
  double widest = 0;
  for (Edge e : pm.edges()) {
    const Vertex la = pm.vertex(e, 0), lb = pm.vertex(e, 1);
    const Halfedge rh = rm.halfedge(piece.ribbon_vertex(la), piece.ribbon_vertex(lb));
    if (rh == Mesh::null_halfedge() || !ribbon.is_ruling(rm.edge(rh))) continue;
    widest = std::max(widest, (piece.position(la) - piece.position(lb)).norm());
  }
  return widest;
}

void check_sliver(const PieceOutline& o, double widest, double width, const SewabilityBounds& b, int piece, int sheet,
                  Sewability& out) {
  const std::size_t m = o.points.size();
  double area = 0, perimeter = 0, left = 0, right = 0;
  double open = 0;
  Vector2d centre = Vector2d::Zero();
  for (std::size_t i = 0; i < m; ++i) {
    const Vector2d& p = o.points[i];
    const Vector2d& q = o.points[(i + 1) % m];
    area += 0.5 * cross(p, q);
    const double len = (q - p).norm();
    perimeter += len;
    if (o.side[i] == int(RibbonSide::left)) left += len;
    if (o.side[i] == int(RibbonSide::right)) right += len;
    if (o.kind[i] == EdgeKind::open) open += len;
    centre += p;
  }
  centre /= double(m);
  const double zipper = std::max(left, right);
  if (zipper < b.sliver_widths * width) {
    out.violations.push_back({"sliver", piece, sheet, centre, zipper, b.sliver_widths * width, {}, std::nan("")});
    return;
  }
  const double thickness = detail::sliver_thickness(area, perimeter, open, widest, width);
  if (thickness < 0.5 * width) {
    out.violations.push_back({"sliver", piece, sheet, centre, thickness, 0.5 * width, {}, std::nan("")});
  }
}

} // namespace

Sewability check_sewability(const Ribbon& ribbon, const Layout& layout, double width_mm, const SewabilityBounds& bounds) {
  bounds.validate();
  if (!(std::isfinite(width_mm) && width_mm > 0)) throw OptionError("width_mm", "must be a positive number of mm");
  Sewability out;
  SewabilityBounds& b = out.bounds;
  b = bounds;
  if (b.min_turn_radius == 0) b.min_turn_radius = b.turn_radius_per_width * width_mm;
  if (b.end_guard == 0) b.end_guard = width_mm;
  if (b.tip_guard == 0) b.tip_guard = 2 * width_mm;
  if (b.min_self_distance == 0) b.min_self_distance = layout.clearance > 0 ? layout.clearance : 2;
  if (b.self_neighbourhood == 0) b.self_neighbourhood = 5 * b.min_self_distance;
  for (std::size_t pi = 0; pi < layout.pieces.size(); ++pi) {
    const FlatPiece& piece = layout.pieces[pi];
    const PieceOutline o = read_outline(ribbon, piece);
    if (o.points.size() < 3) continue;
    const int number = int(pi) + 1, sheet = piece.sheet + 1;
    check_turns(o, b, b.end_guard, number, sheet, out);
    check_self_distance(o, b, number, sheet, out);
    check_sliver(o, widest_ruling(ribbon, piece), width_mm, b, number, sheet, out);
  }
  return out;
}

} // namespace zipit
