#pragma once
// An analytic tube as a caller's own chart: a cylinder of radius r and height h around the z
// axis, cut along the seam at angle 0, with uv = (r theta, z). Used by examples/tube_atlas.cpp
// and by the atlas tests, which check the curve it gives against the helix formula.
#include <cmath>

#include <zipit/atlas/atlas_chart.hpp>

namespace zipit_example {

/// `segments` columns of quads around the tube (each split into two triangles), `rings` rows
/// along it. Vertex (i, j) is the i-th column edge (i = segments is the seam's second copy) of
/// the j-th ring. On the mesh's flat facets the uv is isometric up to the chord factor
/// sin(pi / segments) / (pi / segments) around the tube; along it, exactly.
inline zipit::AtlasChart tube_chart(double radius, double height, int segments, int rings) {
  const double pi = 3.14159265358979323846;
  zipit::AtlasChart c;
  c.period = 2 * pi * radius;
  c.height = height;
  c.far_loop_open = true; // a lone tube: both loops are open ends
  auto vertex = [&](int i, int j) { return zipit::Vertex(zipit::Mesh::size_type(j * (segments + 1) + i)); };
  for (int j = 0; j <= rings; ++j) {
    const double z = height * j / rings;
    for (int i = 0; i <= segments; ++i) {
      const double theta = 2 * pi * (i % segments) / segments; // both seam copies at angle 0
      c.mesh.add_vertex(zipit::Point_3(radius * std::cos(theta), radius * std::sin(theta), z));
      c.uv.emplace_back(c.period * i / segments, z);
    }
  }
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < segments; ++i) { // counter-clockwise in uv
      c.mesh.add_face(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      c.mesh.add_face(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  }
  for (int j = 0; j <= rings; ++j) {
    c.seam_b.push_back(vertex(0, j));        // left edge of the strip, x = 0
    c.seam_a.push_back(vertex(segments, j)); // right edge, x = l
  }
  for (int i = 0; i <= segments; ++i) c.open_loop.push_back(vertex(i, 0));           // bottom, +x
  for (int i = segments; i >= 0; --i) c.far_loop.push_back(vertex(i, rings));        // top, -x
  return c;
}

} // namespace zipit_example
