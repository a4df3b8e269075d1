#pragma once
// Minimizes the symmetric Dirichlet energy of a SymmetricDirichletProblem over its unknowns z,
// flip-free from a flip-free start: projected Newton or SLIM for the direction, then a line
// search that never leaves the flip-free region (paper section 3.2). Newton's direction is
// refined by conjugate gradients on the exact Hessian, and vertex-by-vertex Newton sweeps follow
// each iteration, or in the tail Newton on a patch of vertices (SolverOptions::
// exact_hessian_iterations, vertex_sweeps, patch_newton).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "zipit/param/detail/reduced_hessian.hpp"
#include "zipit/param/solver_options.hpp"
#include "zipit/param/sparse_cholesky.hpp"
#include "zipit/param/symmetric_dirichlet_problem.hpp"

namespace zipit {

/// Why the solver stopped.
enum class SolverStop {
  small_decrease, ///< the last iteration lowered the energy by less than relative_tolerance
  stationary,     ///< the model's gradient in z vanished: nothing moved
  no_descent,     ///< the direction does not descend: a minimum to round-off, nothing moved
  no_decrease,    ///< the line search found no lower energy along the direction, nothing moved
  max_iterations  ///< solve() ran out of iterations (the only stop that is not convergence)
};

/// What one step() did.
struct SolverStep {
  bool moved = false;              ///< z moved to a lower energy: one more iteration
  std::optional<SolverStop> stop;  ///< set when this step converged (never max_iterations)
  double energy = 0;               ///< after the step
  double step_length = 0;          ///< alpha along the direction; 0 when nothing moved
  double flip_free_step = 0;       ///< largest alpha before a triangle flips (+infinity: none
                                   ///< ever does); 0 when no direction was searched
};

struct SolverResult {
  int iterations = 0;                  ///< iterations that moved
  bool converged = false;              ///< any stop but max_iterations
  SolverStop stop = SolverStop::max_iterations;
  double initial_energy = 0, energy = 0;
  std::vector<double> energy_history;  ///< the start's energy first, then one per iteration
};

/// Keeps the problem by reference: it must outlive the solver. The factorization's symbolic
/// analysis is done once and reused by every step.
class SymmetricDirichletSolver {
public:
  /// Throws zipit::OptionError for bad options and zipit::Error for an inconsistent problem or a
  /// start (X = N z + x0) with a flipped or degenerate triangle, where the energy is infinite.
  SymmetricDirichletSolver(const SymmetricDirichletProblem& problem, Eigen::VectorXd z,
                           SolverOptions options = {});
  /// A temporary problem would not outlive the solver.
  SymmetricDirichletSolver(SymmetricDirichletProblem&&, Eigen::VectorXd, SolverOptions = {}) = delete;

  /// One iteration: the method's direction, then the flip-free line search (max step from
  /// det J = 0, Armijo backtracking, then doubling while the energy keeps falling); for Newton
  /// with vertex_sweeps, then the sweeps or, in the tail, Newton on a patch (and before the first
  /// iteration, one sweep over every vertex: the first iteration's decrease includes it).
  SolverStep step();
  /// Steps until a step converges or max_iterations iterations have been made in all.
  SolverResult solve();

  const Eigen::VectorXd& z() const { return z_; }
  const Eigen::VectorXd& uv() const { return X_; } ///< X = N z + x0, kept updated with z
  double energy() const { return energy_; }
  int iterations() const { return iterations_; }
  const std::vector<double>& energy_history() const { return history_; }
  const SymmetricDirichletProblem& problem() const { return problem_; }

private:
  struct LineSearch {
    double alpha, energy, flip_free;
  };
  void assemble_model();
  bool factorize_model();
  LineSearch line_search(const Eigen::VectorXd& dX, double slope) const;
  SolverStep accept(const Eigen::VectorXd& dz, const Eigen::VectorXd& dX, const LineSearch& search);
  SolverStep stay(SolverStop why, double flip_free = 0) const;
  Eigen::VectorXd newton_direction(const Eigen::VectorXd& gz);
  Eigen::VectorXd exact_hessian_times(const Eigen::VectorXd& v) const;
  void build_vertex_map();
  double vertex_energy(std::size_t v, const Eigen::Vector2d& d) const;
  double vertex_step(std::size_t v);
  void sweep_vertices(bool every_vertex, bool tail);
  void patch_newton(std::vector<std::size_t> patch);

  const SymmetricDirichletProblem& problem_;
  SolverOptions options_;
  Eigen::VectorXd z_, X_;
  double energy_ = 0;
  int iterations_ = 0;
  std::vector<double> history_;
  detail::ReducedHessian hessian_;
  SparseCholesky cholesky_;
  bool analyzed_ = false, swept_start_ = false;
  Eigen::VectorXd grad_, model_grad_; ///< in X: the energy's and the model's (SLIM's proxy)
  /// What the projection dropped: triangle t's exact Hessian (in X, area-weighted) is its
  /// projected one minus c c^T, for each (t, c).
  std::vector<std::size_t> clamped_triangles_;
  std::vector<Eigen::Matrix<double, 6, 1>> clamped_vectors_;
  /// For the vertex sweeps: per coordinate of X, the column of z that is it alone (N's row is a
  /// single 1 and no other row uses the column), or -1; the triangles around each vertex.
  std::vector<int> own_column_, vertex_first_, vertex_triangles_;
};

} // namespace zipit
