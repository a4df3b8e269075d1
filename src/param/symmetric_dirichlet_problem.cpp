#include "zipit/param/symmetric_dirichlet_problem.hpp"

#include <string>
#include <utility>

#include "zipit/mesh/error.hpp"

namespace zipit {

Eigen::VectorXd SymmetricDirichletProblem::uv(const Eigen::VectorXd& z) const {
  // x0 empty, not a zero vector: adding zeros would turn the -0 of a product into +0.
  if (x0.size() == 0) return N * z;
  return N * z + x0;
}

void SymmetricDirichletProblem::validate() const {
  const std::string where = "symmetric Dirichlet problem: ";
  if (rest.area.empty()) throw Error(where + "there are no triangles");
  if (rest.corners.size() != rest.area.size() || rest.inverse_edges.size() != rest.area.size()) {
    throw Error(where + "the rest triangles' corners, inverse edges and areas differ in number");
  }
  if (N.rows() % 2 != 0) throw Error(where + "N has an odd number of rows; X stacks (x, y) per vertex");
  if (x0.size() != 0 && x0.size() != N.rows()) {
    throw Error(where + "x0 has " + std::to_string(x0.size()) + " entries, N has " + std::to_string(N.rows()) +
                " rows");
  }
  for (const auto& corner : rest.corners) {
    for (Eigen::Index v : corner) {
      if (v < 0 || 2 * v + 1 >= N.rows()) {
        throw Error(where + "a triangle corner names vertex " + std::to_string(v) + ", X has " +
                    std::to_string(N.rows() / 2) + " vertices");
      }
    }
  }
}

SymmetricDirichletProblem problem_with_fixed_coordinates(RestTriangles rest, const Eigen::VectorXd& X,
                                                         const std::vector<Eigen::Index>& fixed) {
  std::vector<char> is_fixed(std::size_t(X.size()), 0);
  for (Eigen::Index i : fixed) {
    if (i < 0 || i >= X.size()) {
      throw Error("symmetric Dirichlet problem: fixed coordinate " + std::to_string(i) + " is outside X (" +
                  std::to_string(X.size()) + " entries)");
    }
    is_fixed[std::size_t(i)] = 1;
  }
  SymmetricDirichletProblem problem;
  problem.rest = std::move(rest);
  problem.x0 = Eigen::VectorXd::Zero(X.size());
  std::vector<Eigen::Triplet<double>> select;
  for (Eigen::Index i = 0; i < X.size(); ++i) {
    if (is_fixed[std::size_t(i)]) problem.x0[i] = X[i];
    else select.emplace_back(i, Eigen::Index(select.size()), 1.0);
  }
  problem.N.resize(X.size(), Eigen::Index(select.size()));
  problem.N.setFromTriplets(select.begin(), select.end());
  return problem;
}

} // namespace zipit
