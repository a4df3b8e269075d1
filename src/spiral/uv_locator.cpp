#include "zipit/spiral/detail/uv_locator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace zipit::detail {

UvLocator::UvLocator(const Mesh& cut, const std::vector<Eigen::Vector2d>& uv, double period)
    : cut_(cut), uv_(uv), period_(period) {
  lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  for (const auto& p : uv) {
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  const std::size_t nf = cut.number_of_faces();
  corners_.reserve(nf);
  for (Face f : cut.faces()) {
    std::array<int, 3> c{};
    int k = 0;
    for (Vertex v : CGAL::vertices_around_face(cut.halfedge(f), cut)) c[k++] = int(v.idx());
    corners_.push_back(c);
  }
  // About two triangles per cell.
  const Eigen::Vector2d ext = (hi_ - lo_).cwiseMax(1e-12);
  cell_ = std::sqrt(ext.x() * ext.y() / std::max<double>(1, nf) * 2);
  nx_ = std::max(1, std::min(4096, int(std::ceil(ext.x() / cell_))));
  ny_ = std::max(1, std::min(4096, int(std::ceil(ext.y() / cell_))));
  cells_.assign(std::size_t(nx_) * ny_, {});
  for (std::size_t f = 0; f < corners_.size(); ++f) {
    Eigen::Vector2d a = uv[corners_[f][0]], b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(uv[corners_[f][k]]);
      b = b.cwiseMax(uv[corners_[f][k]]);
    }
    const int x0 = std::clamp(int((a.x() - lo_.x()) / cell_), 0, nx_ - 1);
    const int x1 = std::clamp(int((b.x() - lo_.x()) / cell_), 0, nx_ - 1);
    const int y0 = std::clamp(int((a.y() - lo_.y()) / cell_), 0, ny_ - 1);
    const int y1 = std::clamp(int((b.y() - lo_.y()) / cell_), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells_[std::size_t(y) * nx_ + x].push_back(int(f));
  }
}

double UvLocator::inside(int f, const Eigen::Vector2d& q, Eigen::Vector3d& bary) const {
  const Eigen::Vector2d& a = uv_[corners_[f][0]];
  const Eigen::Vector2d& b = uv_[corners_[f][1]];
  const Eigen::Vector2d& c = uv_[corners_[f][2]];
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cross(b - a, c - a);
  if (!(area > 0)) return -std::numeric_limits<double>::infinity();
  bary = {cross(b - q, c - q) / area, cross(c - q, a - q) / area, cross(a - q, b - q) / area};
  return bary.minCoeff();
}

std::optional<UvLocation> UvLocator::locate(const Eigen::Vector2d& p) const {
  // Translates of p whose x falls into the domain's x range (plus one cell of slack).
  const double slack = cell_;
  const long k_lo = long(std::ceil((p.x() - hi_.x() - slack) / period_));
  const long k_hi = long(std::floor((p.x() - lo_.x() + slack) / period_));
  double best = -std::numeric_limits<double>::infinity();
  UvLocation result;
  for (long k = k_lo; k <= k_hi; ++k) {
    const Eigen::Vector2d q(p.x() - double(k) * period_, p.y());
    const int cx = int(std::floor((q.x() - lo_.x()) / cell_)), cy = int(std::floor((q.y() - lo_.y()) / cell_));
    // The point's cell first; its neighbours matter only for points just outside the domain.
    for (int ring = 0; ring <= 1; ++ring) {
      if (ring == 1 && best > -1e-9) break;
      for (int y = cy - ring; y <= cy + ring; ++y) {
        for (int x = cx - ring; x <= cx + ring; ++x) {
          if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
          for (int f : cells_[std::size_t(y) * nx_ + x]) {
            Eigen::Vector3d bary;
            const double score = inside(f, q, bary);
            if (score > best) {
              best = score;
              result.face = Face(Mesh::size_type(f));
              result.barycentric = bary;
              result.uv = q;
            }
          }
        }
      }
    }
  }
  if (best == -std::numeric_limits<double>::infinity() || best < -0.5) return std::nullopt;
  // Outside by round-off: clamp to the triangle so the surface point stays on it.
  Eigen::Vector3d& bc = result.barycentric;
  if (bc.minCoeff() < 0) {
    bc = bc.cwiseMax(0.0);
    bc /= bc.sum();
  }
  const auto& c = corners_[result.face.idx()];
  result.position.setZero();
  for (int k = 0; k < 3; ++k) {
    const Point_3& q = cut_.point(Vertex(Mesh::size_type(c[k])));
    result.position += bc[k] * Eigen::Vector3d(q.x(), q.y(), q.z());
  }
  return result;
}

} // namespace zipit::detail
