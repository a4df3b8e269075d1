#pragma once
// A symmetric Dirichlet minimization over an affine subspace of the stacked uv: the unknowns z
// give X = N z + x0. The seamless-cylinder parameterization is one (N from the constraints'
// elimination, x0 = 0); a free-boundary disk with one vertex and one coordinate pinned is another.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "zipit/param/symmetric_dirichlet.hpp"

namespace zipit {

struct SymmetricDirichletProblem {
  RestTriangles rest;            ///< the triangles, corners indexing the vertices of X
  Eigen::SparseMatrix<double> N; ///< #X by #z, full column rank, #X = 2 * #vertices
  Eigen::VectorXd x0;            ///< #X offset, or empty for zero

  Eigen::Index unknowns() const { return N.cols(); }
  /// X = N z + x0 (stacked uv: x of vertex i at X[2i], y at X[2i+1]).
  Eigen::VectorXd uv(const Eigen::VectorXd& z) const;
  /// Throws zipit::Error when the sizes disagree, a corner lies outside X or there is no triangle.
  void validate() const;
};

/// The problem in which the coordinates `fixed` of X keep their values in X and every other
/// coordinate is an unknown: N selects the free coordinates in increasing order and x0 holds the
/// fixed ones. For such an N the start is z = N^T X (it picks X's free entries).
SymmetricDirichletProblem problem_with_fixed_coordinates(RestTriangles rest, const Eigen::VectorXd& X,
                                                         const std::vector<Eigen::Index>& fixed);

} // namespace zipit
