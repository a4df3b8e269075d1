// Links zipit::ribbon and zipit::unfold alone: a ribbon from an own boundary (a strip bent
// around a quarter cylinder), triangulated and unfolded; its edge lengths must be kept.
#include <cmath>
#include <iostream>

#include <zipit/ribbon/ribbon.hpp>
#include <zipit/unfold/unfold.hpp>

int main() {
  const int n = 40;
  const double pi = std::acos(-1.0), radius = 100, width = 20;
  zipit::RibbonBoundary b;
  // Left side along the bottom edge (z = 0), then back along the top edge (z = width).
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k <= n; ++k) {
      const int i = side == 0 ? k : n - k;
      const double a = 0.5 * pi * i / n;
      zipit::RibbonVertex v;
      v.position = Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), side * width);
      v.side = side == 0 ? zipit::RibbonSide::left : zipit::RibbonSide::right;
      v.arc_length = radius * a;
      b.cycle.push_back(v);
    }
  }
  for (int k = 1; k < n; ++k) b.rulings.push_back({std::size_t(k), std::size_t(2 * n + 1 - k)});
  const zipit::Ribbon ribbon = zipit::triangulate_ribbon(b);
  zipit::UnfoldOptions bed;
  bed.bed_width = bed.bed_height = 1000;
  const zipit::Layout flat = zipit::unfold(ribbon, bed);
  std::cout << "consumer_ribbon_unfold: " << flat.pieces.size() << " pieces, edge error " << flat.max_edge_error
            << " mm, " << flat.flipped << " flipped\n";
  return (flat.pieces.size() == 1 && flat.max_edge_error < 1e-9 && flat.flipped == 0) ? 0 : 1;
}
