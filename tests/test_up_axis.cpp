// detect_up_axis(): the side a model stands on, from the mesh alone.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/up_axis.hpp"

using namespace zipit;

namespace {

Mesh rotated(const Mesh& in, const Eigen::Matrix3d& R) {
  Mesh out = in;
  for (Vertex v : out.vertices()) {
    const Point_3& p = out.point(v);
    const Eigen::Vector3d q = R * Eigen::Vector3d(p.x(), p.y(), p.z());
    out.point(v) = Point_3(q.x(), q.y(), q.z());
  }
  return out;
}

// The rotations (by quarter turns) that take +z to each of the six axis directions.
std::vector<Eigen::Matrix3d> z_to_each_axis() {
  using Eigen::AngleAxisd;
  const double q = EIGEN_PI / 2;
  return {Eigen::Matrix3d::Identity(),
          AngleAxisd(-q, Eigen::Vector3d::UnitX()).toRotationMatrix(), // z -> y
          AngleAxisd(q, Eigen::Vector3d::UnitY()).toRotationMatrix(),  // z -> x
          AngleAxisd(2 * q, Eigen::Vector3d::UnitX()).toRotationMatrix(), // z -> -z
          AngleAxisd(q, Eigen::Vector3d::UnitX()).toRotationMatrix(),  // z -> -y
          AngleAxisd(-q, Eigen::Vector3d::UnitY()).toRotationMatrix()}; // z -> -x
}

} // namespace

TEST_CASE("up axis: zipit's own shapes are z-up", "[mesh][up]") {
  CHECK(detect_up_axis(make_tube({1.0, 4.0, 32})).chosen.name == "z");
  CHECK(detect_up_axis(make_torus({2.0, 0.7, 48})).chosen.name == "z");
  const UpAxisChoice t = detect_up_axis(make_t_shape().mesh);
  CHECK(t.chosen.name == "z");
  CHECK(t.chosen.stable);
  REQUIRE(t.candidates.size() == 6);
}

TEST_CASE("up axis: turning the model turns the detected axis with it", "[mesh][up]") {
  // The T and the tube stand equally well on either side of their up axis, so the rotated
  // up may come out as either sign; the axis itself must follow the rotation.
  for (const Mesh& shape : {make_t_shape().mesh, make_tube({1.0, 4.0, 24})}) {
    for (const Eigen::Matrix3d& R : z_to_each_axis()) {
      const Eigen::Vector3d expected = R * Eigen::Vector3d::UnitZ();
      const UpAxisChoice c = detect_up_axis(rotated(shape, R));
      INFO("expected +-" << expected.transpose() << ", got " << c.chosen.name);
      CHECK(std::abs(c.chosen.up.dot(expected)) == Approx(1).margin(1e-12));
    }
  }
}

TEST_CASE("up axis: a cone stands on its base, not on its tip", "[mesh][up]") {
  // A closed cone (base disk at z = 0, apex at z = 2): only +z is stable on a large footprint.
  Mesh cone;
  const int n = 32;
  std::vector<Vertex> ring;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * EIGEN_PI * i / n;
    ring.push_back(cone.add_vertex(Point_3(std::cos(a), std::sin(a), 0)));
  }
  const Vertex apex = cone.add_vertex(Point_3(0, 0, 2)), centre = cone.add_vertex(Point_3(0, 0, 0));
  for (int i = 0; i < n; ++i) {
    cone.add_face(ring[i], ring[(i + 1) % n], apex);
    cone.add_face(ring[(i + 1) % n], ring[i], centre);
  }
  for (const Eigen::Matrix3d& R : z_to_each_axis()) {
    const Eigen::Vector3d expected = R * Eigen::Vector3d::UnitZ();
    const UpAxisChoice c = detect_up_axis(rotated(cone, R));
    INFO("expected " << expected.transpose() << ", got " << c.chosen.name);
    CHECK(c.chosen.up.dot(expected) == Approx(1).margin(1e-12));
  }
}

TEST_CASE("up axis: CGAL's bunny00, cow and homer are y-up", "[mesh][up][cgal]") {
  for (const char* name : {"bunny00", "cow", "homer"}) {
    const std::optional<Mesh> mesh = test::cgal_test_mesh(name);
    if (!mesh) continue;
    const UpAxisChoice c = detect_up_axis(*mesh);
    INFO(name << ": " << c.chosen.name << " (support " << c.chosen.support << ")");
    CHECK(c.chosen.name == "y");
    CHECK(c.chosen.stable);
  }
}

TEST_CASE("up axis: an empty mesh is refused", "[mesh][up][errors]") {
  REQUIRE_THROWS_AS(detect_up_axis(Mesh()), zipit::Error);
}
