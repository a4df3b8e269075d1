#include "zipit/decompose/auto_decompose.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <set>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/decompose/detail/geodesics.hpp"
#include "zipit/decompose/detail/region_boundary.hpp"
#include "zipit/decompose/shape_extremities.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {
namespace {

constexpr int removed = -1;

using detail::Geodesics;

Vertex argmax(const std::vector<double>& d) {
  return Vertex(static_cast<Mesh::size_type>(std::max_element(d.begin(), d.end()) - d.begin()));
}

Vertex farthest_from_centroid(const Mesh& mesh) {
  Vector_3 sum(0, 0, 0);
  for (Vertex v : mesh.vertices()) sum = sum + (mesh.point(v) - CGAL::ORIGIN);
  const Point_3 c = CGAL::ORIGIN + sum / double(mesh.number_of_vertices());
  std::vector<double> d;
  for (Vertex v : mesh.vertices()) d.push_back(CGAL::squared_distance(mesh.point(v), c));
  return argmax(d);
}

/// An extremity: a picked vertex (hole to punch) or one of the mesh's boundary loops.
struct Seed {
  std::vector<Vertex> sources;
  int label = 0;
  bool punch = false;
};

int label_of(const std::vector<int>& labels, Face f) {
  return f == Mesh::null_face() ? removed : labels[f.idx()];
}

// Removes a geodesic disc of faces around the seed, inside its own cell and at least one ring
// of cell faces away from the cell's border, so the hole becomes a clean open loop.
void punch_hole(const Mesh& mesh, const std::vector<double>& dist, Vertex seed, int owner,
                const std::vector<int>& face_owner, double radius, std::vector<int>& labels) {
  auto interior = [&](Vertex v) {
    if (mesh.is_border(v)) return false;
    for (Face f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
      if (face_owner[f.idx()] != owner) return false;
    }
    return true;
  };
  auto deep = [&](Vertex v) {
    if (!interior(v)) return false;
    for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
      if (!interior(w)) return false;
    }
    return true;
  };
  Vertex centre = seed;
  if (!deep(centre)) {
    double best = HUGE_VAL;
    centre = Mesh::null_vertex();
    for (Vertex v : mesh.vertices()) {
      if (dist[v.idx()] < best && deep(v)) {
        best = dist[v.idx()];
        centre = v;
      }
    }
    if (centre == Mesh::null_vertex()) {
      throw Error("auto_decompose: the cell around extremity vertex " + std::to_string(seed.idx()) +
                  " is too thin to hold a hole; use fewer cylinders or a finer mesh");
    }
  }
  std::set<std::size_t> disc{centre.idx()};
  std::vector<Vertex> stack{centre};
  while (!stack.empty()) {
    Vertex v = stack.back();
    stack.pop_back();
    for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
      if (!disc.count(w.idx()) && dist[w.idx()] < dist[centre.idx()] + radius && deep(w)) {
        disc.insert(w.idx());
        stack.push_back(w);
      }
    }
  }
  // The hole is the star of the disc. A vertex on its rim where hole faces form two fans would
  // make the cell touch itself there: swallow it (it is deep, so the rim stays inside the cell).
  for (bool grown = true; grown;) {
    grown = false;
    std::set<std::size_t> rim;
    for (std::size_t v : disc) {
      for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(Vertex(Mesh::size_type(v))), mesh)) {
        if (!disc.count(w.idx())) rim.insert(w.idx());
      }
    }
    for (std::size_t r : rim) {
      const Vertex w(static_cast<Mesh::size_type>(r));
      int changes = 0;
      Halfedge first = mesh.halfedge(w);
      auto in_hole = [&](Halfedge h) {
        for (Vertex x : CGAL::vertices_around_face(h, mesh)) if (disc.count(x.idx())) return true;
        return false;
      };
      for (Halfedge h : CGAL::halfedges_around_target(first, mesh)) {
        changes += in_hole(h) != in_hole(mesh.opposite(mesh.next(h)));
      }
      if (changes > 2 && deep(w)) {
        disc.insert(r);
        grown = true;
      }
    }
  }
  for (std::size_t v : disc) {
    for (Face f : CGAL::faces_around_target(mesh.halfedge(Vertex(Mesh::size_type(v))), mesh)) {
      labels[f.idx()] = removed;
    }
  }
}

// Repair 1: every label keeps one connected part, the one touching an open boundary (its hole or
// the mesh border); other parts go to the neighbour they share most edges with.
int merge_fragments(const Mesh& mesh, std::vector<int>& labels) {
  std::vector<int> part(mesh.number_of_faces(), -1);
  struct Part {
    int label;
    std::vector<Face> faces;
    bool touches_open = false;
  };
  std::vector<Part> parts;
  for (Face seed : mesh.faces()) {
    if (part[seed.idx()] >= 0 || labels[seed.idx()] == removed) continue;
    Part p{labels[seed.idx()], {}, false};
    std::vector<Face> stack{seed};
    part[seed.idx()] = int(parts.size());
    while (!stack.empty()) {
      Face f = stack.back();
      stack.pop_back();
      p.faces.push_back(f);
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        Face n = mesh.face(mesh.opposite(h));
        const int ln = label_of(labels, n);
        if (ln == removed) p.touches_open = true;
        else if (ln == p.label && part[n.idx()] < 0) {
          part[n.idx()] = int(parts.size());
          stack.push_back(n);
        }
      }
    }
    parts.push_back(std::move(p));
  }
  std::map<int, int> keep; // label -> part kept
  for (int i = 0; i < int(parts.size()); ++i) {
    auto it = keep.find(parts[i].label);
    if (it == keep.end()) {
      keep[parts[i].label] = i;
      continue;
    }
    const Part& kept = parts[it->second];
    const Part& p = parts[i];
    if (std::make_pair(p.touches_open, p.faces.size()) > std::make_pair(kept.touches_open, kept.faces.size())) {
      it->second = i;
    }
  }
  int changed = 0;
  for (int i = 0; i < int(parts.size()); ++i) {
    if (keep[parts[i].label] == i) continue;
    std::map<int, int> shared;
    for (Face f : parts[i].faces) {
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        const int ln = label_of(labels, mesh.face(mesh.opposite(h)));
        if (ln != removed && ln != parts[i].label) ++shared[ln];
      }
    }
    if (shared.empty()) continue;
    const int to = std::max_element(shared.begin(), shared.end(),
                                    [](auto& a, auto& b) { return a.second < b.second; })->first;
    for (Face f : parts[i].faces) labels[f.idx()] = to;
    changed += int(parts[i].faces.size());
  }
  return changed;
}

// Repair 2: where a label touches itself at a vertex, give the vertex's faces one label - the one
// next to the removed faces when there are some (so holes stay inside one cell), else the most
// common one.
int join_pinches(const Mesh& mesh, std::vector<int>& labels) {
  int changed = 0;
  for (const auto& pinch : detail::region_pinches(mesh, labels)) {
    const Vertex v = pinch.first;
    std::map<int, int> count;
    int next_to_open = removed;
    for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      const int l = label_of(labels, mesh.face(h));
      if (l == removed) continue;
      ++count[l];
      if (label_of(labels, mesh.face(mesh.opposite(h))) == removed) next_to_open = l;
    }
    int to = next_to_open;
    if (to == removed) {
      to = std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    }
    for (Face f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
      if (f != Mesh::null_face() && labels[f.idx()] != removed && labels[f.idx()] != to) {
        labels[f.idx()] = to;
        ++changed;
      }
    }
  }
  return changed;
}

// Which labels are cylinders as the decomposition will judge them: one connected annulus with
// one open and one transition loop, touching itself at no vertex. Indexed by label.
std::vector<char> cylinder_labels(const Mesh& mesh, const std::vector<int>& labels) {
  const int count = *std::max_element(labels.begin(), labels.end()) + 1;
  if (count <= 0) return {};
  std::vector<int> open(count, 0), transition(count, 0);
  std::vector<char> ok(count, 1);
  for (const auto& l : detail::region_boundary_loops(mesh, labels)) {
    if (l.has_open && l.has_transition) ok[l.region] = 0;
    ++(l.has_open ? open : transition)[l.region];
  }
  for (const auto& pinch : detail::region_pinches(mesh, labels)) ok[pinch.second] = 0;
  // Euler characteristic (0 for an annulus) and connected parts per label.
  std::vector<long> euler(count, 0);
  std::vector<int> parts(count, 0);
  for (Vertex v : mesh.vertices()) {
    std::set<int> around;
    for (Face f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
      if (label_of(labels, f) != removed) around.insert(label_of(labels, f));
    }
    for (int l : around) ++euler[l];
  }
  for (Edge e : mesh.edges()) {
    const int a = label_of(labels, mesh.face(mesh.halfedge(e))), b = label_of(labels, mesh.face(mesh.opposite(mesh.halfedge(e))));
    if (a != removed) --euler[a];
    if (b != removed && b != a) --euler[b];
  }
  std::vector<char> seen(mesh.number_of_faces(), 0);
  for (Face start : mesh.faces()) {
    const int r = labels[start.idx()];
    if (r == removed || seen[start.idx()]) continue;
    ++euler[r];
    ++parts[r];
    seen[start.idx()] = 1;
    std::vector<Face> stack{start};
    while (!stack.empty()) {
      const Face f = stack.back();
      stack.pop_back();
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        const Face n = mesh.face(mesh.opposite(h));
        if (label_of(labels, n) == r && !seen[n.idx()]) {
          seen[n.idx()] = 1;
          ++euler[r];
          stack.push_back(n);
        }
      }
    }
  }
  for (int r = 0; r < count; ++r) {
    ok[r] = ok[r] && open[r] == 1 && transition[r] == 1 && parts[r] == 1 && euler[r] == 0;
  }
  return ok;
}

// Edge-path distances inside region r from a set of its vertices (absent: not reached).
std::map<std::size_t, double> distances_in_region(const Mesh& mesh, const std::vector<int>& labels, int r,
                                                  const std::set<std::size_t>& sources) {
  using Item = std::pair<double, std::size_t>;
  std::map<std::size_t, double> dist;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (std::size_t v : sources) queue.push({dist[v] = 0.0, v});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    for (Halfedge h : CGAL::halfedges_around_source(Vertex(static_cast<Mesh::size_type>(u)), mesh)) {
      if (label_of(labels, mesh.face(h)) != r && label_of(labels, mesh.face(mesh.opposite(h))) != r) continue;
      const std::size_t w = mesh.target(h).idx();
      const double nd = d + std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
      auto it = dist.find(w);
      if (it == dist.end() || nd < it->second) queue.push({dist[w] = nd, w});
    }
  }
  return dist;
}

// Repair 3: a band-shaped cell (two or more transition loops besides its hole) keeps only the
// faces nearer to its hole than to its transition loops; every other face goes to the neighbour
// across the nearest stretch of those loops (a geodesic Voronoi split of the cell between its
// hole and its neighbours, distances summed over a face's corners as for the cells). The
// neighbours grow into the band from their own side. (Handing a neighbour a strip across the
// band instead gives it a lobe whose whole outline lies on its transition loop, which the
// parameterization lays out on one straight line: the uniform Tutte start squeezes such a lobe
// exponentially in its length over its width, a one-face-wide strip down to degenerate
// triangles.) The hole's share is varied until the cell and every neighbour that was a cylinder
// come out as cylinders; failing that, the first split that leaves the cell a cylinder is taken
// (a neighbour turned into a band is split in the next round); failing that too, the band is
// cut by the shortest face strip between two of its loops.
int cut_bands(const Mesh& mesh, std::vector<int>& labels) {
  std::map<int, std::vector<const detail::RegionBoundaryLoop*>> transition, open;
  const auto loops = detail::region_boundary_loops(mesh, labels);
  for (const auto& l : loops) {
    if (l.has_transition && !l.has_open) transition[l.region].push_back(&l);
    if (l.has_open) open[l.region].push_back(&l);
  }
  int changed = 0;
  for (auto& [r, list] : transition) {
    if (list.size() < 2) continue;
    std::set<std::size_t> near_open;
    for (const auto* l : open[r]) {
      for (Halfedge h : l->halfedges) near_open.insert(mesh.source(h).idx());
    }
    std::vector<Face> faces;
    for (Face f : mesh.faces()) {
      if (labels[f.idx()] == r) faces.push_back(f);
    }

    if (!near_open.empty()) {
      // One distance field from the hole and one from each neighbour's stretch of the loops.
      std::map<int, std::set<std::size_t>> sources;
      for (const auto* l : list) {
        for (Halfedge h : l->halfedges) {
          const int across = label_of(labels, mesh.face(mesh.opposite(h)));
          sources[across].insert(mesh.source(h).idx());
          sources[across].insert(mesh.target(h).idx());
        }
      }
      sources[removed] = near_open;
      std::map<int, std::map<std::size_t, double>> dist;
      for (const auto& [owner, set] : sources) dist[owner] = distances_in_region(mesh, labels, r, set);
      // The split, with the hole's distances counting `hole_weight` times.
      auto split = [&](double hole_weight, std::set<int>& owners) {
        std::vector<int> trial = labels;
        for (Face f : faces) {
          double best = HUGE_VAL;
          int to = r;
          for (auto& [owner, d] : dist) {
            double sum = 0;
            for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
              auto it = d.find(v.idx());
              sum += it == d.end() ? HUGE_VAL : it->second;
            }
            if (owner == removed) sum *= hole_weight;
            if (sum < best) {
              best = sum;
              to = owner == removed ? r : owner;
            }
          }
          trial[f.idx()] = to;
          if (to != r) owners.insert(to);
        }
        // Stray bits (faces of one owner among another's) go where the other repairs send them.
        merge_fragments(mesh, trial);
        join_pinches(mesh, trial);
        return trial;
      };
      // Prefer a split after which every neighbour that was a cylinder still is one, trying a
      // smaller and a larger share for the hole: a neighbour whose share the hole cell surrounds
      // would keep a loop of the cell's (or gain one). Else take the first split after which
      // the cell itself is a cylinder; a neighbour that became a band is split in the next round.
      const std::vector<char> before = cylinder_labels(mesh, labels);
      std::vector<int> accepted, relaxed;
      for (double hole_weight : {1.0, 1.5, 2.5, 4.0, 0.7, 0.5}) {
        std::set<int> owners;
        std::vector<int> trial = split(hole_weight, owners);
        const std::vector<char> after = cylinder_labels(mesh, trial);
        if (owners.empty() || r >= int(after.size()) || !after[r]) continue;
        bool good = true;
        for (int n : owners) good = good && (after[n] || !before[n]);
        if (good) {
          accepted = std::move(trial);
          break;
        }
        if (relaxed.empty()) relaxed = std::move(trial);
      }
      if (accepted.empty()) accepted = std::move(relaxed);
      if (!accepted.empty()) {
        for (Face f : mesh.faces()) changed += accepted[f.idx()] != labels[f.idx()];
        labels = std::move(accepted);
        return changed; // the neighbours' loops changed: other bands wait for the next round
      }
    }

    // Fallback: the shortest face strip between the first two loops, away from the hole.
    auto allowed = [&](Face f) {
      if (labels[f.idx()] != r) return false;
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) if (near_open.count(v.idx())) return false;
      return true;
    };
    std::map<std::size_t, std::size_t> parent;
    std::set<std::size_t> goal;
    for (Halfedge h : list[1]->halfedges) goal.insert(mesh.face(h).idx());
    std::queue<Face> queue;
    for (Halfedge h : list[0]->halfedges) {
      Face f = mesh.face(h);
      if (allowed(f) && !parent.count(f.idx())) {
        parent[f.idx()] = f.idx();
        queue.push(f);
      }
    }
    Face end = Mesh::null_face();
    while (!queue.empty() && end == Mesh::null_face()) {
      Face f = queue.front();
      queue.pop();
      if (goal.count(f.idx())) {
        end = f;
        break;
      }
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        Face n = mesh.face(mesh.opposite(h));
        if (n != Mesh::null_face() && allowed(n) && !parent.count(n.idx())) {
          parent[n.idx()] = f.idx();
          queue.push(n);
        }
      }
    }
    if (end == Mesh::null_face()) continue;
    // The neighbour across the first loop, next to where the strip starts.
    std::vector<Face> strip;
    for (std::size_t f = end.idx();; f = parent[f]) {
      strip.push_back(Face(static_cast<Mesh::size_type>(f)));
      if (parent[f] == f) break;
    }
    int to = removed;
    for (Halfedge h : list[0]->halfedges) {
      if (mesh.face(h) == strip.back()) to = label_of(labels, mesh.face(mesh.opposite(h)));
    }
    for (Face f : strip) labels[f.idx()] = to;
    changed += int(strip.size());
  }
  return changed;
}

// Repair 4: ears. A face with exactly one edge inside its region, the other two on the region's
// border with other cylinders, goes to a neighbour across one of those two edges. This peels,
// tip first, the teeth and one-face-wide tongues the Voronoi cells and the other repairs leave:
// the parameterization maps a transition loop to a straight line, and a tongue whose every
// corner lies on that loop is squeezed flat there (exponentially in its length, down to
// degenerate triangles). A move keeps every region's topology: the face leaves its region at an
// end of each of its fans, and the new owner gains it along one or two edges; when along one
// edge only, the new owner must not already have faces at the third corner (that would pinch).
// A move to a common neighbour shortens the borders by one edge; a move where the two edges face
// different neighbours keeps their length and, to end, goes only to a lower label.
int peel_ears(const Mesh& mesh, std::vector<int>& labels) {
  auto has_face_at = [&](Vertex x, int label) {
    for (Face g : CGAL::faces_around_target(mesh.halfedge(x), mesh)) {
      if (label_of(labels, g) == label) return true;
    }
    return false;
  };
  // A worklist of faces to look at; a move can only change the faces around its corners.
  std::vector<Face> work(mesh.faces().begin(), mesh.faces().end());
  std::vector<char> queued(mesh.number_of_faces(), 1);
  int changed = 0;
  while (!work.empty()) {
    const Face f = work.back();
    work.pop_back();
    queued[f.idx()] = 0;
    const int r = labels[f.idx()];
    if (r == removed) continue;
    // The inner edge h; the border edges are next(h) and prev(h), meeting at the apex.
    Halfedge inner = Mesh::null_halfedge();
    int inside = 0;
    bool open = false;
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const int across = label_of(labels, mesh.face(mesh.opposite(h)));
      if (across == r) {
        ++inside;
        inner = h;
      }
      open = open || across == removed;
    }
    if (inside != 1 || open) continue;
    const Halfedge e1 = mesh.next(inner), e2 = mesh.prev(inner); // e1 ends at the apex, e2 leaves it
    const int s1 = label_of(labels, mesh.face(mesh.opposite(e1)));
    const int s2 = label_of(labels, mesh.face(mesh.opposite(e2)));
    int to = removed;
    if (s1 == s2) to = s1;
    else if (s1 < r && !has_face_at(mesh.target(e2), s1)) to = s1; // s1 gains the corner e2 leads to
    else if (s2 < r && !has_face_at(mesh.source(e1), s2)) to = s2; // s2 gains the corner e1 starts at
    if (to == removed) continue;
    labels[f.idx()] = to;
    ++changed;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      for (Face g : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
        if (g != Mesh::null_face() && !queued[g.idx()]) {
          queued[g.idx()] = 1;
          work.push_back(g);
        }
      }
    }
  }
  return changed;
}

} // namespace

AutoDecomposition auto_decompose(const Mesh& mesh, int k, const AutoDecomposeOptions& options) {
  if (k < 1) throw Error("auto decomposition needs at least one cylinder (k >= 1), got k = " + std::to_string(k));
  if (!(options.hole_radius > 0)) throw Error("auto decomposition: hole_radius must be positive");
  const TopologySummary topo = topology_summary(mesh);
  if (topo.components != 1) {
    throw Error("auto decomposition needs one connected surface; this mesh has " +
                std::to_string(topo.components) + " components");
  }
  if (topo.genus > 0) {
    throw Error("auto decomposition works on genus-0 surfaces, but this mesh has genus " +
                std::to_string(topo.genus) + ": cut its " + std::to_string(topo.genus) +
                " handle(s) open first (cut_handles(), or auto_decompose_surface() which does it), or "
                "give a labels file with `cut` lines");
  }
  const std::vector<BoundaryLoop> border = boundary_loops(mesh);
  const int b = int(border.size());
  if (k < b) {
    throw Error("the mesh has " + std::to_string(b) + " open boundaries and each needs its own cylinder: use k >= " +
                std::to_string(b));
  }
  if (mesh.number_of_faces() < std::size_t(50) * std::size_t(k)) {
    throw Error("k = " + std::to_string(k) + " cylinders is too many for a mesh of " +
                std::to_string(mesh.number_of_faces()) + " faces (at most one per 50 faces)");
  }

  Geodesics geodesics(mesh);
  std::vector<Seed> seeds;
  std::vector<Vertex> all_sources;
  for (int i = 0; i < b; ++i) {
    seeds.push_back({border[i].vertices, k == 1 ? 0 : i, false});
    all_sources.insert(all_sources.end(), border[i].vertices.begin(), border[i].vertices.end());
  }
  const int picks = k == 1 ? 2 - b : k - b;
  AutoDecomposition result;
  // Farthest-point sampling among the shape's tips: plain farthest points land mid-flank on a
  // wide body before every limb has its hole (cow: the back before the fourth hoof), and a limb
  // without a hole folds the spiral back on itself at its end. The tips are the peaks of the
  // distance from where sampling starts; only when they run out do plain farthest points follow.
  // The tips that stand out (shape_tips(), those shape_extremities() counts) come first, then
  // the other peaks at least tip_prominence persistent, then plain farthest points.
  std::vector<Vertex> tips;
  std::vector<char> taken, standing_out;
  bool tips_found = false;
  const double scale = std::sqrt(CGAL::Polygon_mesh_processing::area(mesh));
  for (int j = 0; j < picks; ++j) {
    Vertex v;
    if (all_sources.empty()) {
      v = farthest_from_centroid(mesh);
    } else {
      const std::vector<double> d = geodesics.from(all_sources);
      if (!tips_found) { // from the first distance: the boundaries', or the first hole's
        std::vector<std::vector<double>> per_boundary;
        if (b >= 2 && j == 0) {
          for (const BoundaryLoop& loop : border) per_boundary.push_back(geodesics.from(loop.vertices));
        }
        tips = shape_tips(mesh, d, per_boundary, options.tips);
        standing_out.assign(tips.size(), 1);
        for (Vertex p : prominent_peaks(mesh, d, options.tip_prominence * scale)) {
          if (std::find(tips.begin(), tips.end(), p) == tips.end()) {
            tips.push_back(p);
            standing_out.push_back(0);
          }
        }
        taken.assign(tips.size(), 0);
        tips_found = true;
      }
      int best = -1;
      for (char first : {1, 0}) {
        for (int t = 0; t < int(tips.size()); ++t) {
          const std::size_t i = std::size_t(t);
          if (standing_out[i] == first && !taken[i] && d[tips[i].idx()] > 0 &&
              (best < 0 || d[tips[i].idx()] > d[tips[std::size_t(best)].idx()])) best = t;
        }
        if (best >= 0) break;
      }
      if (best >= 0) taken[std::size_t(best)] = 1;
      v = best >= 0 ? tips[std::size_t(best)] : argmax(d);
    }
    seeds.push_back({{v}, k == 1 ? 0 : b + j, true});
    all_sources.push_back(v);
    result.extremities.push_back(v);
  }

  // Geodesic Voronoi cells: each face goes to the seed nearest to its corners on average.
  std::vector<std::vector<double>> dist;
  for (const Seed& s : seeds) dist.push_back(geodesics.from(s.sources));
  std::vector<int> face_owner(mesh.number_of_faces(), 0);
  result.labels.assign(mesh.number_of_faces(), 0);
  for (Face f : mesh.faces()) {
    double best = HUGE_VAL;
    for (int s = 0; s < int(seeds.size()); ++s) {
      double sum = 0;
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) sum += dist[s][v.idx()];
      if (sum < best) {
        best = sum;
        face_owner[f.idx()] = s;
      }
    }
    result.labels[f.idx()] = seeds[face_owner[f.idx()]].label;
  }

  const double radius = options.hole_radius * std::sqrt(CGAL::Polygon_mesh_processing::area(mesh));
  for (int s = 0; s < int(seeds.size()); ++s) {
    if (seeds[s].punch) punch_hole(mesh, dist[s], seeds[s].sources[0], s, face_owner, radius, result.labels);
  }

  for (int round = 0; round < options.max_repair_rounds; ++round) {
    const int changed = merge_fragments(mesh, result.labels) + join_pinches(mesh, result.labels) +
                        cut_bands(mesh, result.labels) +
                        peel_ears(mesh, result.labels);
    result.repairs += changed;
    if (changed == 0) break;
  }
  // A repair can merge a whole cell into its neighbours (a cell squeezed between many holes):
  // number the cells left without gaps, as decompose() expects.
  std::map<int, int> renumbered;
  for (int l : result.labels) {
    if (l >= 0) renumbered.emplace(l, 0);
  }
  int next = 0;
  for (auto& [label, to] : renumbered) to = next++;
  for (int& l : result.labels) {
    if (l >= 0) l = renumbered[l];
  }
  try {
    result.decomposition = decompose(mesh, result.labels);
  } catch (const Error& e) {
    throw Error(std::string("auto decomposition with k = ") + std::to_string(k) +
                " could not be repaired into cylinders (" + e.what() +
                "); try another k or write a labels file");
  }
  return result;
}

} // namespace zipit
