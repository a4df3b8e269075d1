#pragma once
// Building the ribbon's and the flat pieces' meshes from triangles in a fixed order, and the
// shape both must have: a disk whose vertices all lie on its boundary.
#include <array>
#include <vector>

#include <CGAL/boost/graph/iterator.h>

#include "zipit/mesh/mesh.hpp"

namespace zipit::detail {

/// Adds `triangles` (corner indices into the mesh's vertices) to `mesh` in their order, so face
/// k is triangle k and vertices_around_face(halfedge(face k)) lists its corners as given.
/// False, with the mesh part-built, when an index is out of range or a triangle cannot be added
/// (it would make an edge or vertex non-manifold or flip the orientation).
inline bool add_triangles(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles) {
  const auto n = long(mesh.number_of_vertices());
  for (const auto& t : triangles) {
    for (int c : t) {
      if (c < 0 || c >= n) return false;
    }
    if (mesh.add_face(Vertex(Mesh::size_type(t[0])), Vertex(Mesh::size_type(t[1])), Vertex(Mesh::size_type(t[2]))) ==
        Mesh::null_face()) {
      return false;
    }
  }
  return true;
}

/// Whether `mesh` is a triangulated polygon: one boundary loop passing once through every
/// vertex and #V - 2 faces (so no interior vertex, and its dual graph is a tree).
inline bool is_boundary_only_disk(const Mesh& mesh) {
  const std::size_t n = mesh.number_of_vertices();
  if (n < 3 || mesh.number_of_faces() != n - 2) return false;
  Halfedge start;
  for (Halfedge h : mesh.halfedges()) {
    if (mesh.is_border(h)) {
      start = h;
      break;
    }
  }
  if (start == Halfedge()) return false;
  std::vector<char> seen(n, 0);
  std::size_t length = 0;
  for (Halfedge h : CGAL::halfedges_around_face(start, mesh)) {
    if (seen[mesh.target(h).idx()]++) return false;
    ++length;
  }
  return length == n;
}

/// The corners of a face built by add_triangles(), in the order they were given.
inline std::array<Vertex, 3> corners(const Mesh& mesh, Face f) {
  const Halfedge h = mesh.halfedge(f);
  return {mesh.target(h), mesh.target(mesh.next(h)), mesh.source(h)};
}

/// The halfedge from corners(f)[0] to corners(f)[1]; next() walks on to the other two edges.
inline Halfedge first_halfedge(const Mesh& mesh, Face f) { return mesh.next(mesh.halfedge(f)); }

} // namespace zipit::detail
