// The param module's optimizer on a problem of the user's own: a hemisphere flattened with a free
// boundary. The start is a Tutte embedding on the unit circle (uniform weights, solved with
// zipit::SparseCholesky), which is flip-free; the unknowns are all uv except what removes the
// energy's null space: the energy ignores translations and rotations, so the pole is pinned and
// the start is turned until one boundary vertex lies level with it, whose y is pinned too.
// Prints the energy before and after, the iterations and the flipped triangles; exits 1 unless
// Newton converged to a lower energy without a flip.
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>

#include <CGAL/boost/graph/helpers.h>

#include <zipit/mesh/error.hpp>
#include <zipit/mesh/mesh_build.hpp>
#include <zipit/param/sparse_cholesky.hpp>
#include <zipit/param/symmetric_dirichlet_problem.hpp>
#include <zipit/param/symmetric_dirichlet_solver.hpp>

namespace {

constexpr double pi = 3.14159265358979323846;

// A unit hemisphere: the pole (vertex 0), then ring k = 1..rings of 6k vertices at polar angle
// (pi / 2) k / rings. Neighbouring rings are stitched by walking both in angle, so the triangles
// are near-equilateral.
zipit::Mesh make_hemisphere(int rings) {
  zipit::PolygonSoup soup;
  std::vector<std::size_t> previous{0};
  soup.points.emplace_back(0, 0, 1);
  for (int k = 1; k <= rings; ++k) {
    const double polar = 0.5 * pi * k / rings;
    std::vector<std::size_t> ring;
    for (int i = 0; i < 6 * k; ++i) {
      const double azimuth = 2 * pi * i / (6 * k);
      ring.push_back(soup.points.size());
      soup.points.emplace_back(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    }
    const std::size_t n0 = previous.size(), n1 = ring.size();
    for (std::size_t i0 = 0, i1 = 0; i0 < n0 || i1 < n1;) {
      // Advance on the ring whose next vertex comes first in angle: (i1 + 1) / n1 <= (i0 + 1) / n0.
      if (i0 == n0 || (i1 < n1 && (i1 + 1) * n0 <= (i0 + 1) * n1)) {
        soup.polygons.push_back({previous[i0 % n0], ring[i1], ring[(i1 + 1) % n1]});
        ++i1;
      } else {
        if (n0 > 1) soup.polygons.push_back({previous[i0], ring[i1 % n1], previous[(i0 + 1) % n0]}); // not at the pole
        ++i0;
      }
    }
    previous = ring;
  }
  return zipit::build_mesh(soup).mesh;
}

// Tutte's embedding: the boundary on the unit circle by arc length, every other vertex at the
// mean of its neighbours. With a convex boundary and positive weights it is flip-free.
Eigen::VectorXd tutte_on_circle(const zipit::Mesh& mesh) {
  const Eigen::Index n = Eigen::Index(mesh.number_of_vertices());
  std::vector<zipit::Vertex> border;
  zipit::Halfedge first = zipit::Mesh::null_halfedge();
  for (zipit::Halfedge h : mesh.halfedges()) {
    if (mesh.is_border(h)) first = h;
  }
  for (zipit::Halfedge h : CGAL::halfedges_around_face(first, mesh)) border.push_back(mesh.target(h));
  std::vector<double> length(border.size() + 1, 0.0);
  for (std::size_t k = 0; k < border.size(); ++k) {
    length[k + 1] = length[k] + std::sqrt(CGAL::squared_distance(mesh.point(border[k]), mesh.point(border[(k + 1) % border.size()])));
  }
  Eigen::VectorXd X = Eigen::VectorXd::Zero(2 * n);
  std::vector<char> on_border(std::size_t(n), 0);
  for (std::size_t k = 0; k < border.size(); ++k) {
    // Border halfedges run against the faces' orientation: clockwise, so the angle decreases.
    const double angle = -2 * pi * length[k] / length.back();
    X.segment<2>(2 * Eigen::Index(border[k].idx())) = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    on_border[border[k].idx()] = 1;
  }
  // The Laplacian of the inner vertices (symmetric positive definite); neighbours on the border
  // go to the right-hand side.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs_x = Eigen::VectorXd::Zero(n), rhs_y = Eigen::VectorXd::Zero(n);
  for (zipit::Vertex v : mesh.vertices()) {
    const Eigen::Index i = Eigen::Index(v.idx());
    if (on_border[v.idx()]) {
      entries.emplace_back(i, i, 1.0); // X_v = its circle position
      rhs_x[i] = X[2 * i];
      rhs_y[i] = X[2 * i + 1];
      continue;
    }
    for (zipit::Vertex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
      const Eigen::Index j = Eigen::Index(w.idx());
      entries.emplace_back(i, i, 1.0);
      if (on_border[w.idx()]) {
        rhs_x[i] += X[2 * j];
        rhs_y[i] += X[2 * j + 1];
      } else {
        entries.emplace_back(i, j, -1.0);
      }
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  zipit::SparseCholesky cholesky;
  cholesky.analyze(L);
  if (!cholesky.factorize(L)) throw zipit::Error("flatten_disk: the Tutte system is singular");
  const Eigen::VectorXd x = cholesky.solve(rhs_x), y = cholesky.solve(rhs_y);
  for (Eigen::Index i = 0; i < n; ++i) X.segment<2>(2 * i) = Eigen::Vector2d(x[i], y[i]);
  return X;
}

// Turns X about vertex a until vertex b lies level with it (the energy ignores rotations), so
// pinning a and the y of b removes the null space without holding the shape back.
void level(Eigen::VectorXd& X, Eigen::Index a, Eigen::Index b) {
  const Eigen::Vector2d origin = X.segment<2>(2 * a), d = X.segment<2>(2 * b) - origin;
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(-std::atan2(d.y(), d.x())).toRotationMatrix();
  for (Eigen::Index i = 0; i < X.size() / 2; ++i) X.segment<2>(2 * i) = origin + turn * (X.segment<2>(2 * i) - origin);
}

} // namespace

int main() {
  try {
    const zipit::Mesh mesh = make_hemisphere(12);
    Eigen::VectorXd X = tutte_on_circle(mesh);
    const Eigen::Index pole = 0, rim = Eigen::Index(mesh.number_of_vertices()) - 1;
    level(X, pole, rim);
    zipit::RestTriangles rest;
    zipit::append_rest_triangles(mesh, 0, rest);
    const zipit::SymmetricDirichletProblem problem =
        zipit::problem_with_fixed_coordinates(std::move(rest), X, {2 * pole, 2 * pole + 1, 2 * rim + 1});
    zipit::SymmetricDirichletSolver solver(problem, problem.N.transpose() * X);
    const zipit::SolverResult result = solver.solve();
    const int flipped = zipit::flipped_triangles(problem.rest, solver.uv());
    std::printf("flatten_disk: hemisphere, %zu triangles, %td unknowns; newton (%s): energy %.6f -> %.6f in %d "
                "iterations, %s, %d flipped\n",
                mesh.number_of_faces(), problem.unknowns(), zipit::SparseCholesky::backend(), result.initial_energy,
                result.energy, result.iterations, result.converged ? "converged" : "not converged", flipped);
    return result.converged && flipped == 0 && result.energy < result.initial_energy ? 0 : 1;
  } catch (const zipit::Error& e) {
    std::fprintf(stderr, "flatten_disk: %s\n", e.what());
    return 2;
  }
}
