#include "zipit/mesh/repair.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>

#include "zipit/mesh/detail/triangulate_polygon.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {
namespace PMP = CGAL::Polygon_mesh_processing;

void RepairOptions::validate() const {
  if (!(sliver_area >= 0 && sliver_area <= 1e-3)) {
    throw OptionError("repair.sliver_area", "must be between 0 and 0.001 (got " + std::to_string(sliver_area) + ")");
  }
}

namespace {

using Index = std::size_t;
using Polygon = std::vector<Index>;

std::string plural(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// What CGAL's soup functions cannot take (they would index out of range, or sort NaNs): refused
// with build_mesh()'s own words.
void check_soup_is_readable(const PolygonSoup& soup) {
  if (soup.polygons.empty()) throw Error("empty mesh: it has no faces");
  if (soup.points.empty()) throw Error("empty mesh: it has no vertices");
  for (Index i = 0; i < soup.points.size(); ++i) {
    const Point_3& p = soup.points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      std::ostringstream s;
      s << "vertex " << i << " has a non-finite coordinate (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
      throw Error(s.str());
    }
  }
  for (Index f = 0; f < soup.polygons.size(); ++f) {
    for (Index v : soup.polygons[f]) {
      if (v >= soup.points.size()) {
        throw Error("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + ", but the mesh has only " +
                    std::to_string(soup.points.size()) + " vertices");
      }
    }
  }
}

// A polygon that visits a corner twice in a row loses the repeat; one that still has fewer than
// three distinct corners, or visits one twice apart (a pinched polygon), has no area and goes.
std::size_t drop_degenerate_polygons(std::vector<Polygon>& polygons) {
  std::size_t dropped = 0;
  std::vector<Polygon> kept;
  kept.reserve(polygons.size());
  for (Polygon& p : polygons) {
    Polygon q;
    for (Index v : p) {
      if (q.empty() || q.back() != v) q.push_back(v);
    }
    while (q.size() > 1 && q.front() == q.back()) q.pop_back();
    Polygon sorted = q;
    std::sort(sorted.begin(), sorted.end());
    if (q.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      ++dropped;
      continue;
    }
    kept.push_back(std::move(q));
  }
  polygons = std::move(kept);
  return dropped;
}

std::size_t triangulate_polygons(PolygonSoup& soup) {
  std::size_t split = 0;
  std::vector<Polygon> triangles;
  triangles.reserve(soup.polygons.size());
  for (Index f = 0; f < soup.polygons.size(); ++f) {
    const Polygon& p = soup.polygons[f];
    if (p.size() == 3) {
      triangles.push_back(p);
      continue;
    }
    for (const detail::Triangle& t : detail::triangulate_polygon(p, soup.points, f)) {
      triangles.push_back({t[0], t[1], t[2]});
    }
    ++split;
  }
  soup.polygons = std::move(triangles);
  return split;
}

// Whether polygon b runs through the same positions as polygon a, the other way round (orienting
// may have replaced a corner by a copy at the same position).
bool is_reversed(const Polygon& a, const Polygon& b, const std::vector<Point_3>& points) {
  if (a.size() != b.size() || a.size() < 3) return false;
  const std::size_t n = a.size();
  for (std::size_t start = 0; start < n; ++start) {
    if (points[b[start]] != points[a[0]]) continue;
    bool all = true;
    for (std::size_t i = 1; i < n && all; ++i) all = points[a[i]] == points[b[(start + n - i) % n]];
    if (all) return true;
  }
  return false;
}

double area(const Mesh& mesh, Face f) {
  const Halfedge h = mesh.halfedge(f);
  const Point_3 &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)),
                &c = mesh.point(mesh.target(mesh.next(h)));
  return 0.5 * std::sqrt(CGAL::cross_product(b - a, c - a).squared_length());
}

double diagonal(const Mesh& mesh) {
  const CGAL::Bbox_3 b = PMP::bbox(mesh);
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::vector<Face> slivers(const Mesh& mesh, double sliver_area) {
  const double d = diagonal(mesh), min_area = sliver_area * d * d;
  std::vector<Face> found;
  for (Face f : mesh.faces()) {
    if (area(mesh, f) <= min_area) found.push_back(f);
  }
  return found;
}

PolygonSoup to_soup(Mesh& mesh, std::vector<std::string> notes) {
  mesh.collect_garbage();
  PolygonSoup soup;
  soup.notes = std::move(notes);
  soup.points.reserve(mesh.number_of_vertices());
  for (Vertex v : mesh.vertices()) soup.points.push_back(mesh.point(v));
  for (Face f : mesh.faces()) {
    Polygon p;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p.push_back(v.idx());
    soup.polygons.push_back(std::move(p));
  }
  return soup;
}

// The number of face-connected components, and their sizes in faces (largest first, at most 8).
std::string component_sizes(Mesh& mesh, std::size_t& count) {
  auto component = mesh.add_property_map<Face, std::size_t>("f:zipit_repair_component", 0).first;
  count = PMP::connected_components(mesh, component);
  std::vector<std::size_t> sizes(count, 0);
  for (Face f : mesh.faces()) ++sizes[component[f]];
  mesh.remove_property_map(component);
  std::sort(sizes.rbegin(), sizes.rend());
  std::ostringstream s;
  for (std::size_t c = 0; c < std::min<std::size_t>(count, 8); ++c) s << (c ? ", " : "") << sizes[c];
  if (count > 8) s << ", ...";
  return s.str();
}

} // namespace

RepairedMesh repair_mesh(PolygonSoup soup, const RepairOptions& options) {
  options.validate();
  check_soup_is_readable(soup);
  std::vector<std::string> repairs;

  // The soup: welded, cleaned, triangulated and oriented.
  const std::size_t welded = PMP::merge_duplicate_points_in_polygon_soup(soup.points, soup.polygons);
  if (welded) repairs.push_back("welded " + plural(welded, "duplicated vertex", "duplicated vertices") + " (same position)");
  const std::size_t degenerate = drop_degenerate_polygons(soup.polygons);
  if (degenerate) {
    repairs.push_back("removed " + plural(degenerate, "degenerate face", "degenerate faces") +
                      " (a corner used twice, or fewer than 3 corners)");
  }
  const std::size_t duplicates = PMP::merge_duplicate_polygons_in_polygon_soup(soup.points, soup.polygons);
  if (duplicates) repairs.push_back("removed " + plural(duplicates, "duplicated face", "duplicated faces"));
  if (soup.polygons.empty()) throw Error("the mesh has no faces left after removing its degenerate and duplicated ones");
  const std::size_t split = triangulate_polygons(soup);
  if (split) soup.notes.push_back("split " + plural(split, "face", "faces") + " with more than 3 corners into triangles");

  const std::vector<Polygon> before = soup.polygons;
  const std::size_t points_before = soup.points.size();
  PMP::orient_polygon_soup(soup.points, soup.polygons);
  std::size_t flipped = 0;
  for (Index f = 0; f < before.size() && f < soup.polygons.size(); ++f) {
    if (is_reversed(before[f], soup.polygons[f], soup.points)) ++flipped;
  }
  const std::size_t duplicated = soup.points.size() - points_before;
  if (duplicated) {
    repairs.push_back("split " + plural(duplicated, "non-manifold vertex", "non-manifold vertices") +
                      " (where sheets touch or more than two faces meet at an edge) into separate copies");
  }
  if (flipped) repairs.push_back("flipped " + plural(flipped, "face", "faces") + " to make the orientation consistent");

  // The mesh: exact and almost degenerate faces collapsed or flipped away, small parts dropped.
  if (!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons)) {
    throw Error("the faces could not be joined into a manifold surface even after orienting them; "
                "check the mesh in a mesh editor");
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  const std::size_t faces_before = mesh.number_of_faces();
  std::size_t flat = 0; // a flat face may be flipped away, leaving the count as it was
  for (Face f : mesh.faces()) flat += PMP::is_degenerate_triangle_face(f, mesh);
  if (flat) PMP::remove_degenerate_faces(mesh);
  std::vector<Face> thin = slivers(mesh, options.sliver_area);
  if (!thin.empty()) {
    const double d = diagonal(mesh);
    // Caps (an angle near 180 degrees) are flipped, needles (one edge far shorter than the
    // others) collapsed; both only where the triangle is a sliver by area.
    PMP::experimental::remove_almost_degenerate_faces(thin, mesh, std::cos(179.0 * CGAL_PI / 180.0), 1e3, 1e-4 * d);
    mesh.collect_garbage();
  }
  const std::size_t removed = faces_before - std::min<std::size_t>(faces_before, mesh.number_of_faces());
  if (!thin.empty() || flat || removed) {
    repairs.push_back("removed " + plural(thin.size() + flat, "sliver", "slivers") +
                      " (zero-area faces and zero-length edges; " + std::to_string(faces_before) + " faces -> " +
                      std::to_string(mesh.number_of_faces()) + ")");
  }

  std::size_t components = 0;
  const std::string sizes = component_sizes(mesh, components);
  if (components > 1) {
    if (!options.largest_component) {
      throw OptionError("repair.largest_component",
                        "the mesh has " + std::to_string(components) + " connected components (" + sizes +
                            " faces); zipit needs one connected surface: keep the largest, or remove the extra parts");
    }
    const std::size_t faces = mesh.number_of_faces();
    PMP::keep_largest_connected_components(mesh, 1);
    mesh.collect_garbage();
    repairs.push_back("kept the largest of " + std::to_string(components) + " connected components (" +
                      std::to_string(mesh.number_of_faces()) + " of " + std::to_string(faces) + " faces)");
  }

  // A closed surface faces outwards, so the ribbon's printed side is the outside.
  if (CGAL::is_closed(mesh) && !PMP::is_outward_oriented(mesh)) {
    PMP::reverse_face_orientations(mesh);
    repairs.push_back("turned all faces to point outwards (the surface was oriented inside out)");
  }

  std::vector<std::string> notes = std::move(soup.notes);
  notes.insert(notes.end(), repairs.begin(), repairs.end());
  RepairedMesh result;
  result.built = build_mesh(to_soup(mesh, std::move(notes)));
  result.repairs = std::move(repairs);
  return result;
}

RepairedMesh read_repaired_mesh(const std::filesystem::path& path, const RepairOptions& options) {
  options.validate();
  return repair_mesh(read_polygon_soup(path), options);
}

} // namespace zipit
