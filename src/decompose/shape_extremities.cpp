#include "zipit/decompose/shape_extremities.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <boost/property_map/property_map.hpp>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {
namespace {

std::vector<double> geodesic_distance(const Mesh& mesh, const std::vector<Vertex>& sources) {
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay> heat(mesh);
  heat.add_sources(sources);
  std::vector<double> d(mesh.number_of_vertices(), 0.0);
  auto map = boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, mesh));
  heat.estimate_geodesic_distances(map);
  return d;
}

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

} // namespace

std::vector<Vertex> prominent_peaks(const Mesh& mesh, const std::vector<double>& f, double min_persistence) {
  // 0-dimensional persistence of the superlevel sets: vertices join in decreasing f; where two
  // hills meet, the lower one dies, with persistence its peak minus f here.
  const std::size_t n = f.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] > f[b] || (f[a] == f[b] && a < b); });
  UnionFind sets(n);
  std::vector<std::size_t> peak(n); // per hill's root: the vertex at its top
  std::vector<char> added(n, 0);
  std::vector<std::pair<double, std::size_t>> found; // persistence, peak
  for (std::size_t u : order) {
    added[u] = 1;
    peak[u] = u;
    const Vertex vu(static_cast<Mesh::size_type>(u));
    if (mesh.is_isolated(vu)) continue;
    for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(vu), mesh)) {
      if (!added[w.idx()]) continue;
      std::size_t a = sets.find(u), b = sets.find(w.idx());
      if (a == b) continue;
      if (f[peak[a]] > f[peak[b]] || (f[peak[a]] == f[peak[b]] && peak[a] < peak[b])) std::swap(a, b);
      // a: the lower hill, which dies here
      if (f[peak[a]] - f[u] >= min_persistence) found.emplace_back(f[peak[a]] - f[u], peak[a]);
      sets.parent[a] = b;
    }
  }
  if (n > 0) found.emplace_back(HUGE_VAL, order.front()); // the highest hill never dies
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
  std::vector<Vertex> out;
  for (const auto& [persistence, v] : found) out.emplace_back(static_cast<Mesh::size_type>(v));
  return out;
}

ShapeExtremities shape_extremities(const Mesh& mesh, const ShapeExtremityOptions& options) {
  if (mesh.number_of_faces() == 0) throw Error("shape_extremities: the mesh has no faces");
  ShapeExtremities result;
  const std::vector<BoundaryLoop> border = boundary_loops(mesh);
  result.boundaries = int(border.size());
  std::vector<Vertex> sources;
  for (const BoundaryLoop& loop : border) sources.insert(sources.end(), loop.vertices.begin(), loop.vertices.end());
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
  const std::vector<double> d = geodesic_distance(mesh, sources);
  const double scale = std::sqrt(CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh)));
  const int maxima = int(prominent_peaks(mesh, d, options.min_prominence * scale).size());
  // Closed: the source is a tip too. With boundaries, the highest hill is where the cells of the
  // boundaries meet (the middle of a tube, the far side of a cut torus), not a limb.
  result.tips = border.empty() ? maxima + 1 : maxima - 1;
  return result;
}

} // namespace zipit
