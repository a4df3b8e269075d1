#pragma once
// How many cylinders a shape asks for: its open boundaries plus the tips of its limbs.
//
// A tip is a maximum of the geodesic distance from the boundaries (or, on a closed surface, from
// the vertex farthest from the centroid, itself a tip) that stands out. Its persistence - how
// far it rises above the saddle where its hill meets a higher one - is measured two ways: against
// the whole shape (at least `min_prominence` times sqrt(surface area)), or against the limb
// itself: at least `min_local_prominence` sqrt(area) and `min_elongation` times the square root
// of the hill's own area (the part of the surface above that saddle, about the limb's length
// times its girth: persistence^2 / hill area is about length over girth), on a hill of at least
// `min_hill_area` of the surface (smaller ones, a cow's horns and ears, hold too few windings of
// a ribbon as wide as the whole shape asks for). Legs, a tail, arms and a head are tips, short
// legs under a long neck and tail and a teddy's stubby limbs included; the bumps of a noisy
// surface and the broad hills of a body are not.
//
// With two or more boundaries, a maximum can also be where the boundaries' cells meet (the
// middle of a tube, the far side of a cut torus): there the distance from the nearest boundary
// alone still rises onwards (towards the other boundary). Those are not tips. With one boundary
// and a single tip, that tip is the far end of one tube (auto_decompose() with k = 1).
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

struct ShapeExtremityOptions {
  double min_prominence = 0.15;      ///< a tip's persistence over sqrt(surface area), alone enough
  double min_local_prominence = 0.05; ///< ... or at least this over sqrt(surface area),
  double min_elongation = 0.5;       ///< and this over sqrt(area of the tip's hill),
  double min_hill_area = 0.01;       ///< with a hill of at least this part of the surface
};

struct ShapeExtremities {
  int boundaries = 0; ///< open boundary loops of the mesh
  int tips = 0;       ///< prominent maxima as above (the source of a closed surface included)
  int cylinders() const { return boundaries + tips > 0 ? boundaries + tips : 1; }
};

/// A peak of a function over the vertex graph: its persistence (HUGE_VAL for the highest) and
/// the area of its hill (the vertices above the saddle where it dies, a third of each face's
/// area per corner; the whole surface for the highest).
struct PersistentPeak {
  Vertex vertex;
  double persistence = 0;
  double hill_area = 0;
};

/// The peaks of `f` (one value per vertex) with persistence at least `min_persistence`, most
/// persistent first; the highest peak always counts (it never dies).
std::vector<PersistentPeak> persistent_peaks(const Mesh& mesh, const std::vector<double>& f, double min_persistence);

/// persistent_peaks()' vertices.
std::vector<Vertex> prominent_peaks(const Mesh& mesh, const std::vector<double>& f, double min_persistence);

/// The tips among the peaks of `d`, the geodesic distance from the boundaries (or from one
/// source vertex), most persistent first. `per_boundary` holds the distance from each boundary
/// loop alone when there are two or more (else empty): a peak from which that of its nearest
/// boundary still climbs by min_local_prominence sqrt(area) is where cells meet, not a tip.
std::vector<Vertex> shape_tips(const Mesh& mesh, const std::vector<double>& d,
                               const std::vector<std::vector<double>>& per_boundary,
                               const ShapeExtremityOptions& options = {});

/// Counts the boundaries and tips of a connected surface (of any genus; cut handles first so
/// their loops count as boundaries). Throws zipit::Error for an empty mesh.
ShapeExtremities shape_extremities(const Mesh& mesh, const ShapeExtremityOptions& options = {});

} // namespace zipit
