#include "zipit/param/symmetric_dirichlet_solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "zipit/mesh/error.hpp"
#include "zipit/param/detail/symmetric_dirichlet_kernel.hpp"

namespace zipit {

namespace {

// Line search constants: stay this fraction short of the first flip, accept a step when it
// lowers the energy by this fraction of the linear model (Armijo), give up below this step.
constexpr double flip_margin = 0.9, armijo = 1e-4, smallest_step = 1e-14;
// The model's gradient in z below which nothing is left to do.
constexpr double stationary_gradient = 1e-14;

const SymmetricDirichletProblem& checked(const SymmetricDirichletProblem& problem) {
  problem.validate();
  return problem;
}

SolverOptions checked(SolverOptions options) {
  options.validate();
  return options;
}

Eigen::VectorXd checked_start(const SymmetricDirichletProblem& problem, Eigen::VectorXd z) {
  if (z.size() != problem.unknowns()) {
    throw Error("symmetric Dirichlet solver: the start has " + std::to_string(z.size()) + " unknowns, the problem " +
                std::to_string(problem.unknowns()));
  }
  return z;
}

// The start's X; the energy is infinite at a flipped or degenerate triangle, so none may be.
Eigen::VectorXd flip_free_start(const SymmetricDirichletProblem& problem, const Eigen::VectorXd& z) {
  Eigen::VectorXd X = problem.uv(z);
  const int flipped = flipped_triangles(problem.rest, X);
  if (flipped > 0) {
    throw Error("symmetric Dirichlet solver: the start has " + std::to_string(flipped) + " of " +
                std::to_string(problem.rest.area.size()) +
                " triangles flipped or degenerate (det J <= 0), where the energy is infinite; start from a "
                "flip-free map, e.g. a Tutte embedding");
  }
  return X;
}

} // namespace

SymmetricDirichletSolver::SymmetricDirichletSolver(const SymmetricDirichletProblem& problem, Eigen::VectorXd z,
                                                   SolverOptions options)
    : problem_(checked(problem)), options_(checked(std::move(options))), z_(checked_start(problem, std::move(z))),
      X_(flip_free_start(problem, z_)), hessian_(problem.rest, problem.N) {
  energy_ = symmetric_dirichlet_energy(problem_.rest, X_);
  history_.push_back(energy_);
  grad_.resize(X_.size());
  model_grad_.resize(X_.size());
}

// The energy's gradient in X and the method's model of it: the projected Newton Hessian (whose
// model gradient is the gradient itself) or SLIM's proxy, per triangle into N^T H N.
void SymmetricDirichletSolver::assemble_model() {
  const RestTriangles& rest = problem_.rest;
  const bool newton = options_.method == SolverMethod::newton;
  grad_.setZero();
  if (!newton) model_grad_.setZero();
  hessian_.clear();
  const double inv_area = 1.0 / rest.total_area;
  for (std::size_t t = 0; t < rest.area.size(); ++t) {
    const Eigen::Matrix2d J = triangle_jacobian(rest, t, X_);
    const Eigen::Matrix<double, 4, 6> B = detail::jacobian_derivative(rest.inverse_edges[t]);
    Eigen::Vector4d g;
    Eigen::Matrix4d h;
    detail::symmetric_dirichlet_derivatives(J, true, g, h);
    const double w = rest.area[t] * inv_area;
    const Eigen::Matrix<double, 6, 1> gl = w * B.transpose() * g;
    Eigen::Matrix<double, 6, 6> hl;
    Eigen::Matrix<double, 6, 1> ml;
    if (!newton) {
      detail::slim_proxy_derivatives(J, g, h);
      ml = w * B.transpose() * g;
    }
    hl = w * B.transpose() * h * B;
    for (int k = 0; k < 3; ++k) {
      grad_.segment<2>(2 * rest.corners[t][std::size_t(k)]) += gl.segment<2>(2 * k);
      if (!newton) model_grad_.segment<2>(2 * rest.corners[t][std::size_t(k)]) += ml.segment<2>(2 * k);
    }
    hessian_.add(t, hl);
  }
  hessian_.finish();
}

// Factorizes the model Hessian with a tiny shift for the directions the projected Hessian may
// leave flat, grown until the factorization succeeds.
bool SymmetricDirichletSolver::factorize_model() {
  const double mu0 = 1e-10 * hessian_.mean_diagonal();
  hessian_.add_to_diagonal(mu0);
  if (!analyzed_) {
    cholesky_.analyze(hessian_.matrix());
    analyzed_ = true;
  }
  double mu = mu0;
  while (!cholesky_.factorize(hessian_.matrix())) {
    hessian_.add_to_diagonal(mu * 99);
    mu *= 100;
    if (mu > 1e6 * hessian_.mean_diagonal()) return false;
  }
  return true;
}

SymmetricDirichletSolver::LineSearch SymmetricDirichletSolver::line_search(const Eigen::VectorXd& dX,
                                                                           double slope) const {
  const RestTriangles& rest = problem_.rest;
  LineSearch s;
  s.flip_free = max_flip_free_step(rest, X_, dX);
  s.alpha = std::min(1.0, flip_margin * s.flip_free);
  s.energy = symmetric_dirichlet_energy(rest, X_ + s.alpha * dX);
  while (s.energy > energy_ + armijo * s.alpha * slope && s.alpha > smallest_step) {
    s.alpha *= 0.5;
    s.energy = symmetric_dirichlet_energy(rest, X_ + s.alpha * dX);
  }
  // Where compressed triangles must grow, the |J^-1|^2 term softens along the step and Newton
  // undershoots (on the T the line minimum lies at 2 to 4 times the full step, iteration after
  // iteration). So after a full step the step is doubled while the energy keeps falling and no
  // triangle flips: T 33k 14 -> 10 iterations, bunny00 27 -> 22.
  while (s.alpha >= 1.0 && 2 * s.alpha <= flip_margin * s.flip_free && s.alpha < 64) {
    const double longer = symmetric_dirichlet_energy(rest, X_ + 2 * s.alpha * dX);
    if (!(longer < s.energy)) break;
    s.alpha *= 2;
    s.energy = longer;
  }
  return s;
}

SolverStep SymmetricDirichletSolver::accept(const Eigen::VectorXd& dz, const Eigen::VectorXd& dX,
                                            const LineSearch& search) {
  X_ += search.alpha * dX;
  z_ += search.alpha * dz;
  ++iterations_;
  history_.push_back(search.energy);
  if (options_.progress) options_.progress({iterations_, search.energy});
  const bool small = (energy_ - search.energy) < options_.relative_tolerance * energy_;
  energy_ = search.energy;
  SolverStep step;
  step.moved = true;
  if (small) step.stop = SolverStop::small_decrease;
  step.energy = energy_;
  step.step_length = search.alpha;
  step.flip_free_step = search.flip_free;
  return step;
}

SolverStep SymmetricDirichletSolver::stay(SolverStop why, double flip_free) const {
  SolverStep step;
  step.stop = why;
  step.energy = energy_;
  step.flip_free_step = flip_free;
  return step;
}

SolverStep SymmetricDirichletSolver::step() {
  assemble_model();
  const Eigen::VectorXd gz = problem_.N.transpose() * (options_.method == SolverMethod::newton ? grad_ : model_grad_);
  if (gz.norm() < stationary_gradient) return stay(SolverStop::stationary);
  if (!factorize_model()) throw std::runtime_error("symmetric Dirichlet solver: Hessian factorization failed");
  const Eigen::VectorXd dz = cholesky_.solve(-gz);
  const Eigen::VectorXd dX = problem_.N * dz;
  const double slope = grad_.dot(dX);
  if (!(slope < 0)) return stay(SolverStop::no_descent);
  const LineSearch search = line_search(dX, slope);
  if (!(search.energy < energy_)) return stay(SolverStop::no_decrease, search.flip_free);
  return accept(dz, dX, search);
}

SolverResult SymmetricDirichletSolver::solve() {
  SolverResult result;
  while (iterations_ < options_.max_iterations) {
    const SolverStep s = step();
    if (s.stop) {
      result.converged = true;
      result.stop = *s.stop;
      break;
    }
  }
  result.iterations = iterations_;
  result.initial_energy = history_.front();
  result.energy = energy_;
  result.energy_history = history_;
  return result;
}

} // namespace zipit
