#pragma once
// The two copies of an interface: where its edges lie in the cut meshes of the two cylinders it
// joins. The Int constraints (paper eq. 4) and the hand-off to the later stages both pair them
// this way, so it is done in one place.
#include <array>
#include <vector>

#include "zipit/decompose/decomposition.hpp"

namespace zipit {

/// One edge of an interface in both cut meshes. In cylinder_a's cut mesh it runs a[0] -> a[1],
/// a step of that cylinder's far loop; b[0] and b[1] are the copies of a[0] and a[1] in
/// cylinder_b's cut mesh, whose far loop walks the edge the other way (b[1] -> b[0]).
struct InterfaceEdgeCopies {
  std::array<Vertex, 2> a, b;
};

/// Per interface of `decomposition` (same order), per halfedge of it (same order): its copies.
/// `mesh` is the surface the decomposition was made from; the cut meshes must have been built.
std::vector<std::vector<InterfaceEdgeCopies>> interface_edge_copies(const Mesh& mesh,
                                                                   const Decomposition& decomposition);

} // namespace zipit
