#pragma once
// Point location in one cylinder's uv triangles, periodic in x: the inverse of the
// parameterization, used to lift curve points to the surface.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "zipit/mesh/mesh.hpp"

namespace zipit::detail {

struct UvLocation {
  Face face;
  Eigen::Vector3d barycentric; ///< of the face's three corners, in halfedge order
  Eigen::Vector2d uv;          ///< the located translate of the query point
  Eigen::Vector3d position;    ///< on the surface
};

/// A uniform grid over the triangles' bounding boxes: O(1) expected per query instead of a scan.
class UvLocator {
public:
  /// `period` is the seam translation l (> 0): the query p and p + k (l, 0) are the same point.
  UvLocator(const Mesh& cut, const std::vector<Eigen::Vector2d>& uv, double period);

  /// The triangle containing p or one of its translates (tolerating round-off on edges), or the
  /// nearest triangle when p lies slightly outside the domain. Empty only if p is far outside.
  std::optional<UvLocation> locate(const Eigen::Vector2d& p) const;

private:
  const Mesh& cut_;
  const std::vector<Eigen::Vector2d>& uv_;
  double period_;
  Eigen::Vector2d lo_, hi_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<std::array<int, 3>> corners_;

  // Smallest barycentric coordinate of q in face f (negative outside), and the coordinates.
  double inside(int f, const Eigen::Vector2d& q, Eigen::Vector3d& bary) const;
};

} // namespace zipit::detail
