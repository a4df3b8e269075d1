#include "zipit/mesh/shapes.hpp"

#include <array>
#include <cmath>
#include <map>

#include <CGAL/boost/graph/helpers.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_build.hpp"

namespace zipit {
namespace {

constexpr double pi = 3.14159265358979323846;

void require(bool ok, const char* what) {
  if (!ok) throw Error(what);
}

/// A meridian point of a surface of revolution: distance rho from the z axis, height z.
struct ProfilePoint {
  double rho, z;
};

// Revolves `profile` (ordered so that z grows along it where the surface faces outward) around
// the z axis. A profile point with rho == 0 becomes a single pole vertex. Every other ring is
// turned by half a segment so that triangles are near-equilateral. With `periodic`, the last
// ring connects back to the first (the profile must then have an even number of points).
Mesh revolve(const std::vector<ProfilePoint>& profile, int segments, bool periodic, bool staggered = true) {
  PolygonSoup soup;
  const int rings = int(profile.size());
  std::vector<std::size_t> first(rings);
  std::vector<bool> pole(rings);
  for (int i = 0; i < rings; ++i) {
    first[i] = soup.points.size();
    pole[i] = profile[i].rho == 0.0;
    if (pole[i]) {
      soup.points.emplace_back(0.0, 0.0, profile[i].z);
      continue;
    }
    const double shift = staggered ? 0.5 * (i % 2) : 0.0;
    for (int j = 0; j < segments; ++j) {
      const double theta = 2 * pi * (j + shift) / segments;
      soup.points.emplace_back(profile[i].rho * std::cos(theta), profile[i].rho * std::sin(theta),
                               profile[i].z);
    }
  }
  auto at = [&](int i, int j) { return first[i] + std::size_t((j + segments) % segments); };
  const int bands = periodic ? rings : rings - 1;
  for (int i = 0; i < bands; ++i) {
    const int k = (i + 1) % rings;
    for (int j = 0; j < segments; ++j) {
      // Counter-clockwise in (angle, profile) parameters gives outward normals.
      if (pole[i]) {
        soup.polygons.push_back({first[i], at(k, j + 1), at(k, j)});
      } else if (pole[k]) {
        soup.polygons.push_back({at(i, j), at(i, j + 1), first[k]});
      } else if (!staggered) { // aligned rings: split each quad along one diagonal
        soup.polygons.push_back({at(i, j), at(i, j + 1), at(k, j + 1)});
        soup.polygons.push_back({at(i, j), at(k, j + 1), at(k, j)});
      } else if (i % 2 == 0) { // ring k is turned by +1/2 relative to ring i
        soup.polygons.push_back({at(i, j), at(i, j + 1), at(k, j)});
        soup.polygons.push_back({at(i, j + 1), at(k, j + 1), at(k, j)});
      } else { // ring i is turned by +1/2 relative to ring k
        soup.polygons.push_back({at(i, j), at(k, j + 1), at(k, j)});
        soup.polygons.push_back({at(i, j), at(i, j + 1), at(k, j + 1)});
      }
    }
  }
  return build_mesh(std::move(soup)).mesh;
}

int equilateral_rings(double length, double edge) {
  return std::max(1, int(std::lround(length / (edge * std::sqrt(3.0) / 2))));
}

} // namespace

Mesh make_tube(const TubeOptions& o) {
  require(o.radius > 0 && o.length > 0, "make_tube: radius and length must be positive");
  require(o.segments >= 3, "make_tube: segments must be at least 3");
  require(o.rings == 0 || o.rings >= 2, "make_tube: rings must be 0 (automatic) or at least 2");
  const int bands = o.rings ? o.rings - 1 : equilateral_rings(o.length, 2 * pi * o.radius / o.segments);
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= bands; ++i) profile.push_back({o.radius, o.length * i / bands});
  return revolve(profile, o.segments, false, o.staggered);
}

Mesh make_capsule(const CapsuleOptions& o) {
  require(o.radius > 0 && o.length >= 0, "make_capsule: radius must be positive, length >= 0");
  require(o.segments >= 3, "make_capsule: segments must be at least 3");
  const double edge = 2 * pi * o.radius / o.segments;
  const int cap_rings = std::max(2, equilateral_rings(0.5 * pi * o.radius, edge));
  const int body_bands = o.length > 0 ? equilateral_rings(o.length, edge) : 0;
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= cap_rings; ++i) { // bottom hemisphere, from the pole up to the equator
    const double phi = -0.5 * pi + 0.5 * pi * i / cap_rings;
    profile.push_back({i == 0 ? 0.0 : o.radius * std::cos(phi), o.radius * std::sin(phi)});
  }
  for (int i = 1; i <= body_bands; ++i) profile.push_back({o.radius, o.length * i / body_bands});
  for (int i = 1; i <= cap_rings; ++i) { // top hemisphere, from the equator up to the pole
    const double phi = 0.5 * pi * i / cap_rings;
    profile.push_back({i == cap_rings ? 0.0 : o.radius * std::cos(phi),
                       o.length + o.radius * std::sin(phi)});
  }
  return revolve(profile, o.segments, false);
}

Mesh make_torus(const TorusOptions& o) {
  require(o.minor_radius > 0 && o.major_radius > o.minor_radius,
          "make_torus: need 0 < minor_radius < major_radius");
  require(o.major_segments >= 3, "make_torus: major_segments must be at least 3");
  require(o.minor_segments == 0 || o.minor_segments >= 3,
          "make_torus: minor_segments must be 0 (automatic) or at least 3");
  int rings = o.minor_segments;
  if (rings == 0) {
    rings = equilateral_rings(2 * pi * o.minor_radius, 2 * pi * o.major_radius / o.major_segments);
  }
  rings += rings % 2; // alternate ring turns must match up across the wrap
  std::vector<ProfilePoint> profile;
  for (int i = 0; i < rings; ++i) {
    const double phi = 2 * pi * i / rings;
    profile.push_back({o.major_radius + o.minor_radius * std::cos(phi), o.minor_radius * std::sin(phi)});
  }
  return revolve(profile, o.major_segments, true);
}

namespace {

// Taubin's lambda|mu smoothing with uniform weights: rounds creases without shrinking the shape
// much. Boundary vertices stay where they are.
void taubin_smooth(Mesh& mesh, int iterations) {
  const double factors[2] = {0.5, -0.53};
  std::vector<Point_3> next(mesh.number_of_vertices());
  for (int it = 0; it < 2 * iterations; ++it) {
    const double f = factors[it % 2];
    for (Vertex v : mesh.vertices()) {
      const Point_3& p = mesh.point(v);
      if (mesh.is_border(v)) {
        next[v.idx()] = p;
        continue;
      }
      Vector_3 sum(0, 0, 0);
      int n = 0;
      for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
        sum = sum + (mesh.point(w) - p);
        ++n;
      }
      next[v.idx()] = p + sum * (f / n);
    }
    for (Vertex v : mesh.vertices()) mesh.point(v) = next[v.idx()];
  }
}

// Radial map of a square of half-side s onto the disc of radius s.
std::array<double, 2> square_to_disc(double a, double b) {
  const double r = std::hypot(a, b);
  if (r == 0) return {0, 0};
  const double s = std::max(std::abs(a), std::abs(b)) / r;
  return {a * s, b * s};
}

} // namespace

TShape make_t_shape(const TShapeOptions& o) {
  require(o.arm_radius > 0 && o.arm_length > 0, "make_t_shape: arm_radius and arm_length must be positive");
  require(o.resolution >= 2, "make_t_shape: resolution must be at least 2");
  require(o.smoothing_iterations >= 0, "make_t_shape: smoothing_iterations must be >= 0");
  const int n = o.resolution + o.resolution % 2; // x = 0 must be a grid line
  const int half = n / 2;
  const int arm = std::max(1, int(std::lround(o.arm_length * n)));
  const int x_end = half + arm; // bar: x in [-x_end, x_end), y in [0, n); stem: x in [-half, half), y in [-arm, 0)

  auto occupied = [&](int i, int j, int k) {
    if (k < 0 || k >= n) return false;
    if (j >= 0 && j < n) return i >= -x_end && i < x_end;
    if (j >= -arm && j < 0) return i >= -half && i < half;
    return false;
  };

  PolygonSoup soup;
  std::map<std::array<int, 3>, std::size_t> vertex_of; // ordered: deterministic numbering
  auto vertex = [&](std::array<int, 3> g) {
    auto [it, inserted] = vertex_of.emplace(g, soup.points.size());
    if (inserted) soup.points.emplace_back(g[0], g[1], g[2]);
    return it->second;
  };
  std::vector<int> labels;
  const double cap_hole = 0.25 * n; // half-side of the hole punched in a closed cap, in cells

  for (int i = -x_end; i < x_end; ++i) {
    for (int j = -arm; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        if (!occupied(i, j, k)) continue;
        const std::array<int, 3> cell = {i, j, k};
        for (int d = 0; d < 3; ++d) {
          for (int s : {-1, 1}) {
            std::array<int, 3> nb = cell;
            nb[d] += s;
            if (occupied(nb[0], nb[1], nb[2])) continue;
            const bool bar_end = d == 0 && (i == -x_end || i == x_end - 1);
            const bool stem_end = d == 1 && s < 0 && j == -arm;
            if ((bar_end || stem_end) && !o.closed) continue;

            // Quad on the face of `cell` facing direction s along axis d, counter-clockwise
            // seen from outside.
            const int u = (d + 1) % 3, w = (d + 2) % 3;
            std::array<std::array<int, 3>, 4> q;
            const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
            for (int c = 0; c < 4; ++c) {
              q[c] = cell;
              q[c][d] += s > 0 ? 1 : 0;
              q[c][u] += du[c];
              q[c][w] += dw[c];
            }
            if (s < 0) std::swap(q[1], q[3]);

            // Paper labelling from the face centre in grid units.
            double centre[3];
            for (int a = 0; a < 3; ++a) centre[a] = 0.25 * (q[0][a] + q[1][a] + q[2][a] + q[3][a]);
            int label = centre[1] < 0 ? 2 : (centre[0] < 0 ? 0 : 1);
            if (bar_end || stem_end) {
              const double a = stem_end ? centre[0] : centre[1] - half;
              if (std::abs(a) < cap_hole && std::abs(centre[2] - half) < cap_hole) label = -1;
            }
            std::size_t id[4];
            for (int c = 0; c < 4; ++c) id[c] = vertex(q[c]);
            soup.polygons.push_back({id[0], id[1], id[2]});
            soup.polygons.push_back({id[0], id[2], id[3]});
            labels.push_back(label);
            labels.push_back(label);
          }
        }
      }
    }
  }

  // Round the square cross-sections: the bar's around its axis (y, z) = (n/2, n/2), the stem's
  // around (x, z) = (0, n/2). Then scale so an arm's diameter is 2 * arm_radius.
  const double scale = 2 * o.arm_radius / n;
  for (Point_3& p : soup.points) {
    double x = p.x(), y = p.y(), z = p.z();
    if (y >= 0) {
      auto [a, b] = square_to_disc(y - half, z - half);
      y = a + half;
      z = b + half;
    } else {
      auto [a, b] = square_to_disc(x, z - half);
      x = a;
      z = b + half;
    }
    p = Point_3(x * scale, y * scale, (z - half) * scale);
  }

  TShape shape{build_mesh(std::move(soup)).mesh, std::move(labels)};
  taubin_smooth(shape.mesh, o.smoothing_iterations);
  return shape;
}

} // namespace zipit
