#include "zipit/decompose/open_loops.hpp"

#include <algorithm>
#include <cmath>

namespace zipit {
namespace {

// The removed faces reachable from the far sides of the loop's halfedges through removed faces.
// Per loop, not shared: both ends of a lone tube can open onto one removed band (the torus).
std::size_t hole_faces(const Mesh& mesh, const Decomposition& d, const CylinderLoop& loop) {
  std::vector<char> seen(mesh.number_of_faces(), 0);
  std::vector<Face> stack;
  for (Halfedge h : loop.halfedges) {
    const Face f = mesh.face(mesh.opposite(h));
    if (f != Face() && d.face_cylinder[f.idx()] < 0 && !seen[f.idx()]) seen[f.idx()] = 1, stack.push_back(f);
  }
  std::size_t count = 0;
  while (!stack.empty()) {
    const Face f = stack.back();
    stack.pop_back();
    ++count;
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const Face g = mesh.face(mesh.opposite(h));
      if (g != Face() && d.face_cylinder[g.idx()] < 0 && !seen[g.idx()]) seen[g.idx()] = 1, stack.push_back(g);
    }
  }
  return count;
}

OpenLoopSummary summarize(const Mesh& mesh, const Decomposition& d, int cylinder, const CylinderLoop& loop) {
  OpenLoopSummary s;
  s.cylinder = cylinder;
  s.removed_faces = hole_faces(mesh, d, loop);
  s.punched = s.removed_faces > 0;
  Vector_3 weighted(0, 0, 0);
  const std::size_t n = loop.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point_3& a = mesh.point(loop.vertices[i]);
    const Point_3& b = mesh.point(loop.vertices[(i + 1) % n]);
    const double l = std::sqrt(CGAL::squared_distance(a, b));
    s.perimeter += l;
    weighted = weighted + l * 0.5 * ((a - CGAL::ORIGIN) + (b - CGAL::ORIGIN));
    s.points.push_back(a);
  }
  s.centre = s.perimeter > 0 ? CGAL::ORIGIN + weighted / s.perimeter
                             : (n ? mesh.point(loop.vertices.front()) : CGAL::ORIGIN);
  double widest = 0; // loops are short (a hole's rim): all pairs are cheap
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) widest = std::max(widest, CGAL::squared_distance(s.points[i], s.points[j]));
  }
  s.diameter = std::sqrt(widest);
  return s;
}

} // namespace

std::vector<OpenLoopSummary> open_loops(const Mesh& mesh, const Decomposition& decomposition) {
  std::vector<OpenLoopSummary> out;
  for (const Cylinder& c : decomposition.cylinders) {
    out.push_back(summarize(mesh, decomposition, c.label, c.open_loop));
    if (c.far_loop.kind == LoopKind::open) out.push_back(summarize(mesh, decomposition, c.label, c.far_loop));
  }
  return out;
}

} // namespace zipit
