#pragma once
// The parameterization's feasible, flip-free start (paper section 3.2): every cylinder laid out
// on a rectangle by Tutte's method with its seam periodic, then fitted to the surface by one
// uniform scale and a shear and vertical stretch per cylinder that keep every constraint.
#include <Eigen/Core>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/param/constraints.hpp"
#include "zipit/param/symmetric_dirichlet.hpp"

namespace zipit {

struct ParamStart {
  Eigen::VectorXd X;  ///< stacked uv (see UvLayout)
  RestTriangles rest; ///< every cylinder's triangles, corners indexing X's vertices
};

/// Per cylinder: uniform Tutte weights on the rectangle [0, l] x [0, h], loops horizontal,
/// transition edges of one common length so Int holds (Floater's mean value weights instead when
/// they give a lower energy), the best shear and vertical stretch; then all scaled uniformly to
/// the best isometric fit (not scaled when a triangle came out degenerate, so the caller can tell
/// which ones; see parameterize()).
ParamStart parameterization_start(const Decomposition& decomposition, const UvLayout& layout);

/// parameterization_start()'s X alone.
Eigen::VectorXd initial_parameterization(const Decomposition& decomposition, const UvLayout& layout);

} // namespace zipit
