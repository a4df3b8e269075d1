#include "zipit/mesh/mesh_build.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <sstream>

#include "zipit/mesh/detail/triangulate_polygon.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {
namespace {

using Index = std::size_t;
using detail::Triangle;
using detail::triangulate_polygon;

std::string describe_face(Index t, const std::vector<Index>& source_polygon,
                          const std::vector<bool>& was_split) {
  std::ostringstream s;
  Index p = source_polygon[t];
  if (was_split[p]) s << "a triangle of face " << p;
  else s << "face " << p;
  return s.str();
}

void check_points(const std::vector<Point_3>& points) {
  for (Index i = 0; i < points.size(); ++i) {
    const Point_3& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      std::ostringstream s;
      s << "vertex " << i << " has a non-finite coordinate (" << p.x() << ", " << p.y() << ", "
        << p.z() << ")";
      throw Error(s.str());
    }
  }
}

// Areas are computed from squared cross products, products of four coordinate differences: far
// beyond these bounds they overflow to infinity or underflow to 0, and every face would read as
// "degenerate". The bounds leave a wide margin (1e120 and 1e-120 stay far from the double range)
// and cover any real model in any unit; the pipeline rescales the mesh to millimetres anyway.
constexpr double largest_coordinate = 1e30, smallest_extent = 1e-30;

void check_coordinate_range(const std::vector<Point_3>& points, const std::vector<std::vector<Index>>& polygons) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& polygon : polygons) {
    for (Index v : polygon) {
      for (int k = 0; k < 3; ++k) {
        const double c = points[v][k];
        if (std::abs(c) > largest_coordinate) {
          std::ostringstream s;
          s << "vertex " << v << " has the coordinate " << c << "; zipit works with coordinates up to "
            << largest_coordinate << " in size: rescale the model (its unit does not matter, zipit scales it "
            << "to the size asked for)";
          throw Error(s.str());
        }
        lo[k] = std::min(lo[k], c);
        hi[k] = std::max(hi[k], c);
      }
    }
  }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (extent < smallest_extent) {
    std::ostringstream s;
    s << "the mesh is only " << extent << " across (the largest side of its bounding box); zipit needs at least "
      << smallest_extent << ": rescale the model (its unit does not matter, zipit scales it to the size asked for)";
    throw Error(s.str());
  }
}

void check_polygon(const std::vector<Index>& polygon, Index f, Index vertex_count) {
  if (polygon.size() < 3) {
    throw Error("face " + std::to_string(f) + " has " + std::to_string(polygon.size()) +
                " corners; a face needs at least 3");
  }
  for (Index v : polygon) {
    if (v >= vertex_count) {
      throw Error("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                  ", but the mesh has only " + std::to_string(vertex_count) + " vertices");
    }
  }
  std::vector<Index> sorted = polygon;
  std::sort(sorted.begin(), sorted.end());
  auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeated != sorted.end()) {
    throw Error("face " + std::to_string(f) + " is degenerate: it uses vertex " +
                std::to_string(*repeated) + " twice");
  }
}

double bounding_diagonal(const std::vector<Point_3>& points, const std::vector<Triangle>& tris) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Triangle& t : tris) {
    for (Index v : t) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], points[v][k]);
        hi[k] = std::max(hi[k], points[v][k]);
      }
    }
  }
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  return std::sqrt(d2);
}

void check_degenerate(const std::vector<Point_3>& points, const std::vector<Triangle>& tris,
                      const std::vector<Index>& source_polygon, const std::vector<bool>& was_split,
                      double tolerance) {
  const double diag = bounding_diagonal(points, tris);
  const double min_area = tolerance * diag * diag;
  for (Index t = 0; t < tris.size(); ++t) {
    const Point_3 &a = points[tris[t][0]], &b = points[tris[t][1]], &c = points[tris[t][2]];
    const double area = 0.5 * std::sqrt(CGAL::cross_product(b - a, c - a).squared_length());
    if (CGAL::collinear(a, b, c) || area <= min_area) {
      std::ostringstream s;
      s << describe_face(t, source_polygon, was_split) << " is degenerate (area " << area
        << ", corners " << tris[t][0] << ", " << tris[t][1] << ", " << tris[t][2]
        << "); remove it or merge its vertices";
      throw Error(s.str());
    }
  }
}

void check_duplicates(const std::vector<Triangle>& tris, const std::vector<Index>& source_polygon,
                      const std::vector<bool>& was_split) {
  std::vector<std::pair<Triangle, Index>> keyed;
  keyed.reserve(tris.size());
  for (Index t = 0; t < tris.size(); ++t) {
    Triangle k = tris[t];
    std::sort(k.begin(), k.end());
    keyed.push_back({k, t});
  }
  std::sort(keyed.begin(), keyed.end());
  for (Index i = 1; i < keyed.size(); ++i) {
    if (keyed[i].first == keyed[i - 1].first) {
      const Triangle& k = keyed[i].first;
      throw Error(describe_face(keyed[i - 1].second, source_polygon, was_split) + " and " +
                  describe_face(keyed[i].second, source_polygon, was_split) +
                  " are duplicates (same corners " + std::to_string(k[0]) + ", " +
                  std::to_string(k[1]) + ", " + std::to_string(k[2]) + "); remove one of them");
    }
  }
}

struct HalfedgeRecord {
  std::uint64_t edge_key; // (min vertex << 32) | max vertex
  Index triangle;
  bool forward; // traversed from the smaller to the larger vertex index
  bool operator<(const HalfedgeRecord& o) const {
    return edge_key != o.edge_key ? edge_key < o.edge_key : triangle < o.triangle;
  }
};

struct Adjacency {
  // neighbour[t][i]: the triangle across edge (t[i], t[i+1]), or npos on a boundary.
  std::vector<std::array<Index, 3>> neighbour;
  // same_direction[t][i]: both triangles traverse that edge the same way (orientation conflict).
  std::vector<std::array<bool, 3>> same_direction;
};
constexpr Index npos = static_cast<Index>(-1);

Adjacency build_adjacency(const std::vector<Triangle>& tris,
                          const std::vector<Index>& source_polygon,
                          const std::vector<bool>& was_split) {
  std::vector<HalfedgeRecord> records;
  records.reserve(3 * tris.size());
  for (Index t = 0; t < tris.size(); ++t) {
    for (int i = 0; i < 3; ++i) {
      Index a = tris[t][i], b = tris[t][(i + 1) % 3];
      Index lo = std::min(a, b), hi = std::max(a, b);
      records.push_back({(std::uint64_t(lo) << 32) | std::uint64_t(hi), t, a < b});
    }
  }
  std::sort(records.begin(), records.end());

  Adjacency adj;
  adj.neighbour.assign(tris.size(), {npos, npos, npos});
  adj.same_direction.assign(tris.size(), {false, false, false});
  auto slot = [&](Index t, std::uint64_t key) {
    for (int i = 0; i < 3; ++i) {
      Index a = tris[t][i], b = tris[t][(i + 1) % 3];
      if (((std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b))) == key) return i;
    }
    return 0;
  };
  for (Index i = 0; i < records.size();) {
    Index j = i;
    while (j < records.size() && records[j].edge_key == records[i].edge_key) ++j;
    const Index count = j - i;
    if (count > 2) {
      std::ostringstream s;
      s << "non-manifold edge (" << (records[i].edge_key >> 32) << ", "
        << (records[i].edge_key & 0xffffffffu) << ") is shared by " << count << " faces (";
      for (Index k = i; k < j; ++k) {
        s << (k > i ? ", " : "") << describe_face(records[k].triangle, source_polygon, was_split);
      }
      s << "); an edge may border at most two faces";
      throw Error(s.str());
    }
    if (count == 2) {
      const HalfedgeRecord &r0 = records[i], &r1 = records[i + 1];
      int s0 = slot(r0.triangle, r0.edge_key), s1 = slot(r1.triangle, r1.edge_key);
      adj.neighbour[r0.triangle][s0] = r1.triangle;
      adj.neighbour[r1.triangle][s1] = r0.triangle;
      adj.same_direction[r0.triangle][s0] = adj.same_direction[r1.triangle][s1] =
          (r0.forward == r1.forward);
    }
    i = j;
  }
  return adj;
}

// Makes neighbouring triangles traverse their shared edge in opposite directions, component by
// component (the lowest triangle of a component keeps its orientation). Returns the component of
// every triangle; `flip` says which triangles to reverse.
std::vector<Index> orient_and_label_components(const std::vector<Triangle>& tris,
                                               const Adjacency& adj, std::vector<bool>& flip,
                                               Index& component_count,
                                               const std::vector<Index>& source_polygon,
                                               const std::vector<bool>& was_split) {
  std::vector<Index> component(tris.size(), npos);
  flip.assign(tris.size(), false);
  component_count = 0;
  std::vector<Index> stack;
  for (Index seed = 0; seed < tris.size(); ++seed) {
    if (component[seed] != npos) continue;
    component[seed] = component_count;
    stack.push_back(seed);
    while (!stack.empty()) {
      Index t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        Index n = adj.neighbour[t][i];
        if (n == npos) continue;
        // Neighbour must be flipped relative to t when both traverse the edge the same way.
        bool want_flip = flip[t] != adj.same_direction[t][i];
        if (component[n] == npos) {
          component[n] = component_count;
          flip[n] = want_flip;
          stack.push_back(n);
        } else if (flip[n] != want_flip) {
          throw Error("the surface is not orientable (like a Moebius strip): no consistent "
                      "orientation exists around " +
                      describe_face(n, source_polygon, was_split) +
                      "; zipit needs an orientable surface");
        }
      }
    }
    ++component_count;
  }
  return component;
}

// A vertex is manifold when its triangles form a single fan (joined through edges at the vertex).
void check_vertex_fans(const std::vector<Triangle>& tris, const Adjacency& adj,
                       Index vertex_count) {
  std::vector<Index> offset(vertex_count + 1, 0);
  for (const Triangle& t : tris) for (Index v : t) ++offset[v + 1];
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  std::vector<Index> corner(offset.back());
  std::vector<Index> fill(offset.begin(), offset.end() - 1);
  for (Index t = 0; t < tris.size(); ++t) for (Index v : tris[t]) corner[fill[v]++] = t;

  std::vector<Index> visited_mark(tris.size(), npos), stack;
  for (Index v = 0; v < vertex_count; ++v) {
    const Index begin = offset[v], end = offset[v + 1];
    if (begin == end) continue;
    // Walk the fan from the first triangle through edges that contain v.
    Index reached = 0;
    stack.assign(1, corner[begin]);
    visited_mark[corner[begin]] = v;
    while (!stack.empty()) {
      Index t = stack.back();
      stack.pop_back();
      ++reached;
      for (int i = 0; i < 3; ++i) {
        bool edge_has_v = tris[t][i] == v || tris[t][(i + 1) % 3] == v;
        Index n = adj.neighbour[t][i];
        if (edge_has_v && n != npos && visited_mark[n] != v) {
          visited_mark[n] = v;
          stack.push_back(n);
        }
      }
    }
    if (reached != end - begin) {
      throw Error("non-manifold vertex " + std::to_string(v) + ": its " +
                  std::to_string(end - begin) +
                  " faces do not form a single fan (the surface touches itself there); "
                  "separate the sheets or remove faces around it");
    }
  }
}

} // namespace

BuiltMesh build_mesh(PolygonSoup soup, const MeshCheckOptions& options) {
  if (soup.polygons.empty()) throw Error("empty mesh: it has no faces");
  if (soup.points.empty()) throw Error("empty mesh: it has no vertices");
  if (soup.points.size() >= (std::size_t(1) << 32)) throw Error("mesh has too many vertices");
  check_points(soup.points);
  for (Index f = 0; f < soup.polygons.size(); ++f) {
    check_polygon(soup.polygons[f], f, soup.points.size());
  }
  check_coordinate_range(soup.points, soup.polygons);

  BuiltMesh result;
  std::vector<Triangle> tris;
  std::vector<Index> source_polygon;
  std::vector<bool> was_split(soup.polygons.size(), false);
  tris.reserve(soup.polygons.size());
  for (Index f = 0; f < soup.polygons.size(); ++f) {
    const auto& polygon = soup.polygons[f];
    if (polygon.size() == 3) {
      tris.push_back({polygon[0], polygon[1], polygon[2]});
      source_polygon.push_back(f);
      continue;
    }
    for (const Triangle& t : triangulate_polygon(polygon, soup.points, f)) {
      tris.push_back(t);
      source_polygon.push_back(f);
    }
    was_split[f] = true;
    ++result.report.triangulated_polygons;
  }

  check_degenerate(soup.points, tris, source_polygon, was_split, options.degenerate_area_tolerance);
  check_duplicates(tris, source_polygon, was_split);
  const Adjacency adj = build_adjacency(tris, source_polygon, was_split);
  check_vertex_fans(tris, adj, soup.points.size());

  std::vector<bool> flip;
  Index component_count = 0;
  const std::vector<Index> component =
      orient_and_label_components(tris, adj, flip, component_count, source_polygon, was_split);
  if (component_count > 1 && !options.allow_several_components) {
    std::vector<Index> sizes(component_count, 0);
    for (Index c : component) ++sizes[c];
    std::ostringstream s;
    s << "the mesh has " << component_count << " connected components (";
    for (Index c = 0; c < std::min<Index>(component_count, 8); ++c) {
      s << (c ? ", " : "") << sizes[c];
    }
    s << (component_count > 8 ? ", ..." : "")
      << " faces); zipit needs one connected surface: remove the extra parts";
    throw Error(s.str());
  }

  // Only now, with every check passed, renumber vertices to drop the unused ones.
  std::vector<Index> new_index(soup.points.size(), npos);
  for (const Triangle& t : tris) for (Index v : t) new_index[v] = 0;
  Mesh& mesh = result.mesh;
  mesh.reserve(soup.points.size(), 3 * tris.size() / 2 + 1, tris.size());
  for (Index v = 0; v < soup.points.size(); ++v) {
    if (new_index[v] == npos) {
      ++result.report.dropped_unused_vertices;
      continue;
    }
    new_index[v] = mesh.add_vertex(soup.points[v]).idx();
  }
  for (Index t = 0; t < tris.size(); ++t) {
    Vertex a(static_cast<Mesh::size_type>(new_index[tris[t][0]]));
    Vertex b(static_cast<Mesh::size_type>(new_index[tris[t][1]]));
    Vertex c(static_cast<Mesh::size_type>(new_index[tris[t][2]]));
    if (flip[t]) {
      std::swap(b, c);
      ++result.report.reoriented_faces;
    }
    if (mesh.add_face(a, b, c) == Mesh::null_face()) {
      throw std::logic_error("build_mesh: CGAL refused " +
                             describe_face(t, source_polygon, was_split) +
                             " after validation passed");
    }
  }

  BuildReport& report = result.report;
  report.notes = std::move(soup.notes);
  if (report.triangulated_polygons) {
    report.notes.push_back("split " + std::to_string(report.triangulated_polygons) +
                           " faces with more than 3 corners into triangles");
  }
  if (report.reoriented_faces) {
    report.notes.push_back("flipped " + std::to_string(report.reoriented_faces) +
                           " faces to make the orientation consistent");
  }
  if (report.dropped_unused_vertices) {
    report.notes.push_back("dropped " + std::to_string(report.dropped_unused_vertices) +
                           " vertices that no face uses");
  }
  return result;
}

} // namespace zipit
