#pragma once
// Boundaries of labelled face regions, shared by decompose() (which validates them) and
// auto_decompose() (which repairs labellings until they validate). Not part of the public API.
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit::detail {

/// A closed loop of halfedges whose faces carry `region` and whose opposite faces do not,
/// walked with the region on the left (turning inside the region's fan at every vertex).
struct RegionBoundaryLoop {
  int region = 0;
  std::vector<Halfedge> halfedges;
  bool has_open = false;       ///< some halfedge borders a removed face or the mesh border
  bool has_transition = false; ///< some halfedge borders another region
};

/// Every boundary loop of every region (label >= 0), in halfedge-index order of their starts.
std::vector<RegionBoundaryLoop> region_boundary_loops(const Mesh& mesh, const std::vector<int>& labels);

/// Vertices where one region's faces form several fans (the region touches itself there),
/// with that region: pairs (vertex, region), sorted.
std::vector<std::pair<Vertex, int>> region_pinches(const Mesh& mesh, const std::vector<int>& labels);

} // namespace zipit::detail
