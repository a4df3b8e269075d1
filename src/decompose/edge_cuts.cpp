#include "zipit/decompose/edge_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include <CGAL/Curves_on_surface_topology.h>
#include <CGAL/Path_on_surface.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {
namespace {

double edge_length(const Mesh& mesh, Vertex a, Vertex b) {
  return std::sqrt(CGAL::squared_distance(mesh.point(a), mesh.point(b)));
}

std::string vertex_name(Vertex v) { return "vertex " + std::to_string(v.idx()); }

// The checks of make_edge_cut() on a cut given as vertices; measures its length.
void check_cut(const Mesh& mesh, EdgeCut& cut) {
  const std::string& name = cut.origin;
  const std::size_t n = cut.vertices.size();
  if (n < 3) {
    throw Error(name + ": a cut is a closed cycle of at least 3 vertices joined by mesh edges (got " +
                std::to_string(n) + ")");
  }
  std::unordered_set<std::size_t> seen;
  cut.length = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vertex a = cut.vertices[i], b = cut.vertices[(i + 1) % n];
    if (!seen.insert(a.idx()).second) {
      throw Error(name + ": " + vertex_name(a) + " comes twice; a cut must be a simple cycle");
    }
    if (mesh.halfedge(a, b) == Mesh::null_halfedge()) {
      throw Error(name + ": vertices " + std::to_string(a.idx()) + " and " + std::to_string(b.idx()) +
                  " are not joined by a mesh edge; a cut must run along mesh edges" +
                  (i + 1 == n ? " (the last vertex joins back to the first)" : ""));
    }
    if (mesh.is_border(a)) {
      throw Error(name + ": " + vertex_name(a) + " lies on the mesh's border; a cut must stay inside the surface");
    }
    cut.length += edge_length(mesh, a, b);
  }
}

// Which corners (halfedges pointing at a cut vertex, in their face) lie on the cut's right side:
// those get the vertex's copy. The left side of cut edge v_i -> v_(i+1) is its halfedge's face;
// at v_(i+1) the left corners are the fan from that face round to the face of the next cut edge.
void mark_left_corners(const Mesh& mesh, const EdgeCut& cut, std::vector<char>& left) {
  const std::size_t n = cut.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Halfedge in = mesh.halfedge(cut.vertices[i], cut.vertices[(i + 1) % n]);
    const Halfedge out = mesh.halfedge(cut.vertices[(i + 1) % n], cut.vertices[(i + 2) % n]);
    Halfedge c = in;
    for (std::size_t guard = 0;; ++guard) {
      if (guard > mesh.number_of_halfedges()) throw std::logic_error("cut_along: a fan did not close");
      left[c.idx()] = 1;
      if (mesh.next(c) == out) break;
      c = mesh.opposite(mesh.next(c));
    }
  }
}

} // namespace

EdgeCut make_edge_cut(const Mesh& mesh, const std::vector<long long>& vertex_indices, const std::string& origin) {
  EdgeCut cut;
  cut.origin = origin;
  for (long long i : vertex_indices) {
    if (i < 0 || i >= static_cast<long long>(mesh.number_of_vertices())) {
      throw Error(origin + ": vertex " + std::to_string(i) + " does not exist (the mesh has vertices 0 to " +
                  std::to_string(mesh.number_of_vertices() - 1) + ")");
    }
    cut.vertices.push_back(Vertex(static_cast<Mesh::size_type>(i)));
  }
  check_cut(mesh, cut);
  return cut;
}

std::vector<EdgeCut> make_edge_cuts(const Mesh& mesh, const std::vector<LabelsCut>& cuts) {
  std::vector<EdgeCut> out;
  for (const LabelsCut& c : cuts) out.push_back(make_edge_cut(mesh, c.vertices, c.origin));
  return out;
}

std::vector<std::vector<std::size_t>> cut_vertex_indices(const std::vector<EdgeCut>& cuts) {
  std::vector<std::vector<std::size_t>> out;
  for (const EdgeCut& c : cuts) {
    out.emplace_back();
    for (Vertex v : c.vertices) out.back().push_back(v.idx());
  }
  return out;
}

CutSurface cut_along(const Mesh& mesh, const std::vector<EdgeCut>& cuts) {
  if (mesh.has_garbage()) throw Error("cut_along: the mesh has removed elements; call collect_garbage() on it first");
  CutSurface result;
  std::unordered_map<std::size_t, std::size_t> owner; // cut vertex -> index of its cut
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    EdgeCut cut = cuts[k];
    if (cut.origin.empty()) cut.origin = "cut " + std::to_string(k + 1);
    for (Vertex v : cut.vertices) {
      if (v.idx() >= mesh.number_of_vertices()) {
        throw Error(cut.origin + ": vertex " + std::to_string(v.idx()) + " does not exist");
      }
    }
    check_cut(mesh, cut);
    for (Vertex v : cut.vertices) {
      const auto [it, fresh] = owner.emplace(v.idx(), k);
      if (!fresh) {
        throw Error(cut.origin + ": " + vertex_name(v) + " also lies on " + result.cuts[it->second].origin +
                    "; cuts must not meet (the surface would touch itself there)");
      }
    }
    result.cuts.push_back(std::move(cut));
  }

  std::vector<char> left(mesh.number_of_halfedges(), 0);
  for (const EdgeCut& cut : result.cuts) mark_left_corners(mesh, cut, left);

  Mesh& out = result.mesh;
  for (Vertex v : mesh.vertices()) {
    out.add_vertex(mesh.point(v));
    result.input_vertex.push_back(v);
  }
  std::unordered_map<std::size_t, Vertex> copy;
  for (const EdgeCut& cut : result.cuts) {
    for (Vertex v : cut.vertices) {
      copy[v.idx()] = out.add_vertex(mesh.point(v));
      result.input_vertex.push_back(v);
    }
  }
  std::vector<Vertex> corners;
  for (Face f : mesh.faces()) {
    corners.clear();
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const Vertex v = mesh.target(h);
      const bool right = owner.count(v.idx()) && !left[h.idx()];
      corners.push_back(right ? copy.at(v.idx()) : Vertex(v.idx()));
    }
    if (out.add_face(corners) == Mesh::null_face()) {
      throw std::logic_error("cut_along: face " + std::to_string(f.idx()) + " could not be rebuilt on the cut surface");
    }
  }
  return result;
}

namespace {

// A mesh with every boundary loop closed by a fan around a new centre vertex, so the search
// for non-contractible cycles does not count loops around the boundaries (CGAL treats a
// boundary as a puncture). `is_fill` marks the centres; `near_border` the old border vertices.
struct ClosedMesh {
  Mesh mesh;
  std::vector<char> near_border; // per vertex of `mesh`
};

ClosedMesh close_boundaries(const Mesh& surface) {
  ClosedMesh c;
  c.mesh = surface;
  c.near_border.assign(surface.number_of_vertices(), 0);
  for (const BoundaryLoop& loop : boundary_loops(surface)) {
    Vector_3 sum(0, 0, 0);
    for (Vertex v : loop.vertices) {
      sum = sum + (surface.point(v) - CGAL::ORIGIN);
      c.near_border[v.idx()] = 1;
    }
    const Vertex centre = c.mesh.add_vertex(CGAL::ORIGIN + sum / double(loop.vertices.size()));
    c.near_border.push_back(1);
    for (Halfedge h : loop.halfedges) {
      if (c.mesh.add_face(surface.source(h), surface.target(h), centre) == Mesh::null_face()) {
        throw std::logic_error("find_handle_cuts: a boundary loop could not be closed");
      }
    }
  }
  return c;
}

// Edge weights for the cycle search: lengths, and a penalty that keeps cycles off the border
// (and off the fans that close it) whenever the surface allows.
struct EdgeWeights {
  using Weight_t = double;
  const Mesh* mesh = nullptr;
  const std::vector<double>* weight = nullptr; // per edge
  Weight_t operator()(Halfedge h) const { return (*weight)[mesh->edge(h).idx()]; }
};

// Farthest-point samples by edge-path distance (deterministic, from vertex 0).
std::vector<Vertex> spread_vertices(const Mesh& mesh, const std::vector<char>& excluded, std::size_t count) {
  const std::size_t n = mesh.number_of_vertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<Vertex> picked;
  Vertex next = Mesh::null_vertex();
  for (Vertex v : mesh.vertices()) {
    if (!excluded[v.idx()]) {
      next = v;
      break;
    }
  }
  using Item = std::pair<double, std::size_t>;
  while (next != Mesh::null_vertex() && picked.size() < count) {
    picked.push_back(next);
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[next.idx()] = 0;
    queue.push({0.0, next.idx()});
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > dist[u]) continue;
      for (Halfedge h : CGAL::halfedges_around_source(Vertex(static_cast<Mesh::size_type>(u)), mesh)) {
        const Vertex w = mesh.target(h);
        const double nd = d + edge_length(mesh, mesh.source(h), w);
        if (nd < dist[w.idx()]) {
          dist[w.idx()] = nd;
          queue.push({nd, w.idx()});
        }
      }
    }
    double best = 0;
    next = Mesh::null_vertex();
    for (Vertex v : mesh.vertices()) {
      if (!excluded[v.idx()] && dist[v.idx()] > best) {
        best = dist[v.idx()];
        next = v;
      }
    }
  }
  return picked;
}

// The vertices of a closed path of halfedges: consecutive edges share a vertex.
std::vector<Vertex> cycle_vertices(const Mesh& mesh, const std::vector<Halfedge>& path) {
  const std::size_t n = path.size();
  std::vector<Vertex> out;
  if (n < 3) return out;
  auto shared = [&](Halfedge a, Halfedge b) {
    for (Vertex x : {mesh.source(a), mesh.target(a)}) {
      if (x == mesh.source(b) || x == mesh.target(b)) return x;
    }
    return Mesh::null_vertex();
  };
  Vertex v = shared(path[n - 1], path[0]);
  for (std::size_t i = 0; i < n; ++i) {
    if (v == Mesh::null_vertex()) return {};
    out.push_back(v);
    const Halfedge h = path[i];
    if (v != mesh.source(h) && v != mesh.target(h)) return {};
    v = v == mesh.source(h) ? mesh.target(h) : mesh.source(h);
  }
  if (v != out.front()) return {};
  return out;
}

using SurfacePath = CGAL::Surface_mesh_topology::Path_on_surface<Mesh>;
using SurfaceTopology = CGAL::Surface_mesh_topology::Curves_on_surface_topology<Mesh>;

// A closed walk with its back-and-forth steps cancelled. The search through a base point returns
// a loop hung on a stem from the base (out along the stem, round the loop, back the same way).
std::vector<Halfedge> without_spurs(const Mesh& m, const std::vector<Halfedge>& walk) {
  std::vector<Halfedge> kept;
  for (Halfedge h : walk) {
    if (!kept.empty() && m.edge(kept.back()) == m.edge(h)) {
      kept.pop_back();
    } else {
      kept.push_back(h);
    }
  }
  std::size_t first = 0;
  while (kept.size() >= first + 2 && m.edge(kept[first]) == m.edge(kept.back())) {
    kept.pop_back();
    ++first;
  }
  return {kept.begin() + long(first), kept.end()};
}

bool contractible(const Mesh& m, const SurfaceTopology& topology, const std::vector<Halfedge>& walk) {
  SurfacePath path(m);
  for (Halfedge h : walk) path.push_back(h);
  return topology.is_contractible(path);
}

// A simple non-contractible cycle inside a non-contractible closed walk: the walk is split where
// it meets itself, and one of the two closed parts is non-contractible, since together they make
// the walk. Empty when the walk is not a closed edge walk.
std::vector<Vertex> simple_cycle(const Mesh& m, const SurfaceTopology& topology, std::vector<Halfedge> walk) {
  for (;;) {
    walk = without_spurs(m, walk);
    const std::vector<Vertex> vertices = cycle_vertices(m, walk);
    if (vertices.empty()) return {};
    std::unordered_map<std::size_t, std::size_t> seen_at;
    std::size_t i = 0, j = 0;
    for (std::size_t k = 0; k < vertices.size() && j == 0; ++k) {
      const auto [it, fresh] = seen_at.emplace(vertices[k].idx(), k);
      if (!fresh) i = it->second, j = k;
    }
    if (j == 0) return vertices;
    // vertices[k] is where walk[k] starts, so walk[i, j) is closed, and so is the rest.
    std::vector<Halfedge> inner(walk.begin() + long(i), walk.begin() + long(j)), outer;
    outer.insert(outer.end(), walk.begin() + long(j), walk.end());
    outer.insert(outer.end(), walk.begin(), walk.begin() + long(i));
    walk = contractible(m, topology, inner) ? outer : inner;
  }
}

double cycle_length(const Mesh& m, const std::vector<double>& weight, const std::vector<Vertex>& cycle) {
  double length = 0;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    length += weight[m.edge(m.halfedge(cycle[i], cycle[(i + 1) % cycle.size()])).idx()];
  }
  return length;
}

// The shortest non-contractible simple cycle of `surface` that avoids its border and for which
// `opens` holds, as vertices of `surface`; empty when none does. `candidates` counts the cycles
// offered to `opens`. Non-contractible is not enough: a cycle around a waist between two handles
// separates the surface rather than opening one (polygon_mesh). On a small mesh the shortest of
// all is offered first; then, or at once on a large mesh, the shortest through each of spread
// base points, shortest first.
std::vector<Vertex> shortest_opening_cycle(const Mesh& surface, const HandleCutOptions& options,
                                           const std::function<bool(const std::vector<Vertex>&)>& opens, int& candidates) {
  const ClosedMesh closed = close_boundaries(surface);
  const Mesh& m = closed.mesh;
  double total = 0;
  for (Edge e : m.edges()) total += edge_length(m, m.source(m.halfedge(e)), m.target(m.halfedge(e)));
  std::vector<double> weight(m.number_of_edges());
  for (Edge e : m.edges()) {
    const Vertex a = m.source(m.halfedge(e)), b = m.target(m.halfedge(e));
    weight[e.idx()] = edge_length(m, a, b) + (closed.near_border[a.idx()] || closed.near_border[b.idx()] ? 4 * total : 0.0);
  }
  const EdgeWeights wf{&m, &weight};
  SurfaceTopology topology(m);
  auto darts_of = [](const SurfacePath& path) {
    std::vector<Halfedge> darts;
    for (std::size_t i = 0; i < path.length(); ++i) darts.push_back(path.get_ith_dart(i));
    return darts;
  };
  std::set<std::vector<Vertex>> seen; // each cycle's sorted vertices: offered once
  auto fresh = [&](const std::vector<Vertex>& cycle) {
    if (cycle.empty()) return false;
    for (Vertex v : cycle) {
      if (closed.near_border[v.idx()]) return false;
    }
    std::vector<Vertex> key = cycle;
    std::sort(key.begin(), key.end());
    return seen.insert(std::move(key)).second;
  };
  auto offer = [&](const std::vector<Vertex>& cycle) { return ++candidates, opens(cycle); };
  // Every vertex as a base costs a Dijkstra each (minutes on the 2,775-vertex elephant); beyond
  // 16 times the base points, the farthest-point bases find the same short handles.
  const std::size_t exhaustive = std::min(options.exhaustive_vertices, 16 * options.base_points);
  if (m.number_of_vertices() <= exhaustive) {
    std::vector<Vertex> shortest = simple_cycle(m, topology, darts_of(topology.compute_shortest_non_contractible_cycle(wf)));
    if (fresh(shortest) && offer(shortest)) return shortest;
  }
  std::vector<std::pair<double, std::vector<Vertex>>> found;
  for (Vertex base : spread_vertices(m, closed.near_border, options.base_points)) {
    const SurfacePath path = topology.compute_shortest_non_contractible_cycle_with_base_point(m.halfedge(base), wf);
    std::vector<Vertex> cycle = simple_cycle(m, topology, darts_of(path));
    if (fresh(cycle)) found.emplace_back(cycle_length(m, weight, cycle), std::move(cycle));
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (auto& [length, cycle] : found) {
    if (offer(cycle)) return std::move(cycle);
  }
  return {};
}

} // namespace

std::vector<EdgeCut> find_handle_cuts(const Mesh& mesh, const HandleCutOptions& options) {
  const TopologySummary topo = topology_summary(mesh);
  if (topo.components != 1) {
    throw Error("cutting handles needs one connected surface; this mesh has " + std::to_string(topo.components) +
                " components");
  }
  std::vector<EdgeCut> cuts;
  CutSurface current{mesh, {}, {}};
  for (Vertex v : mesh.vertices()) current.input_vertex.push_back(v);
  for (int g = topo.genus; g > 0; --g) {
    const std::string name = "handle cut " + std::to_string(cuts.size() + 1);
    const std::string refuse = "the surface has genus " + std::to_string(topo.genus) + " and " + name +
                               " could not be found automatically: ";
    const std::string fix = "; cut its handles with `cut` lines in a labels file";
    // The shortest cycle that opens a handle: one that leaves the surface connected, a genus less.
    CutSurface next;
    auto opens = [&](const std::vector<Vertex>& candidate) {
      CutSurface opened = cut_along(current.mesh, {EdgeCut{candidate, 0, name}});
      const TopologySummary after = topology_summary(opened.mesh);
      if (after.components != 1 || after.genus != g - 1) return false;
      next = std::move(opened);
      return true;
    };
    int candidates = 0;
    const std::vector<Vertex> cycle = shortest_opening_cycle(current.mesh, options, opens, candidates);
    if (candidates == 0) throw Error(refuse + "no short cycle around the handle stays off the mesh's border" + fix);
    if (cycle.empty()) throw Error(refuse + "every short cycle found separates the surface instead of opening a handle" + fix);
    EdgeCut cut;
    cut.origin = name;
    for (Vertex v : cycle) cut.vertices.push_back(current.input_vertex[v.idx()]);
    for (Vertex& v : next.input_vertex) v = current.input_vertex[v.idx()];
    current = std::move(next);
    cuts.push_back(std::move(cut));
  }
  for (EdgeCut& cut : cuts) check_cut(mesh, cut); // measures it on the input
  return cuts;
}

CutSurface cut_handles(const Mesh& mesh, const HandleCutOptions& options) {
  return cut_along(mesh, find_handle_cuts(mesh, options));
}

} // namespace zipit
