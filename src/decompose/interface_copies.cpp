#include "zipit/decompose/interface_copies.hpp"

#include <algorithm>
#include <cstddef>
#include <unordered_map>

namespace zipit {

namespace {

// Input-mesh halfedge index -> k such that the halfedge runs from cut.far_loop[k] to
// cut.far_loop[k + 1] (the cut far loop starts where the seam ends).
std::unordered_map<std::size_t, std::size_t> far_loop_positions(const Cylinder& c) {
  const auto& loop = c.far_loop;
  const std::size_t m = loop.halfedges.size();
  const std::size_t start =
      std::size_t(std::find(loop.vertices.begin(), loop.vertices.end(), c.seam.back()) - loop.vertices.begin());
  std::unordered_map<std::size_t, std::size_t> position;
  for (std::size_t k = 0; k < m; ++k) position[loop.halfedges[(start + k) % m].idx()] = k;
  return position;
}

} // namespace

std::vector<std::vector<InterfaceEdgeCopies>> interface_edge_copies(const Mesh& mesh, const Decomposition& d) {
  std::vector<std::unordered_map<std::size_t, std::size_t>> position(d.cylinders.size());
  for (const Cylinder& c : d.cylinders) {
    if (c.far_loop.kind == LoopKind::transition) position[std::size_t(c.label)] = far_loop_positions(c);
  }
  std::vector<std::vector<InterfaceEdgeCopies>> copies;
  copies.reserve(d.interfaces.size());
  for (const Interface& arc : d.interfaces) {
    const std::size_t P = std::size_t(arc.cylinder_a), Q = std::size_t(arc.cylinder_b);
    const std::vector<Vertex>& far_p = d.cylinders[P].cut.far_loop;
    const std::vector<Vertex>& far_q = d.cylinders[Q].cut.far_loop;
    std::vector<InterfaceEdgeCopies>& edges = copies.emplace_back();
    for (Halfedge h : arc.halfedges) {
      const std::size_t kp = position[P].at(h.idx());
      // In Q the same edge is walked the other way, from v to u.
      const std::size_t kq = position[Q].at(mesh.opposite(h).idx());
      edges.push_back({{far_p[kp], far_p[kp + 1]}, {far_q[kq + 1], far_q[kq]}});
    }
  }
  return copies;
}

} // namespace zipit
