#include "zipit/mesh/fill_holes.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {

HoleFilling fill_holes(Mesh& mesh, double max_perimeter) {
  if (!(max_perimeter >= 0) || !std::isfinite(max_perimeter)) {
    throw Error("fill_holes: the largest perimeter to fill must be a finite number >= 0, got " + std::to_string(max_perimeter));
  }
  HoleFilling result;
  // Loops first, then filling: a fill adds halfedges but leaves the other loops' halfedges be.
  for (const BoundaryLoop& loop : boundary_loops(mesh)) {
    if (loop.length > max_perimeter) {
      ++result.kept;
      continue;
    }
    std::vector<Face> faces;
    std::vector<Vertex> vertices;
    CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole(mesh, loop.halfedges.front(), std::back_inserter(faces),
                                                                    std::back_inserter(vertices));
    if (faces.empty()) {
      ++result.failed, ++result.kept;
      continue;
    }
    ++result.filled;
    result.faces_added += faces.size();
    result.longest_filled = std::max(result.longest_filled, loop.length);
  }
  return result;
}

} // namespace zipit
