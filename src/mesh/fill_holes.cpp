#include "zipit/mesh/fill_holes.hpp"

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include "zipit/mesh/error.hpp"

namespace zipit {
namespace {

// One border halfedge per boundary loop, with the loop's length.
struct BorderLoop {
  Halfedge start;
  double length = 0;
};

std::vector<BorderLoop> border_loops(const Mesh& mesh) {
  std::vector<BorderLoop> loops;
  std::vector<char> seen(mesh.number_of_halfedges(), 0);
  for (Halfedge h : mesh.halfedges()) {
    if (!mesh.is_border(h) || seen[h.idx()]) continue;
    BorderLoop loop{h, 0};
    for (Halfedge g : CGAL::halfedges_around_face(h, mesh)) {
      seen[g.idx()] = 1;
      loop.length += std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(g)), mesh.point(mesh.target(g))));
    }
    loops.push_back(loop);
  }
  return loops;
}

} // namespace

HoleFilling fill_holes(Mesh& mesh, double max_perimeter) {
  if (!(max_perimeter >= 0) || !std::isfinite(max_perimeter)) {
    throw Error("fill_holes: the largest perimeter to fill must be a finite number >= 0, got " + std::to_string(max_perimeter));
  }
  HoleFilling result;
  // Loops first, then filling: a fill adds halfedges but leaves the other loops' halfedges be.
  for (const BorderLoop& loop : border_loops(mesh)) {
    if (loop.length > max_perimeter) {
      ++result.kept;
      continue;
    }
    std::vector<Face> faces;
    std::vector<Vertex> vertices;
    CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole(mesh, loop.start, std::back_inserter(faces),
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
