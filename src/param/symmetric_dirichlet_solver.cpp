#include "zipit/param/symmetric_dirichlet_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/SparseCholesky>

#include "zipit/mesh/error.hpp"
#include "zipit/param/detail/symmetric_dirichlet_kernel.hpp"

namespace zipit {

namespace {

// Line search constants: stay this fraction short of the first flip, accept a step when it
// lowers the energy by this fraction of the linear model (Armijo), give up below this step.
constexpr double flip_margin = 0.9, armijo = 1e-4, smallest_step = 1e-14;
// The model's gradient in z below which nothing is left to do.
constexpr double stationary_gradient = 1e-14;
// Conjugate gradients on the exact Hessian stop when the preconditioned residual has fallen by
// this factor. The vertex sweeps after an iteration visit this many vertices (those with the
// largest predicted local decrease), this many times.
constexpr double cg_tolerance = 1e-2;
constexpr std::size_t swept_vertices = 500;
constexpr int sweeps_per_iteration = 5, sweeps_at_start = 3;
// The start's sweeps over every vertex stop after one that lowers the energy by less than this
// fraction of it.
constexpr double start_sweep_gain = 1e-3;
// Newton on a patch replaces an iteration's sweeps once the global step lowers the energy by
// less than this fraction of it (the tail: camel has minima within 1e-4 of each other, and a
// patch in every iteration changed which one it reached, higher or lower); the patch grows from
// at most this fraction of the vertices (and at most swept_vertices) by one ring, and makes at
// most this many steps.
constexpr double patch_tail = 1e-3, patch_seed_fraction = 0.03;
constexpr int patch_steps = 20;
// The Newton decrement test (SolverOptions::decrement_stop): converged, without taking the step,
// when the exact model promises the full step less than this fraction of relative_tolerance and
// the last iteration lowered the energy by less than decrement_guard of it (Newton's regime).
constexpr double decrement_fraction = 0.5, decrement_guard = 1e-4;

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

// Preconditioned conjugate gradients on the exact Newton system H x = -g from x = 0, where
// `solve` applies the projected Hessian's factorization and `times` the exact Hessian; pn =
// solve(-g), the projected Newton direction. Stops at a small residual, after `iterations` or on
// negative curvature, keeping the last iterate (pn if there is none). See newton_direction.
template <class Solve, class Times>
Eigen::VectorXd exact_newton_cg(const Eigen::VectorXd& g, const Eigen::VectorXd& pn, int iterations,
                                const Solve& solve, const Times& times) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(g.size()), r = -g, y = pn, p = pn;
  double ry = r.dot(y);
  const double ry0 = ry;
  for (int k = 0; k < iterations; ++k) {
    const Eigen::VectorXd Ap = times(p);
    const double pAp = p.dot(Ap);
    if (!(pAp > 0)) break;
    const double a = ry / pAp;
    x += a * p;
    r -= a * Ap;
    if (k + 1 == iterations) break;
    y = solve(r);
    const double ry_next = r.dot(y);
    if (!(ry_next >= cg_tolerance * cg_tolerance * ry0)) break;
    p = y + (ry_next / ry) * p;
    ry = ry_next;
  }
  return x.squaredNorm() > 0 ? x : pn;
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
  clamped_triangles_.clear();
  clamped_vectors_.clear();
  const double inv_area = 1.0 / rest.total_area;
  for (std::size_t t = 0; t < rest.area.size(); ++t) {
    const Eigen::Matrix2d J = triangle_jacobian(rest, t, X_);
    const Eigen::Matrix<double, 4, 6> B = detail::jacobian_derivative(rest.inverse_edges[t]);
    Eigen::Vector4d g;
    Eigen::Matrix4d h;
    std::pair<double, Eigen::Vector4d> clamped;
    detail::symmetric_dirichlet_derivatives(J, true, g, h, &clamped);
    const double w = rest.area[t] * inv_area;
    if (newton && clamped.first < 0) {
      clamped_triangles_.push_back(t);
      clamped_vectors_.push_back(std::sqrt(-w * clamped.first) * (B.transpose() * clamped.second));
    }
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

// The exact Hessian times v, in z: the factorized matrix (projected, with its small shift)
// minus the rank-one terms the projection dropped.
Eigen::VectorXd SymmetricDirichletSolver::exact_hessian_times(const Eigen::VectorXd& v) const {
  Eigen::VectorXd y = hessian_.matrix().selfadjointView<Eigen::Lower>() * v;
  if (clamped_triangles_.empty()) return y;
  const Eigen::VectorXd u = problem_.N * v;
  Eigen::VectorXd yx = Eigen::VectorXd::Zero(u.size());
  for (std::size_t k = 0; k < clamped_triangles_.size(); ++k) {
    const auto& corners = problem_.rest.corners[clamped_triangles_[k]];
    const Eigen::Matrix<double, 6, 1>& c = clamped_vectors_[k];
    double s = 0;
    for (int i = 0; i < 3; ++i) s += c.segment<2>(2 * i).dot(u.segment<2>(2 * corners[std::size_t(i)]));
    for (int i = 0; i < 3; ++i) yx.segment<2>(2 * corners[std::size_t(i)]) -= s * c.segment<2>(2 * i);
  }
  y += problem_.N.transpose() * yx;
  return y;
}

// Projected Newton converges linearly where the exact Hessian is indefinite (compressed
// triangles, whose rotation mode the projection drops): camel took 65 iterations, 50 of them
// each lowering the energy by 1e-5..1e-4 of it. So the direction is refined by preconditioned
// conjugate gradients on the exact Newton system H dz = -g, the factorized projected Hessian as
// preconditioner, from dz = 0: the first iterate is the projected Newton direction scaled to the
// exact model's minimum along it, each further one lowers the exact model. Stops at a small
// residual, after exact_hessian_iterations, or on negative curvature, keeping the last iterate
// (the projected Newton direction if that is the first). Each iteration costs one solve with the
// factorization already made, no new one.
Eigen::VectorXd SymmetricDirichletSolver::newton_direction(const Eigen::VectorXd& gz) {
  const Eigen::VectorXd pn = cholesky_.solve(-gz);
  if (options_.exact_hessian_iterations == 0) return pn;
  return exact_newton_cg(
      gz, pn, options_.exact_hessian_iterations, [&](const Eigen::VectorXd& r) { return cholesky_.solve(r); },
      [&](const Eigen::VectorXd& p) { return exact_hessian_times(p); });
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

void SymmetricDirichletSolver::build_vertex_map() {
  const RestTriangles& rest = problem_.rest;
  Eigen::SparseMatrix<double, Eigen::RowMajor> Nr = problem_.N;
  Nr.makeCompressed();
  std::vector<int> uses(std::size_t(Nr.cols()), 0);
  for (Eigen::Index k = 0; k < Nr.nonZeros(); ++k) ++uses[std::size_t(Nr.innerIndexPtr()[k])];
  own_column_.assign(std::size_t(Nr.rows()), -1);
  for (Eigen::Index x = 0; x < Nr.rows(); ++x) {
    const int b = Nr.outerIndexPtr()[x];
    // A coordinate the constraints fix has an empty row (its inner index would be the next
    // row's, or past the end on the last row).
    if (Nr.outerIndexPtr()[x + 1] - b != 1) continue;
    const int column = Nr.innerIndexPtr()[b];
    if (Nr.valuePtr()[b] == 1.0 && uses[std::size_t(column)] == 1) own_column_[std::size_t(x)] = column;
  }
  const std::size_t nv = std::size_t(Nr.rows() / 2);
  vertex_first_.assign(nv + 1, 0);
  for (const auto& corners : rest.corners)
    for (Eigen::Index v : corners) ++vertex_first_[std::size_t(v) + 1];
  for (std::size_t v = 0; v < nv; ++v) vertex_first_[v + 1] += vertex_first_[v];
  vertex_triangles_.resize(std::size_t(vertex_first_.back()));
  std::vector<int> fill(vertex_first_.begin(), vertex_first_.end() - 1);
  for (std::size_t t = 0; t < rest.corners.size(); ++t)
    for (Eigen::Index v : rest.corners[t]) vertex_triangles_[std::size_t(fill[std::size_t(v)]++)] = int(t);
}

// Area times D summed over the triangles around vertex v, with v moved by d; +infinity when one
// of them flips.
double SymmetricDirichletSolver::vertex_energy(std::size_t v, const Eigen::Vector2d& d) const {
  const RestTriangles& rest = problem_.rest;
  double sum = 0;
  for (int k = vertex_first_[v]; k < vertex_first_[v + 1]; ++k) {
    const std::size_t t = std::size_t(vertex_triangles_[std::size_t(k)]);
    const auto& corners = rest.corners[t];
    const Eigen::Matrix2d E = detail::uv_edges(corners, X_) + detail::uv_edges_moved(corners, Eigen::Index(v), d);
    const double e = detail::weighted_symmetric_dirichlet(E * rest.inverse_edges[t], rest.area[t]);
    if (!std::isfinite(e)) return e;
    sum += e;
  }
  return sum;
}

// One Newton step of vertex v alone, in those of its coordinates that are unknowns of their own
// (the constraints' vertices keep their place), flip-free and lowering the energy, as the global
// line search. Returns the decrease of area times D.
double SymmetricDirichletSolver::vertex_step(std::size_t v) {
  const RestTriangles& rest = problem_.rest;
  const int cx = own_column_[2 * v], cy = own_column_[2 * v + 1];
  if (cx < 0 && cy < 0) return 0;
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  for (int k = vertex_first_[v]; k < vertex_first_[v + 1]; ++k) {
    const std::size_t t = std::size_t(vertex_triangles_[std::size_t(k)]);
    int corner = 0;
    while (std::size_t(rest.corners[t][std::size_t(corner)]) != v) ++corner;
    const Eigen::Matrix<double, 4, 2> B =
        detail::jacobian_derivative(rest.inverse_edges[t]).middleCols<2>(2 * corner);
    Eigen::Vector4d gj;
    Eigen::Matrix4d hj;
    detail::symmetric_dirichlet_derivatives(triangle_jacobian(rest, t, X_), true, gj, hj);
    g += rest.area[t] * B.transpose() * gj;
    H += rest.area[t] * B.transpose() * hj * B;
  }
  for (int i = 0; i < 2; ++i) {
    if ((i == 0 ? cx : cy) >= 0) continue;
    g[i] = 0;
    H.row(i).setZero();
    H.col(i).setZero();
    H(i, i) = 1;
  }
  const Eigen::Vector2d d = -H.ldlt().solve(g);
  const double slope = g.dot(d);
  if (!(slope < 0)) return 0;
  double flip_free = std::numeric_limits<double>::infinity();
  for (int k = vertex_first_[v]; k < vertex_first_[v + 1]; ++k) {
    const std::size_t t = std::size_t(vertex_triangles_[std::size_t(k)]);
    const auto& corners = rest.corners[t];
    flip_free = std::min(flip_free, detail::flip_free_step(detail::uv_edges(corners, X_),
                                                           detail::uv_edges_moved(corners, Eigen::Index(v), d)));
  }
  const double e0 = vertex_energy(v, Eigen::Vector2d::Zero());
  double alpha = std::min(1.0, flip_margin * flip_free);
  double e = vertex_energy(v, alpha * d);
  while (e > e0 + armijo * alpha * slope && alpha > smallest_step) {
    alpha *= 0.5;
    e = vertex_energy(v, alpha * d);
  }
  if (!(e < e0)) return 0;
  X_.segment<2>(2 * Eigen::Index(v)) += alpha * d;
  if (cx >= 0) z_[cx] += alpha * d[0];
  if (cy >= 0) z_[cy] += alpha * d[1];
  return e0 - e;
}

// Vertex-by-vertex Newton (Gauss-Seidel over single vertices). Far from the minimum the global
// steps are cut short by the flip-free bound at one or two triangles; near it the slow modes are
// local (a few dozen compressed triangles, where the energy is far from its quadratic model at
// the global step's length). Single vertices relinearize at every move, and are cheap. Before
// the first iteration every vertex is swept; after each, the swept_vertices with the largest
// |g|^2 / tr H of their own coordinates, or in the tail (`tail`) Newton on a patch grown from the
// first of them instead. Moves only lower the energy and flip nothing, and only coordinates that
// are unknowns of their own, so X = N z + x0 still holds.
void SymmetricDirichletSolver::sweep_vertices(bool every_vertex, bool tail) {
  if (vertex_first_.empty()) build_vertex_map();
  const RestTriangles& rest = problem_.rest;
  const std::size_t nv = vertex_first_.size() - 1;
  std::vector<std::size_t> order;
  if (every_vertex) {
    order.resize(nv);
    for (std::size_t v = 0; v < nv; ++v) order[v] = v;
  } else {
    std::vector<Eigen::Vector2d> g(nv, Eigen::Vector2d::Zero());
    std::vector<double> h(nv, 0.0);
    for (std::size_t t = 0; t < rest.area.size(); ++t) {
      const Eigen::Matrix<double, 4, 6> B = detail::jacobian_derivative(rest.inverse_edges[t]);
      Eigen::Vector4d gj;
      Eigen::Matrix4d hj;
      detail::symmetric_dirichlet_derivatives(triangle_jacobian(rest, t, X_), true, gj, hj);
      const Eigen::Matrix<double, 6, 1> gl = rest.area[t] * B.transpose() * gj;
      const Eigen::Matrix<double, 6, 6> hl = rest.area[t] * B.transpose() * hj * B;
      for (int k = 0; k < 3; ++k) {
        const std::size_t v = std::size_t(rest.corners[t][std::size_t(k)]);
        for (int i = 0; i < 2; ++i) {
          if (own_column_[2 * v + std::size_t(i)] < 0) continue;
          g[v][i] += gl[2 * k + i];
          h[v] += hl(2 * k + i, 2 * k + i);
        }
      }
    }
    std::vector<std::pair<double, std::size_t>> score;
    for (std::size_t v = 0; v < nv; ++v) {
      if (h[v] > 0) score.push_back({-g[v].squaredNorm() / h[v], v});
    }
    const std::size_t count = std::min(score.size(), swept_vertices);
    std::partial_sort(score.begin(), score.begin() + std::ptrdiff_t(count), score.end());
    for (std::size_t i = 0; i < count; ++i) order.push_back(score[i].second);
    if (options_.patch_newton && tail) {
      const std::size_t seeds = std::min(order.size(), std::size_t(patch_seed_fraction * double(nv)));
      order.resize(seeds);
      if (!order.empty()) {
        patch_newton(order);
        return;
      }
    }
  }
  const int sweeps = every_vertex ? sweeps_at_start : sweeps_per_iteration;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    double decrease = 0;
    for (std::size_t v : order) decrease += vertex_step(v);
    // Where a sweep over every vertex gains little, the start is locally smooth already and
    // the global steps do the rest (the bumpy tube: 4e-4 of the energy a sweep, where cow,
    // homer, camel, bunny00 and the T gain 2e-2 to 0.25 from the first).
    if (every_vertex && decrease < start_sweep_gain * energy_ * rest.total_area) break;
  }
}

// Newton on a patch: the seeds and their neighbours, in those of their coordinates that are
// unknowns of their own, every other vertex fixed. In the tail the slow mode is local: on camel
// 76-90 % of the squared displacement of its last ten iterations was on 100 vertices, one
// connected cluster, which the global iterations moved down a long valley by 1e-5 of the energy
// each and the vertex sweeps after them did not take down either. The patch's problem is small
// (a few thousand unknowns), so many of its
// steps cost about one global iteration: each is a projected Newton step refined by conjugate
// gradients on the exact Hessian as in newton_direction, with the global line search's rules
// (flip-free, Armijo, doubling). Stops after patch_steps, or after a step lowering the energy by
// less than relative_tolerance of it; moves only lower the energy and flip nothing.
void SymmetricDirichletSolver::patch_newton(std::vector<std::size_t> patch) {
  const RestTriangles& rest = problem_.rest;
  const std::size_t nv = vertex_first_.size() - 1;
  std::vector<char> in_patch(nv, 0), in_triangles(rest.area.size(), 0);
  for (std::size_t v : patch) in_patch[v] = 1;
  const std::size_t seeds = patch.size();
  std::vector<std::size_t> triangles;
  for (std::size_t i = 0; i < seeds; ++i) {
    for (int k = vertex_first_[patch[i]]; k < vertex_first_[patch[i] + 1]; ++k) {
      for (Eigen::Index w : rest.corners[std::size_t(vertex_triangles_[std::size_t(k)])]) {
        if (!in_patch[std::size_t(w)]) {
          in_patch[std::size_t(w)] = 1;
          patch.push_back(std::size_t(w));
        }
      }
    }
  }
  // The patch's unknowns, per coordinate of X (-1: fixed), and every triangle they move.
  std::vector<int> local(2 * nv, -1);
  int n = 0;
  for (std::size_t v : patch) {
    for (std::size_t i = 0; i < 2; ++i) {
      if (own_column_[2 * v + i] >= 0) local[2 * v + i] = n++;
    }
  }
  if (n == 0) return;
  for (std::size_t v : patch) {
    for (int k = vertex_first_[v]; k < vertex_first_[v + 1]; ++k) {
      const std::size_t t = std::size_t(vertex_triangles_[std::size_t(k)]);
      if (!in_triangles[t]) {
        in_triangles[t] = 1;
        triangles.push_back(t);
      }
    }
  }
  auto unknown = [&](std::size_t j, int a) {
    return local[2 * std::size_t(rest.corners[triangles[j]][std::size_t(a / 2)]) + std::size_t(a % 2)];
  };
  // The patch Hessian's pattern (lower triangle) and where each triangle's entries go, built once.
  Eigen::SparseMatrix<double> H(n, n);
  std::vector<int> slots(36 * triangles.size(), -1), diagonal(static_cast<std::size_t>(n), 0);
  {
    std::vector<Eigen::Triplet<double>> pattern;
    for (std::size_t j = 0; j < triangles.size(); ++j) {
      for (int a = 0; a < 6; ++a) {
        for (int b = 0; b < 6; ++b) {
          if (unknown(j, a) >= 0 && unknown(j, b) >= unknown(j, a)) pattern.emplace_back(unknown(j, b), unknown(j, a), 0.0);
        }
      }
    }
    H.setFromTriplets(pattern.begin(), pattern.end());
    H.makeCompressed();
  }
  auto slot = [&](int row, int column) {
    const int* rows = H.innerIndexPtr();
    return int(std::lower_bound(rows + H.outerIndexPtr()[column], rows + H.outerIndexPtr()[column + 1], row) - rows);
  };
  for (int i = 0; i < n; ++i) diagonal[std::size_t(i)] = slot(i, i);
  for (std::size_t j = 0; j < triangles.size(); ++j) {
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < 6; ++b) {
        if (unknown(j, a) >= 0 && unknown(j, b) >= unknown(j, a)) slots[36 * j + std::size_t(6 * a + b)] = slot(unknown(j, b), unknown(j, a));
      }
    }
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.analyzePattern(H);
  // What the projection dropped, as in exact_hessian_times: (triangle's index in `triangles`, c).
  std::vector<std::pair<std::size_t, Eigen::Matrix<double, 6, 1>>> clamped;
  auto exact_times = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd y = H.selfadjointView<Eigen::Lower>() * v;
    for (const auto& [j, c] : clamped) {
      double s = 0;
      for (int a = 0; a < 6; ++a) s += unknown(j, a) >= 0 ? c[a] * v[unknown(j, a)] : 0.0;
      for (int a = 0; a < 6; ++a) {
        if (unknown(j, a) >= 0) y[unknown(j, a)] -= s * c[a];
      }
    }
    return y;
  };
  Eigen::VectorXd g(n), dX = Eigen::VectorXd::Zero(X_.size());
  auto patch_energy = [&](double alpha) { // area times D over the patch's triangles at X + alpha dX
    double sum = 0;
    for (std::size_t t : triangles) {
      const auto& c = rest.corners[t];
      const Eigen::Matrix2d E = detail::uv_edges(c, X_) + alpha * detail::uv_edges(c, dX);
      sum += detail::weighted_symmetric_dirichlet(E * rest.inverse_edges[t], rest.area[t]);
    }
    return sum;
  };
  const double enough = options_.relative_tolerance * energy_ * rest.total_area;
  for (int step = 0; step < patch_steps; ++step) {
    g.setZero();
    std::fill(H.valuePtr(), H.valuePtr() + H.nonZeros(), 0.0);
    clamped.clear();
    for (std::size_t j = 0; j < triangles.size(); ++j) {
      const std::size_t t = triangles[j];
      const Eigen::Matrix<double, 4, 6> B = detail::jacobian_derivative(rest.inverse_edges[t]);
      Eigen::Vector4d gj;
      Eigen::Matrix4d hj;
      std::pair<double, Eigen::Vector4d> dropped;
      detail::symmetric_dirichlet_derivatives(triangle_jacobian(rest, t, X_), true, gj, hj, &dropped);
      if (dropped.first < 0) clamped.push_back({j, std::sqrt(-rest.area[t] * dropped.first) * (B.transpose() * dropped.second)});
      const Eigen::Matrix<double, 6, 1> gl = rest.area[t] * B.transpose() * gj;
      const Eigen::Matrix<double, 6, 6> hl = rest.area[t] * B.transpose() * hj * B;
      for (int a = 0; a < 6; ++a) {
        if (unknown(j, a) < 0) continue;
        g[unknown(j, a)] += gl[a];
        for (int b = 0; b < 6; ++b) {
          const int k = slots[36 * j + std::size_t(6 * a + b)];
          if (k >= 0) H.valuePtr()[k] += hl(b, a);
        }
      }
    }
    // The same tiny shift as factorize_model's first try, for directions the projection leaves flat.
    double trace = 0;
    for (int k : diagonal) trace += H.valuePtr()[k];
    for (int k : diagonal) H.valuePtr()[k] += 1e-10 * trace / n;
    ldlt.factorize(H);
    if (ldlt.info() != Eigen::Success) return;
    const Eigen::VectorXd pn = ldlt.solve(-g);
    const Eigen::VectorXd d =
        options_.exact_hessian_iterations == 0
            ? pn
            : exact_newton_cg(g, pn, options_.exact_hessian_iterations,
                              [&](const Eigen::VectorXd& r) { return Eigen::VectorXd(ldlt.solve(r)); }, exact_times);
    const double slope = g.dot(d);
    if (!(slope < 0)) return;
    for (std::size_t v : patch) {
      for (std::size_t i = 0; i < 2; ++i) {
        if (local[2 * v + i] >= 0) dX[Eigen::Index(2 * v + i)] = d[local[2 * v + i]];
      }
    }
    double flip_free = std::numeric_limits<double>::infinity();
    for (std::size_t t : triangles) {
      const auto& c = rest.corners[t];
      flip_free = std::min(flip_free, detail::flip_free_step(detail::uv_edges(c, X_), detail::uv_edges(c, dX)));
    }
    const double e0 = patch_energy(0);
    double alpha = std::min(1.0, flip_margin * flip_free);
    double e = patch_energy(alpha);
    while (e > e0 + armijo * alpha * slope && alpha > smallest_step) {
      alpha *= 0.5;
      e = patch_energy(alpha);
    }
    while (alpha >= 1.0 && 2 * alpha <= flip_margin * flip_free && alpha < 64) {
      const double longer = patch_energy(2 * alpha);
      if (!(longer < e)) break;
      alpha *= 2;
      e = longer;
    }
    if (!(e < e0)) return;
    for (std::size_t v : patch) {
      for (std::size_t i = 0; i < 2; ++i) {
        const int l = local[2 * v + i];
        if (l < 0) continue;
        X_[Eigen::Index(2 * v + i)] += alpha * d[l];
        z_[own_column_[2 * v + i]] += alpha * d[l];
      }
    }
    if (e0 - e < enough) return;
  }
}

SolverStep SymmetricDirichletSolver::accept(const Eigen::VectorXd& dz, const Eigen::VectorXd& dX,
                                            const LineSearch& search) {
  X_ += search.alpha * dX;
  z_ += search.alpha * dz;
  double energy = search.energy;
  if (options_.method == SolverMethod::newton && options_.vertex_sweeps) {
    sweep_vertices(false, search.energy > energy_ * (1 - patch_tail));
    energy = symmetric_dirichlet_energy(problem_.rest, X_);
  }
  ++iterations_;
  history_.push_back(energy);
  if (options_.progress) options_.progress({iterations_, energy});
  // The start's energy is history_'s first: the sweep before the first iteration counts in it.
  const double before = iterations_ == 1 ? history_.front() : energy_;
  const bool small = (before - energy) < options_.relative_tolerance * before;
  energy_ = energy;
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
  const bool newton = options_.method == SolverMethod::newton;
  bool swept = false; // the start's sweep moved z: this call is an iteration whatever follows
  if (newton && options_.vertex_sweeps && iterations_ == 0 && !swept_start_) {
    sweep_vertices(true, false);
    swept_start_ = true;
    const double energy = symmetric_dirichlet_energy(problem_.rest, X_);
    swept = energy < energy_;
    energy_ = energy;
  }
  auto no_step = [&](SolverStop why, double flip_free = 0) {
    if (!swept) return stay(why, flip_free);
    const Eigen::VectorXd zero_z = Eigen::VectorXd::Zero(z_.size()), zero_X = Eigen::VectorXd::Zero(X_.size());
    return accept(zero_z, zero_X, {0.0, energy_, flip_free});
  };
  assemble_model();
  const Eigen::VectorXd gz = problem_.N.transpose() * (newton ? grad_ : model_grad_);
  if (gz.norm() < stationary_gradient) return no_step(SolverStop::stationary);
  if (!factorize_model()) throw std::runtime_error("symmetric Dirichlet solver: Hessian factorization failed");
  const Eigen::VectorXd dz = newton ? newton_direction(gz) : cholesky_.solve(-gz);
  const Eigen::VectorXd dX = problem_.N * dz;
  const double slope = grad_.dot(dX);
  if (!(slope < 0)) return no_step(SolverStop::no_descent);
  // At the end Newton converges quadratically (bull: 1e-5, 1.1e-6, 3.6e-8 of the energy in its
  // last three iterations), and the decrease test needs one iteration past the point where the
  // model already knew: its predicted decrease was 3.5e-8 there, the actual one 3.3e-8.
  if (newton && options_.decrement_stop && iterations_ > 0 &&
      history_[history_.size() - 2] - energy_ < decrement_guard * energy_) {
    const double predicted = -(gz.dot(dz) + 0.5 * dz.dot(exact_hessian_times(dz)));
    if (predicted < decrement_fraction * options_.relative_tolerance * energy_) return no_step(SolverStop::small_decrease);
  }
  const LineSearch search = line_search(dX, slope);
  if (!(search.energy < energy_)) return no_step(SolverStop::no_decrease, search.flip_free);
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
