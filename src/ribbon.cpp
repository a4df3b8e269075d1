#include "zipit/ribbon.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "zipit/decomposition.hpp"
#include "zipit/detail/far_loop.hpp"
#include "zipit/detail/stats.hpp"
#include "zipit/error.hpp"
#include "zipit/parameterization.hpp"
#include "zipit/spiral.hpp"

namespace zipit {

namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d vec(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

// A constrained Delaunay triangulation of a simple polygon given in the plane, using only its
// vertices; empty if the polygon is not simple (then the triangle count would be off).
std::vector<std::array<int, 3>> cdt_polygon(const std::vector<Eigen::Vector2d>& poly) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;
  const int k = int(poly.size());
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> vh;
  try {
    for (int i = 0; i < k; ++i) {
      vh.push_back(cdt.insert(Point_2(poly[std::size_t(i)].x(), poly[std::size_t(i)].y())));
      vh.back()->info() = i;
    }
    if (int(cdt.number_of_vertices()) != k) return {}; // two vertices at one point
    for (int i = 0; i < k; ++i) cdt.insert_constraint(vh[std::size_t(i)], vh[std::size_t((i + 1) % k)]);
  } catch (const std::exception&) {
    return {}; // crossing edges
  }
  // Inside = reached from the infinite face by crossing an odd number of constraints.
  std::map<Cdt::Face_handle, int> depth;
  std::vector<Cdt::Face_handle> todo{cdt.infinite_face()};
  depth[cdt.infinite_face()] = 0;
  for (std::size_t at = 0; at < todo.size(); ++at) {
    const Cdt::Face_handle f = todo[at];
    for (int e = 0; e < 3; ++e) {
      const Cdt::Face_handle g = f->neighbor(e);
      if (depth.count(g)) continue;
      depth[g] = depth[f] + (cdt.is_constrained({f, e}) ? 1 : 0);
      todo.push_back(g);
    }
  }
  std::vector<std::array<int, 3>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (depth[f] % 2 == 1) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  if (int(out.size()) != k - 2) return {};
  return out;
}

// A fill polygon whose vertices lie in two neighbouring cylinders, laid out in one flat chart
// and triangulated by the CDT: walking the polygon, steps inside a cylinder are uv differences
// (x unwrapped by the period); a step into the other cylinder passes through the shared point
// nearest to it, where the chart turns by pi (the Int constraints make the two domains' copies
// of an interface differ by exactly that). Empty when the polygon touches more or other
// cylinders, the walk does not close (around a junction's cone point it cannot) or the chart
// polygon is not simple.
std::vector<std::array<int, 3>> cdt_across_interface(const RibbonBoundary& b, const std::vector<RibbonVertex>& vertices,
                                                     const std::vector<std::size_t>& poly) {
  if (b.shared_points.empty() || b.periods.empty()) return {};
  const int c0 = vertices[poly[0]].cylinder;
  int c1 = -1;
  for (std::size_t i : poly) {
    const int c = vertices[i].cylinder;
    if (c < 0 || std::size_t(c) >= b.periods.size()) return {};
    if (c != c0) {
      if (c1 >= 0 && c != c1) return {};
      c1 = c;
    }
  }
  if (c1 < 0) return {};
  std::vector<const RibbonBoundary::SharedPoint*> shared;
  for (const auto& sp : b.shared_points) {
    if ((sp.cylinder_a == c0 && sp.cylinder_b == c1) || (sp.cylinder_a == c1 && sp.cylinder_b == c0)) shared.push_back(&sp);
  }
  if (shared.empty()) return {};
  auto unwrap = [&](Eigen::Vector2d d, int c) {
    const double l = b.periods[std::size_t(c)];
    d.x() -= l * std::round(d.x() / l);
    return d;
  };
  std::vector<Eigen::Vector2d> flat{vertices[poly[0]].uv};
  double sign = 1; // the chart is c0's domain; c1's is turned by pi in it
  for (std::size_t k = 1; k <= poly.size(); ++k) {
    const RibbonVertex& from = vertices[poly[k - 1]];
    const RibbonVertex& to = vertices[poly[k % poly.size()]];
    if (from.cylinder == to.cylinder) {
      flat.push_back(flat.back() + sign * unwrap(to.uv - from.uv, to.cylinder));
      continue;
    }
    const Eigen::Vector3d middle = 0.5 * (from.position + to.position);
    const RibbonBoundary::SharedPoint* via = shared.front();
    for (const auto* sp : shared) {
      if ((sp->position - middle).squaredNorm() < (via->position - middle).squaredNorm()) via = sp;
    }
    const bool a_is_from = via->cylinder_a == from.cylinder;
    const Eigen::Vector2d via_from = a_is_from ? via->uv_a : via->uv_b, via_to = a_is_from ? via->uv_b : via->uv_a;
    const Eigen::Vector2d at_via = flat.back() + sign * unwrap(via_from - from.uv, from.cylinder);
    sign = -sign;
    flat.push_back(at_via + sign * unwrap(to.uv - via_to, to.cylinder));
  }
  const double scale = std::max(b.periods[std::size_t(c0)], b.periods[std::size_t(c1)]);
  if (sign != 1 || (flat.back() - flat.front()).norm() > 1e-6 * scale) return {};
  flat.pop_back();
  return cdt_polygon(flat);
}

// A polygon's triangulation without new vertices: CGAL's 3D hole filling (minimal area; no
// projection to a plane, which would fold a ring-shaped region into a disk), or, for large
// polygons or should that fail, greedy ear cutting by the shortest new edge.
std::vector<std::array<int, 3>> fill_polygon(const std::vector<Eigen::Vector3d>& poly) {
  const int k = int(poly.size());
  std::vector<std::array<int, 3>> out;
  if (k == 3) return {{0, 1, 2}};
  std::vector<Point_3> pts;
  for (const auto& p : poly) pts.push_back(point(p));
  std::vector<CGAL::Triple<int, int, int>> patch;
  // The exhaustive search (cubic in k, seconds at a few hundred vertices) is deterministic; CGAL 5.5's Delaunay-restricted one
  // returned different triangulations for one polygon in one process, so it is not used, and
  // large polygons go straight to the ear cutting below.
  if (k <= 60) {
    CGAL::Polygon_mesh_processing::triangulate_hole_polyline(
        pts, std::back_inserter(patch),
        CGAL::parameters::use_2d_constrained_delaunay_triangulation(false).use_delaunay_triangulation(false));
  }
  if (int(patch.size()) == k - 2) {
    for (const auto& t : patch) out.push_back({t.first, t.second, t.third});
    return out;
  }
  std::vector<int> ring(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) ring[std::size_t(i)] = i;
  while (ring.size() > 3) {
    std::size_t best = 0;
    double shortest = 1e300;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const int a = ring[(i + ring.size() - 1) % ring.size()], c = ring[(i + 1) % ring.size()];
      const double len = (poly[std::size_t(a)] - poly[std::size_t(c)]).norm();
      if (len < shortest) shortest = len, best = i;
    }
    out.push_back({ring[(best + ring.size() - 1) % ring.size()], ring[best], ring[(best + 1) % ring.size()]});
    ring.erase(ring.begin() + long(best));
  }
  out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

} // namespace

Eigen::MatrixXd Ribbon::V() const {
  Eigen::MatrixXd v(Eigen::Index(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) v.row(Eigen::Index(i)) = vertices[i].position.transpose();
  return v;
}

Eigen::MatrixXi Ribbon::F() const {
  Eigen::MatrixXi f(Eigen::Index(triangles.size()), 3);
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) f(Eigen::Index(i), k) = triangles[i][std::size_t(k)];
  }
  return f;
}

Mesh Ribbon::mesh() const {
  Mesh m;
  for (const auto& v : vertices) m.add_vertex(point(v.position));
  for (const auto& t : triangles) {
    if (m.add_face(Vertex(Mesh::size_type(t[0])), Vertex(Mesh::size_type(t[1])), Vertex(Mesh::size_type(t[2]))) ==
        Mesh::null_face()) {
      throw std::logic_error("ribbon: the triangulation is not a manifold disk");
    }
  }
  return m;
}

Ribbon triangulate_ribbon(const RibbonBoundary& b, const Mesh* surface) {
  const std::size_t n = b.cycle.size();
  if (n < 3) throw Error("a ribbon boundary needs at least three vertices");
  for (const auto& v : b.cycle) {
    if (!v.position.allFinite()) throw Error("a ribbon boundary vertex has a non-finite position");
  }
  // Chords as intervals [a, b] of the cycle; non-crossing chords nest like brackets.
  struct Chord {
    std::size_t a, b;
  };
  std::vector<Chord> chords;
  for (const auto& r : b.rulings) {
    if (r[0] >= n || r[1] >= n || r[0] == r[1]) throw Error("a ruling names a vertex outside the ribbon boundary");
    const std::size_t lo = std::min(r[0], r[1]), hi = std::max(r[0], r[1]);
    if (hi - lo < 2 || (lo == 0 && hi == n - 1)) continue; // a boundary edge, not a chord
    chords.push_back({lo, hi});
  }
  std::sort(chords.begin(), chords.end(), [](const Chord& x, const Chord& y) {
    return x.a != y.a ? x.a < y.a : x.b > y.b;
  });
  chords.erase(std::unique(chords.begin(), chords.end(),
                           [](const Chord& x, const Chord& y) { return x.a == y.a && x.b == y.b; }),
               chords.end());
  // Nesting tree: children[c + 1] lists the chords directly inside chord c (index 0: the root).
  std::vector<std::vector<std::size_t>> children(chords.size() + 1);
  std::vector<std::size_t> stack;
  for (std::size_t c = 0; c < chords.size(); ++c) {
    while (!stack.empty() && chords[stack.back()].b <= chords[c].a) stack.pop_back();
    if (!stack.empty() && chords[c].b > chords[stack.back()].b) {
      throw Error("two rulings of the ribbon cross each other");
    }
    children[stack.empty() ? 0 : stack.back() + 1].push_back(c);
    stack.push_back(c);
  }

  Ribbon rb;
  rb.vertices = b.cycle;
  std::unique_ptr<Tree> tree;
  if (surface) {
    tree = std::make_unique<Tree>(faces(*surface).first, faces(*surface).second, *surface);
    tree->accelerate_distance_queries();
  }
  auto add = [&](int x, int y, int z) {
    std::array<int, 3> t{x, y, z};
    std::sort(t.begin(), t.end()); // cycle order: consistent orientation
    rb.triangles.push_back(t);
  };
  auto region = [&](std::size_t node, std::size_t first, std::size_t last, bool closed_by_chord) {
    std::vector<std::size_t> poly;
    std::size_t at = first;
    for (std::size_t c : children[node]) {
      for (std::size_t i = at; i <= chords[c].a; ++i) poly.push_back(i);
      at = chords[c].b;
    }
    for (std::size_t i = at; i <= last; ++i) poly.push_back(i);
    (void)closed_by_chord;
    if (poly.size() < 3) return;
    if (poly.size() == 4) {
      // Between two rulings: (a, a+1, b-1, b) with chord (a, b) and the child chord (a+1, b-1).
      const auto P = [&](std::size_t i) { return rb.vertices[poly[i]].position; };
      bool first_diagonal = (P(0) - P(2)).norm() < (P(1) - P(3)).norm();
      if (tree) {
        const double d02 = std::sqrt(CGAL::to_double(tree->squared_distance(point(0.5 * (P(0) + P(2))))));
        const double d13 = std::sqrt(CGAL::to_double(tree->squared_distance(point(0.5 * (P(1) + P(3))))));
        first_diagonal = d02 < d13;
      }
      const int v0 = int(poly[0]), v1 = int(poly[1]), v2 = int(poly[2]), v3 = int(poly[3]);
      if (first_diagonal) {
        add(v0, v1, v2);
        add(v0, v2, v3);
      } else {
        add(v0, v1, v3);
        add(v1, v2, v3);
      }
      if (node != 0 && !children[node].empty()) ++rb.quads; else ++rb.fill_regions, rb.fill_triangles += 2;
      return;
    }
    if (poly.size() == 3) {
      add(int(poly[0]), int(poly[1]), int(poly[2]));
      return;
    }
    // In one cylinder's domain, unwrapped along the polygon, if all its vertices lie there.
    std::vector<std::array<int, 3>> tris;
    const int c = rb.vertices[poly[0]].cylinder;
    bool one_chart = c >= 0 && std::size_t(c) < b.periods.size();
    for (std::size_t i : poly) one_chart = one_chart && rb.vertices[i].cylinder == c;
    if (one_chart) {
      const double l = b.periods[std::size_t(c)];
      std::vector<Eigen::Vector2d> flat{rb.vertices[poly[0]].uv};
      for (std::size_t i = 1; i <= poly.size(); ++i) {
        const Eigen::Vector2d q = rb.vertices[poly[i % poly.size()]].uv;
        const double dx = q.x() - flat.back().x();
        flat.emplace_back(flat.back().x() + dx - l * std::round(dx / l), q.y());
      }
      // The walk must close without going around the cylinder.
      if ((flat.back() - flat.front()).norm() < 1e-9 * l) {
        flat.pop_back();
        tris = cdt_polygon(flat);
      }
      if (!tris.empty()) ++rb.fill_regions_uv;
    }
    if (tris.empty() && !one_chart) {
      tris = cdt_across_interface(b, rb.vertices, poly);
      if (!tris.empty()) ++rb.fill_regions_uv;
    }
    if (tris.empty()) {
      std::vector<Eigen::Vector3d> pts;
      for (std::size_t i : poly) pts.push_back(rb.vertices[i].position);
      tris = fill_polygon(pts);
    }
    for (const auto& t : tris) add(int(poly[std::size_t(t[0])]), int(poly[std::size_t(t[1])]), int(poly[std::size_t(t[2])]));
    ++rb.fill_regions;
    rb.fill_triangles += tris.size();
  };
  region(0, 0, n - 1, false);
  for (std::size_t c = 0; c < chords.size(); ++c) region(c + 1, chords[c].a, chords[c].b, true);
  for (const Chord& c : chords) rb.rulings.push_back({c.a, c.b});
  if (rb.triangles.size() != n - 2) {
    throw std::logic_error("ribbon: " + std::to_string(rb.triangles.size()) + " triangles for a polygon of " +
                           std::to_string(n) + " vertices");
  }
  return rb;
}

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

namespace {

// Deterministic area-weighted samples: a barycentric grid per triangle.
std::vector<Point_3> samples_on(const std::vector<std::array<Eigen::Vector3d, 3>>& tris, std::size_t want) {
  double total = 0;
  for (const auto& t : tris) total += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
  std::vector<Point_3> out;
  for (const auto& t : tris) {
    const double area = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
    const double share = total > 0 ? area / total * double(want) : 0;
    int r = 1;
    while (r * (r + 1) / 2 < share) ++r;
    for (int i = 0; i < r; ++i) {
      for (int j = 0; i + j < r; ++j) {
        const double u = (i + 1.0 / 3) / r, v = (j + 1.0 / 3) / r;
        out.push_back(point((1 - u - v) * t[0] + u * t[1] + v * t[2]));
      }
    }
  }
  return out;
}

std::vector<std::array<Eigen::Vector3d, 3>> triangles_of(const Mesh& m, const std::vector<int>& keep = {}) {
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  for (Face f : m.faces()) {
    if (!keep.empty() && keep[f.idx()] < 0) continue;
    std::array<Eigen::Vector3d, 3> t;
    int k = 0;
    for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) t[std::size_t(k++)] = vec(m.point(v));
    out.push_back(t);
  }
  return out;
}

} // namespace

RibbonMetrics measure_ribbon(const Ribbon& ribbon, const Mesh& surface, std::size_t samples,
                             const std::vector<int>& face_cylinder) {
  RibbonMetrics m;
  m.triangles = ribbon.triangles.size();
  const Mesh rm = ribbon.mesh();
  for (Vertex v : rm.vertices()) m.interior_vertices += !rm.is_border(v, false);
  std::vector<double> lengths;
  for (const auto& r : ribbon.rulings) lengths.push_back((ribbon.vertices[r[0]].position - ribbon.vertices[r[1]].position).norm());
  detail::mean_and_cv(lengths, m.width_mean, m.width_cv);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
  m.bbox_diagonal = std::sqrt(std::pow(box.xmax() - box.xmin(), 2) + std::pow(box.ymax() - box.ymin(), 2) +
                              std::pow(box.zmax() - box.zmin(), 2));
  // Ribbon -> surface and surface -> ribbon, each from its own samples.
  Tree to_surface(faces(surface).first, faces(surface).second, surface);
  to_surface.accelerate_distance_queries();
  Tree to_ribbon(faces(rm).first, faces(rm).second, rm);
  to_ribbon.accelerate_distance_queries();
  double mean = 0, worst = 0;
  const auto from_ribbon = samples_on(triangles_of(rm), samples);
  for (const Point_3& p : from_ribbon) {
    const double dist = std::sqrt(CGAL::to_double(to_surface.squared_distance(p)));
    mean += dist;
    worst = std::max(worst, dist);
  }
  for (const Point_3& p : samples_on(triangles_of(surface, face_cylinder), samples)) {
    worst = std::max(worst, std::sqrt(CGAL::to_double(to_ribbon.squared_distance(p))));
  }
  m.hausdorff = worst;
  m.mean_distance = from_ribbon.empty() ? 0 : mean / double(from_ribbon.size());
  return m;
}

} // namespace zipit
