#include <catch2/catch.hpp>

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
