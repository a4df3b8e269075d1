#pragma once
// The decomposition of any surface a user brings: cut open along edge cuts (given, or one per
// handle), then split into cylinders by labels or automatically with K picked from the shape.
// A cut's two loops are open loops like any other boundary, so each gets its own cylinder (or,
// for a lone tube, its two ends).
#include <string>
#include <vector>

#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/decompose/edge_cuts.hpp"
#include "zipit/decompose/labels.hpp"
#include "zipit/decompose/shape_extremities.hpp"

namespace zipit {

struct SurfaceDecomposition {
  CutSurface surface;          ///< the input cut open (no cuts: the input itself); faces keep their order
  FaceLabels labels;           ///< per face
  Decomposition decomposition; ///< of surface.mesh
  int k = 0;                   ///< cylinders made
  std::vector<std::string> notes; ///< what was decided on the user's behalf (cuts, K), one line each
};

/// Cuts `mesh` along `cuts` and decomposes the cut surface by `labels` (one per face). Throws
/// zipit::Error naming the cut or the region that is wrong (decompose(), cut_along()).
SurfaceDecomposition decompose_surface(const Mesh& mesh, const FaceLabels& labels,
                                       const std::vector<EdgeCut>& cuts = {});

struct AutoSurfaceOptions {
  /// Cylinders; 0 picks them from the shape (shape_extremities()). Raised, with a note, to the
  /// open boundaries' count when smaller (a lone tube, k = 1 with two boundaries, stays).
  int k = 0;
  int max_k = 1000;                 ///< upper bound on a k picked from the shape
  HandleCutOptions handles;
  ShapeExtremityOptions extremities;
  AutoDecomposeOptions decompose;
};

/// Cuts every handle of a surface of genus > 0 (find_handle_cuts()), then auto_decompose()s
/// the cut surface. Throws zipit::Error as those do.
SurfaceDecomposition auto_decompose_surface(const Mesh& mesh, const AutoSurfaceOptions& options = {});

} // namespace zipit
