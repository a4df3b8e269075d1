#include "zipit/mesh/up_axis.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <CGAL/convex_hull_2.h>
#include <Eigen/Geometry>

#include "zipit/mesh/error.hpp"

namespace zipit {
namespace {

// Area of a convex polygon given counter-clockwise (CGAL's hull order).
double polygon_area(const std::vector<Point_2>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point_2 &a = p[i], &b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

// Whether `q` lies strictly inside the counter-clockwise convex polygon `p`.
bool inside_convex(const std::vector<Point_2>& p, const Point_2& q) {
  if (p.size() < 3) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (CGAL::orientation(p[i], p[(i + 1) % p.size()], q) != CGAL::LEFT_TURN) return false;
  }
  return true;
}

Eigen::Vector3d to_eigen(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

// The surface's area-weighted centroid (a point cloud's would lean towards finely meshed parts).
Eigen::Vector3d surface_centroid(const Mesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (Face f : mesh.faces()) {
    const Halfedge h = mesh.halfedge(f);
    const Eigen::Vector3d a = to_eigen(mesh.point(mesh.source(h))), b = to_eigen(mesh.point(mesh.target(h))),
                          c = to_eigen(mesh.point(mesh.target(mesh.next(h))));
    const double t = 0.5 * (b - a).cross(c - a).norm();
    sum += t * (a + b + c) / 3;
    area += t;
  }
  if (area > 0) return sum / area;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (Vertex v : mesh.vertices()) mean += to_eigen(mesh.point(v));
  return mean / double(mesh.number_of_vertices());
}

} // namespace

UpAxisChoice detect_up_axis(const Mesh& mesh, const UpAxisOptions& options) {
  if (mesh.number_of_vertices() == 0) throw Error("detect_up_axis: the mesh has no vertices");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (Vertex v : mesh.vertices()) {
    const Eigen::Vector3d p = to_eigen(mesh.point(v));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d extent = hi - lo;
  const double band = options.ground_band * extent.maxCoeff();
  const Eigen::Vector3d centroid = surface_centroid(mesh);

  UpAxisChoice choice;
  static const char* const names[] = {"z", "y", "x", "-z", "-y", "-x"};
  static const int axes[] = {2, 1, 0, 2, 1, 0};
  for (int k = 0; k < 6; ++k) {
    const int a = axes[k], u = (a + 1) % 3, w = (a + 2) % 3; // (u, w): the ground plane's axes
    const double sign = k < 3 ? 1 : -1;
    const double ground = sign > 0 ? lo[a] : -hi[a]; // lowest height sign * p[a]
    std::vector<Point_2> footprint, hull;
    for (Vertex v : mesh.vertices()) {
      const Point_3& p = mesh.point(v);
      const double height = sign * (a == 0 ? p.x() : a == 1 ? p.y() : p.z()) - ground;
      const Eigen::Vector3d q = to_eigen(p);
      if (height <= band) footprint.emplace_back(q[u], q[w]);
    }
    CGAL::convex_hull_2(footprint.begin(), footprint.end(), std::back_inserter(hull));
    UpAxisCandidate c;
    c.name = names[k];
    c.up = Eigen::Vector3d::Zero();
    c.up[a] = sign;
    const double base = extent[u] * extent[w];
    c.support = hull.size() >= 3 && base > 0 ? polygon_area(hull) / base : 0;
    c.stable = inside_convex(hull, Point_2(centroid[u], centroid[w]));
    choice.candidates.push_back(c);
  }
  const bool any_stable = std::any_of(choice.candidates.begin(), choice.candidates.end(),
                                      [](const UpAxisCandidate& c) { return c.stable; });
  const UpAxisCandidate* best = nullptr;
  for (const UpAxisCandidate& c : choice.candidates) {
    if (any_stable && !c.stable) continue;
    if (!best || c.support > best->support * (1 + options.tie_margin)) best = &c;
  }
  choice.chosen = *best;
  return choice;
}

} // namespace zipit
