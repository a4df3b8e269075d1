#pragma once
// Stage 3 (paper section 3.2, equations 2-4): the seamless-cylinder constraints over the stacked
// uv of all cut cylinders, and their reduction by sparse Gaussian elimination to X = N z.
#include <cstddef>
#include <vector>

#include <Eigen/SparseCore>

#include "zipit/decompose/decomposition.hpp"

namespace zipit {

/// Where each cylinder's cut-mesh vertices sit in the stacked coordinate vector X: cut vertex v
/// of cylinder c has x at X[2 * (offset[c] + v)] and y at X[2 * (offset[c] + v) + 1].
struct UvLayout {
  std::vector<std::size_t> offset; ///< first stacked vertex of each cylinder (size cylinders + 1)
  std::size_t vertex_count() const { return offset.empty() ? 0 : offset.back(); }
  std::size_t x(int cylinder, Vertex v) const { return 2 * (offset[cylinder] + v.idx()); }
  std::size_t y(int cylinder, Vertex v) const { return x(cylinder, v) + 1; }
};
UvLayout uv_layout(const Decomposition& decomposition);

enum class ConstraintKind {
  cyl,  ///< eq. 2: the two seam copies differ by one translation (differential form)
  str,  ///< eq. 3: open and far loops horizontal
  intr, ///< eq. 4: the two copies of an interface related by a rotation by pi
  gauge ///< one vertex per cylinder pinned at the origin (the energy ignores translations)
};

/// One homogeneous row: sum of coefficient * X[index] = 0.
struct ConstraintRow {
  ConstraintKind kind;
  int cylinder;  ///< the cylinder it belongs to (for intr: the first of the two)
  std::vector<std::pair<std::size_t, double>> entries;
};

struct ConstraintSystem {
  UvLayout layout;
  std::vector<ConstraintRow> rows;
  /// C as a sparse matrix (rows x 2 * vertex_count).
  Eigen::SparseMatrix<double> matrix() const;
};

/// All Cyl, Str and Int rows of the decomposition (and the gauge rows), in that order.
ConstraintSystem build_constraints(const Mesh& mesh, const Decomposition& decomposition);

/// The constraints' null space as a sparse basis: X = N z, C N = 0, N of full column rank.
/// Every free variable z_j is one of the original coordinates (X[free_variables[j]] = z_j), so a
/// feasible X gives z by picking those entries.
struct ReducedBasis {
  Eigen::SparseMatrix<double> N;
  std::vector<std::size_t> free_variables;
  std::size_t redundant_rows = 0; ///< rows that other rows already implied
};

/// Sparse Gaussian elimination by substitution: each row is rewritten in the current free
/// variables; a row that vanishes is redundant, otherwise one of its variables (preferring one no
/// other expression uses, so expressions stay short) becomes dependent. No dense step.
ReducedBasis eliminate(const ConstraintSystem& system, double tolerance = 1e-10);

} // namespace zipit
