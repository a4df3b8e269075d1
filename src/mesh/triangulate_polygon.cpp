#include "zipit/mesh/detail/triangulate_polygon.hpp"

#include <iterator>
#include <utility>

#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include "zipit/mesh/error.hpp"

namespace zipit::detail {

using Index = std::size_t;

// Splits a polygon with more than 3 corners into triangles. CGAL's hole filler finds the
// triangulation of the 3D polyline with the best dihedral angles, so non-planar and
// non-convex polygons come out without folds where a plain fan would fold.
std::vector<Triangle> triangulate_polygon(const std::vector<Index>& polygon,
                                          const std::vector<Point_3>& points, Index f) {
  std::vector<Point_3> polyline;
  for (Index v : polygon) polyline.push_back(points[v]);
  std::vector<CGAL::Triple<int, int, int>> patch;
  CGAL::Polygon_mesh_processing::triangulate_hole_polyline(polyline, std::back_inserter(patch));
  if (patch.size() != polygon.size() - 2) {
    throw Error("face " + std::to_string(f) + " (" + std::to_string(polygon.size()) +
                " corners) could not be split into triangles");
  }
  std::vector<Triangle> triangles;
  for (const auto& t : patch) {
    triangles.push_back({polygon[t.first], polygon[t.second], polygon[t.third]});
  }
  // The filler does not promise the polygon's orientation: align with the polygon's first edge.
  auto has_directed_edge = [](const Triangle& t, Index a, Index b) {
    for (int i = 0; i < 3; ++i) {
      if (t[i] == a && t[(i + 1) % 3] == b) return true;
    }
    return false;
  };
  bool same = false;
  for (const Triangle& t : triangles) same = same || has_directed_edge(t, polygon[0], polygon[1]);
  if (!same) {
    for (Triangle& t : triangles) std::swap(t[1], t[2]);
  }
  return triangles;
}

} // namespace zipit::detail
