#pragma once
// Where the zipped shape stays open: every cylinder's open loop described for a maker.
//
// Each cylinder's spiral turns at its open loop, so the zipped ribbon leaves that loop uncovered.
// An automatic decomposition punches these holes at the shape's tips; a mesh's own boundary or a
// handle cut can serve instead. The report lists them so a maker knows, before cutting, where the
// finished piece has openings and how large they are.
#include <cstddef>
#include <vector>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/mesh.hpp"

namespace zipit {

struct OpenLoopSummary {
  int cylinder = 0;
  /// true: faces were removed inside the loop (a hole punched by the decomposition or a labels
  /// file's -1 faces); false: the loop is a boundary of the surface itself (an open end, a cut).
  bool punched = false;
  std::size_t removed_faces = 0; ///< faces of the hole inside the loop (0 when not punched)
  Point_3 centre;                ///< the loop's centroid, weighted by edge length
  double perimeter = 0;          ///< the loop's length
  double diameter = 0;           ///< the largest distance between two of its vertices
  std::vector<Point_3> points;   ///< the loop's vertices, in order
};

/// The open loops of `decomposition` (built on `mesh`), in cylinder order; a lone tube gives two.
std::vector<OpenLoopSummary> open_loops(const Mesh& mesh, const Decomposition& decomposition);

} // namespace zipit
