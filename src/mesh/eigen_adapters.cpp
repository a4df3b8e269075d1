#include "zipit/mesh/eigen_adapters.hpp"

#include <CGAL/boost/graph/helpers.h>

#include "zipit/mesh/error.hpp"

namespace zipit {

void mesh_to_matrices(const Mesh& mesh, Eigen::MatrixXd& V, Eigen::MatrixXi& F) {
  std::vector<int> row(mesh.num_vertices(), -1);
  V.resize(Eigen::Index(mesh.number_of_vertices()), 3);
  int next = 0;
  for (Vertex v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    V.row(next) << p.x(), p.y(), p.z();
    row[v.idx()] = next++;
  }
  F.resize(Eigen::Index(mesh.number_of_faces()), 3);
  int r = 0;
  for (Face f : mesh.faces()) {
    int c = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (c == 3) throw Error("mesh_to_matrices: face " + std::to_string(f.idx()) + " is not a triangle");
      F(r, c++) = row[v.idx()];
    }
    ++r;
  }
}

BuiltMesh mesh_from_matrices(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                             const MeshCheckOptions& options) {
  if (V.cols() != 3) {
    throw Error("vertex matrix V must have 3 columns (x, y, z); it has " + std::to_string(V.cols()));
  }
  if (F.rows() > 0 && F.cols() < 3) {
    throw Error("face matrix F needs at least 3 columns; it has " + std::to_string(F.cols()));
  }
  PolygonSoup soup;
  soup.points.reserve(std::size_t(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) soup.points.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  soup.polygons.reserve(std::size_t(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::vector<std::size_t> polygon;
    for (Eigen::Index c = 0; c < F.cols(); ++c) {
      if (F(f, c) < 0) {
        throw Error("face " + std::to_string(f) + " has a negative vertex index " +
                    std::to_string(F(f, c)));
      }
      polygon.push_back(std::size_t(F(f, c)));
    }
    soup.polygons.push_back(std::move(polygon));
  }
  return build_mesh(std::move(soup), options);
}

} // namespace zipit
