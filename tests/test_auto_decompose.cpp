#include <catch2/catch.hpp>

#include <cmath>

#include "decomposition_checks.hpp"
#include "test_support.hpp"
#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/decompose/shape_extremities.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

TEST_CASE("auto_decompose: CGAL meshes always validate for k = 2..8", "[auto_decompose][cgal][slow]") {
  for (const char* name : {"bunny00", "cow", "homer", "mushroom"}) {
    const std::optional<Mesh> found = test::cgal_test_mesh(name);
    if (!found) continue;
    const Mesh& mesh = *found;
    for (int k = 2; k <= 8; ++k) {
      INFO(name << ", k = " << k);
      const AutoDecomposition a = auto_decompose(mesh, k);
      REQUIRE(a.decomposition.cylinders.size() == std::size_t(k));
      REQUIRE(a.labels.size() == mesh.number_of_faces());
      test::require_valid_decomposition(mesh, a.decomposition);
    }
  }
}

TEST_CASE("auto_decompose: a long capsule in three needs its middle band cut open", "[auto_decompose]") {
  const Mesh capsule = make_capsule({1.0, 8.0, 32});
  const AutoDecomposition a = auto_decompose(capsule, 3);
  REQUIRE(a.decomposition.cylinders.size() == 3);
  CHECK(a.repairs > 0);
  test::require_valid_decomposition(capsule, a.decomposition);
}

TEST_CASE("auto_decompose: k = 1 on a closed surface gives one tube", "[auto_decompose]") {
  const Mesh capsule = make_capsule({1.0, 3.0, 24});
  const AutoDecomposition a = auto_decompose(capsule, 1);
  REQUIRE(a.decomposition.cylinders.size() == 1);
  CHECK(a.extremities.size() == 2);
  test::require_valid_decomposition(capsule, a.decomposition);
}

TEST_CASE("auto_decompose: the open T's ends serve as the three extremities", "[auto_decompose]") {
  TShapeOptions o;
  o.resolution = 10;
  const TShape tee = make_t_shape(o);
  const AutoDecomposition a = auto_decompose(tee.mesh, 3);
  CHECK(a.extremities.empty()); // no hole punched: the open ends are the open boundaries
  REQUIRE(a.decomposition.cylinders.size() == 3);
  test::require_valid_decomposition(tee.mesh, a.decomposition);
  REQUIRE_THROWS_WITH(auto_decompose(tee.mesh, 2), Contains("3 open boundaries") && Contains("k >= 3"));
}

TEST_CASE("auto_decompose: surfaces with handles are sent to cut_handles or a labels file", "[auto_decompose][errors]") {
  REQUIRE_THROWS_WITH(auto_decompose(make_torus(), 3), Contains("genus 1") && Contains("labels file"));
  for (auto [name, genus] : {std::pair{"elephant", 3}, {"knot", 1}}) {
    const auto file = test::cgal_mesh(name);
    if (file.empty()) continue;
    REQUIRE_THROWS_WITH(auto_decompose(read_mesh(file).mesh, 4),
                        Contains("genus " + std::to_string(genus)) && Contains("cut_handles"));
  }
  REQUIRE_THROWS_WITH(auto_decompose(make_capsule(), 0), Contains("k >= 1"));
  REQUIRE_THROWS_WITH(auto_decompose(make_capsule({1, 1, 8}), 40), Contains("too many"));
}

TEST_CASE("prominent_peaks: the peaks of a capsule's distance from its middle are its two caps", "[auto_decompose]") {
  const Mesh capsule = make_capsule({1.0, 3.0, 32});
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (Vertex v : capsule.vertices()) lo = std::min(lo, capsule.point(v).z()), hi = std::max(hi, capsule.point(v).z());
  std::vector<double> f;
  for (Vertex v : capsule.vertices()) f.push_back(std::abs(capsule.point(v).z() - (lo + hi) / 2));
  const std::vector<Vertex> peaks = prominent_peaks(capsule, f, 0.5);
  REQUIRE(peaks.size() == 2);
  CHECK(capsule.point(peaks[0]).z() != Approx(capsule.point(peaks[1]).z()));
  for (Vertex p : peaks) CHECK(f[p.idx()] == Approx((hi - lo) / 2));
  CHECK(prominent_peaks(capsule, f, 100).size() == 1); // the highest peak always counts
}

TEST_CASE("auto_decompose: the cow's six extremities are its tips, four hooves among them", "[auto_decompose][cgal]") {
  const std::optional<Mesh> cow = test::cgal_test_mesh("cow");
  if (!cow) return;
  const AutoDecomposition a = auto_decompose(*cow, 6);
  REQUIRE(a.extremities.size() == 6);
  double lo = HUGE_VAL, hi = -HUGE_VAL; // the cow stands on y
  for (Vertex v : cow->vertices()) lo = std::min(lo, cow->point(v).y()), hi = std::max(hi, cow->point(v).y());
  int hooves = 0;
  for (Vertex v : a.extremities) hooves += cow->point(v).y() < lo + 0.05 * (hi - lo);
  // Plain farthest points gave three hooves and a hole on the flank.
  CHECK(hooves == 4);
}

namespace {

// Pushes limbs out of the cylindrical part (lo < z < hi) of a tube or capsule around the z axis:
// each a smooth radial bump of `height` over a footprint of radius `width`, at height z and
// angle `angle` around the axis.
struct Limb {
  double z, angle, height, width;
};

Mesh with_limbs(Mesh mesh, const std::vector<Limb>& limbs, double lo, double hi) {
  for (Vertex v : mesh.vertices()) {
    const Point_3 p = mesh.point(v);
    if (p.z() <= lo || p.z() >= hi) continue;
    const double r = std::hypot(p.x(), p.y()), around = std::atan2(p.y(), p.x());
    double grow = 0;
    for (const Limb& l : limbs) {
      const double turn = std::remainder(around - l.angle, 2 * M_PI);
      const double t = ((p.z() - l.z) * (p.z() - l.z) + r * r * turn * turn) / (l.width * l.width);
      if (t < 1) grow += l.height * (1 - t) * (1 - t);
    }
    mesh.point(v) = Point_3(p.x() * (r + grow) / r, p.y() * (r + grow) / r, p.z());
  }
  return mesh;
}

double nearest_distance(const Mesh& mesh, const std::vector<Vertex>& among, const Point_3& p) {
  double best = HUGE_VAL;
  for (Vertex v : among) best = std::min(best, std::sqrt(CGAL::squared_distance(mesh.point(v), p)));
  return best;
}

} // namespace

TEST_CASE("shape_extremities: four short legs under a long body are tips, each with its hole", "[auto_decompose]") {
  // A capsule 12 long (a neck, body and tail in one), radius 1, on four legs 2.5 high: each leg's
  // persistence is about 0.11 sqrt(area), under the whole-shape bar of 0.15 (which alone counted
  // only the two ends, so the spiral ran down each leg and turned back at its foot), but the
  // legs are longer than their girth and each holds 3 % of the surface.
  const double body = 10, lo = -1, hi = body + 1, mid = body / 2;
  const std::vector<Limb> legs{{mid - 2, -M_PI / 2 - 0.6, 2.5, 0.6}, {mid - 2, -M_PI / 2 + 0.6, 2.5, 0.6},
                               {mid + 2, -M_PI / 2 - 0.6, 2.5, 0.6}, {mid + 2, -M_PI / 2 + 0.6, 2.5, 0.6}};
  const Mesh animal = with_limbs(make_capsule({1.0, body, 48}), legs, lo + 1, hi - 1);
  ShapeExtremityOptions whole_shape_only;
  whole_shape_only.min_local_prominence = HUGE_VAL;
  CHECK(shape_extremities(animal, whole_shape_only).tips == 2);
  const ShapeExtremities e = shape_extremities(animal);
  CHECK(e.boundaries == 0);
  REQUIRE(e.tips == 6); // the two ends and the four feet
  const AutoDecomposition a = auto_decompose(animal, e.cylinders());
  test::require_valid_decomposition(animal, a.decomposition);
  for (const Limb& l : legs) {
    const double reach = 1 + l.height;
    const Point_3 foot(reach * std::cos(l.angle), reach * std::sin(l.angle), l.z);
    INFO("leg at z = " << l.z << ", angle " << l.angle);
    CHECK(nearest_distance(animal, a.extremities, foot) < 0.6); // legs stand 1.4 apart at least
  }
  // Bumps as wide as they are high are no tips.
  const std::vector<Limb> bumps{{mid - 2, -M_PI / 2, 1.0, 0.7}, {mid + 2, -M_PI / 2, 1.0, 0.7}};
  CHECK(shape_extremities(with_limbs(make_capsule({1.0, body, 48}), bumps, lo + 1, hi - 1)).tips == 2);
}

TEST_CASE("shape_extremities: a limb higher than a tube's middle is a tip but the middle where the ends' cells meet is not",
          "[auto_decompose]") {
  // The distance from the two open ends peaks at the limb's tip, above the middle ring. Counting
  // every peak but the highest (as if the highest were always where the ends' cells meet) left
  // the limb without a hole.
  const Mesh tube = make_tube({1.0, 8.0, 48});
  CHECK(shape_extremities(tube).tips == 0);
  const Mesh armed = with_limbs(tube, {{4.0, -M_PI / 2, 3.0, 0.6}}, 0.5, 7.5);
  const ShapeExtremities e = shape_extremities(armed);
  CHECK(e.boundaries == 2);
  REQUIRE(e.tips == 1);
  const AutoDecomposition a = auto_decompose(armed, e.cylinders());
  REQUIRE(a.extremities.size() == 1);
  CHECK(nearest_distance(armed, a.extremities, Point_3(0, -4, 4)) < 0.6);
  test::require_valid_decomposition(armed, a.decomposition);
}
