#pragma once
// Stage 4 (paper section 3.2): a seamless, flip-free, low-distortion parameterization of every
// cylinder, each mapped to a strip of width l (the seam translation) and height h.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zipit/param/constraints.hpp"
#include "zipit/decompose/decomposition.hpp"

namespace zipit {

enum class ParamSolver {
  newton, ///< projected Newton: per-triangle Hessians of the symmetric Dirichlet energy made PSD
  slim    ///< SLIM: local-global with reweighted proxy (Rabinovich et al. 2017)
};

/// One line per iteration for progress displays.
struct ParamProgress {
  int iteration;
  double energy; ///< normalized: divided by the total area, 4 for an isometry
};

struct ParamOptions {
  ParamSolver solver = ParamSolver::newton;
  int max_iterations = 200;
  /// Stop when the energy decreases by less than this fraction in one iteration.
  double relative_tolerance = 1e-6;
  /// Called after every iteration; may be empty.
  std::function<void(const ParamProgress&)> progress;

  /// Throws zipit::Error for non-positive iteration counts or tolerances.
  void validate() const;
};

struct CylinderParam {
  std::vector<Eigen::Vector2d> uv; ///< per cut-mesh vertex of Cylinder::cut
  double width = 0;                ///< l_i: seam translation, x(seam_a) - x(seam_b)
  double height = 0;               ///< h_i: y of the far loop minus y of the open loop
};

struct Parameterization {
  std::vector<CylinderParam> cylinders; ///< one per decomposition cylinder
  Eigen::VectorXd X;                    ///< stacked uv (see UvLayout)
  UvLayout layout;
  std::string solver;                   ///< "newton" or "slim"
  std::string linear_solver;            ///< "cholmod" or "eigen-simplicial-ldlt"
  int iterations = 0;
  bool converged = false;
  std::vector<double> energy_history;   ///< normalized energy, the initial one first
  double initial_energy = 0, energy = 0;
  int flipped = 0;                      ///< triangles with det J <= 0 (0 by construction)
  double constraint_residual = 0;       ///< max |C X|
  std::size_t constraint_rows = 0, redundant_rows = 0, free_variables = 0;
  double seconds_elimination = 0, seconds_init = 0, seconds_solve = 0;
};

/// Feasible flip-free start: every cylinder on a rectangle by uniform Tutte weights with the seam
/// periodic (orbifold-Tutte style), loops horizontal and transition edges of one common length so
/// Int holds, then scaled uniformly to the best isometric fit (not scaled when a triangle came out
/// degenerate, see parameterize()). Returns the stacked X.
Eigen::VectorXd initial_parameterization(const Decomposition& decomposition, const UvLayout& layout);

/// The whole stage: constraints, elimination, initialization, optimization. Throws zipit::Error
/// naming the cylinder and a mesh face when the start is not flip-free: that happens (in double
/// precision) only where a long strip of a cylinder, a face or two wide, has every corner on one
/// of its loops, which squeezes it flat against that loop's straight line; auto_decompose()
/// leaves no such strips.
Parameterization parameterize(const Mesh& mesh, const Decomposition& decomposition,
                              const ParamOptions& options = {});

} // namespace zipit
