#include "zipit/mesh/topology.hpp"

#include <CGAL/boost/graph/helpers.h>

#include "zipit/mesh/error.hpp"

namespace zipit {

long euler_characteristic(const Mesh& mesh) {
  return long(mesh.number_of_vertices()) - long(mesh.number_of_edges()) +
         long(mesh.number_of_faces());
}

std::vector<BoundaryLoop> boundary_loops(const Mesh& mesh) {
  std::vector<BoundaryLoop> loops;
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  for (Halfedge start : mesh.halfedges()) {
    if (!mesh.is_border(start) || seen[start.idx()]) continue;
    BoundaryLoop loop;
    Halfedge h = start;
    do {
      seen[h.idx()] = true;
      loop.halfedges.push_back(h);
      loop.vertices.push_back(mesh.source(h));
      loop.length += std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)),
                                                      mesh.point(mesh.target(h))));
      h = mesh.next(h);
    } while (h != start);
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::size_t connected_components(const Mesh& mesh) {
  std::vector<int> component(mesh.number_of_faces(), -1);
  std::size_t count = 0;
  std::vector<Face> stack;
  for (Face seed : mesh.faces()) {
    if (component[seed.idx()] >= 0) continue;
    component[seed.idx()] = int(count);
    stack.push_back(seed);
    while (!stack.empty()) {
      Face f = stack.back();
      stack.pop_back();
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        Face n = mesh.face(mesh.opposite(h));
        if (n != Mesh::null_face() && component[n.idx()] < 0) {
          component[n.idx()] = int(count);
          stack.push_back(n);
        }
      }
    }
    ++count;
  }
  return count;
}

namespace {
int genus_from(long euler, std::size_t components, std::size_t loops) {
  // Summed over components: chi = sum (2 - 2 g_i - b_i) = 2c - 2g - b.
  return int((2 * long(components) - long(loops) - euler) / 2);
}
} // namespace

int genus(const Mesh& mesh) {
  const std::size_t components = connected_components(mesh);
  if (components != 1) {
    throw Error("genus is defined for one connected surface; this mesh has " +
                std::to_string(components) + " components");
  }
  return genus_from(euler_characteristic(mesh), 1, boundary_loops(mesh).size());
}

TopologySummary topology_summary(const Mesh& mesh) {
  TopologySummary s;
  s.vertices = mesh.number_of_vertices();
  s.edges = mesh.number_of_edges();
  s.faces = mesh.number_of_faces();
  s.components = connected_components(mesh);
  s.boundary_loops = boundary_loops(mesh).size();
  s.euler_characteristic = euler_characteristic(mesh);
  s.genus = genus_from(s.euler_characteristic, s.components, s.boundary_loops);
  s.closed = s.boundary_loops == 0;
  return s;
}

} // namespace zipit
