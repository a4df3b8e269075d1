#include "zipit/atlas/cylinder_atlas.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

#include <CGAL/boost/graph/iterator.h>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {

namespace {

using detail::short_number;

std::string text(const Eigen::Vector2d& p) { return "(" + short_number(p.x()) + ", " + short_number(p.y()) + ")"; }

Eigen::Vector3d position(const Mesh& m, Vertex v) {
  const Point_3& p = m.point(v);
  return {p.x(), p.y(), p.z()};
}

// What "equal" means in one chart (AtlasOptions::relative_tolerance, scaled to its size).
struct Tolerance {
  double uv = 0, space = 0;
};

Tolerance chart_tolerance(const AtlasChart& c, double relative) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (Vertex v : c.mesh.vertices()) {
    lo = lo.cwiseMin(position(c.mesh, v));
    hi = hi.cwiseMax(position(c.mesh, v));
  }
  return {relative * std::max(c.period, c.height), relative * (hi - lo).norm()};
}

// Throws for one chart: "chart 2, vertex 17: <what>".
class ChartCheck {
public:
  ChartCheck(int index, const AtlasChart& chart) : index_(index), c_(chart) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error("chart " + std::to_string(index_) + ": " + what);
  }
  [[noreturn]] void fail(Vertex v, const std::string& what) const {
    fail("vertex " + std::to_string(v.idx()) + " " + what);
  }

  // Triangles with finite positions, a finite uv per vertex, the surface maps' sizes.
  void mesh_and_uv() const {
    const Mesh& m = c_.mesh;
    if (m.has_garbage()) fail("the mesh has removed elements; collect_garbage() it first");
    if (m.number_of_faces() == 0) fail("the mesh has no triangles");
    for (Face f : m.faces()) {
      if (m.degree(f) != 3) fail("face " + std::to_string(f.idx()) + " is not a triangle");
    }
    for (Vertex v : m.vertices()) {
      if (!position(m, v).allFinite()) fail(v, "has a non-finite 3D position");
    }
    if (c_.uv.size() != m.number_of_vertices()) {
      fail(std::to_string(c_.uv.size()) + " uv for " + std::to_string(m.number_of_vertices()) +
           " vertices; give one per vertex");
    }
    for (Vertex v : m.vertices()) {
      if (!c_.uv[v.idx()].allFinite()) fail(v, "has a uv that is not finite");
    }
    if (!c_.surface_vertex.empty() && c_.surface_vertex.size() != m.number_of_vertices()) {
      fail("surface_vertex has " + std::to_string(c_.surface_vertex.size()) + " entries for " +
           std::to_string(m.number_of_vertices()) + " vertices (give one per vertex, or none)");
    }
    if (!c_.surface_face.empty() && c_.surface_face.size() != m.number_of_faces()) {
      fail("surface_face has " + std::to_string(c_.surface_face.size()) + " entries for " +
           std::to_string(m.number_of_faces()) + " faces (give one per face, or none)");
    }
  }

  // The strip's size, and seams and loops long enough, of vertices in the mesh.
  void strip_and_lists() const {
    if (!(c_.period > 0 && std::isfinite(c_.period)) || !(c_.height > 0 && std::isfinite(c_.height))) {
      fail("period " + short_number(c_.period) + " and height " + short_number(c_.height) +
           " must be positive and finite");
    }
    if (c_.seam_a.size() < 2 || c_.seam_a.size() != c_.seam_b.size()) {
      fail("the seam copies have " + std::to_string(c_.seam_a.size()) + " and " + std::to_string(c_.seam_b.size()) +
           " vertices; both need the same number, at least 2");
    }
    if (c_.open_loop.size() < 2 || c_.far_loop.size() < 2) fail("a loop has fewer than 2 vertices");
    for (const auto* list : {&c_.seam_a, &c_.seam_b, &c_.open_loop, &c_.far_loop}) {
      for (Vertex v : *list) {
        if (v.idx() >= c_.mesh.number_of_vertices()) fail(v, "is named by a seam or loop but is not in the mesh");
      }
    }
  }

  // Disk topology, and the boundary is open loop, seam A, far loop, seam B reversed.
  void boundary() const {
    const Mesh& m = c_.mesh;
    if (c_.open_loop.front() != c_.seam_b.front() || c_.open_loop.back() != c_.seam_a.front() ||
        c_.far_loop.front() != c_.seam_a.back() || c_.far_loop.back() != c_.seam_b.back()) {
      fail("the loops must run from seam_b[0] to seam_a[0] (open) and from seam_a.back() to seam_b.back() (far)");
    }
    std::vector<Vertex> cycle = c_.open_loop;
    cycle.insert(cycle.end(), c_.seam_a.begin() + 1, c_.seam_a.end());
    cycle.insert(cycle.end(), c_.far_loop.begin() + 1, c_.far_loop.end());
    cycle.insert(cycle.end(), c_.seam_b.rbegin() + 1, c_.seam_b.rend());
    for (std::size_t k = 0; k + 1 < cycle.size(); ++k) {
      const Halfedge h = m.halfedge(cycle[k], cycle[k + 1]);
      if (h == Mesh::null_halfedge() || m.is_border(h) || !m.is_border(m.opposite(h))) {
        fail(cycle[k], "-> vertex " + std::to_string(cycle[k + 1].idx()) +
                           " is not a boundary edge with the chart on its left (the boundary must be the open "
                           "loop, seam_a, the far loop, then seam_b reversed)");
      }
    }
    std::size_t border = 0;
    for (Halfedge h : m.halfedges()) border += m.is_border(h);
    if (border != cycle.size() - 1 || euler_characteristic(m) != 1 || connected_components(m) != 1) {
      fail("the mesh is not a disk bounded by its loops and seam copies alone");
    }
  }

  // Paper eq. 2: the seam copies differ by the translation (l, 0).
  void seam(const Tolerance& tol) const {
    const Eigen::Vector2d shift(c_.period, 0);
    for (std::size_t i = 0; i < c_.seam_a.size(); ++i) {
      const Vertex a = c_.seam_a[i], b = c_.seam_b[i];
      const std::string which =
          "(seam point " + std::to_string(i) + ", copy of vertex " + std::to_string(b.idx()) + ")";
      if ((position(c_.mesh, a) - position(c_.mesh, b)).norm() > tol.space) fail(a, which + " lies elsewhere in 3D");
      const Eigen::Vector2d d = c_.uv[a.idx()] - c_.uv[b.idx()];
      if ((d - shift).norm() > tol.uv) {
        fail(a, which + ": the copies' uv differ by " + text(d) + ", not by the period " + text(shift));
      }
    }
  }

  // Paper eq. 3: both loops horizontal, h apart.
  void loops(const Tolerance& tol) const {
    const double y_open = c_.uv[c_.open_loop.front().idx()].y();
    for (const auto& [loop, name, y] : {std::tuple{&c_.open_loop, "open", y_open},
                                        std::tuple{&c_.far_loop, "far", y_open + c_.height}}) {
      for (Vertex v : *loop) {
        if (std::abs(c_.uv[v.idx()].y() - y) > tol.uv) {
          fail(v, std::string("on the ") + name + " loop has uv y = " + short_number(c_.uv[v.idx()].y()) +
                      "; the loop must be horizontal at y = " + short_number(y));
        }
      }
    }
  }

  void no_flips() const {
    const Mesh& m = c_.mesh;
    for (Face f : m.faces()) {
      std::array<Vertex, 3> t;
      int k = 0;
      for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) t[std::size_t(k++)] = v;
      const Eigen::Vector2d e1 = c_.uv[t[1].idx()] - c_.uv[t[0].idx()], e2 = c_.uv[t[2].idx()] - c_.uv[t[0].idx()];
      const double area2 = e1.x() * e2.y() - e1.y() * e2.x();
      if (!(area2 > 0)) {
        fail("triangle " + std::to_string(f.idx()) + " (vertices " + std::to_string(t[0].idx()) + ", " +
             std::to_string(t[1].idx()) + ", " + std::to_string(t[2].idx()) +
             ") is flipped or degenerate in uv (signed area " + short_number(area2 / 2) + ")");
      }
    }
  }

private:
  int index_;
  const AtlasChart& c_;
};

// Per chart: far-loop vertex -> the next one along the loop.
std::unordered_map<std::size_t, std::size_t> far_loop_steps(const AtlasChart& c) {
  std::unordered_map<std::size_t, std::size_t> next;
  for (std::size_t k = 0; k + 1 < c.far_loop.size(); ++k) next[c.far_loop[k].idx()] = c.far_loop[k + 1].idx();
  return next;
}

class InterfaceCheck {
public:
  InterfaceCheck(int index, const AtlasInterface& arc) : index_(index), arc_(arc) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error("interface " + std::to_string(index_) + " (charts " + std::to_string(arc_.chart_a) + "-" +
                std::to_string(arc_.chart_b) + "): " + what);
  }

  void joins(const std::vector<AtlasChart>& charts) const {
    const int n = int(charts.size());
    if (arc_.chart_a < 0 || arc_.chart_b >= n || !(arc_.chart_a < arc_.chart_b)) {
      fail("needs two charts among 0.." + std::to_string(n - 1) + " with chart_a < chart_b");
    }
    if (arc_.edges.empty()) fail("has no edges");
    for (int c : {arc_.chart_a, arc_.chart_b}) {
      if (charts[std::size_t(c)].far_loop_open) fail("chart " + std::to_string(c) + "'s far loop is open, not shared");
    }
  }

  // Each copy is a far-loop step, the copies coincide in 3D and are turned by pi (eq. 4).
  void edges(const AtlasChart& A, const AtlasChart& B, const Tolerance& ta, const Tolerance& tb) const {
    const auto next_a = far_loop_steps(A), next_b = far_loop_steps(B);
    for (std::size_t e = 0; e < arc_.edges.size(); ++e) {
      const InterfaceEdge& edge = arc_.edges[e];
      const std::string where = "edge " + std::to_string(e) + ": ";
      if (!steps(next_a, edge.a[0], edge.a[1])) fail(where + step(arc_.chart_a, edge.a) + " is not a far-loop step");
      if (!steps(next_b, edge.b[1], edge.b[0])) {
        fail(where + step(arc_.chart_b, {edge.b[1], edge.b[0]}) +
             " is not a far-loop step (chart_b walks the edge the other way)");
      }
      for (std::size_t k = 0; k < 2; ++k) {
        if ((position(A.mesh, edge.a[k]) - position(B.mesh, edge.b[k])).norm() > ta.space) {
          fail(where + vertex(arc_.chart_b, edge.b[k]) + " lies elsewhere in 3D than its copy, " +
               vertex(arc_.chart_a, edge.a[k]));
        }
      }
      const Eigen::Vector2d da = A.uv[edge.a[1].idx()] - A.uv[edge.a[0].idx()];
      const Eigen::Vector2d db = B.uv[edge.b[1].idx()] - B.uv[edge.b[0].idx()];
      if ((da + db).norm() > std::max(ta.uv, tb.uv)) {
        fail(where + step(arc_.chart_b, edge.b) + " runs " + text(db) + " in uv, not " + step(arc_.chart_a, edge.a) +
             "'s " + text(da) + " turned by pi");
      }
    }
  }

private:
  static bool steps(const std::unordered_map<std::size_t, std::size_t>& next, Vertex from, Vertex to) {
    const auto it = next.find(from.idx());
    return it != next.end() && it->second == to.idx();
  }
  static std::string vertex(int chart, Vertex v) {
    return "chart " + std::to_string(chart) + "'s vertex " + std::to_string(v.idx());
  }
  static std::string step(int chart, const std::array<Vertex, 2>& ends) {
    return vertex(chart, ends[0]) + " -> " + std::to_string(ends[1].idx());
  }

  int index_;
  const AtlasInterface& arc_;
};

void check_vertex(const std::vector<AtlasChart>& charts, int chart, Vertex v, const std::string& who) {
  if (chart < 0 || std::size_t(chart) >= charts.size()) {
    throw Error(who + " names chart " + std::to_string(chart) + ", which does not exist");
  }
  if (v.idx() >= charts[std::size_t(chart)].mesh.number_of_vertices()) {
    throw Error(who + " names vertex " + std::to_string(v.idx()) + " of chart " + std::to_string(chart) +
                ", which does not exist");
  }
}

void check_junction(std::size_t j, const AtlasJunction& junction, const std::vector<AtlasChart>& charts,
                    const std::vector<Tolerance>& tol) {
  const std::string who = "junction " + std::to_string(j);
  if (junction.copies.empty()) throw Error(who + " has no copies");
  for (const auto& [chart, v] : junction.copies) check_vertex(charts, chart, v, who);
  const auto& [c0, v0] = junction.copies.front();
  const Eigen::Vector3d p0 = position(charts[std::size_t(c0)].mesh, v0);
  for (const auto& [chart, v] : junction.copies) {
    if ((position(charts[std::size_t(chart)].mesh, v) - p0).norm() > tol[std::size_t(c0)].space) {
      throw Error(who + ": chart " + std::to_string(chart) + ", vertex " + std::to_string(v.idx()) +
                  " lies elsewhere in 3D than the copy in chart " + std::to_string(c0) + ", vertex " +
                  std::to_string(v0.idx()));
    }
  }
}

// The derived fields: the arc's 3D length and its points in both charts.
void describe_interface(AtlasInterface& arc, const AtlasChart& A, const AtlasChart& B) {
  auto named = [](const AtlasChart& c, Vertex v) { return v == c.seam_b.back() ? c.seam_a.back() : v; };
  arc.length = 0;
  arc.points.clear();
  for (const InterfaceEdge& e : arc.edges) {
    arc.length += std::sqrt(CGAL::squared_distance(A.mesh.point(e.a[0]), A.mesh.point(e.a[1])));
    arc.points.push_back({named(A, e.a[0]), named(B, e.b[0])});
  }
  if (!arc.closed) arc.points.push_back({named(A, arc.edges.back().a[1]), named(B, arc.edges.back().b[1])});
}

std::vector<std::vector<int>> adjacency_of(std::size_t charts, const std::vector<AtlasInterface>& interfaces) {
  std::vector<std::vector<int>> adjacency(charts);
  for (const AtlasInterface& i : interfaces) {
    adjacency[std::size_t(i.chart_a)].push_back(i.chart_b);
    adjacency[std::size_t(i.chart_b)].push_back(i.chart_a);
  }
  for (auto& a : adjacency) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adjacency;
}

} // namespace

void AtlasOptions::validate() const {
  if (!(relative_tolerance >= 0 && relative_tolerance < 1)) {
    throw OptionError("atlas.relative_tolerance", "must be at least 0 and below 1 (got " +
                                                      short_number(relative_tolerance) + ")");
  }
}

CylinderAtlas make_cylinder_atlas(AtlasParts parts, const AtlasOptions& options) {
  options.validate();
  std::vector<Tolerance> tol;
  for (std::size_t c = 0; c < parts.charts.size(); ++c) {
    const ChartCheck check(int(c), parts.charts[c]);
    check.mesh_and_uv();
    check.strip_and_lists();
    check.boundary();
    tol.push_back(chart_tolerance(parts.charts[c], options.relative_tolerance));
    check.seam(tol.back());
    check.loops(tol.back());
    check.no_flips();
  }
  for (std::size_t i = 0; i < parts.interfaces.size(); ++i) {
    AtlasInterface& arc = parts.interfaces[i];
    const InterfaceCheck check(int(i), arc);
    check.joins(parts.charts);
    const AtlasChart &A = parts.charts[std::size_t(arc.chart_a)], &B = parts.charts[std::size_t(arc.chart_b)];
    check.edges(A, B, tol[std::size_t(arc.chart_a)], tol[std::size_t(arc.chart_b)]);
    describe_interface(arc, A, B);
  }
  for (std::size_t j = 0; j < parts.junctions.size(); ++j) check_junction(j, parts.junctions[j], parts.charts, tol);

  CylinderAtlas atlas;
  atlas.adjacency_ = adjacency_of(parts.charts.size(), parts.interfaces);
  atlas.parts_ = std::move(parts);
  return atlas;
}

} // namespace zipit
