// A spiral on a tube, the simplest case of the method: one cylinder, one straight line in its
// parameter domain, lifted to a helix. Prints its pitch and radius and fails if they are off.
#include <cmath>
#include <cstdio>
#include <vector>

#include <zipit/zipit.hpp>

int main() {
  zipit::TubeOptions tube;
  tube.radius = 40;  // mm
  tube.length = 200; // mm
  const zipit::Mesh mesh = zipit::make_tube(tube);

  // One label for every face: the whole tube is one cylinder with two open ends.
  const zipit::Decomposition d = zipit::decompose(mesh, std::vector<int>(mesh.number_of_faces(), 0));
  const zipit::Parameterization param = zipit::parameterize(mesh, d);
  const zipit::CylinderAtlas atlas = zipit::cylinder_atlas_from_param(mesh, d, param);

  zipit::SpiralOptions options;
  options.windings = {6};
  const zipit::Spiral spiral = zipit::make_spiral(atlas, options);

  double radius_error = 0;
  for (const zipit::SpiralPoint& p : spiral.points) {
    radius_error = std::max(radius_error, std::abs(std::hypot(p.position.x(), p.position.y()) - tube.radius));
  }
  const double pitch = spiral.spacing_mean; // rulings join adjacent windings along the axis
  std::printf("helix: %zu samples, length %.1f mm, pitch %.2f mm (expected %.2f), radius within %.3f mm\n",
              spiral.points.size(), spiral.length, pitch, tube.length / 6, radius_error);
  const bool ok = std::abs(pitch - tube.length / 6) < 0.01 * tube.length / 6 && radius_error < 0.01 * tube.radius;
  return ok ? 0 : 1;
}
