// The ribbon and unfolding stages used alone, on a curve that did not come from zipit: a helix
// strip around a cone, given as its two sides (samples with arc length) plus straight rulings
// joining adjacent windings. triangulate_ribbon() makes a developable mesh of it (no interior
// vertex), unfold() lays it flat, and the edge lengths survive.
#include <cmath>
#include <cstdio>

#include <zipit/zipit.hpp>

int main() {
  const double pi = 3.14159265358979323846;
  const int per_turn = 48, turns = 3;
  const int n = per_turn * turns + 1;
  // Point i of the curve at height z on a cone of radius r(z); the strip's other side is the
  // same curve one turn higher.
  auto curve = [&](double t) {
    const double z = 20 * t / per_turn, r = 60 - 0.4 * z;
    return Eigen::Vector3d(r * std::cos(2 * pi * t / per_turn), r * std::sin(2 * pi * t / per_turn), z);
  };
  zipit::RibbonBoundary b;
  double s = 0;
  // The lower edge of the strip (left side of the curve), start to end ...
  for (int i = 0; i < n; ++i) {
    if (i) s += (curve(i) - curve(i - 1)).norm();
    b.cycle.push_back({curve(i), zipit::RibbonSide::left, i, s});
  }
  // ... and the upper edge (the next winding's right side), back.
  for (int i = n; i-- > 0;) b.cycle.push_back({curve(i + per_turn), zipit::RibbonSide::right, i + per_turn, 0});
  for (int i = 1; i + 1 < n; ++i) b.rulings.push_back({std::size_t(i), std::size_t(2 * n - 1 - i)});

  const zipit::Ribbon ribbon = zipit::triangulate_ribbon(b);
  zipit::UnfoldOptions bed;
  bed.bed_width = 1000;
  bed.bed_height = 700;
  const zipit::Layout flat = zipit::unfold(ribbon, bed);
  const zipit::RibbonMetrics m = zipit::measure_ribbon(ribbon, ribbon.mesh(), 1000);
  std::printf("own ribbon: %zu triangles, %zu quads, %zu interior vertices, %zu pieces, edge error %.2e mm\n",
              ribbon.mesh().number_of_faces(), ribbon.quads, m.interior_vertices, flat.pieces.size(), flat.max_edge_error);
  return m.interior_vertices == 0 && flat.max_edge_error < 1e-9 ? 0 : 1;
}
