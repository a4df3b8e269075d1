#pragma once
// The lines of a sheet in a uniform grid, to ask quickly what a label's box would meet.
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "zipit/plan/cut_plan.hpp"
#include "zipit/plan/label_layout.hpp"

namespace zipit::detail {

inline Eigen::Vector2d perp(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

/// Even-odd point in polygon (a piece's outline).
inline bool inside(const PlanPath& poly, const Eigen::Vector2d& q) {
  bool in = false;
  const std::size_t n = poly.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d &a = poly.points[i], &b = poly.points[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

// Uniform grid of items (segments or boxes) by their bounding boxes.
class Grid {
public:
  explicit Grid(double cell) : cell_(cell) {}
  void add(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, std::size_t item) {
    for_cells(lo, hi, [&](std::uint64_t k) { cells_[k].push_back(item); });
  }
  template <class F> bool any(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& hit) const {
    bool found = false;
    for_cells(lo, hi, [&](std::uint64_t k) {
      if (found) return;
      const auto it = cells_.find(k);
      if (it == cells_.end()) return;
      for (std::size_t item : it->second) {
        if (hit(item)) {
          found = true;
          return;
        }
      }
    });
    return found;
  }

private:
  template <class F> void for_cells(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) const {
    const auto x0 = std::int64_t(std::floor(lo.x() / cell_)), x1 = std::int64_t(std::floor(hi.x() / cell_));
    const auto y0 = std::int64_t(std::floor(lo.y() / cell_)), y1 = std::int64_t(std::floor(hi.y() / cell_));
    for (auto x = x0; x <= x1; ++x) {
      for (auto y = y0; y <= y1; ++y) f((std::uint64_t(x) << 32) ^ std::uint64_t(std::uint32_t(y)));
    }
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

inline void box_bounds(const std::array<Eigen::Vector2d, 4>& b, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = hi = b[0];
  for (const Eigen::Vector2d& p : b) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
}

// The sheet's lines (cut and marks) as segments, in a grid.
struct SheetLines {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
  Grid grid{10};
  void add(const PlanPath& path) {
    const std::size_t n = path.points.size();
    for (std::size_t i = 0; i + 1 < n + (path.closed ? 1 : 0); ++i) {
      const Eigen::Vector2d &p = path.points[i], &q = path.points[(i + 1) % n];
      grid.add(p.cwiseMin(q), p.cwiseMax(q), segments.size());
      segments.push_back({p, q});
    }
  }
  bool meet(const std::array<Eigen::Vector2d, 4>& box) const {
    Eigen::Vector2d lo, hi;
    box_bounds(box, lo, hi);
    return grid.any(lo, hi, [&](std::size_t s) { return box_meets_segment(box, segments[s].first, segments[s].second); });
  }
};

} // namespace zipit::detail
