#include "zipit/decompose/shape_extremities.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/decompose/detail/geodesics.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {
namespace {

using detail::Geodesics;

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

} // namespace

std::vector<PersistentPeak> persistent_peaks(const Mesh& mesh, const std::vector<double>& f, double min_persistence) {
  // 0-dimensional persistence of the superlevel sets: vertices join in decreasing f; where two
  // hills meet, the lower one dies, with persistence its peak minus f here.
  const std::size_t n = f.size();
  std::vector<double> vertex_area(n, 0.0);
  for (Face face : mesh.faces()) {
    const double a = CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(face, mesh));
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) {
      if (v.idx() < n) vertex_area[v.idx()] += a / 3;
    }
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] > f[b] || (f[a] == f[b] && a < b); });
  UnionFind sets(n);
  std::vector<std::size_t> peak(n); // per hill's root: the vertex at its top
  std::vector<double> area(n, 0.0); // per hill's root: the area of its vertices
  std::vector<char> added(n, 0);
  std::vector<PersistentPeak> found;
  for (std::size_t u : order) {
    added[u] = 1;
    peak[u] = u;
    area[u] = vertex_area[u];
    const Vertex vu(static_cast<Mesh::size_type>(u));
    if (mesh.is_isolated(vu)) continue;
    for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(vu), mesh)) {
      if (!added[w.idx()]) continue;
      std::size_t a = sets.find(u), b = sets.find(w.idx());
      if (a == b) continue;
      if (f[peak[a]] > f[peak[b]] || (f[peak[a]] == f[peak[b]] && peak[a] < peak[b])) std::swap(a, b);
      // a: the lower hill, which dies here
      if (f[peak[a]] - f[u] >= min_persistence) {
        found.push_back({Vertex(static_cast<Mesh::size_type>(peak[a])), f[peak[a]] - f[u], area[a]});
      }
      sets.parent[a] = b;
      area[b] += area[a];
    }
  }
  if (n > 0) { // the highest hill never dies
    const double total = std::accumulate(vertex_area.begin(), vertex_area.end(), 0.0);
    found.push_back({Vertex(static_cast<Mesh::size_type>(order.front())), HUGE_VAL, total});
  }
  std::sort(found.begin(), found.end(), [](const PersistentPeak& x, const PersistentPeak& y) {
    return x.persistence > y.persistence || (x.persistence == y.persistence && x.vertex < y.vertex);
  });
  return found;
}

std::vector<Vertex> prominent_peaks(const Mesh& mesh, const std::vector<double>& f, double min_persistence) {
  std::vector<Vertex> out;
  for (const PersistentPeak& p : persistent_peaks(mesh, f, min_persistence)) out.push_back(p.vertex);
  return out;
}

std::vector<Vertex> shape_tips(const Mesh& mesh, const std::vector<double>& d,
                               const std::vector<std::vector<double>>& per_boundary,
                               const ShapeExtremityOptions& options) {
  const double scale = std::sqrt(CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh)));
  const double floor = std::min(options.min_prominence, options.min_local_prominence) * scale;
  // Where the cells of two boundaries meet: the distance from the nearest boundary alone climbs
  // on from the peak (greedily, vertex to higher neighbour) by at least the floor.
  auto meeting = [&](Vertex v) {
    if (per_boundary.size() < 2) return false;
    std::size_t j = 0;
    for (std::size_t i = 1; i < per_boundary.size(); ++i) {
      if (per_boundary[i][v.idx()] < per_boundary[j][v.idx()]) j = i;
    }
    const std::vector<double>& dj = per_boundary[j];
    const double start = dj[v.idx()];
    for (Vertex at = v;;) {
      Vertex up = at;
      for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(at), mesh)) {
        if (dj[w.idx()] > dj[up.idx()]) up = w;
      }
      if (up == at) return false;
      if (dj[up.idx()] - start >= floor) return true;
      at = up;
    }
  };
  std::vector<Vertex> tips;
  for (const PersistentPeak& p : persistent_peaks(mesh, d, floor)) {
    const bool stands_out = p.persistence >= options.min_prominence * scale ||
                            (p.persistence >= options.min_local_prominence * scale &&
                             p.persistence >= options.min_elongation * std::sqrt(p.hill_area) &&
                             p.hill_area >= options.min_hill_area * scale * scale);
    if (stands_out && !meeting(p.vertex)) tips.push_back(p.vertex);
  }
  return tips;
}

ShapeExtremities shape_extremities(const Mesh& mesh, const ShapeExtremityOptions& options) {
  if (mesh.number_of_faces() == 0) throw Error("shape_extremities: the mesh has no faces");
  ShapeExtremities result;
  const std::vector<BoundaryLoop> border = boundary_loops(mesh);
  result.boundaries = int(border.size());
  Geodesics geodesics(mesh);
  std::vector<Vertex> sources;
  std::vector<std::vector<double>> per_boundary;
  for (const BoundaryLoop& loop : border) {
    sources.insert(sources.end(), loop.vertices.begin(), loop.vertices.end());
    if (border.size() >= 2) per_boundary.push_back(geodesics.from(loop.vertices));
  }
  if (sources.empty()) {
    Vector_3 sum(0, 0, 0);
    for (Vertex v : mesh.vertices()) sum = sum + (mesh.point(v) - CGAL::ORIGIN);
    const Point_3 c = CGAL::ORIGIN + sum / double(mesh.number_of_vertices());
    Vertex far = *mesh.vertices().begin();
    for (Vertex v : mesh.vertices()) {
      if (CGAL::squared_distance(mesh.point(v), c) > CGAL::squared_distance(mesh.point(far), c)) far = v;
    }
    sources.push_back(far);
  }
  const std::vector<double> d = geodesics.from(sources);
  const int tips = int(shape_tips(mesh, d, per_boundary, options).size());
  // Closed: the source is a tip too. One boundary and one tip: the far end of a single tube.
  if (border.empty()) result.tips = tips + 1;
  else result.tips = border.size() == 1 && tips == 1 ? 0 : tips;
  return result;
}

} // namespace zipit
