#include "zipit/ribbon/detail/polygon_fill.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace zipit::detail {

bool degenerate_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double min_edge,
                         double flat) {
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  const double longest = std::max({ab, bc, ca});
  if (std::min({ab, bc, ca}) <= min_edge * min_edge) return true;
  return (b - a).cross(c - a).norm() <= flat * longest;
}

std::vector<std::array<int, 3>> optimal_polygon_fill(const std::vector<Eigen::Vector3d>& poly,
                                                     const SegmentDeviation& deviation) {
  const int k = int(poly.size());
  if (k < 3) return {};
  if (k == 3) return {{0, 1, 2}};
  const auto at = [&](int i, int j) { return std::size_t(i) * std::size_t(k) + std::size_t(j); };
  // Per diagonal its weight; per chain [i, j] the cheapest triangulation of the polygon i..j
  // closed by the chord (i, j), and the apex m of its triangle on that chord.
  double scale = 0;
  for (int i = 0; i < k; ++i) scale = std::max(scale, (poly[std::size_t(i)] - poly[0]).norm());
  const double min_edge = 1e-9 * std::max(scale, 1.0);
  std::vector<double> weight(std::size_t(k) * std::size_t(k), 0.0);
  for (int i = 0; i < k; ++i) {
    for (int j = i + 2; j < k; ++j) {
      if (i == 0 && j == k - 1) continue; // a polygon edge
      const Eigen::Vector3d &a = poly[std::size_t(i)], &b = poly[std::size_t(j)];
      const double len = (b - a).norm();
      weight[at(i, j)] = len + (deviation ? deviation(a, b) : 0.0);
    }
  }
  // A degenerate triangle costs more than any triangulation without one (weights are bounded by
  // k diagonals of at most this much each), so it is taken only where nothing else closes.
  double heaviest = 0;
  for (double w : weight) heaviest = std::max(heaviest, w);
  const double penalty = 4 * double(k) * (heaviest + scale + 1);
  std::vector<double> cost(std::size_t(k) * std::size_t(k), 0.0);
  std::vector<int> apex(std::size_t(k) * std::size_t(k), -1);
  for (int span = 2; span < k; ++span) {
    for (int i = 0; i + span < k; ++i) {
      const int j = i + span;
      double best = std::numeric_limits<double>::infinity();
      int best_m = -1;
      for (int m = i + 1; m < j; ++m) {
        double c = cost[at(i, m)] + cost[at(m, j)] + weight[at(i, m)] + weight[at(m, j)];
        if (degenerate_triangle(poly[std::size_t(i)], poly[std::size_t(m)], poly[std::size_t(j)], min_edge)) c += penalty;
        if (c < best) best = c, best_m = m;
      }
      cost[at(i, j)] = best;
      apex[at(i, j)] = best_m;
    }
  }
  std::vector<std::array<int, 3>> out;
  std::vector<std::array<int, 2>> todo{{0, k - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int m = apex[at(i, j)];
    out.push_back({i, m, j});
    todo.push_back({i, m});
    todo.push_back({m, j});
  }
  return out;
}

} // namespace zipit::detail
