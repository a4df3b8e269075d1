#include "zipit/ribbon/ribbon.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <Eigen/Geometry>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/ribbon/detail/disk_mesh.hpp"
#include "zipit/ribbon/detail/outline_flips.hpp"
#include "zipit/ribbon/detail/polygon_fill.hpp"
#include "zipit/spiral/spiral.hpp"

namespace zipit {

namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// Fill polygons up to this many vertices get the optimal triangulation (cubic time: about a
// second at this size); larger ones, rare, are ear-cut.
constexpr int max_optimal_fill = 400;
// A fill diagonal costs its length plus this many times its largest distance from the surface:
// triangles that lie on the surface keep the flat outline's turns those of the curve on it.
constexpr double off_surface_weight = 10;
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
std::vector<std::array<int, 3>> cdt_across_interface(const RibbonBoundary& b, const std::vector<std::size_t>& poly) {
  const std::vector<RibbonVertex>& vertices = b.cycle;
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

// A polygon's triangulation without new vertices where no flat chart has it: the cheapest by
// detail::optimal_polygon_fill() (diagonals charged by how far they leave the surface, no
// degenerate triangle where one can be avoided), or, for polygons too large for its cubic time,
// greedy ear cutting by the shortest new edge that makes no degenerate triangle where it can.
std::vector<std::array<int, 3>> fill_polygon(const std::vector<Eigen::Vector3d>& poly, const Tree* surface) {
  const int k = int(poly.size());
  if (k == 3) return {{0, 1, 2}};
  if (k <= max_optimal_fill) {
    detail::SegmentDeviation deviation;
    if (surface) {
      deviation = [surface](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        double worst = 0;
        for (double t : {0.25, 0.5, 0.75}) {
          worst = std::max(worst, CGAL::to_double(surface->squared_distance(point((1 - t) * a + t * b))));
        }
        return off_surface_weight * std::sqrt(worst);
      };
    }
    return detail::optimal_polygon_fill(poly, deviation);
  }
  std::vector<std::array<int, 3>> out;
  std::vector<int> ring(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) ring[std::size_t(i)] = i;
  while (ring.size() > 3) {
    std::size_t best = 0;
    double shortest = 1e300;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const int a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i], c = ring[(i + 1) % ring.size()];
      double len = (poly[std::size_t(a)] - poly[std::size_t(c)]).norm();
      if (detail::degenerate_triangle(poly[std::size_t(a)], poly[std::size_t(b)], poly[std::size_t(c)])) len += 1e100;
      if (len < shortest) shortest = len, best = i;
    }
    out.push_back({ring[(best + ring.size() - 1) % ring.size()], ring[best], ring[(best + 1) % ring.size()]});
    ring.erase(ring.begin() + long(best));
  }
  out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

// The rulings that are chords of the cycle (not boundary edges), as intervals [a, b] of it,
// outer ones first where they start together: non-crossing chords nest like brackets.
struct Chord {
  std::size_t a, b;
};

std::vector<Chord> chords_of(const RibbonBoundary& b) {
  const std::size_t n = b.cycle.size();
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
  return chords;
}

// Nesting tree: children[c + 1] lists the chords directly inside chord c (index 0: the root).
std::vector<std::vector<std::size_t>> nest(const std::vector<Chord>& chords) {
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
  return children;
}

// One region's polygon: the cycle from `first` to `last`, stepping over each chord inside it.
std::vector<std::size_t> region_polygon(const std::vector<Chord>& chords, const std::vector<std::size_t>& inside,
                                        std::size_t first, std::size_t last) {
  std::vector<std::size_t> poly;
  std::size_t at = first;
  for (std::size_t c : inside) {
    for (std::size_t i = at; i <= chords[c].a; ++i) poly.push_back(i);
    at = chords[c].b;
  }
  for (std::size_t i = at; i <= last; ++i) poly.push_back(i);
  return poly;
}

// Twice a triangle's area over its longest edge squared below which it counts as flat (about
// the sine of its largest angle: 1e-6 is a microradian).
constexpr double flat_triangle = 1e-6;

// The two triangles of the quad (a, a+1, b-1, b) between two rulings, in local indices: the
// diagonal whose midpoint lies closer to the surface, or without one the shorter diagonal.
std::vector<std::array<int, 3>> split_quad(const std::vector<RibbonVertex>& cycle, const std::vector<std::size_t>& quad,
                                           const Tree* surface) {
  const auto P = [&](std::size_t i) { return cycle[quad[i]].position; };
  bool first_diagonal = (P(0) - P(2)).norm() < (P(1) - P(3)).norm();
  if (surface) {
    const double d02 = std::sqrt(CGAL::to_double(surface->squared_distance(point(0.5 * (P(0) + P(2))))));
    const double d13 = std::sqrt(CGAL::to_double(surface->squared_distance(point(0.5 * (P(1) + P(3))))));
    first_diagonal = d02 < d13;
  }
  // Where a ruling's end and the next curve sample lie in line with the ruling (the curve runs
  // along it, as at a turn), one diagonal makes a triangle with collinear corners: its flat copy
  // has no orientation (triceratops --auto 6 unfolded one as flipped). The other one is fine.
  const auto flat = [&](int i, int j, int k) {
    const Eigen::Vector3d a = P(std::size_t(i)), b = P(std::size_t(j)), c = P(std::size_t(k));
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    return (b - a).cross(c - a).norm() <= flat_triangle * longest;
  };
  const bool first_flat = flat(0, 1, 2) || flat(0, 2, 3), second_flat = flat(0, 1, 3) || flat(1, 2, 3);
  if (first_flat != second_flat) first_diagonal = second_flat;
  if (first_diagonal) return {{0, 1, 2}, {0, 2, 3}};
  return {{0, 1, 3}, {1, 2, 3}};
}

// A fill polygon in one cylinder's domain, unwrapped along the polygon, triangulated by the CDT;
// empty when the walk goes around the cylinder or the chart polygon is not simple.
std::vector<std::array<int, 3>> cdt_in_cylinder(const RibbonBoundary& b, const std::vector<std::size_t>& poly, int c) {
  const double l = b.periods[std::size_t(c)];
  std::vector<Eigen::Vector2d> flat{b.cycle[poly[0]].uv};
  for (std::size_t i = 1; i <= poly.size(); ++i) {
    const Eigen::Vector2d q = b.cycle[poly[i % poly.size()]].uv;
    const double dx = q.x() - flat.back().x();
    flat.emplace_back(flat.back().x() + dx - l * std::round(dx / l), q.y());
  }
  if ((flat.back() - flat.front()).norm() >= 1e-9 * l) return {};
  flat.pop_back();
  return cdt_polygon(flat);
}

// A fill region's triangles in local indices: a CDT in a flat chart where the polygon has one
// (`in_uv` says so), CGAL's 3D hole filling otherwise.
std::vector<std::array<int, 3>> triangulate_fill(const RibbonBoundary& b, const std::vector<std::size_t>& poly,
                                                 const Tree* surface, bool& in_uv) {
  std::vector<std::array<int, 3>> tris;
  const int c = b.cycle[poly[0]].cylinder;
  bool one_chart = c >= 0 && std::size_t(c) < b.periods.size();
  for (std::size_t i : poly) one_chart = one_chart && b.cycle[i].cylinder == c;
  if (one_chart) tris = cdt_in_cylinder(b, poly, c);
  if (tris.empty() && !one_chart) tris = cdt_across_interface(b, poly);
  // A chart's CDT is only as good as the chart: where it makes a triangle that is flat in 3D
  // (three collinear corners, two copies of one point), the polygon is filled in 3D instead.
  for (const auto& t : tris) {
    if (detail::degenerate_triangle(b.cycle[poly[std::size_t(t[0])]].position, b.cycle[poly[std::size_t(t[1])]].position,
                                    b.cycle[poly[std::size_t(t[2])]].position)) {
      tris.clear();
      break;
    }
  }
  in_uv = !tris.empty();
  if (tris.empty()) {
    std::vector<Eigen::Vector3d> pts;
    for (std::size_t i : poly) pts.push_back(b.cycle[i].position);
    tris = fill_polygon(pts, surface);
  }
  return tris;
}

// The outline's corners by design, where its turn is not smoothed: vertices where a run of zipper
// edges of one side (consecutive curve samples) or of open-boundary edges ends - the curve's ends,
// its Fermat turns, where it meets an open loop.
std::vector<char> outline_corners(const std::vector<RibbonVertex>& cycle) {
  const std::size_t n = cycle.size();
  const auto same_run = [&](const RibbonVertex& x, const RibbonVertex& y) {
    if (x.side != y.side) return false;
    return x.side == RibbonSide::open || std::abs(x.curve_point - y.curve_point) == 1;
  };
  std::vector<char> corner(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const RibbonVertex &prev = cycle[(i + n - 1) % n], &v = cycle[i], &next = cycle[(i + 1) % n];
    corner[i] = !(same_run(prev, v) && same_run(v, next));
  }
  return corner;
}

void check_cycle(const std::vector<RibbonVertex>& cycle) {
  if (cycle.size() < 3) throw Error("a ribbon boundary needs at least three vertices");
  for (const auto& v : cycle) {
    if (!v.position.allFinite()) throw Error("a ribbon boundary vertex has a non-finite position");
  }
}

// The triangles of all regions, in cycle indices with sorted corners (cycle order: one
// orientation), and what triangulate_ribbon() counts of them.
struct RegionTriangles {
  std::vector<std::array<int, 3>> triangles;
  std::size_t quads = 0, fill_regions = 0, fill_triangles = 0, fill_regions_uv = 0;

  void add(const std::vector<std::size_t>& poly, const std::vector<std::array<int, 3>>& local) {
    for (const auto& t : local) {
      std::array<int, 3> g{int(poly[std::size_t(t[0])]), int(poly[std::size_t(t[1])]), int(poly[std::size_t(t[2])])};
      std::sort(g.begin(), g.end());
      triangles.push_back(g);
    }
  }
};

} // namespace

Ribbon::Ribbon() : Ribbon({}, {}, {}) {}

Ribbon::Ribbon(const std::vector<RibbonVertex>& vertices, const std::vector<std::array<int, 3>>& triangles,
               const std::vector<std::array<std::size_t, 2>>& rulings) {
  auto m = std::make_shared<Mesh>();
  arc_length_ = m->add_property_map<Vertex, double>("v:arc_length", 0).first;
  side_ = m->add_property_map<Vertex, RibbonSide>("v:side", RibbonSide::open).first;
  curve_point_ = m->add_property_map<Vertex, int>("v:curve_point", -1).first;
  cylinder_ = m->add_property_map<Vertex, int>("v:cylinder", -1).first;
  uv_ = m->add_property_map<Vertex, Eigen::Vector2d>("v:uv", Eigen::Vector2d::Zero()).first;
  ruling_ = m->add_property_map<Edge, bool>("e:ruling", false).first;
  for (const RibbonVertex& rv : vertices) {
    const Vertex v = m->add_vertex(point(rv.position));
    arc_length_[v] = rv.arc_length;
    side_[v] = rv.side;
    curve_point_[v] = rv.curve_point;
    cylinder_[v] = rv.cylinder;
    uv_[v] = rv.uv;
  }
  if (!vertices.empty()) {
    if (!detail::add_triangles(*m, triangles) || !detail::is_boundary_only_disk(*m)) {
      throw Error("a ribbon's triangles must form a disk with every vertex on its boundary");
    }
  } else if (!triangles.empty()) {
    throw Error("a ribbon's triangles name vertices it does not have");
  }
  for (const auto& r : rulings) {
    const Mesh::size_type n = m->number_of_vertices();
    const Halfedge h = r[0] < n && r[1] < n ? m->halfedge(Vertex(Mesh::size_type(std::min(r[0], r[1]))),
                                                          Vertex(Mesh::size_type(std::max(r[0], r[1]))))
                                            : Halfedge();
    if (h == Halfedge()) throw Error("a ruling of the ribbon is not an edge of its triangles");
    ruling_[m->edge(h)] = true;
    rulings_.push_back(h);
  }
  mesh_ = std::move(m);
}

Eigen::Vector3d Ribbon::position(Vertex v) const { return vec(mesh_->point(v)); }

RibbonVertex Ribbon::vertex(Vertex v) const {
  return {position(v), side(v), curve_point(v), arc_length(v), cylinder(v), uv(v)};
}

std::array<Vertex, 3> Ribbon::corners(Face f) const { return detail::corners(*mesh_, f); }

Eigen::MatrixXd Ribbon::V() const {
  Eigen::MatrixXd v(Eigen::Index(mesh_->number_of_vertices()), 3);
  for (Vertex x : mesh_->vertices()) v.row(Eigen::Index(x.idx())) = position(x).transpose();
  return v;
}

Eigen::MatrixXi Ribbon::F() const {
  Eigen::MatrixXi f(Eigen::Index(mesh_->number_of_faces()), 3);
  for (Face x : mesh_->faces()) {
    const auto c = corners(x);
    for (int k = 0; k < 3; ++k) f(Eigen::Index(x.idx()), k) = int(c[std::size_t(k)].idx());
  }
  return f;
}

double zipper_length(const Ribbon& ribbon) {
  double length = 0;
  for (Vertex v : ribbon.mesh().vertices()) length = std::max(length, ribbon.arc_length(v));
  return length;
}

Ribbon triangulate_ribbon(const RibbonBoundary& b, const Mesh* surface) {
  check_cycle(b.cycle);
  const std::size_t n = b.cycle.size();
  const std::vector<Chord> chords = chords_of(b);
  const std::vector<std::vector<std::size_t>> children = nest(chords);
  std::unique_ptr<Tree> tree;
  if (surface) {
    tree = std::make_unique<Tree>(faces(*surface).first, faces(*surface).second, *surface);
    tree->accelerate_distance_queries();
  }
  RegionTriangles out;
  auto region = [&](std::size_t node, std::size_t first, std::size_t last) {
    const std::vector<std::size_t> poly = region_polygon(chords, children[node], first, last);
    if (poly.size() < 3) return;
    if (poly.size() == 3) return out.add(poly, {{0, 1, 2}});
    if (poly.size() == 4) {
      out.add(poly, split_quad(b.cycle, poly, tree.get()));
      if (node != 0 && !children[node].empty()) ++out.quads; else ++out.fill_regions, out.fill_triangles += 2;
      return;
    }
    bool in_uv = false;
    const std::vector<std::array<int, 3>> tris = triangulate_fill(b, poly, tree.get(), in_uv);
    out.add(poly, tris);
    ++out.fill_regions;
    out.fill_triangles += tris.size();
    out.fill_regions_uv += in_uv;
  };
  region(0, 0, n - 1);
  for (std::size_t c = 0; c < chords.size(); ++c) region(c + 1, chords[c].a, chords[c].b);
  if (out.triangles.size() != n - 2) {
    throw std::logic_error("ribbon: " + std::to_string(out.triangles.size()) + " triangles for a polygon of " +
                           std::to_string(n) + " vertices");
  }
  std::vector<std::array<std::size_t, 2>> rulings;
  for (const Chord& c : chords) rulings.push_back({c.a, c.b});
  // Where the regions' triangles put each boundary vertex's turn is a choice; spread it along
  // the outline, so the cut follows the curve instead of notching at a fill.
  std::vector<Eigen::Vector3d> positions;
  for (const RibbonVertex& v : b.cycle) positions.push_back(v.position);
  detail::flip_for_smooth_outline(positions, out.triangles, rulings, outline_corners(b.cycle));
  Ribbon rb(b.cycle, out.triangles, rulings);
  rb.quads = out.quads;
  rb.fill_regions = out.fill_regions;
  rb.fill_triangles = out.fill_triangles;
  rb.fill_regions_uv = out.fill_regions_uv;
  return rb;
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
  m.triangles = ribbon.mesh().number_of_faces();
  const Mesh& rm = ribbon.mesh();
  for (Vertex v : rm.vertices()) m.interior_vertices += !rm.is_border(v, false);
  std::vector<double> lengths;
  for (Halfedge r : ribbon.rulings()) lengths.push_back((ribbon.position(rm.source(r)) - ribbon.position(rm.target(r))).norm());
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
  m.ribbon_to_surface = worst;
  for (const Point_3& p : samples_on(triangles_of(surface, face_cylinder), samples)) {
    m.surface_to_ribbon = std::max(m.surface_to_ribbon, std::sqrt(CGAL::to_double(to_ribbon.squared_distance(p))));
  }
  m.hausdorff = std::max(m.ribbon_to_surface, m.surface_to_ribbon);
  m.mean_distance = from_ribbon.empty() ? 0 : mean / double(from_ribbon.size());
  return m;
}

} // namespace zipit
