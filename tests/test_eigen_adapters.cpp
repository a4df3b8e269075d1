#include <catch2/catch.hpp>

#include "zipit/mesh/eigen_adapters.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

TEST_CASE("eigen_adapters: mesh -> V, F -> mesh keeps vertices and faces", "[eigen]") {
  const Mesh torus = make_torus({2.0, 0.5, 24});
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  mesh_to_matrices(torus, V, F);
  REQUIRE(V.rows() == Eigen::Index(torus.number_of_vertices()));
  REQUIRE(F.rows() == Eigen::Index(torus.number_of_faces()));
  const Mesh back = mesh_from_matrices(V, F).mesh;
  REQUIRE(back.number_of_faces() == torus.number_of_faces());
  for (Vertex v : torus.vertices()) REQUIRE(back.point(v) == torus.point(v));
  Eigen::MatrixXi F2;
  Eigen::MatrixXd V2;
  mesh_to_matrices(back, V2, F2);
  CHECK((F2 - F).cwiseAbs().maxCoeff() == 0);
}

TEST_CASE("eigen_adapters: wrong shapes and indices are refused", "[eigen][errors]") {
  Eigen::MatrixXd V(3, 2);
  V.setZero();
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  REQUIRE_THROWS_WITH(mesh_from_matrices(V, F), Contains("V must have 3 columns"));
  Eigen::MatrixXd V3(3, 3);
  V3 << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  F << 0, -1, 2;
  REQUIRE_THROWS_WITH(mesh_from_matrices(V3, F), Contains("negative vertex index"));
  Eigen::MatrixXi F2(1, 2);
  F2 << 0, 1;
  REQUIRE_THROWS_WITH(mesh_from_matrices(V3, F2), Contains("at least 3 columns"));
}
