#pragma once
// Ribbons the tests build in code: the two sides of a curve, joined at its ends.
#include <functional>

#include <Eigen/Core>

#include "zipit/ribbon/ribbon.hpp"

namespace zipit::test {

/// The boundary of a strip along curve points 0 .. n-1: their left copies at left(i) from the
/// start to the end, the right copies at right(i) back, both at arc length i; rulings straight
/// across between the two copies of every inner point.
inline RibbonBoundary strip_boundary(int n, const std::function<Eigen::Vector3d(int)>& left,
                                     const std::function<Eigen::Vector3d(int)>& right) {
  RibbonBoundary b;
  for (int i = 0; i < n; ++i) b.cycle.push_back({left(i), RibbonSide::left, i, double(i)});
  for (int i = n; i-- > 0;) b.cycle.push_back({right(i), RibbonSide::right, i, double(i)});
  for (int i = 1; i + 1 < n; ++i) b.rulings.push_back({std::size_t(i), std::size_t(2 * n - 1 - i)});
  return b;
}

/// A strip 10 mm wide and 300 mm long, arc length in mm along it.
inline Ribbon straight_strip() {
  RibbonBoundary b = strip_boundary(
      31, [](int i) { return Eigen::Vector3d(10 * i, 0, 0); }, [](int i) { return Eigen::Vector3d(10 * i, 10, 0); });
  for (RibbonVertex& v : b.cycle) v.arc_length *= 10;
  return triangulate_ribbon(b);
}

} // namespace zipit::test
