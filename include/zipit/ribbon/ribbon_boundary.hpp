#pragma once
// The ribbon of a zipit spiral: its boundary cycle and rulings built from the curve (the generic
// triangulation is in ribbon.hpp).
#include "zipit/ribbon/ribbon.hpp"

namespace zipit {

struct Decomposition;
struct Parameterization;
struct Spiral;

/// The ribbon's boundary for a spiral: the left side of the curve from its start to its end
/// (taking the open loop's arc at each Fermat turn), the open loop at the end all round, the
/// right side back (the other arc at each turn), the first open loop all round; the spiral's
/// rulings as chords.
RibbonBoundary ribbon_boundary(const Decomposition& decomposition, const Parameterization& param,
                               const Spiral& spiral);

/// ribbon_boundary() then triangulate_ribbon() against `mesh`.
Ribbon make_ribbon(const Mesh& mesh, const Decomposition& decomposition, const Parameterization& param,
                   const Spiral& spiral);

} // namespace zipit
