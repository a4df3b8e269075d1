#pragma once
// The hand-off from zipit's own parameterization to the later stages: the decomposition's cut
// cylinders and their uv as a checked CylinderAtlas.
#include "zipit/atlas/cylinder_atlas.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/param/parameterization.hpp"

namespace zipit {

/// Chart i is cylinder i's cut mesh (CutCylinder: mesh, surface maps, seam copies, loops) with
/// its uv, l_i and h_i (CylinderParam); its far loop is open for a lone tube. The interfaces
/// follow Decomposition::interfaces (same order, edges paired by interface_edge_copies()), the
/// junctions Decomposition::junctions (each with every cut vertex that is a copy of it). The
/// source is "solver <Parameterization::solver>". `mesh` is the surface both were made from.
/// Throws zipit::Error when the parameterization does not belong to the decomposition or, from
/// make_cylinder_atlas(), names the chart and vertex where it breaks an invariant.
CylinderAtlas cylinder_atlas_from_param(const Mesh& mesh, const Decomposition& decomposition,
                                        const Parameterization& param, const AtlasOptions& options = {});

} // namespace zipit
