#pragma once
// A sparse Cholesky factorization for repeated solves with one sparsity pattern: the symbolic
// analysis once, then a numeric factorization per matrix. CHOLMOD's supernodal LLT when zipit
// was built with SuiteSparse, otherwise Eigen's SimplicialLDLT; backend() says which.
#include <memory>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace zipit {

/// Factorizes symmetric matrices given by their lower triangle (entries above the diagonal are
/// ignored). Calls into SuiteSparse are serialized process-wide, so solvers on several threads
/// are safe (Debian's serial OpenBLAS below CHOLMOD is not reentrant).
class SparseCholesky {
public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  /// "cholmod" or "eigen-simplicial-ldlt".
  static const char* backend();

  /// Symbolic analysis (fill-reducing ordering) of A's pattern; once per pattern.
  void analyze(const Eigen::SparseMatrix<double>& A);
  /// Numeric factorization of A, whose pattern was analyzed. False when it failed: A not
  /// positive definite (CHOLMOD) or singular (Eigen's LDLT, which accepts indefinite A).
  bool factorize(const Eigen::SparseMatrix<double>& A);
  /// x with A x = b for the last factorized A (b: A.rows() entries).
  Eigen::VectorXd solve(const Eigen::VectorXd& b);

private:
  struct Factorization;
  std::unique_ptr<Factorization> factorization_;
};

} // namespace zipit
