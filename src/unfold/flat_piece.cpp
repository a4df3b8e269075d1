#include "zipit/unfold/unfold.hpp"

#include "zipit/mesh/error.hpp"
#include "zipit/ribbon/detail/disk_mesh.hpp"

namespace zipit {

FlatPiece::FlatPiece() : FlatPiece({}, {}, {}, {}) {}

FlatPiece::FlatPiece(const std::vector<Eigen::Vector2d>& positions, const std::vector<Vertex>& ribbon_vertices,
                     const std::vector<std::array<int, 3>>& triangles, const std::vector<Face>& ribbon_faces) {
  if (positions.size() != ribbon_vertices.size() || triangles.size() != ribbon_faces.size()) {
    throw Error("a flat piece needs one ribbon vertex per position and one ribbon face per triangle");
  }
  auto m = std::make_shared<Mesh>();
  ribbon_vertex_ = m->add_property_map<Vertex, Vertex>("v:ribbon_vertex", Vertex()).first;
  ribbon_face_ = m->add_property_map<Face, Face>("f:ribbon_face", Face()).first;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    ribbon_vertex_[m->add_vertex(Point_3(positions[i].x(), positions[i].y(), 0))] = ribbon_vertices[i];
  }
  if (!(positions.empty() && triangles.empty()) &&
      (!detail::add_triangles(*m, triangles) || !detail::is_boundary_only_disk(*m))) {
    throw Error("a flat piece's triangles must form a disk with every vertex on its boundary");
  }
  for (Face f : m->faces()) ribbon_face_[f] = ribbon_faces[f.idx()];
  mesh_ = std::move(m);
}

Eigen::Vector2d FlatPiece::position(Vertex v) const {
  const Point_3& p = mesh_->point(v);
  return {p.x(), p.y()};
}

std::array<Vertex, 3> FlatPiece::corners(Face f) const { return detail::corners(*mesh_, f); }

Vertex FlatPiece::vertex_of(Vertex ribbon_vertex) const {
  for (Vertex v : mesh_->vertices()) {
    if (ribbon_vertex_[v] == ribbon_vertex) return v;
  }
  return Mesh::null_vertex();
}

std::vector<Halfedge> FlatPiece::outline() const {
  const Mesh& m = *mesh_;
  std::vector<Halfedge> out;
  if (m.is_empty()) return out;
  // Vertex 0's edge along the border, piece on its left; then on from each edge's end.
  Halfedge h;
  for (Halfedge g : CGAL::halfedges_around_source(*m.vertices().begin(), m)) {
    if (!m.is_border(g) && m.is_border(m.opposite(g))) h = g;
  }
  const Halfedge start = h;
  do {
    out.push_back(h);
    h = m.opposite(m.prev(m.opposite(h)));
  } while (h != start);
  return out;
}

} // namespace zipit
