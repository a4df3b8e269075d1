#pragma once
// The ribbon of a zipit spiral: its boundary cycle and rulings built from the curve (the generic
// triangulation is in ribbon.hpp).
#include "zipit/atlas/cylinder_atlas.hpp"
#include "zipit/ribbon/ribbon.hpp"

namespace zipit {

struct Spiral;

/// The ribbon's boundary for a spiral made on `atlas`: the left side of the curve from its start
/// to its end (taking the open loop's arc at each Fermat turn), the open loop at the end all
/// round, the right side back (the other arc at each turn), the first open loop all round; the
/// spiral's rulings as chords, plus rulings across the interfaces; the charts' periods and the
/// interfaces' points (RibbonBoundary::shared_points, per pair of charts, in chart_a's vertex
/// order) so fills can be triangulated in uv. Throws zipit::Error for a spiral of fewer than two
/// points.
RibbonBoundary ribbon_boundary(const CylinderAtlas& atlas, const Spiral& spiral);

/// ribbon_boundary() then triangulate_ribbon() against `surface` (the input surface, or any mesh
/// of it: it picks the quads' diagonals).
Ribbon make_ribbon(const Mesh& surface, const CylinderAtlas& atlas, const Spiral& spiral);

} // namespace zipit
