#pragma once
// The options of SymmetricDirichletSolver (symmetric_dirichlet_solver.hpp), apart from the
// solver so that option holders such as ParamOptions need not include it.
#include <functional>
#include <string>

namespace zipit {

enum class SolverMethod {
  newton, ///< projected Newton: per-triangle Hessians of the symmetric Dirichlet energy made PSD
  slim    ///< SLIM: local-global with reweighted proxy (Rabinovich et al. 2017)
};

/// Reported after every iteration, for progress displays.
struct SolverProgress {
  int iteration;
  double energy; ///< normalized: divided by the total area, 4 for an isometry
};

struct SolverOptions {
  SolverMethod method = SolverMethod::newton;
  /// solve() stops after this many iterations (>= 0), counting those step() made before.
  int max_iterations = 200;
  /// Converged when one iteration lowers the energy by less than this fraction (> 0); see also
  /// decrement_stop.
  double relative_tolerance = 1e-6;
  /// Newton only: conjugate gradient iterations (>= 0) on the exact Hessian per iteration,
  /// preconditioned by the projected Hessian's factorization; 0 is plain projected Newton.
  int exact_hessian_iterations = 5;
  /// Newton only: vertex-by-vertex Newton sweeps, over every vertex before the first iteration
  /// (three times, or until a sweep lowers the energy by less than 1e-3 of it) and over the
  /// vertices with the largest local gradient after each one.
  bool vertex_sweeps = true;
  /// Newton with vertex_sweeps only: in the tail (once an iteration's global step lowers the
  /// energy by less than 1e-3 of it), Newton on the patch of those vertices and their neighbours
  /// instead of that iteration's sweeps, until a patch step lowers the energy by less than
  /// relative_tolerance of it (at most 20 steps).
  bool patch_newton = true;
  /// Newton only: also converged, before an iteration's step, when the exact Hessian's model
  /// predicts the full step lowers the energy by less than half relative_tolerance of it and the
  /// last iteration lowered it by less than 1e-4 of it (the Newton decrement test).
  bool decrement_stop = true;
  /// Called after every iteration; may be empty.
  std::function<void(const SolverProgress&)> progress;

  /// Throws zipit::OptionError naming `<prefix>.max_iterations`, `<prefix>.relative_tolerance` or
  /// `<prefix>.exact_hessian_iterations`.
  void validate(const std::string& prefix = "solver") const;
};

} // namespace zipit
