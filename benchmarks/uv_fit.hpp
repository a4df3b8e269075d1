#pragma once
// Putting another parameterizer's map (CGAL's ARAP) on an equal footing with zipit's before its
// symmetric Dirichlet energy is measured: ARAP fixes neither the orientation nor the scale.
#include <cmath>
#include <cstddef>

#include <Eigen/Dense>

#include "zipit/param/symmetric_dirichlet.hpp"

namespace zipit::bench {

/// Mirrors X in x when most of its triangles are reversed: a mirror image is as good a map.
/// Returns whether it did.
inline bool unmirror(const RestTriangles& rest, Eigen::VectorXd& X) {
  if (!(2 * flipped_triangles(rest, X) > int(rest.area.size()))) return false;
  for (Eigen::Index i = 0; i < X.size(); i += 2) X[i] = -X[i];
  return true;
}

/// The uniform scale s at which X's energy E(s) = s^2 sum A|J|^2 + s^-2 sum A|J^-1|^2 is least:
/// s^4 = sum A|J^-1|^2 / sum A|J|^2 (1 when a sum is empty).
inline double best_uniform_scale(const RestTriangles& rest, const Eigen::VectorXd& X) {
  double a = 0, b = 0;
  for (std::size_t t = 0; t < rest.area.size(); ++t) {
    const Eigen::Matrix2d J = triangle_jacobian(rest, t, X);
    const double det = J.determinant();
    if (det == 0) continue;
    a += rest.area[t] * J.squaredNorm();
    b += rest.area[t] * J.squaredNorm() / (det * det); // |J^-1|^2 = |J|^2 / det^2 for 2x2
  }
  return a > 0 && b > 0 ? std::pow(b / a, 0.25) : 1.0;
}

} // namespace zipit::bench
