#pragma once
// Per-triangle pieces of the symmetric Dirichlet energy shared by the energy functions and the
// solvers: uv edge matrices, the closed-form 2x2 SVD, gradient and (projected) Hessian with
// respect to J, SLIM's proxy, and the flip-free step of one triangle.
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace zipit::detail {

/// [u1 - u0, u2 - u0] of one triangle, from stacked uv X.
inline Eigen::Matrix2d uv_edges(const std::array<Eigen::Index, 3>& c, const Eigen::VectorXd& X) {
  const Eigen::Vector2d u0 = X.segment<2>(2 * c[0]);
  Eigen::Matrix2d E;
  E.col(0) = X.segment<2>(2 * c[1]) - u0;
  E.col(1) = X.segment<2>(2 * c[2]) - u0;
  return E;
}

/// The change of uv_edges() when vertex v of triangle c moves by d (zero when v is not a corner).
inline Eigen::Matrix2d uv_edges_moved(const std::array<Eigen::Index, 3>& c, Eigen::Index v, const Eigen::Vector2d& d) {
  Eigen::Matrix2d D = Eigen::Matrix2d::Zero();
  for (int i = 1; i < 3; ++i) {
    if (c[std::size_t(i)] == v) D.col(i - 1) += d;
    if (c[0] == v) D.col(i - 1) -= d;
  }
  return D;
}

/// weight D(J), D(J) = |J|^2 + |J^-1|^2 = |J|^2 (1 + 1 / det^2); +infinity for a flipped or
/// degenerate J.
inline double weighted_symmetric_dirichlet(const Eigen::Matrix2d& J, double weight) {
  const double det = J.determinant();
  if (!(det > 0)) return std::numeric_limits<double>::infinity();
  return weight * J.squaredNorm() * (1.0 + 1.0 / (det * det));
}

/// J = U diag(s1, s2) V^T with U, V rotations, s1 >= |s2| (s2 < 0 when det J < 0), kept as
/// the two matrices the derivatives need, without angles: J = q R + r M with R = U V^T (a
/// rotation) and M = U diag(1, -1) V^T (a reflection), q = (s1 + s2) / 2, r = (s1 - s2) / 2.
/// (An earlier form took U and V from atan2, hypot, sin and cos: a third of the kernel's time.)
struct Svd2 {
  Eigen::Matrix2d R, M;
  double s1, s2;
};

inline Svd2 svd2(const Eigen::Matrix2d& J) {
  const double e = 0.5 * (J(0, 0) + J(1, 1)), f = 0.5 * (J(0, 0) - J(1, 1));
  const double g = 0.5 * (J(1, 0) + J(0, 1)), h = 0.5 * (J(1, 0) - J(0, 1));
  const double q = std::sqrt(e * e + h * h), r = std::sqrt(f * f + g * g);
  // R's angle is atan2(h, e) and M = diag(1, -1) R(-atan2(g, f)); at r = 0 (J conformal) any
  // reflection does.
  const double c2 = q > 0 ? e / q : 1, s2 = q > 0 ? h / q : 0;
  const double c1 = r > 0 ? f / r : 1, s1 = r > 0 ? g / r : 0;
  Svd2 s;
  s.R << c2, -s2, s2, c2;
  s.M << c1, s1, s1, -c1;
  s.s1 = q + r;
  s.s2 = q - r;
  return s;
}

/// The smallest positive root of a s^2 + b s + c (c > 0), or +infinity. A nearly vanishing a is
/// treated as the linear case, with a tolerance relative to the other coefficients.
inline double smallest_positive_root(double a, double b, double c) {
  const double inf = std::numeric_limits<double>::infinity();
  if (std::abs(a) <= 1e-12 * (std::abs(b) + std::abs(c))) return b < 0 ? -c / b : inf;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return inf;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double best = inf;
  for (double root : {q / a, q != 0 ? c / q : inf}) {
    if (root > 0) best = std::min(best, root);
  }
  return best;
}

/// The largest s with det(A + s' B) > 0 for all s' in [0, s): where a triangle with uv edges A
/// moved by s B first degenerates (+infinity if never). det(A + s B) = a s^2 + b s + c.
inline double flip_free_step(const Eigen::Matrix2d& A, const Eigen::Matrix2d& B) {
  const double a = B.determinant();
  const double b = A(0, 0) * B(1, 1) + A(1, 1) * B(0, 0) - A(0, 1) * B(1, 0) - A(1, 0) * B(0, 1);
  return smallest_positive_root(a, b, A.determinant());
}

/// Gradient (vec, row-major: J00, J01, J10, J11) and Hessian of D(J) = |J|^2 + |J^-1|^2 for
/// det J > 0, from the analytic eigensystem (Smith et al. 2019, "Analytic eigensystems for
/// isotropic distortion energies"). With `project`, negative eigenvalues are clamped to zero.
/// With `clamped`, its first is the eigenvalue the projection dropped (<= 0; 0 when nothing was
/// clamped or without `project`) and its second that eigenvector: the exact Hessian is
/// hess + first * second * second^T.
inline void symmetric_dirichlet_derivatives(const Eigen::Matrix2d& J, bool project, Eigen::Vector4d& grad,
                                            Eigen::Matrix4d& hess,
                                            std::pair<double, Eigen::Vector4d>* clamped = nullptr) {
  const Svd2 s = svd2(J);
  const double s1 = s.s1, s2 = s.s2;
  const double p1 = 2 * s1 - 2 / (s1 * s1 * s1), p2 = 2 * s2 - 2 / (s2 * s2 * s2);
  auto vec = [](const Eigen::Matrix2d& M) { return Eigen::Vector4d(M(0, 0), M(0, 1), M(1, 0), M(1, 1)); };
  // U diag(a, b) V^T = (a + b) / 2 R + (a - b) / 2 M.
  const Eigen::Matrix2d G = 0.5 * (p1 + p2) * s.R + 0.5 * (p1 - p2) * s.M;
  grad = vec(G);

  // The four modes U X V^T for X = diag(1, 0), diag(0, 1), the twist [0 -1; 1 0] (which commutes
  // with rotations: U X V^T = X R) and the flip [0 1; 1 0] (U X V^T = X diag(1, -1) M).
  Eigen::Matrix2d twist, flip;
  twist << 0, -1, 1, 0;
  flip << 0, 1, 1, 0;
  const Eigen::Matrix2d unflip = Eigen::Vector2d(1, -1).asDiagonal() * s.M;
  const double r = 1 / std::sqrt(2.0);
  const Eigen::Vector4d q[4] = {vec(0.5 * (s.R + s.M)), vec(0.5 * (s.R - s.M)), r * vec(twist * s.R),
                                r * vec(flip * unflip)};
  const double s1_2 = s1 * s1, s2_2 = s2 * s2;
  double lambda[4] = {2 + 6 / (s1_2 * s1_2), 2 + 6 / (s2_2 * s2_2),
                      // rotation mode: (p1 + p2) / (s1 + s2), may be negative
                      2 - 2 * (1 / (s1 * s1 * s1) + 1 / (s2 * s2 * s2)) / (s1 + s2),
                      // shear mode: (p1 - p2) / (s1 - s2) in closed form, finite at s1 = s2
                      2 + 2 * (s1 * s1 + s1 * s2 + s2 * s2) / (s1 * s1 * s1 * s2 * s2 * s2)};
  hess.setZero();
  for (int k = 0; k < 4; ++k) {
    const double l = project ? std::max(lambda[k], 0.0) : lambda[k];
    hess += l * q[k] * q[k].transpose();
  }
  if (clamped) {
    // Only the rotation mode's eigenvalue can be negative (the others are > 2 for det J > 0).
    clamped->first = project ? std::min(lambda[2], 0.0) : 0.0;
    clamped->second = q[2];
  }
}

/// Gradient and Hessian (vec as above) of SLIM's proxy |W (J - R)|^2 (Rabinovich et al. 2017),
/// with R = U V^T and W = U diag(w_i) U^T, w_i^2 = (s_i + 1)(s_i^2 + 1) / s_i^3: the weights for
/// which the proxy's gradient at J is that of D (both are U diag(2 s_i - 2 / s_i^3) V^T).
inline void slim_proxy_derivatives(const Eigen::Matrix2d& J, Eigen::Vector4d& grad, Eigen::Matrix4d& hess) {
  const Svd2 s = svd2(J);
  Eigen::Vector2d wi;
  for (int k = 0; k < 2; ++k) {
    const double sk = k == 0 ? s.s1 : s.s2;
    wi[k] = std::sqrt((sk + 1) * (sk * sk + 1) / (sk * sk * sk));
  }
  // W^T W = U diag(w_i^2) U^T, and U diag(a, b) U^T = (a + b) / 2 I + (a - b) / 2 U diag(1, -1) U^T
  // with U diag(1, -1) U^T = M R^T.
  const double w1 = wi[0] * wi[0], w2 = wi[1] * wi[1];
  const Eigen::Matrix2d WtW = 0.5 * (w1 + w2) * Eigen::Matrix2d::Identity() + 0.5 * (w1 - w2) * s.M * s.R.transpose();
  const Eigen::Matrix2d& R = s.R;
  hess.setZero();
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c)
      for (int b = 0; b < 2; ++b) hess(2 * a + b, 2 * c + b) = 2 * WtW(a, c);
  const Eigen::Matrix2d G = 2 * WtW * (J - R);
  grad = Eigen::Vector4d(G(0, 0), G(0, 1), G(1, 0), G(1, 1));
}

/// d vec(J) / d (x0, y0, x1, y1, x2, y2) for J = [u1 - u0, u2 - u0] M.
inline Eigen::Matrix<double, 4, 6> jacobian_derivative(const Eigen::Matrix2d& M) {
  Eigen::Matrix<double, 4, 6> B = Eigen::Matrix<double, 4, 6>::Zero();
  for (int b = 0; b < 2; ++b) {
    const double g1 = M(0, b), g2 = M(1, b), g0 = -g1 - g2;
    for (int a = 0; a < 2; ++a) {
      B(2 * a + b, 0 + a) = g0;
      B(2 * a + b, 2 + a) = g1;
      B(2 * a + b, 4 + a) = g2;
    }
  }
  return B;
}

} // namespace zipit::detail
