#pragma once
// Counting what a surface is: Euler characteristic, boundary loops, components, genus.
#include <cstddef>
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

/// One closed boundary curve: its halfedges (each with no face on its side, in walking order),
/// the vertices they start at, and its length.
struct BoundaryLoop {
  std::vector<Halfedge> halfedges;
  std::vector<Vertex> vertices;
  double length = 0;
};

/// V - E + F.
long euler_characteristic(const Mesh& mesh);

/// Every boundary loop, ordered by its smallest halfedge index (deterministic).
std::vector<BoundaryLoop> boundary_loops(const Mesh& mesh);

/// Number of face-connected components (isolated vertices are not counted).
std::size_t connected_components(const Mesh& mesh);

/// Genus g of a connected orientable surface, from V - E + F = 2 - 2g - b.
/// Throws zipit::Error if the mesh has several components.
int genus(const Mesh& mesh);

struct TopologySummary {
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::size_t components = 0;
  std::size_t boundary_loops = 0;
  long euler_characteristic = 0;
  int genus = 0;   ///< of the whole mesh when connected, else summed over components
  bool closed = false;
};

TopologySummary topology_summary(const Mesh& mesh);

} // namespace zipit
