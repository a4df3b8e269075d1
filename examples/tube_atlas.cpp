// The stages after the parameterization used alone, on a parameterization zipit did not make:
// an analytic tube chart (examples/tube_chart.hpp) goes through make_cylinder_atlas(), which
// checks it, then spiral -> ribbon -> unfold, with no decompose() or parameterize() call. This
// program links zipit::unfold only. Prints the zipper length (against the helix formula), the
// pieces and the largest unfolding edge error, and fails if either is off.
#include <cmath>
#include <cstdio>
#include <utility>

#include <zipit/atlas/cylinder_atlas.hpp>
#include <zipit/ribbon/ribbon_boundary.hpp>
#include <zipit/spiral/spiral.hpp>
#include <zipit/unfold/unfold.hpp>

#include "tube_chart.hpp"

int main() {
  const double pi = 3.14159265358979323846;
  const double radius = 40, height = 200; // mm
  const int segments = 96, rings = 40;
  zipit::AtlasParts parts;
  parts.charts.push_back(zipit_example::tube_chart(radius, height, segments, rings));
  parts.source = "analytic tube";
  const zipit::CylinderAtlas atlas = zipit::make_cylinder_atlas(std::move(parts));

  zipit::SpiralOptions curve;
  curve.windings = {6};
  // One sample column per facet column: the samples sit on the facet edges, so the polyline is
  // the curve on the surface, not a chord across a crease.
  curve.sample_spacing = atlas.chart(0).period / segments * (1 + 1e-9);
  const zipit::Spiral spiral = zipit::make_spiral(atlas, curve);
  const zipit::Ribbon ribbon = zipit::make_ribbon(atlas.chart(0).mesh, atlas, spiral);
  zipit::UnfoldOptions bed;
  bed.bed_width = bed.bed_height = 2000;
  const zipit::Layout flat = zipit::unfold(ribbon, bed);

  // On the facets the uv x is stretched by the chord factor: a helix of w turns has length
  // sqrt((w * segments * chord)^2 + h^2), chord = 2 r sin(pi / segments).
  const double chord = 2 * radius * std::sin(pi / segments);
  const double expected = std::hypot(curve.windings[0] * segments * chord, height);
  std::printf("tube atlas: zipper %.3f mm (helix formula %.3f mm), %zu pieces, max edge error %.2e mm\n",
              spiral.length, expected, flat.pieces.size(), flat.max_edge_error);
  const bool ok = std::abs(spiral.length - expected) < 1e-9 * expected && flat.max_edge_error < 1e-9 * height;
  return ok ? 0 : 1;
}
