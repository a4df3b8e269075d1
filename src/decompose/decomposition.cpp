#include "zipit/decompose/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <set>
#include <sstream>
#include <unordered_map>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include "zipit/mesh/error.hpp"
#include "zipit/decompose/labels.hpp"
#include "zipit/decompose/detail/region_boundary.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {
namespace {

constexpr int removed = -1;

std::string region_name(int r) { return "region " + std::to_string(r); }

double edge_length(const Mesh& mesh, Halfedge h) {
  return std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
}

// Reads labels through the face index; the mesh may only be compact (no removed elements).
class Labelling {
public:
  Labelling(const Mesh& mesh, const std::vector<int>& labels) : mesh_(mesh), labels_(labels) {}
  int of_face(Face f) const { return f == Mesh::null_face() ? removed : labels_[f.idx()]; }
  int across(Halfedge h) const { return of_face(mesh_.face(mesh_.opposite(h))); }
  int of(Halfedge h) const { return of_face(mesh_.face(h)); }
  /// h has its face in a cylinder and the face across belongs elsewhere.
  bool on_region_boundary(Halfedge h) const { return of(h) != removed && across(h) != of(h); }

private:
  const Mesh& mesh_;
  const std::vector<int>& labels_;
};

void require_connected(const Mesh& mesh, const Labelling& lab, int r, const std::vector<Face>& faces) {
  std::vector<char> seen(mesh.number_of_faces(), 0);
  std::vector<Face> stack{faces.front()};
  seen[faces.front().idx()] = 1;
  std::size_t reached = 0;
  while (!stack.empty()) {
    Face f = stack.back();
    stack.pop_back();
    ++reached;
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      Face n = mesh.face(mesh.opposite(h));
      if (n != Mesh::null_face() && !seen[n.idx()] && lab.of_face(n) == r) {
        seen[n.idx()] = 1;
        stack.push_back(n);
      }
    }
  }
  if (reached == faces.size()) return;
  Face stray = *std::find_if(faces.begin(), faces.end(), [&](Face f) { return !seen[f.idx()]; });
  throw Error(region_name(r) + " is split into separate parts (faces " +
              std::to_string(faces.front().idx()) + " and " + std::to_string(stray.idx()) +
              " are not connected within it); give each part its own label or join them");
}

// The boundary halfedge of region r leaving target(h), found by turning around that vertex
// inside the region (so a loop never jumps between fans).
Halfedge next_on_region_boundary(const Mesh& mesh, const Labelling& lab, Halfedge h) {
  const int r = lab.of(h);
  Halfedge g = mesh.next(h);
  while (lab.across(g) == r) g = mesh.next(mesh.opposite(g));
  return g;
}

struct RegionLoops {
  std::vector<CylinderLoop> loops;
};

std::vector<RegionLoops> walk_loops(const Mesh& mesh, const Labelling& lab, const std::vector<int>& labels,
                                    int region_count) {
  const auto pinches = detail::region_pinches(mesh, labels);
  if (!pinches.empty()) {
    throw Error(region_name(pinches.front().second) + " touches itself at vertex " +
                std::to_string(pinches.front().first.idx()) +
                " (its faces there form separate fans); relabel the faces around that vertex");
  }
  std::vector<RegionLoops> result(region_count);
  for (const detail::RegionBoundaryLoop& raw : detail::region_boundary_loops(mesh, labels)) {
    const int r = raw.region;
    if (raw.has_open && raw.has_transition) {
      std::set<int> neighbours;
      for (Halfedge h : raw.halfedges) {
        if (lab.across(h) != removed) neighbours.insert(lab.across(h));
      }
      std::ostringstream s;
      s << region_name(r) << " has a boundary loop that is partly open and partly shared with region";
      for (int n : neighbours) s << " " << n;
      s << "; an open boundary (faces labelled -1, or the mesh's own border) must lie inside one "
           "region: keep a ring of region "
        << r << " faces around it";
      throw Error(s.str());
    }
    CylinderLoop loop;
    loop.kind = raw.has_open ? LoopKind::open : LoopKind::transition;
    loop.halfedges = raw.halfedges;
    for (Halfedge h : raw.halfedges) {
      loop.vertices.push_back(mesh.source(h));
      loop.length += edge_length(mesh, h);
    }
    result[r].loops.push_back(std::move(loop));
  }
  return result;
}

// Euler characteristic of one region's faces as a surface of its own.
long region_euler(const Mesh& mesh, int r, const std::vector<Face>& faces,
                  std::vector<int>& vertex_mark, std::vector<int>& edge_mark) {
  long v = 0, e = 0;
  for (Face f : faces) {
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      Vertex x = mesh.target(h);
      if (vertex_mark[x.idx()] != r) {
        vertex_mark[x.idx()] = r;
        ++v;
      }
      Edge ed = mesh.edge(h);
      if (edge_mark[ed.idx()] != r) {
        edge_mark[ed.idx()] = r;
        ++e;
      }
    }
  }
  return v - e + long(faces.size());
}

void validate_region(int r, const std::vector<CylinderLoop>& loops, long euler, int region_count) {
  const int b = int(loops.size());
  const int genus = (2 - b - int(euler)) / 2;
  int open = 0;
  for (const auto& l : loops) open += l.kind == LoopKind::open;
  const int transition = b - open;
  auto found = [&] {
    std::ostringstream s;
    s << " (found " << b << " boundary loop" << (b == 1 ? "" : "s") << ": " << open << " open, "
      << transition << " transition; genus " << genus << ")";
    return s.str();
  };
  const std::string name = region_name(r);
  if (genus > 0) {
    throw Error(name + " has a handle" + found() + "; cut it open with removed faces (label -1) "
                "or split it into regions without handles");
  }
  if (b == 0) {
    throw Error(name + " is closed" + found() + "; remove a few faces inside " + name +
                " to open a hole, and give part of the surface another label");
  }
  if (b == 1 && open == 0) {
    throw Error(name + " is a disk with no hole" + found() + "; remove a few faces inside " + name +
                " to open a hole");
  }
  if (b == 1) {
    throw Error(name + " is a disk bounded only by an open boundary" + found() +
                "; a cylinder needs two boundaries: remove a few faces inside " + name +
                " to open a second hole");
  }
  if (b == 2 && open == 2 && region_count > 1) {
    throw Error(name + " does not touch any other region" + found() +
                "; only a lone tube (the only region) may have two open boundaries");
  }
  if (b == 2 && open == 0) {
    throw Error(name + " has no open boundary" + found() + "; remove a few faces inside " + name +
                " to open a hole, or merge it with a neighbour");
  }
  if (b > 2) {
    throw Error(name + " has too many boundaries" + found() + "; split " + name +
                " so that each part has one open and one transition boundary");
  }
}

// Shortest edge path through the region's interior from a vertex of `from` to one of `to`.
std::vector<Vertex> shortest_seam(const Mesh& mesh, const Labelling& lab, int r,
                                  const std::vector<Face>& faces, const CylinderLoop& from,
                                  const CylinderLoop& to, double& length) {
  enum : char { outside = 0, interior = 1, source = 2, target = 3, other_boundary = 4 };
  std::unordered_map<std::size_t, char> role;
  for (Face f : faces) {
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) role.emplace(v.idx(), interior);
  }
  // Every vertex on the region's boundary is off limits except as an end point.
  for (Face f : faces) {
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (lab.on_region_boundary(h)) role[mesh.source(h).idx()] = other_boundary;
    }
  }
  for (Vertex v : from.vertices) role[v.idx()] = source;
  for (Vertex v : to.vertices) role[v.idx()] = target;

  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::unordered_map<std::size_t, double> dist;
  std::unordered_map<std::size_t, std::size_t> parent;
  for (Vertex v : from.vertices) {
    dist[v.idx()] = 0;
    queue.push({0.0, v.idx()});
  }
  std::size_t reached = std::size_t(-1);
  while (!queue.empty()) {
    auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (role[u] == target) {
      reached = u;
      break;
    }
    const Vertex vu(static_cast<Mesh::size_type>(u));
    for (Halfedge h : CGAL::halfedges_around_source(vu, mesh)) {
      // Only edges with the region on both sides lead through its interior.
      if (lab.of(h) != r || lab.across(h) != r) continue;
      const std::size_t w = mesh.target(h).idx();
      const char rw = role[w];
      if (rw != interior && rw != target) continue;
      const double nd = d + edge_length(mesh, h);
      auto it = dist.find(w);
      if (it == dist.end() || nd < it->second) {
        dist[w] = nd;
        parent[w] = u;
        queue.push({nd, w});
      }
    }
  }
  if (reached == std::size_t(-1)) {
    throw Error(region_name(r) + ": no edge path joins its two boundaries through its interior; "
                "make the region at least two triangles wide");
  }
  length = dist[reached];
  std::vector<Vertex> path;
  for (std::size_t v = reached;; v = parent[v]) {
    path.push_back(Vertex(static_cast<Mesh::size_type>(v)));
    if (role[v] == source) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// The parameterization maps each loop to a straight line, so an inner edge joining two vertices
// of one loop (a chord, or the inner edge of a triangle with two edges on the loop) would have to
// collapse a triangle. Split every such edge at its midpoint, and its two triangles with it.
void split_chords(CutCylinder& cut) {
  Mesh& m = cut.mesh;
  for (const std::vector<Vertex>* loop : {&cut.open_loop, &cut.far_loop}) {
    std::vector<char> on_loop(m.number_of_vertices(), 0);
    for (Vertex v : *loop) on_loop[v.idx()] = 1;
    std::vector<Edge> chords;
    for (Edge e : m.edges()) {
      const Halfedge h = m.halfedge(e);
      if (!m.is_border(e) && on_loop[m.source(h).idx()] && on_loop[m.target(h).idx()]) chords.push_back(e);
    }
    for (Edge e : chords) {
      const Halfedge h = m.halfedge(e);
      const Face f1 = m.face(h), f2 = m.face(m.opposite(h));
      const Face original1 = cut.surface_face[f1.idx()], original2 = cut.surface_face[f2.idx()];
      const Point_3 mid = CGAL::midpoint(m.point(m.source(h)), m.point(m.target(h)));
      const Halfedge into_mid = CGAL::Euler::split_edge(h, m); // source(h) -> mid, then h: mid -> target
      m.point(m.target(into_mid)) = mid;
      cut.surface_vertex.push_back(Mesh::null_vertex());
      CGAL::Euler::split_face(into_mid, m.next(h), m);
      cut.surface_face.push_back(original1);
      CGAL::Euler::split_face(m.opposite(h), m.next(m.opposite(into_mid)), m);
      cut.surface_face.push_back(original2);
      ++cut.split_edges;
    }
  }
}

CutCylinder cut_open(const Mesh& mesh, const Labelling& lab, int r, const std::vector<Face>& faces,
                     const std::vector<Vertex>& seam, const CylinderLoop& open_loop,
                     const CylinderLoop& far_loop) {
  const std::size_t n = seam.size();
  std::unordered_map<std::size_t, std::size_t> seam_index; // mesh vertex -> position on seam
  for (std::size_t i = 0; i < n; ++i) seam_index[seam[i].idx()] = i;
  std::set<std::size_t> seam_edges;
  std::vector<Halfedge> forward(n - 1); // seam[i] -> seam[i + 1]
  for (std::size_t i = 0; i + 1 < n; ++i) {
    forward[i] = mesh.halfedge(seam[i], seam[i + 1]);
    seam_edges.insert(mesh.edge(forward[i]).idx());
  }
  // Corners (halfedges pointing at a seam vertex, in region faces) on side A: flood around each
  // seam vertex from the faces left of the seam, never crossing a seam edge or leaving the region.
  std::unordered_map<std::size_t, bool> side_a; // corner halfedge -> on side A
  auto flood = [&](Halfedge corner) {
    std::vector<Halfedge> stack{corner};
    while (!stack.empty()) {
      Halfedge c = stack.back();
      stack.pop_back();
      if (side_a.count(c.idx())) continue;
      side_a[c.idx()] = true;
      const Halfedge out = mesh.next(c); // leaves the seam vertex in the same face
      if (!seam_edges.count(mesh.edge(out).idx()) && lab.across(out) == r) {
        stack.push_back(mesh.opposite(out));
      }
      if (!seam_edges.count(mesh.edge(c).idx()) && lab.across(c) == r) {
        stack.push_back(mesh.prev(mesh.opposite(c)));
      }
    }
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    flood(mesh.prev(forward[i])); // corner at seam[i] in the face left of the seam
    flood(forward[i]);            // corner at seam[i + 1] in the same face
  }

  CutCylinder cut;
  std::unordered_map<std::size_t, std::size_t> id; // mesh vertex -> cut vertex (side B for seam)
  std::vector<std::size_t> id_a(n);
  std::set<std::size_t> region_vertices;
  for (Face f : faces) {
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) region_vertices.insert(v.idx());
  }
  for (std::size_t v : region_vertices) {
    const Vertex mv(static_cast<Mesh::size_type>(v));
    auto s = seam_index.find(v);
    if (s != seam_index.end()) {
      id_a[s->second] = cut.mesh.add_vertex(mesh.point(mv)).idx();
      cut.surface_vertex.push_back(mv);
    }
    id[v] = cut.mesh.add_vertex(mesh.point(mv)).idx();
    cut.surface_vertex.push_back(mv);
  }
  auto corner_vertex = [&](Halfedge corner) {
    const std::size_t v = mesh.target(corner).idx();
    auto s = seam_index.find(v);
    const bool a = s != seam_index.end() && side_a.count(corner.idx());
    return Vertex(static_cast<Mesh::size_type>(a ? id_a[s->second] : id[v]));
  };
  for (Face f : faces) {
    std::vector<Vertex> corners;
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) corners.push_back(corner_vertex(h));
    if (cut.mesh.add_face(corners) == Mesh::null_face()) {
      throw std::logic_error("decompose: cutting " + region_name(r) + " open produced a non-manifold face");
    }
    cut.surface_face.push_back(f);
  }
  for (std::size_t i = 0; i < n; ++i) {
    cut.seam_a.push_back(Vertex(static_cast<Mesh::size_type>(id_a[i])));
    cut.seam_b.push_back(Vertex(static_cast<Mesh::size_type>(id[seam[i].idx()])));
  }
  // Loops in the cut mesh, starting where they leave their seam vertex.
  auto cut_loop = [&](const CylinderLoop& loop, Vertex seam_vertex) {
    std::size_t start = std::find(loop.vertices.begin(), loop.vertices.end(), seam_vertex) - loop.vertices.begin();
    std::vector<Vertex> out;
    const std::size_t m = loop.halfedges.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Halfedge h = loop.halfedges[(start + k) % m];
      out.push_back(corner_vertex(mesh.prev(h))); // corner at source(h) in h's face
    }
    out.push_back(corner_vertex(loop.halfedges[(start + m - 1) % m])); // back at the seam
    return out;
  };
  cut.open_loop = cut_loop(open_loop, seam.front());
  cut.far_loop = cut_loop(far_loop, seam.back());

  split_chords(cut);

  const TopologySummary t = topology_summary(cut.mesh);
  if (t.boundary_loops != 1 || t.euler_characteristic != 1 || cut.open_loop.front() != cut.seam_b.front() ||
      cut.open_loop.back() != cut.seam_a.front() || cut.far_loop.front() != cut.seam_a.back() ||
      cut.far_loop.back() != cut.seam_b.back()) {
    throw std::logic_error("decompose: cutting " + region_name(r) + " along its seam did not give a disk");
  }
  return cut;
}

void find_interfaces(const Mesh& mesh, const Labelling& lab, Decomposition& d) {
  for (const Cylinder& c : d.cylinders) {
    const CylinderLoop& loop = c.far_loop;
    if (loop.kind != LoopKind::transition) continue;
    const std::size_t m = loop.halfedges.size();
    // Start at a change of neighbour so no run wraps around the loop's start.
    std::size_t start = 0;
    for (std::size_t k = 0; k < m; ++k) {
      if (lab.across(loop.halfedges[k]) != lab.across(loop.halfedges[(k + m - 1) % m])) {
        start = k;
        break;
      }
    }
    for (std::size_t k = 0; k < m;) {
      const int other = lab.across(loop.halfedges[(start + k) % m]);
      Interface arc;
      arc.cylinder_a = c.label;
      arc.cylinder_b = other;
      while (k < m && lab.across(loop.halfedges[(start + k) % m]) == other) {
        const Halfedge h = loop.halfedges[(start + k) % m];
        arc.halfedges.push_back(h);
        arc.vertices.push_back(mesh.source(h));
        arc.length += edge_length(mesh, h);
        ++k;
      }
      arc.closed = arc.halfedges.size() == m;
      if (!arc.closed) arc.vertices.push_back(mesh.target(arc.halfedges.back()));
      if (c.label < other) d.interfaces.push_back(std::move(arc));
    }
  }
  d.adjacency.assign(d.cylinders.size(), {});
  for (const Interface& i : d.interfaces) {
    d.adjacency[i.cylinder_a].push_back(i.cylinder_b);
    d.adjacency[i.cylinder_b].push_back(i.cylinder_a);
  }
  for (auto& a : d.adjacency) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::set<std::size_t> junctions;
  for (const Interface& i : d.interfaces) {
    for (Vertex v : i.vertices) {
      std::set<int> around;
      for (Face f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
        if (lab.of_face(f) != removed) around.insert(lab.of_face(f));
      }
      if (around.size() >= 3) junctions.insert(v.idx());
    }
  }
  for (std::size_t v : junctions) d.junctions.push_back(Vertex(static_cast<Mesh::size_type>(v)));
}

} // namespace

namespace detail {

std::vector<RegionBoundaryLoop> region_boundary_loops(const Mesh& mesh, const std::vector<int>& labels) {
  const Labelling lab(mesh, labels);
  std::vector<RegionBoundaryLoop> loops;
  std::vector<char> seen(mesh.number_of_halfedges(), 0);
  for (Halfedge start : mesh.halfedges()) {
    if (seen[start.idx()] || !lab.on_region_boundary(start)) continue;
    RegionBoundaryLoop loop;
    loop.region = lab.of(start);
    Halfedge h = start;
    do {
      seen[h.idx()] = 1;
      loop.halfedges.push_back(h);
      (lab.across(h) == removed ? loop.has_open : loop.has_transition) = true;
      h = next_on_region_boundary(mesh, lab, h);
    } while (h != start && !seen[h.idx()]);
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<std::pair<Vertex, int>> region_pinches(const Mesh& mesh, const std::vector<int>& labels) {
  const Labelling lab(mesh, labels);
  std::unordered_map<std::uint64_t, int> leaving; // (vertex, region) -> boundary halfedges leaving it
  std::vector<std::pair<Vertex, int>> pinches;
  for (Halfedge h : mesh.halfedges()) {
    if (!lab.on_region_boundary(h)) continue;
    const std::uint64_t key = (std::uint64_t(mesh.source(h).idx()) << 32) | std::uint64_t(lab.of(h));
    if (++leaving[key] == 2) pinches.push_back({mesh.source(h), lab.of(h)});
  }
  std::sort(pinches.begin(), pinches.end());
  return pinches;
}

} // namespace detail

Decomposition decompose(const Mesh& mesh, const std::vector<int>& labels,
                        const DecompositionOptions& options) {
  if (mesh.has_garbage()) throw Error("decompose: the mesh has removed elements; call collect_garbage() on it first");
  check_labels(labels, mesh.number_of_faces());
  const Labelling lab(mesh, labels);
  const int region_count = *std::max_element(labels.begin(), labels.end()) + 1;

  Decomposition d;
  d.face_cylinder = labels;
  std::vector<std::vector<Face>> region_faces(region_count);
  for (Face f : mesh.faces()) {
    if (labels[f.idx()] != removed) region_faces[labels[f.idx()]].push_back(f);
  }
  for (int r = 0; r < region_count; ++r) require_connected(mesh, lab, r, region_faces[r]);

  std::vector<RegionLoops> loops = walk_loops(mesh, lab, labels, region_count);
  std::vector<int> vertex_mark(mesh.number_of_vertices(), -1), edge_mark(mesh.number_of_edges(), -1);
  for (int r = 0; r < region_count; ++r) {
    validate_region(r, loops[r].loops, region_euler(mesh, r, region_faces[r], vertex_mark, edge_mark),
                    region_count);
  }

  d.cylinders.resize(region_count);
  for (int r = 0; r < region_count; ++r) {
    Cylinder& c = d.cylinders[r];
    c.label = r;
    c.faces = std::move(region_faces[r]);
    auto& two = loops[r].loops;
    // The open loop first; for a lone tube, the loop met first in halfedge order.
    if (two[0].kind != LoopKind::open) std::swap(two[0], two[1]);
    c.open_loop = std::move(two[0]);
    c.far_loop = std::move(two[1]);
    c.seam = shortest_seam(mesh, lab, r, c.faces, c.open_loop, c.far_loop, c.seam_length);
    if (options.build_cut_meshes) c.cut = cut_open(mesh, lab, r, c.faces, c.seam, c.open_loop, c.far_loop);
  }
  find_interfaces(mesh, lab, d);
  return d;
}

} // namespace zipit
