#pragma once
// Invariants every valid Decomposition must satisfy, checked with Catch2 assertions.
#include <catch2/catch.hpp>

#include <set>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit::test {

inline void require_valid_seam(const Mesh& mesh, const Decomposition& d, const Cylinder& c) {
  REQUIRE(c.seam.size() >= 2);
  std::set<Vertex> open(c.open_loop.vertices.begin(), c.open_loop.vertices.end());
  std::set<Vertex> far(c.far_loop.vertices.begin(), c.far_loop.vertices.end());
  REQUIRE(open.count(c.seam.front()));
  REQUIRE(far.count(c.seam.back()));
  REQUIRE(std::set<Vertex>(c.seam.begin(), c.seam.end()).size() == c.seam.size()); // simple path
  for (std::size_t i = 1; i + 1 < c.seam.size(); ++i) {
    REQUIRE_FALSE(open.count(c.seam[i]));
    REQUIRE_FALSE(far.count(c.seam[i]));
  }
  for (std::size_t i = 0; i + 1 < c.seam.size(); ++i) {
    const Halfedge h = mesh.halfedge(c.seam[i], c.seam[i + 1]);
    REQUIRE(h != Mesh::null_halfedge());
    REQUIRE(d.face_cylinder[mesh.face(h).idx()] == c.label); // inside the cylinder, both sides
    REQUIRE(mesh.face(mesh.opposite(h)) != Mesh::null_face());
    REQUIRE(d.face_cylinder[mesh.face(mesh.opposite(h)).idx()] == c.label);
  }
}

inline void require_valid_cut(const Mesh& mesh, const Cylinder& c) {
  const CutCylinder& cut = c.cut;
  const TopologySummary t = topology_summary(cut.mesh);
  REQUIRE(t.boundary_loops == 1);
  REQUIRE(t.euler_characteristic == 1); // a disk
  REQUIRE(cut.mesh.number_of_faces() == c.faces.size() + 2 * cut.split_edges);
  REQUIRE(cut.surface_face.size() == cut.mesh.number_of_faces());
  REQUIRE(cut.surface_vertex.size() == cut.mesh.number_of_vertices());
  REQUIRE(cut.seam_a.size() == c.seam.size());
  for (std::size_t i = 0; i < c.seam.size(); ++i) {
    REQUIRE(cut.seam_a[i] != cut.seam_b[i]);
    REQUIRE(cut.surface_vertex[cut.seam_a[i].idx()] == c.seam[i]);
    REQUIRE(cut.surface_vertex[cut.seam_b[i].idx()] == c.seam[i]);
  }
  std::size_t added = 0;
  for (Vertex v : cut.mesh.vertices()) {
    if (cut.surface_vertex[v.idx()] == Mesh::null_vertex()) ++added;
    else REQUIRE(cut.mesh.point(v) == mesh.point(cut.surface_vertex[v.idx()]));
  }
  REQUIRE(added == cut.split_edges);
  // No inner edge joins two vertices of the same loop (they would collapse when loops are straight).
  for (const auto* loop : {&cut.open_loop, &cut.far_loop}) {
    std::set<Vertex> on(loop->begin(), loop->end());
    for (Edge e : cut.mesh.edges()) {
      const Halfedge h = cut.mesh.halfedge(e);
      if (!cut.mesh.is_border(e)) REQUIRE_FALSE((on.count(cut.mesh.source(h)) && on.count(cut.mesh.target(h))));
    }
  }
  REQUIRE(cut.open_loop.size() == c.open_loop.vertices.size() + 1);
  REQUIRE(cut.far_loop.size() == c.far_loop.vertices.size() + 1);
  REQUIRE(cut.open_loop.front() == cut.seam_b.front());
  REQUIRE(cut.open_loop.back() == cut.seam_a.front());
  REQUIRE(cut.far_loop.front() == cut.seam_a.back());
  REQUIRE(cut.far_loop.back() == cut.seam_b.back());
  // Consecutive loop vertices are joined by a border edge of the cut mesh.
  for (const auto* loop : {&cut.open_loop, &cut.far_loop}) {
    for (std::size_t i = 0; i + 1 < loop->size(); ++i) {
      const Halfedge h = cut.mesh.halfedge((*loop)[i], (*loop)[i + 1]);
      REQUIRE(h != Mesh::null_halfedge());
      REQUIRE(cut.mesh.is_border(cut.mesh.opposite(h)));
    }
  }
}

/// Every cylinder has its loops, a valid seam and a valid cut; interfaces and adjacency agree.
inline void require_valid_decomposition(const Mesh& mesh, const Decomposition& d) {
  const bool lone = d.cylinders.size() == 1;
  for (const Cylinder& c : d.cylinders) {
    INFO("cylinder " << c.label);
    REQUIRE(c.open_loop.kind == LoopKind::open);
    REQUIRE(c.far_loop.kind == (lone ? LoopKind::open : LoopKind::transition));
    require_valid_seam(mesh, d, c);
    require_valid_cut(mesh, c);
  }
  std::set<Vertex> junctions(d.junctions.begin(), d.junctions.end());
  for (const Interface& i : d.interfaces) {
    REQUIRE(i.cylinder_a < i.cylinder_b);
    for (Halfedge h : i.halfedges) {
      REQUIRE(d.face_cylinder[mesh.face(h).idx()] == i.cylinder_a);
      REQUIRE(d.face_cylinder[mesh.face(mesh.opposite(h)).idx()] == i.cylinder_b);
    }
    if (!i.closed) {
      REQUIRE(junctions.count(i.vertices.front()));
      REQUIRE(junctions.count(i.vertices.back()));
    }
  }
}

} // namespace zipit::test
