#pragma once
// The symmetric Dirichlet distortion  D = |J|^2 + |J^-1|^2  of a map from a triangle mesh to the
// plane, per triangle and summed with area weights; its gradient, per-triangle Hessians made
// positive semi-definite analytically (Smith et al. 2019 eigensystem), and the largest step along
// a direction before any triangle flips.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

/// Rest shape of the triangles: each triangle's edges in an isometric local 2D frame.
struct RestTriangles {
  std::vector<std::array<Eigen::Index, 3>> corners; ///< uv vertex index of each corner
  std::vector<Eigen::Matrix2d> inverse_edges;       ///< inverse of [p1 - p0, p2 - p0] in the frame
  std::vector<double> area;                         ///< 3D area
  double total_area = 0;
};

/// Rest triangles of `mesh` with corner indices shifted by `vertex_offset` (for stacking meshes).
void append_rest_triangles(const Mesh& mesh, Eigen::Index vertex_offset, RestTriangles& rest);

/// Per-triangle Jacobians of the map given by stacked uv X (x of vertex i at X[2i], y at X[2i+1]).
Eigen::Matrix2d triangle_jacobian(const RestTriangles& rest, std::size_t t, const Eigen::VectorXd& X);

/// Sum of area * D over triangles, divided by the total area (4 for an isometry). Returns
/// +infinity when a triangle is flipped or degenerate.
double symmetric_dirichlet_energy(const RestTriangles& rest, const Eigen::VectorXd& X);

/// Normalized energy of one mesh with per-vertex uv (convenience for comparisons).
double symmetric_dirichlet_energy(const Mesh& mesh, const std::vector<Eigen::Vector2d>& uv);

/// Triangles with det J <= 0.
int flipped_triangles(const RestTriangles& rest, const Eigen::VectorXd& X);

/// Largest alpha in (0, 1] ... such that no triangle flips between X and X + alpha d; +infinity
/// when no triangle ever flips along d. Roots of the quadratic det J(alpha) = 0, with the
/// degenerate (nearly linear) case handled by a tolerance.
double max_flip_free_step(const RestTriangles& rest, const Eigen::VectorXd& X, const Eigen::VectorXd& d);

} // namespace zipit
