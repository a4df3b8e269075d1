#include "zipit/ribbon/ribbon_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/decompose/detail/far_loop.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/spiral/spiral.hpp"

namespace zipit {

namespace {
Eigen::Vector3d vec(const Point_3& p) { return {p.x(), p.y(), p.z()}; }
} // namespace
namespace {

bool chords_cross(std::array<std::size_t, 2> p, std::array<std::size_t, 2> q) {
  if (p[0] > p[1]) std::swap(p[0], p[1]);
  if (q[0] > q[1]) std::swap(q[0], q[1]);
  return (p[0] < q[0] && q[0] < p[1] && p[1] < q[1]) || (q[0] < p[0] && p[0] < q[1] && q[1] < p[1]);
}

// Rulings across interfaces: from the topmost curve sample of a column of cylinder A straight
// up to A's far loop, through the interface (rotated by pi) and down to the topmost sample of
// the neighbour B there. They split the region around the interfaces, which has no ruling
// inside one cylinder, into strips, leaving only small fills at the junctions and crossings.
// Rays near a junction, a crossing or where a top strand ends are skipped, and any chord that
// would cross one already kept is dropped.
void add_interface_rulings(const Decomposition& d, const Parameterization& param, const Spiral& s,
                           const std::vector<std::size_t>& left_at, const std::vector<std::size_t>& right_at,
                           RibbonBoundary& b) {
  const std::size_t n = d.cylinders.size();
  if (n < 2 || s.grid_step.size() != n) return;
  // Per cylinder and column: the topmost sample.
  std::vector<std::map<int, std::size_t>> top(n);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const SpiralPoint& p = s.points[i];
    if (p.column < 0) continue;
    auto& slot = top[std::size_t(p.cylinder)];
    auto it = slot.find(p.column);
    if (it == slot.end() || s.points[it->second].uv.y() < p.uv.y()) slot[p.column] = i;
  }
  auto up_side = [&](std::size_t i) {
    const SpiralLine& ln = s.lines[std::size_t(s.points[i].line)];
    return ln.end.x() > ln.start.x() ? left_at[i] : right_at[i];
  };
  // A column's top sample, if its neighbours' top samples are its neighbours on the same line.
  auto smooth_top = [&](std::size_t c, int column) -> long {
    const int m = int(std::lround(s.period[c] / s.grid_step[c]));
    const auto& t = top[c];
    auto at = [&](int col) -> long {
      auto it = t.find(((col % m) + m) % m);
      return it == t.end() ? -1 : long(it->second);
    };
    const long here = at(column), before = at(column - 1), after = at(column + 1);
    if (here < 0 || before < 0 || after < 0) return -1;
    const int line = s.points[std::size_t(here)].line;
    if (s.points[std::size_t(before)].line != line || s.points[std::size_t(after)].line != line) return -1;
    if (std::abs(before - here) != 1 || std::abs(after - here) != 1) return -1;
    return here;
  };
  // x of the crossings per cylinder (in its own domain), to keep rays away from them.
  std::vector<std::vector<double>> crossings(n);
  for (std::size_t li = 1; li < s.lines.size(); ++li) {
    if (s.lines[li].cylinder == s.lines[li - 1].cylinder) continue;
    crossings[std::size_t(s.lines[li - 1].cylinder)].push_back(s.lines[li - 1].end.x());
    crossings[std::size_t(s.lines[li].cylinder)].push_back(s.lines[li].start.x());
  }
  auto near = [&](std::size_t c, double x, double y, double tol) {
    const double l = s.period[c];
    const double dx = std::remainder(x - y, l);
    return std::abs(dx) < tol;
  };
  std::vector<std::array<std::size_t, 2>> added;
  for (const Interface& arc : d.interfaces) {
    const std::size_t A = std::size_t(arc.cylinder_a), B = std::size_t(arc.cylinder_b);
    const Cylinder &ca = d.cylinders[A], &cb = d.cylinders[B];
    const auto& uva = param.cylinders[A].uv;
    const auto& uvb = param.cylinders[B].uv;
    // B's far-loop edges by their surface vertices.
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> b_edge;
    for (std::size_t k = 0; k + 1 < cb.cut.far_loop.size(); ++k) {
      b_edge[{cb.cut.surface_vertex[cb.cut.far_loop[k].idx()].idx(), cb.cut.surface_vertex[cb.cut.far_loop[k + 1].idx()].idx()}] = k;
    }
    const double step_a = s.grid_step[A], step_b = s.grid_step[B];
    const int m_b = int(std::lround(s.period[B] / step_b));
    // The arc's ends (junctions) in A's domain.
    const auto pos_a = detail::far_loop_positions(ca);
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges_a, edges_b;
    for (Halfedge h : arc.halfedges) {
      const std::size_t ka = pos_a.at(h.idx());
      const Vertex u = ca.cut.far_loop[ka], v = ca.cut.far_loop[ka + 1];
      const auto it = b_edge.find({ca.cut.surface_vertex[v.idx()].idx(), ca.cut.surface_vertex[u.idx()].idx()});
      if (it == b_edge.end()) return; // not a far-loop pair as expected: no interface rulings
      edges_a.push_back({uva[u.idx()], uva[v.idx()]});
      // In B the edge runs v -> u.
      edges_b.push_back({uvb[cb.cut.far_loop[it->second + 1].idx()], uvb[cb.cut.far_loop[it->second].idx()]});
    }
    if (edges_a.empty()) continue;
    const Eigen::Vector2d end_1 = edges_a.front().first, end_2 = edges_a.back().second;
    for (const auto& [column, p] : top[A]) {
      const long pa = smooth_top(A, column);
      if (pa < 0) continue;
      const double x = s.points[std::size_t(pa)].uv.x();
      if (!arc.closed && (near(A, x, end_1.x(), 1.5 * step_a) || near(A, x, end_2.x(), 1.5 * step_a))) continue;
      bool close_to_crossing = false;
      for (double cx : crossings[A]) close_to_crossing = close_to_crossing || near(A, x, cx, 2.5 * step_a);
      if (close_to_crossing) continue;
      // The far-loop edge of this arc above x (edges run towards smaller x).
      long hit = -1;
      double t = 0;
      for (std::size_t e = 0; e < edges_a.size() && hit < 0; ++e) {
        const double x0 = edges_a[e].first.x(), x1 = edges_a[e].second.x();
        const double dx = std::remainder(x - x0, s.period[A]);
        const double len = x0 - x1;
        if (len > 0 && -dx >= 0 && -dx <= len) hit = long(e), t = -dx / len;
      }
      if (hit < 0) continue;
      const Eigen::Vector2d xb = (1 - t) * edges_b[std::size_t(hit)].first + t * edges_b[std::size_t(hit)].second;
      bool near_b = false;
      for (double cx : crossings[B]) near_b = near_b || near(B, xb.x(), cx, 2.5 * step_b);
      if (near_b) continue;
      const int column_b = int(std::lround(xb.x() / step_b)) % m_b;
      const long pb = smooth_top(B, column_b < 0 ? column_b + m_b : column_b);
      if (pb < 0) continue;
      const std::array<std::size_t, 2> chord{up_side(std::size_t(pa)), up_side(std::size_t(pb))};
      bool crosses = false;
      for (const auto& r : b.rulings) crosses = crosses || chords_cross(r, chord);
      for (const auto& r : added) crosses = crosses || chords_cross(r, chord);
      if (!crosses) added.push_back(chord);
    }
  }
  b.rulings.insert(b.rulings.end(), added.begin(), added.end());
}

} // namespace

RibbonBoundary ribbon_boundary(const Decomposition& d, const Parameterization& param, const Spiral& s) {
  RibbonBoundary b;
  b.periods = s.period;
  const std::size_t N = s.points.size();
  if (N < 2) throw Error("the spiral has fewer than two points");
  std::vector<std::size_t> left_at(N), right_at(N);
  auto side_vertex = [&](std::size_t i, RibbonSide side) {
    RibbonVertex v;
    v.position = s.points[i].position;
    v.side = side;
    v.curve_point = int(i);
    v.arc_length = s.points[i].arc_length;
    v.cylinder = s.points[i].cylinder;
    v.uv = s.points[i].uv;
    (side == RibbonSide::left ? left_at : right_at)[i] = b.cycle.size();
    b.cycle.push_back(v);
  };
  // Vertices of cylinder c's open loop (bottom: walked +x) or far loop (top, for a lone tube's
  // second open end: walked -x) strictly between x_from and x_to along that direction.
  auto loop_arc = [&](int c, bool bottom, double x_from, double x_to, bool full) {
    const Cylinder& cyl = d.cylinders[std::size_t(c)];
    const auto& uv = param.cylinders[std::size_t(c)].uv;
    const double l = param.cylinders[std::size_t(c)].width;
    const std::vector<Vertex>& loop = bottom ? cyl.cut.open_loop : cyl.cut.far_loop;
    const double dir = bottom ? 1 : -1;
    auto offset = [&](double x) {
      const double v = std::fmod(dir * (x - x_from), l);
      return v < 0 ? v + l : v;
    };
    const double span = full ? l : offset(x_to);
    const double eps = 1e-9 * l;
    std::vector<std::pair<double, Vertex>> pts;
    for (std::size_t k = 0; k + 1 < loop.size(); ++k) { // the last is the first's seam copy
      const double o = offset(uv[loop[k].idx()].x());
      if (o > eps && o < span - eps) pts.push_back({o, loop[k]});
    }
    std::sort(pts.begin(), pts.end());
    for (const auto& [o, v] : pts) {
      RibbonVertex rv;
      const Point_3& p = cyl.cut.mesh.point(v);
      rv.position = vec(p);
      rv.cylinder = c;
      rv.uv = uv[v.idx()];
      b.cycle.push_back(rv);
    }
  };
  auto on_bottom = [&](std::size_t i) {
    const int c = s.points[i].cylinder;
    const double y0 = param.cylinders[std::size_t(c)].uv[d.cylinders[std::size_t(c)].cut.open_loop[0].idx()].y();
    return std::abs(s.points[i].uv.y() - y0) < 1e-6 * param.cylinders[std::size_t(c)].width;
  };
  // Left side, start to end.
  for (std::size_t i = 0; i < N; ++i) {
    side_vertex(i, RibbonSide::left);
    if (s.is_turn(i)) loop_arc(s.points[i].cylinder, true, s.points[i].uv.x(), s.points[i + 1].uv.x(), false);
  }
  // Around the end's open loop.
  const bool end_bottom = on_bottom(N - 1);
  loop_arc(s.points[N - 1].cylinder, end_bottom, s.points[N - 1].uv.x(), s.points[N - 1].uv.x(), true);
  // Right side, end to start.
  for (std::size_t i = N; i-- > 0;) {
    side_vertex(i, RibbonSide::right);
    if (i > 0 && s.is_turn(i - 1)) {
      loop_arc(s.points[i].cylinder, true, s.points[i].uv.x(), s.points[i - 1].uv.x(), false);
    }
  }
  loop_arc(s.points[0].cylinder, on_bottom(0), s.points[0].uv.x(), s.points[0].uv.x(), true);

  // Rulings: from the lower sample's upper side to the upper sample's lower side. The left
  // normal of a line with direction (dx, dy) is (-dy, dx): the left side is up where dx > 0.
  for (const SpiralRuling& r : s.rulings) {
    auto up_is_left = [&](std::size_t i) {
      const SpiralLine& ln = s.lines[std::size_t(s.points[i].line)];
      return ln.end.x() > ln.start.x();
    };
    const std::size_t a = up_is_left(r.lower) ? left_at[r.lower] : right_at[r.lower];
    const std::size_t c = up_is_left(r.upper) ? right_at[r.upper] : left_at[r.upper];
    b.rulings.push_back({a, c});
  }
  add_interface_rulings(d, param, s, left_at, right_at, b);

  // Points on two cylinders' far loops: their uv in both domains.
  std::vector<std::map<std::size_t, Vertex>> far_by_surface(d.cylinders.size());
  for (std::size_t c = 0; c < d.cylinders.size(); ++c) {
    const CutCylinder& cut = d.cylinders[c].cut;
    for (Vertex v : cut.far_loop) {
      if (cut.surface_vertex[v.idx()] != Vertex()) far_by_surface[c].emplace(cut.surface_vertex[v.idx()].idx(), v);
    }
  }
  std::set<std::pair<std::size_t, std::size_t>> pairs; // two cylinders may share several arcs
  for (const Interface& arc : d.interfaces) {
    pairs.insert(std::minmax(std::size_t(arc.cylinder_a), std::size_t(arc.cylinder_b)));
  }
  for (const auto& [A, B] : pairs) {
    for (const auto& [surface, va] : far_by_surface[A]) {
      const auto it = far_by_surface[B].find(surface);
      if (it == far_by_surface[B].end()) continue;
      RibbonBoundary::SharedPoint sp;
      sp.cylinder_a = int(A);
      sp.cylinder_b = int(B);
      sp.uv_a = param.cylinders[A].uv[va.idx()];
      sp.uv_b = param.cylinders[B].uv[it->second.idx()];
      sp.position = vec(d.cylinders[A].cut.mesh.point(va));
      b.shared_points.push_back(sp);
    }
  }
  return b;
}

Ribbon make_ribbon(const Mesh& mesh, const Decomposition& d, const Parameterization& param, const Spiral& s) {
  return triangulate_ribbon(ribbon_boundary(d, param, s), &mesh);
}

} // namespace zipit
