#pragma once
// Assembly of the reduced Hessian N^T H N from per-triangle 6x6 blocks, for the solvers.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "zipit/param/symmetric_dirichlet.hpp"

namespace zipit::detail {

/// The lower triangle of N^T H N with a fixed pattern and a precomputed map from each
/// triangle's local 6x6 entries to its values, so every assembly only adds numbers. Keeps
/// references to `rest` (N is copied).
class ReducedHessian {
public:
  using Local = Eigen::Matrix<double, 6, 6>; ///< variables x0 y0 x1 y1 x2 y2 of one triangle

  ReducedHessian(const RestTriangles& rest, const Eigen::SparseMatrix<double>& N);

  /// Zeroes the values, keeping the pattern: call before each assembly.
  void clear();
  /// Adds triangle t's local Hessian; a triangle whose variables are not all plain free
  /// variables is kept for finish().
  void add(std::size_t t, const Local& local);
  /// Adds the kept triangles' terms, after every add() of this assembly.
  void finish();
  void add_to_diagonal(double mu);
  double mean_diagonal() const;
  const Eigen::SparseMatrix<double>& matrix() const { return H_; }

private:
  struct Extra {
    int triangle, rs, value;
    double factor;
  };
  Eigen::Index var(std::size_t t, int local) const;
  int row_begin(Eigen::Index x) const { return Nr_.outerIndexPtr()[x]; }
  int row_end(Eigen::Index x) const { return Nr_.outerIndexPtr()[x + 1]; }
  bool simple(std::size_t t, int local) const;
  template <class F> void for_each_term(F&& f) const;
  void build_pattern(int n);
  void map_terms();
  int value_index(int row, int col) const;

  const RestTriangles& rest_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> Nr_;
  Eigen::SparseMatrix<double> H_;
  std::vector<std::array<int, 36>> simple_; ///< value index of each local entry, -1: see extra_
  std::vector<Extra> extra_;
  std::vector<int> diagonal_;
  std::vector<int> slot_;     ///< per triangle: its place in extra_locals_, or -1
  std::vector<Local> extra_locals_;
};

} // namespace zipit::detail
