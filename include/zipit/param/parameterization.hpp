#pragma once
// Stage 4 (paper section 3.2): a seamless, flip-free, low-distortion parameterization of every
// cylinder, each mapped to a strip of width l (the seam translation) and height h.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/param/constraints.hpp"
#include "zipit/param/initial_parameterization.hpp"
#include "zipit/param/solver_options.hpp"

namespace zipit {

using ParamSolver = SolverMethod;
using ParamProgress = SolverProgress;

struct ParamOptions {
  ParamSolver solver = ParamSolver::newton;
  int max_iterations = 200;
  /// Stop when the energy decreases by less than this fraction in one iteration, or (Newton)
  /// when the Newton model predicts the next one would lower it by less than half of it.
  double relative_tolerance = 1e-6;
  /// Called after every iteration; may be empty.
  std::function<void(const ParamProgress&)> progress;

  /// Throws zipit::OptionError naming param.max_iterations (< 0) or param.relative_tolerance
  /// (not positive).
  void validate() const;
  /// The optimizer's options (these fields, unvalidated).
  SolverOptions solver_options() const;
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

/// The whole stage: constraints, elimination, initialization, optimization. Throws zipit::Error
/// naming the cylinder and a mesh face when the start is not flip-free: that happens (in double
/// precision) only where a long strip of a cylinder, a face or two wide, has every corner on one
/// of its loops, which squeezes it flat against that loop's straight line; auto_decompose()
/// leaves no such strips.
Parameterization parameterize(const Mesh& mesh, const Decomposition& decomposition,
                              const ParamOptions& options = {});

} // namespace zipit
