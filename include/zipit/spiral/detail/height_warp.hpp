#pragma once
// SpiralHeights::surface: a height for every point of a chart that follows the surface distance
// to both loops, tabulated per sample column of the spiral.
#include <vector>

#include "zipit/atlas/atlas_chart.hpp"
#include "zipit/spiral/detail/uv_locator.hpp"

namespace zipit::detail {

/// s = y0 + h d_open / (d_open + d_far), d the surface distance to the chart's open and far loop
/// (Dijkstra over the mesh's edges, the seam copies joined). It is y0 on the open loop and
/// y0 + h on the far loop, like the parameter height, so the lines still meet the loops and cross
/// the interfaces where they did. Where a loop is straight in the domain but not equally far
/// from the other loop on the surface (the T's arms: 3 to 4 radii), the parameter height squeezes
/// adjacent windings together (to 0.46 of the mean spacing on the T); this one does not (0.64).
/// Tabulated per sample column (x = column * step) along the parameter height, made monotone,
/// and inverted.
class HeightWarp {
public:
  HeightWarp(const AtlasChart& chart, const UvLocator& locator, double step, int columns);
  /// The parameter height in sample column `column` whose warped height is `target`.
  double parameter_height(int column, double target) const;

private:
  static constexpr int samples_ = 256;
  double y0_ = 0, h_ = 0;
  std::vector<std::vector<double>> tables_;
};

} // namespace zipit::detail
