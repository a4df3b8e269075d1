#pragma once
// How many cylinders a shape asks for: its open boundaries plus the tips of its limbs.
//
// A tip is a maximum of the geodesic distance from the boundaries (or, on a closed surface, from
// the vertex farthest from the centroid, itself a tip) that stands out: its persistence - how
// far it rises above the saddle where its hill meets a higher one - is at least
// `min_prominence` times sqrt(surface area). Ears, legs, a tail and a head are tips; the bumps
// of a noisy surface are not. With boundaries, the highest hill is not counted: it is where the
// boundaries' cells meet (the middle of a tube), so a limb farthest from every boundary is missed.
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

struct ShapeExtremityOptions {
  double min_prominence = 0.15; ///< a tip's persistence over sqrt(surface area)
};

struct ShapeExtremities {
  int boundaries = 0; ///< open boundary loops of the mesh
  int tips = 0;       ///< prominent maxima as above (the source of a closed surface included)
  int cylinders() const { return boundaries + tips > 0 ? boundaries + tips : 1; }
};

/// The peaks of `f` (one value per vertex) over the vertex graph whose persistence is at least
/// `min_persistence`, most persistent first; the highest peak always counts (it never dies).
std::vector<Vertex> prominent_peaks(const Mesh& mesh, const std::vector<double>& f, double min_persistence);

/// Counts the boundaries and tips of a connected surface (of any genus; cut handles first so
/// their loops count as boundaries). Throws zipit::Error for an empty mesh.
ShapeExtremities shape_extremities(const Mesh& mesh, const ShapeExtremityOptions& options = {});

} // namespace zipit
