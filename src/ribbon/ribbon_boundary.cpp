#include "zipit/ribbon/ribbon_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "zipit/mesh/error.hpp"
#include "zipit/spiral/spiral.hpp"

namespace zipit {

namespace {

Eigen::Vector3d vec(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

bool chords_cross(std::array<std::size_t, 2> p, std::array<std::size_t, 2> q) {
  if (p[0] > p[1]) std::swap(p[0], p[1]);
  if (q[0] > q[1]) std::swap(q[0], q[1]);
  return (p[0] < q[0] && q[0] < p[1] && p[1] < q[1]) || (q[0] < p[0] && p[0] < q[1] && q[1] < p[1]);
}

// Where each curve sample's two copies sit in the boundary cycle.
struct SideIndex {
  std::vector<std::size_t> left, right;
  // The copy on the side of sample i that faces up (+y) in its chart. The left normal of a line
  // with direction (dx, dy) is (-dy, dx): the left side is up where dx > 0.
  std::size_t up(const Spiral& s, std::size_t i) const { return rises(s, i) ? left[i] : right[i]; }
  std::size_t down(const Spiral& s, std::size_t i) const { return rises(s, i) ? right[i] : left[i]; }

private:
  static bool rises(const Spiral& s, std::size_t i) {
    const SpiralLine& ln = s.lines[std::size_t(s.points[i].line)];
    return ln.end.x() > ln.start.x();
  }
};

// Walks the ribbon's boundary once: the curve's left side, the last open loop, the right side
// back, the first open loop; open-loop arcs at the Fermat turns.
class CycleBuilder {
public:
  CycleBuilder(const CylinderAtlas& atlas, const Spiral& s, RibbonBoundary& b) : atlas_(atlas), s_(s), b_(b) {
    side_.left.resize(s.points.size());
    side_.right.resize(s.points.size());
  }

  SideIndex walk() {
    const std::size_t N = s_.points.size();
    for (std::size_t i = 0; i < N; ++i) {
      side_vertex(i, RibbonSide::left);
      if (s_.is_turn(i)) loop_arc(s_.points[i].cylinder, true, s_.points[i].uv.x(), s_.points[i + 1].uv.x(), false);
    }
    // Around the end's open loop.
    loop_arc(s_.points[N - 1].cylinder, on_bottom(N - 1), s_.points[N - 1].uv.x(), s_.points[N - 1].uv.x(), true);
    for (std::size_t i = N; i-- > 0;) {
      side_vertex(i, RibbonSide::right);
      if (i > 0 && s_.is_turn(i - 1)) {
        loop_arc(s_.points[i].cylinder, true, s_.points[i].uv.x(), s_.points[i - 1].uv.x(), false);
      }
    }
    loop_arc(s_.points[0].cylinder, on_bottom(0), s_.points[0].uv.x(), s_.points[0].uv.x(), true);
    return side_;
  }

private:
  void side_vertex(std::size_t i, RibbonSide side) {
    RibbonVertex v;
    v.position = s_.points[i].position;
    v.side = side;
    v.curve_point = int(i);
    v.arc_length = s_.points[i].arc_length;
    v.cylinder = s_.points[i].cylinder;
    v.uv = s_.points[i].uv;
    (side == RibbonSide::left ? side_.left : side_.right)[i] = b_.cycle.size();
    b_.cycle.push_back(v);
  }

  // Vertices of chart c's open loop (bottom: walked +x) or far loop (top, for a lone tube's
  // second open end: walked -x) strictly between x_from and x_to along that direction.
  void loop_arc(int c, bool bottom, double x_from, double x_to, bool full) {
    const AtlasChart& chart = atlas_.chart(c);
    const auto& uv = chart.uv;
    const double l = chart.period;
    const std::vector<Vertex>& loop = bottom ? chart.open_loop : chart.far_loop;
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
      rv.position = vec(chart.mesh.point(v));
      rv.cylinder = c;
      rv.uv = uv[v.idx()];
      b_.cycle.push_back(rv);
    }
  }

  bool on_bottom(std::size_t i) const {
    const AtlasChart& chart = atlas_.chart(s_.points[i].cylinder);
    const double y0 = chart.uv[chart.open_loop[0].idx()].y();
    return std::abs(s_.points[i].uv.y() - y0) < 1e-6 * chart.period;
  }

  const CylinderAtlas& atlas_;
  const Spiral& s_;
  RibbonBoundary& b_;
  SideIndex side_;
};

// The spiral's rulings: from the lower sample's upper side to the upper sample's lower side.
void add_spiral_rulings(const Spiral& s, const SideIndex& side, RibbonBoundary& b) {
  for (const SpiralRuling& r : s.rulings) b.rulings.push_back({side.up(s, r.lower), side.down(s, r.upper)});
}

// Rulings across interfaces: from the topmost curve sample of a column of chart A straight up to
// A's far loop, through the interface (rotated by pi) and down to the topmost sample of the
// neighbour B there. They split the region around the interfaces, which has no ruling inside
// one chart, into strips, leaving only small fills at the junctions and crossings. Rays near a
// junction, a crossing or where a top strand ends are skipped, and any chord that would cross
// one already kept is dropped.
class InterfaceRulings {
public:
  InterfaceRulings(const Spiral& s, const SideIndex& side, std::size_t charts)
      : s_(s), side_(side), top_(charts), crossings_(charts) {
    // Per chart and column: the topmost sample.
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const SpiralPoint& p = s.points[i];
      if (p.column < 0) continue;
      auto& slot = top_[std::size_t(p.cylinder)];
      auto it = slot.find(p.column);
      if (it == slot.end() || s.points[it->second].uv.y() < p.uv.y()) slot[p.column] = i;
    }
    // x of the crossings per chart (in its own domain), to keep rays away from them.
    for (std::size_t li = 1; li < s.lines.size(); ++li) {
      if (s.lines[li].cylinder == s.lines[li - 1].cylinder) continue;
      crossings_[std::size_t(s.lines[li - 1].cylinder)].push_back(s.lines[li - 1].end.x());
      crossings_[std::size_t(s.lines[li].cylinder)].push_back(s.lines[li].start.x());
    }
  }

  void add(const CylinderAtlas& atlas, const AtlasInterface& arc, const RibbonBoundary& b) {
    const std::size_t A = std::size_t(arc.chart_a), B = std::size_t(arc.chart_b);
    const auto& uva = atlas.chart(arc.chart_a).uv;
    const auto& uvb = atlas.chart(arc.chart_b).uv;
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges_a, edges_b;
    for (const InterfaceEdge& e : arc.edges) {
      edges_a.push_back({uva[e.a[0].idx()], uva[e.a[1].idx()]});
      edges_b.push_back({uvb[e.b[0].idx()], uvb[e.b[1].idx()]});
    }
    const double step_a = s_.grid_step[A], step_b = s_.grid_step[B];
    const int m_b = int(std::lround(s_.period[B] / step_b));
    // The arc's ends (junctions) in A's domain.
    const Eigen::Vector2d end_1 = edges_a.front().first, end_2 = edges_a.back().second;
    for (const auto& [column, p] : top_[A]) {
      const long pa = smooth_top(A, column);
      if (pa < 0) continue;
      const double x = s_.points[std::size_t(pa)].uv.x();
      if (!arc.closed && (near(A, x, end_1.x(), 1.5 * step_a) || near(A, x, end_2.x(), 1.5 * step_a))) continue;
      if (near_crossing(A, x, 2.5 * step_a)) continue;
      double t = 0;
      const long hit = edge_above(A, edges_a, x, t);
      if (hit < 0) continue;
      const Eigen::Vector2d xb = (1 - t) * edges_b[std::size_t(hit)].first + t * edges_b[std::size_t(hit)].second;
      if (near_crossing(B, xb.x(), 2.5 * step_b)) continue;
      const int column_b = int(std::lround(xb.x() / step_b)) % m_b;
      const long pb = smooth_top(B, column_b < 0 ? column_b + m_b : column_b);
      if (pb < 0) continue;
      const std::array<std::size_t, 2> chord{side_.up(s_, std::size_t(pa)), side_.up(s_, std::size_t(pb))};
      bool crosses = false;
      for (const auto& r : b.rulings) crosses = crosses || chords_cross(r, chord);
      for (const auto& r : added_) crosses = crosses || chords_cross(r, chord);
      if (!crosses) added_.push_back(chord);
    }
  }

  const std::vector<std::array<std::size_t, 2>>& added() const { return added_; }

private:
  // A column's top sample, if its neighbours' top samples are its neighbours on the same line.
  long smooth_top(std::size_t c, int column) const {
    const int m = int(std::lround(s_.period[c] / s_.grid_step[c]));
    const auto& t = top_[c];
    auto at = [&](int col) -> long {
      auto it = t.find(((col % m) + m) % m);
      return it == t.end() ? -1 : long(it->second);
    };
    const long here = at(column), before = at(column - 1), after = at(column + 1);
    if (here < 0 || before < 0 || after < 0) return -1;
    const int line = s_.points[std::size_t(here)].line;
    if (s_.points[std::size_t(before)].line != line || s_.points[std::size_t(after)].line != line) return -1;
    if (std::abs(before - here) != 1 || std::abs(after - here) != 1) return -1;
    return here;
  }

  bool near(std::size_t c, double x, double y, double tol) const {
    const double l = s_.period[c];
    const double dx = std::remainder(x - y, l);
    return std::abs(dx) < tol;
  }

  bool near_crossing(std::size_t c, double x, double tol) const {
    bool close = false;
    for (double cx : crossings_[c]) close = close || near(c, x, cx, tol);
    return close;
  }

  // The far-loop edge of the arc above x (edges run towards smaller x) and where along it.
  long edge_above(std::size_t A, const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& edges_a, double x,
                  double& t) const {
    for (std::size_t e = 0; e < edges_a.size(); ++e) {
      const double x0 = edges_a[e].first.x(), x1 = edges_a[e].second.x();
      const double dx = std::remainder(x - x0, s_.period[A]);
      const double len = x0 - x1;
      if (len > 0 && -dx >= 0 && -dx <= len) {
        t = -dx / len;
        return long(e);
      }
    }
    return -1;
  }

  const Spiral& s_;
  const SideIndex& side_;
  std::vector<std::map<int, std::size_t>> top_;
  std::vector<std::vector<double>> crossings_;
  std::vector<std::array<std::size_t, 2>> added_;
};

void add_interface_rulings(const CylinderAtlas& atlas, const Spiral& s, const SideIndex& side, RibbonBoundary& b) {
  const std::size_t n = atlas.size();
  if (n < 2 || s.grid_step.size() != n) return;
  InterfaceRulings rulings(s, side, n);
  for (const AtlasInterface& arc : atlas.interfaces()) rulings.add(atlas, arc, b);
  b.rulings.insert(b.rulings.end(), rulings.added().begin(), rulings.added().end());
}

// The interfaces' points with their uv in both charts: per pair of charts, each point once, in
// chart_a's vertex order.
void add_shared_points(const CylinderAtlas& atlas, RibbonBoundary& b) {
  std::map<std::pair<int, int>, std::map<std::size_t, Vertex>> by_pair; // -> chart_a vertex -> chart_b copy
  for (const AtlasInterface& arc : atlas.interfaces()) {
    auto& points = by_pair[{arc.chart_a, arc.chart_b}];
    for (const auto& [a, copy_b] : arc.points) points.emplace(a.idx(), copy_b);
  }
  for (const auto& [pair, points] : by_pair) {
    const AtlasChart &A = atlas.chart(pair.first), &B = atlas.chart(pair.second);
    for (const auto& [a, copy_b] : points) {
      RibbonBoundary::SharedPoint sp;
      sp.cylinder_a = pair.first;
      sp.cylinder_b = pair.second;
      sp.uv_a = A.uv[a];
      sp.uv_b = B.uv[copy_b.idx()];
      sp.position = vec(A.mesh.point(Vertex(Mesh::size_type(a))));
      b.shared_points.push_back(sp);
    }
  }
}

} // namespace

RibbonBoundary ribbon_boundary(const CylinderAtlas& atlas, const Spiral& s) {
  if (s.points.size() < 2) throw Error("the spiral has fewer than two points");
  RibbonBoundary b;
  b.periods = s.period;
  const SideIndex side = CycleBuilder(atlas, s, b).walk();
  add_spiral_rulings(s, side, b);
  add_interface_rulings(atlas, s, side, b);
  add_shared_points(atlas, b);
  return b;
}

Ribbon make_ribbon(const Mesh& surface, const CylinderAtlas& atlas, const Spiral& s) {
  return triangulate_ribbon(ribbon_boundary(atlas, s), &surface);
}

} // namespace zipit
