#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_build.hpp"
#include "zipit/param/sparse_cholesky.hpp"
#include "zipit/param/symmetric_dirichlet_problem.hpp"
#include "zipit/param/symmetric_dirichlet_solver.hpp"

using namespace zipit;

namespace {

// The square [-1, 1]^2 on an n x n grid lifted to z = bump * exp(-4 r^2): a disk, faces oriented
// upwards, so its projection to the plane is a flip-free start. Vertex i + (n + 1) j sits at
// grid point (i, j).
Mesh height_field(int n, double bump) {
  PolygonSoup soup;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      soup.points.emplace_back(x, y, bump * std::exp(-4 * (x * x + y * y)));
    }
  }
  auto at = [n](int i, int j) { return std::size_t(i + (n + 1) * j); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      soup.polygons.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      soup.polygons.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return build_mesh(soup).mesh;
}

// Stacked uv of the mesh's vertices mapped by f(x, y).
template <class F> Eigen::VectorXd planar_map(const Mesh& mesh, F&& f) {
  Eigen::VectorXd X(2 * Eigen::Index(mesh.number_of_vertices()));
  for (Vertex v : mesh.vertices()) X.segment<2>(2 * Eigen::Index(v.idx())) = f(mesh.point(v).x(), mesh.point(v).y());
  return X;
}

Eigen::VectorXd projection(const Mesh& mesh) {
  return planar_map(mesh, [](double x, double y) { return Eigen::Vector2d(x, y); });
}

// Free boundary: the energy ignores translations and rotations, so the corner (-1, -1) is
// pinned and so is the y of the corner (1, -1), which the grid puts level with it.
SymmetricDirichletProblem free_disk(const Mesh& mesh, int n, const Eigen::VectorXd& X) {
  RestTriangles rest;
  append_rest_triangles(mesh, 0, rest);
  return problem_with_fixed_coordinates(std::move(rest), X, {0, 1, 2 * Eigen::Index(n) + 1});
}

Eigen::VectorXd start_of(const SymmetricDirichletProblem& problem, const Eigen::VectorXd& X) {
  return problem.N.transpose() * X;
}

// A bumpy height field, its projection as the start, and the free-boundary problem on it.
struct BumpyDisk {
  int n;
  Mesh mesh;
  Eigen::VectorXd X;
  SymmetricDirichletProblem problem;
  Eigen::VectorXd z() const { return start_of(problem, X); }
};

BumpyDisk bumpy_disk(int n, double bump) {
  BumpyDisk d{n, height_field(n, bump), {}, {}};
  d.X = projection(d.mesh);
  d.problem = free_disk(d.mesh, n, d.X);
  return d;
}

SolverOptions with(SolverMethod method, double relative_tolerance = 1e-6, int max_iterations = 200) {
  SolverOptions o;
  o.method = method;
  o.relative_tolerance = relative_tolerance;
  o.max_iterations = max_iterations;
  return o;
}

const char* name(SolverMethod m) { return m == SolverMethod::newton ? "newton" : "slim"; }

} // namespace

TEST_CASE("optimizer: Newton and SLIM flatten a bumpy disk to the same energy", "[optimizer]") {
  const BumpyDisk disk = bumpy_disk(12, 0.6);
  const SymmetricDirichletProblem& problem = disk.problem;
  double energy[2];
  for (SolverMethod method : {SolverMethod::newton, SolverMethod::slim}) {
    INFO(name(method));
    SymmetricDirichletSolver solver(problem, disk.z(), with(method, 1e-12, 2000));
    const SolverResult r = solver.solve();
    REQUIRE(r.converged);
    CHECK(r.stop != SolverStop::max_iterations);
    CHECK(r.energy < r.initial_energy - 0.05); // the projection is far from the optimum
    CHECK(r.energy == solver.energy());
    CHECK(r.energy_history.size() == std::size_t(r.iterations) + 1);
    CHECK(flipped_triangles(problem.rest, solver.uv()) == 0);
    energy[method == SolverMethod::slim] = r.energy;
  }
  CHECK(energy[1] == Approx(energy[0]).epsilon(1e-6));
}

TEST_CASE("optimizer: the decrement test stops Newton no later, within the tolerance", "[optimizer]") {
  const BumpyDisk disk = bumpy_disk(12, 0.8);
  SolverOptions on = with(SolverMethod::newton), off = on;
  off.decrement_stop = false;
  SymmetricDirichletSolver a(disk.problem, disk.z(), on), b(disk.problem, disk.z(), off);
  const SolverResult ra = a.solve(), rb = b.solve();
  REQUIRE(ra.converged);
  REQUIRE(rb.converged);
  CHECK(ra.stop == SolverStop::small_decrease);
  CHECK(ra.iterations <= rb.iterations);
  CHECK(ra.energy_history.size() == std::size_t(ra.iterations) + 1);
  // Stopped where the model promised less than half the tolerance: within it of the other stop.
  CHECK(ra.energy <= rb.energy * (1 + on.relative_tolerance));
  CHECK(flipped_triangles(disk.problem.rest, a.uv()) == 0);
}

TEST_CASE("optimizer: a flat disk from a sheared start becomes an isometry", "[optimizer]") {
  const int n = 10;
  const Mesh square = height_field(n, 0.0);
  // det of the start's Jacobian [[0.6, 0.4 y], [0, 1.5]] is 0.9 everywhere: flip-free.
  const Eigen::VectorXd X = planar_map(square, [](double x, double y) { return Eigen::Vector2d(0.6 * x + 0.2 * y * y, 1.5 * y); });
  const SymmetricDirichletProblem problem = free_disk(square, n, X);
  for (SolverMethod method : {SolverMethod::newton, SolverMethod::slim}) {
    INFO(name(method));
    SymmetricDirichletSolver solver(problem, start_of(problem, X), with(method, 1e-14, 2000));
    const SolverResult r = solver.solve();
    CHECK(r.converged);
    CHECK(r.initial_energy > 4.5);
    CHECK(r.energy == Approx(4.0).margin(1e-8)); // 4 is the energy of an isometry, its minimum
  }
}

TEST_CASE("optimizer: every step lowers the energy, flips nothing and keeps the pinned coordinates", "[optimizer]") {
  const BumpyDisk disk = bumpy_disk(12, 0.8);
  const SymmetricDirichletProblem& problem = disk.problem;
  for (SolverMethod method : {SolverMethod::newton, SolverMethod::slim}) {
    INFO(name(method));
    SymmetricDirichletSolver solver(problem, disk.z(), with(method));
    double previous = solver.energy();
    int moves = 0;
    for (int k = 0; k < 300; ++k) {
      const SolverStep s = solver.step();
      if (!s.moved) {
        REQUIRE(s.stop);
        CHECK(s.step_length == 0);
        CHECK(solver.energy() == previous);
        break;
      }
      ++moves;
      REQUIRE(s.energy < previous);
      REQUIRE(s.energy == solver.energy());
      REQUIRE(s.step_length > 0);
      REQUIRE(s.step_length < s.flip_free_step); // short of the first flip
      REQUIRE(flipped_triangles(problem.rest, solver.uv()) == 0);
      // X stays N z + x0, and the pinned coordinates do not move at all.
      REQUIRE((solver.uv() - problem.uv(solver.z())).cwiseAbs().maxCoeff() < 1e-12);
      for (Eigen::Index i : {Eigen::Index(0), Eigen::Index(1), 2 * Eigen::Index(disk.n) + 1}) REQUIRE(solver.uv()[i] == disk.X[i]);
      previous = s.energy;
      if (s.stop) break;
    }
    CHECK(moves > 2);
    CHECK(solver.iterations() == moves);
    CHECK(solver.energy_history().size() == std::size_t(moves) + 1);
  }
}

TEST_CASE("optimizer: the progress callback is called once per iteration", "[optimizer]") {
  const BumpyDisk disk = bumpy_disk(8, 0.6);
  const SymmetricDirichletProblem& problem = disk.problem;
  for (SolverMethod method : {SolverMethod::newton, SolverMethod::slim}) {
    INFO(name(method));
    std::vector<SolverProgress> seen;
    SolverOptions options = with(method);
    options.progress = [&](const SolverProgress& p) { seen.push_back(p); };
    SymmetricDirichletSolver solver(problem, disk.z(), options);
    const SolverResult r = solver.solve();
    REQUIRE(r.iterations > 0);
    REQUIRE(seen.size() == std::size_t(r.iterations));
    for (std::size_t k = 0; k < seen.size(); ++k) {
      CHECK(seen[k].iteration == int(k) + 1);
      CHECK(seen[k].energy == r.energy_history[k + 1]);
    }
  }
}

TEST_CASE("optimizer: solve() stops unconverged after max_iterations, counting earlier steps", "[optimizer]") {
  const BumpyDisk disk = bumpy_disk(8, 0.8);
  const SymmetricDirichletProblem& problem = disk.problem;
  SymmetricDirichletSolver solver(problem, disk.z(), with(SolverMethod::slim, 1e-12, 3));
  REQUIRE(solver.step().moved);
  const SolverResult r = solver.solve();
  CHECK(r.iterations == 3);
  CHECK_FALSE(r.converged);
  CHECK(r.stop == SolverStop::max_iterations);
  SymmetricDirichletSolver idle(problem, disk.z(), with(SolverMethod::newton, 1e-6, 0));
  CHECK(idle.solve().iterations == 0);
  CHECK(idle.energy() == idle.energy_history().front());
}

TEST_CASE("optimizer: a flipped start is refused", "[optimizer][errors]") {
  const int n = 6;
  const Mesh disk = height_field(n, 0.3);
  // Mirrored: every triangle flipped.
  const Eigen::VectorXd mirrored = planar_map(disk, [](double x, double y) { return Eigen::Vector2d(-x, y); });
  const SymmetricDirichletProblem problem = free_disk(disk, n, mirrored);
  REQUIRE_THROWS_AS(SymmetricDirichletSolver(problem, start_of(problem, mirrored)), Error);
  REQUIRE_THROWS_WITH(SymmetricDirichletSolver(problem, start_of(problem, mirrored)),
                      Catch::Matchers::Contains("72 of 72 triangles flipped"));
  // One inner vertex pushed across its neighbours: only the triangles around it flip.
  Eigen::VectorXd folded = projection(disk);
  const Eigen::Index inner = 2 + (n + 1) * 2; // grid point (2, 2)
  folded[2 * inner] += 3.0 / n;
  const SymmetricDirichletProblem fold = free_disk(disk, n, folded);
  REQUIRE_THROWS_WITH(SymmetricDirichletSolver(fold, start_of(fold, folded)), Catch::Matchers::Contains("flipped"));
}

TEST_CASE("optimizer: inconsistent problems and options are refused", "[optimizer][errors]") {
  const BumpyDisk disk = bumpy_disk(4, 0.3);
  const SymmetricDirichletProblem& problem = disk.problem;
  const Eigen::VectorXd z = disk.z();
  REQUIRE_THROWS_WITH(SymmetricDirichletSolver(problem, Eigen::VectorXd::Zero(z.size() - 1)),
                      Catch::Matchers::Contains("unknowns"));
  SymmetricDirichletProblem short_offset = problem;
  short_offset.x0.conservativeResize(3);
  REQUIRE_THROWS_WITH(SymmetricDirichletSolver(short_offset, z), Catch::Matchers::Contains("x0 has 3 entries"));
  SymmetricDirichletProblem few_rows = problem;
  few_rows.N = problem.N.topRows(10);
  few_rows.x0.resize(0);
  REQUIRE_THROWS_WITH(SymmetricDirichletSolver(few_rows, z), Catch::Matchers::Contains("corner names vertex"));
  REQUIRE_THROWS_AS(problem_with_fixed_coordinates(problem.rest, disk.X, {disk.X.size()}), Error);

  SolverOptions bad;
  bad.max_iterations = -1;
  try {
    const SymmetricDirichletSolver unused(problem, z, bad);
    FAIL("max_iterations = -1 accepted");
  } catch (const OptionError& e) {
    CHECK(e.option() == "solver.max_iterations");
  }
  bad = SolverOptions();
  bad.relative_tolerance = 0;
  REQUIRE_THROWS_WITH(bad.validate("mine"), "mine.relative_tolerance: must be positive");
}

TEST_CASE("sparse cholesky: solves a positive definite system and reports a singular one", "[optimizer]") {
  // The path Laplacian plus the identity, lower triangle only.
  const Eigen::Index n = 50;
  std::vector<Eigen::Triplet<double>> lower;
  for (Eigen::Index i = 0; i < n; ++i) {
    lower.emplace_back(i, i, 3.0);
    if (i + 1 < n) lower.emplace_back(i + 1, i, -1.0);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(lower.begin(), lower.end());
  const Eigen::SparseMatrix<double> full = A.selfadjointView<Eigen::Lower>();
  SparseCholesky cholesky;
  cholesky.analyze(A);
  REQUIRE(cholesky.factorize(A));
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2);
  CHECK((full * cholesky.solve(b) - b).norm() < 1e-12 * b.norm());
  // Refactorized with new values on the same pattern.
  A *= 2;
  REQUIRE(cholesky.factorize(A));
  CHECK((full * cholesky.solve(b) - 0.5 * b).norm() < 1e-12 * b.norm());

  Eigen::SparseMatrix<double> zero = A;
  zero *= 0.0;
  CHECK_FALSE(cholesky.factorize(zero));
  CHECK(std::string(SparseCholesky::backend()).size() > 0);
}
