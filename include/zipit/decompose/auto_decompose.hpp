#pragma once
// Automatic cylinder decomposition of a genus-0 surface (closed or open).
//
// k extremities are picked by farthest-point sampling on geodesic distance (CGAL's heat method)
// among the shape's tips (then among all vertices), starting from the vertex farthest from the
// centroid; every boundary loop the mesh already has counts as one extremity. A small geodesic hole is punched at each picked extremity and the
// surface is split into geodesic Voronoi cells around the extremities. Cells that are not annuli
// are repaired (stray fragments merged into a neighbour, cells touching themselves at a vertex
// relabelled there, a band-shaped cell - one wrapped around the surface, with two transition
// loops - split between its hole, which keeps the faces nearest to it, and its neighbours) until
// the labelling validates, and the borders are cleaned of one-face-wide teeth and tongues: the
// parameterization lays each transition loop out on a straight line, which squeezes a thin strip
// that has every corner on that loop flat.
#include <vector>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/decompose/shape_extremities.hpp"
#include "zipit/mesh/mesh.hpp"

namespace zipit {

struct AutoDecomposeOptions {
  /// Geodesic radius of each punched hole as a fraction of sqrt(surface area). The hole always
  /// removes at least the faces around one vertex.
  double hole_radius = 0.02;
  /// Extremities are picked farthest first among the tips: first those that stand out as
  /// `tips` says (shape_tips() of the geodesic distance from the first extremity, or from the
  /// boundaries: the tips shape_extremities() counts), then the other peaks of that distance at
  /// least this persistent, over sqrt(surface area) (prominent_peaks()); plain farthest points
  /// only once every tip has a hole.
  double tip_prominence = 0.05;
  ShapeExtremityOptions tips; ///< which tips stand out (auto_decompose_surface() passes its own)
  /// Repair passes before giving up with an error.
  int max_repair_rounds = 64;
};

struct AutoDecomposition {
  std::vector<int> labels;         ///< per face: cylinder 0..k-1, or -1 for the punched holes
  std::vector<Vertex> extremities; ///< the picked vertices, one per punched hole
  int repairs = 0;                 ///< labelling changes the repair passes made
  Decomposition decomposition;     ///< decompose(mesh, labels), already validated
};

/// Splits a genus-0 `mesh` into `k` cylinders (k = 1 gives one tube with two open ends).
/// Throws zipit::Error for surfaces of higher genus (cut_handles() them first, or call
/// auto_decompose_surface()),
/// for k smaller than the number of the mesh's boundary loops, and for k too large for the mesh.
AutoDecomposition auto_decompose(const Mesh& mesh, int k, const AutoDecomposeOptions& options = {});

} // namespace zipit
