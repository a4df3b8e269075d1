#pragma once
// zipit's shared surface type: a CGAL half-edge mesh with double coordinates.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace zipit {

/// Double coordinates, exact predicates: orientation and collinearity tests never lie.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Point_2 = Kernel::Point_2;
using Vector_3 = Kernel::Vector_3;

/// A triangle mesh. Meshes made by zipit's readers and shapes have contiguous indices
/// (no removed elements), so `v.idx()` and `f.idx()` index arrays of size `number_of_*`.
using Mesh = CGAL::Surface_mesh<Point_3>;
using Vertex = Mesh::Vertex_index;
using Halfedge = Mesh::Halfedge_index;
using Edge = Mesh::Edge_index;
using Face = Mesh::Face_index;

} // namespace zipit
