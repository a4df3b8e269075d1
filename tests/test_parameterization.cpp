#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseQR>

#include "test_support.hpp"
#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/param/constraints.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/param/detail/symmetric_dirichlet_kernel.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/param/initial_parameterization.hpp"
#include "zipit/param/symmetric_dirichlet.hpp"
#include "zipit/param/symmetric_dirichlet_problem.hpp"
#include "zipit/param/symmetric_dirichlet_solver.hpp"

using namespace zipit;
constexpr double pi = 3.14159265358979323846;

namespace {

Eigen::Index rank_of(const Eigen::SparseMatrix<double>& A) {
  Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr;
  qr.setPivotThreshold(1e-9);
  qr.compute(A);
  return qr.rank();
}

double kernel_energy(const Eigen::Matrix2d& J) { return J.squaredNorm() * (1 + 1 / std::pow(J.determinant(), 2)); }

// Every cylinder's triangles, indexed like the stacked uv of `layout`.
RestTriangles rest_triangles(const Decomposition& d, const UvLayout& layout) {
  RestTriangles rest;
  for (const Cylinder& c : d.cylinders) append_rest_triangles(c.cut.mesh, Eigen::Index(layout.offset[c.label]), rest);
  return rest;
}

// Flipped or degenerate triangles of the Tutte start.
int start_flips(const Decomposition& d) {
  const UvLayout layout = uv_layout(d);
  return flipped_triangles(rest_triangles(d, layout), initial_parameterization(d, layout));
}

// Random Jacobians near the identity with det J >= 0.2, up to 20 of them.
std::vector<Eigen::Matrix2d> orientation_preserving_jacobians(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<Eigen::Matrix2d> found;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix2d J;
    J << 1 + u(rng), u(rng), u(rng), 1 + u(rng);
    if (J.determinant() >= 0.2) found.push_back(J);
  }
  return found;
}

} // namespace

TEST_CASE("constraints: C N = 0, N has full rank and the free count is 2n - rank C", "[constraints]") {
  TShapeOptions o;
  o.resolution = 6;
  const TShape tee = make_t_shape(o);
  const Mesh tube = make_tube({1.0, 3.0, 12});
  for (int which = 0; which < 2; ++which) {
    const Mesh& mesh = which ? tee.mesh : tube;
    const Decomposition d = decompose(mesh, which ? tee.labels : std::vector<int>(tube.number_of_faces(), 0));
    const ConstraintSystem system = build_constraints(mesh, d);
    const ReducedBasis basis = eliminate(system);
    const Eigen::SparseMatrix<double> C = system.matrix();
    INFO((which ? "T shape" : "tube"));
    CHECK((C * basis.N).norm() < 1e-12);
    CHECK(rank_of(basis.N) == basis.N.cols());
    CHECK(Eigen::Index(basis.free_variables.size()) == C.cols() - rank_of(C));
    CHECK(basis.free_variables.size() == std::size_t(C.cols()) - (system.rows.size() - basis.redundant_rows));
    if (!which) {
      // Lone tube: 2 per cut vertex, minus 2 per seam edge (Cyl), one per loop edge (Str),
      // 2 for the gauge, plus the one Str row that Cyl and the other loop already imply.
      const CutCylinder& cut = d.cylinders[0].cut;
      const std::size_t expected = 2 * cut.mesh.number_of_vertices() - 2 * (cut.seam_a.size() - 1) -
                                   (cut.open_loop.size() - 1) - (cut.far_loop.size() - 1) - 2 + 1;
      CHECK(basis.free_variables.size() == expected);
    }
  }
}

TEST_CASE("symmetric dirichlet: gradient and Hessian match finite differences", "[param]") {
  for (const Eigen::Matrix2d& J : orientation_preserving_jacobians(7)) {
    Eigen::Vector4d g;
    Eigen::Matrix4d H, Hp;
    detail::symmetric_dirichlet_derivatives(J, false, g, H);
    detail::symmetric_dirichlet_derivatives(J, true, g, Hp);
    const double h = 1e-6;
    for (int k = 0; k < 4; ++k) {
      Eigen::Matrix2d Jp = J, Jm = J;
      Jp(k / 2, k % 2) += h;
      Jm(k / 2, k % 2) -= h;
      REQUIRE(g[k] == Approx((kernel_energy(Jp) - kernel_energy(Jm)) / (2 * h)).epsilon(1e-6).margin(1e-7));
      Eigen::Vector4d gp, gm;
      Eigen::Matrix4d unused;
      detail::symmetric_dirichlet_derivatives(Jp, false, gp, unused);
      detail::symmetric_dirichlet_derivatives(Jm, false, gm, unused);
      const Eigen::Vector4d column = (gp - gm) / (2 * h);
      for (int r = 0; r < 4; ++r) REQUIRE(H(r, k) == Approx(column[r]).epsilon(1e-5).margin(1e-6));
    }
    // The projected Hessian is positive semi-definite.
    REQUIRE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(Hp).eigenvalues().minCoeff() > -1e-9);
  }
  // d vec(J) / d uv matches a finite difference of the Jacobian.
  const Mesh tube = make_tube({1.0, 1.0, 6});
  RestTriangles rest;
  append_rest_triangles(tube, 0, rest);
  Eigen::VectorXd X = Eigen::VectorXd::Random(2 * Eigen::Index(tube.number_of_vertices()));
  const Eigen::Matrix<double, 4, 6> B = detail::jacobian_derivative(rest.inverse_edges[0]);
  for (int local = 0; local < 6; ++local) {
    Eigen::VectorXd Xp = X;
    Xp[2 * rest.corners[0][std::size_t(local / 2)] + local % 2] += 1.0;
    const Eigen::Matrix2d dJ = triangle_jacobian(rest, 0, Xp) - triangle_jacobian(rest, 0, X);
    for (int k = 0; k < 4; ++k) REQUIRE(dJ(k / 2, k % 2) == Approx(B(k, local)).margin(1e-12));
  }
}

TEST_CASE("symmetric dirichlet: SLIM's proxy has the energy's gradient", "[param][optimizer]") {
  const std::vector<Eigen::Matrix2d> jacobians = orientation_preserving_jacobians(11);
  REQUIRE(jacobians.size() > 10);
  for (const Eigen::Matrix2d& J : jacobians) {
    Eigen::Vector4d g, proxy_g;
    Eigen::Matrix4d h, proxy_h;
    detail::symmetric_dirichlet_derivatives(J, true, g, h);
    detail::slim_proxy_derivatives(J, proxy_g, proxy_h);
    REQUIRE((proxy_g - g).norm() < 1e-9 * g.norm() + 1e-12);
    // The proxy is a weighted least-squares term: its Hessian is positive definite.
    REQUIRE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(proxy_h).eigenvalues().minCoeff() > 0);
  }
}

TEST_CASE("parameterization: a developable tube unrolls to an isometry", "[param]") {
  TubeOptions o{1.3, 3.7, 24, 12, false};
  const Mesh tube = make_tube(o);
  const Decomposition d = decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
  for (ParamSolver solver : {ParamSolver::newton, ParamSolver::slim}) {
    ParamOptions options;
    options.solver = solver;
    options.relative_tolerance = 1e-12;
    const Parameterization p = parameterize(tube, d, options);
    INFO(p.solver);
    CHECK(p.energy == Approx(4.0).margin(1e-6));
    const double perimeter = 2 * o.segments * o.radius * std::sin(pi / o.segments);
    CHECK(p.cylinders[0].width == Approx(perimeter).epsilon(1e-6));
    CHECK(p.cylinders[0].height == Approx(o.length).epsilon(1e-6));
    CHECK(p.flipped == 0);
    CHECK(p.constraint_residual < 1e-9);
  }
}

TEST_CASE("parameterization: the T's start stays near-isometric as the mesh is refined", "[param]") {
  // The uniform Tutte start is squeezed near the junctions, more so the finer the mesh (energy
  // 21.5 at resolution 10, 58 at 28): the mean value start, taken where it is better, is not.
  for (int resolution : {10, 28}) {
    INFO("resolution " << resolution);
    TShapeOptions to;
    to.resolution = resolution;
    const TShape tee = make_t_shape(to);
    const Decomposition dt = decompose(tee.mesh, tee.labels);
    const UvLayout layout = uv_layout(dt);
    const RestTriangles rest = rest_triangles(dt, layout);
    const Eigen::VectorXd X = initial_parameterization(dt, layout);
    CHECK(flipped_triangles(rest, X) == 0);
    // Each cylinder's best shear and vertical stretch take it below 5.5 (5.53 and 6.28 without them).
    CHECK(symmetric_dirichlet_energy(rest, X) < 5.5);
    // ... and keep every constraint: loops straight, interfaces matching, seams periodic.
    CHECK((build_constraints(tee.mesh, dt).matrix() * X).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("parameterization: Newton's line search stretches short steps (the T in at most 10 iterations)", "[param]") {
  // Along the Newton direction the T's energy keeps falling well past the full step; with the
  // step doubled while it does, resolution 10 converges in 8 iterations (12 with full steps only).
  TShapeOptions to;
  to.resolution = 10;
  const TShape tee = make_t_shape(to);
  const Parameterization p = parameterize(tee.mesh, decompose(tee.mesh, tee.labels));
  CHECK(p.converged);
  CHECK(p.iterations <= 10);
  for (std::size_t k = 1; k < p.energy_history.size(); ++k) CHECK(p.energy_history[k] < p.energy_history[k - 1]);
}

TEST_CASE("parameterization: the T is seamless, straight and flip-free at every iteration", "[param]") {
  for (ParamSolver solver : {ParamSolver::newton, ParamSolver::slim}) {
    ParamOptions options;
    options.solver = solver;
    std::vector<double> seen;
    options.progress = [&](const ParamProgress& p) { seen.push_back(p.energy); };
    TShapeOptions to;
    to.resolution = 10;
    const TShape tee = make_t_shape(to);
    const Decomposition dt = decompose(tee.mesh, tee.labels);
    const Parameterization p = parameterize(tee.mesh, dt, options);
    INFO(p.solver);
    REQUIRE(p.converged);
    REQUIRE(p.flipped == 0);
    REQUIRE(p.energy < p.initial_energy);
    REQUIRE(seen.size() == std::size_t(p.iterations));
    // Every iterate has finite energy, i.e. no flipped triangle, and the energy never increases.
    for (std::size_t k = 1; k < p.energy_history.size(); ++k) {
      REQUIRE(std::isfinite(p.energy_history[k]));
      REQUIRE(p.energy_history[k] <= p.energy_history[k - 1]);
    }
    const double scale = p.cylinders[0].width;
    auto uv = [&](int c, Vertex v) { return p.X.segment<2>(2 * Eigen::Index(p.layout.offset[c] + v.idx())); };
    // Open and far loops are horizontal.
    for (const Cylinder& c : dt.cylinders) {
      for (const auto* loop : {&c.cut.open_loop, &c.cut.far_loop}) {
        for (Vertex v : *loop) REQUIRE(uv(c.label, v).y() == Approx(uv(c.label, loop->front()).y()).margin(1e-9 * scale));
      }
      REQUIRE(p.cylinders[c.label].height > 0);
    }
    // The two copies of every interface edge are related by a rotation by pi: opposite vectors.
    for (const Interface& arc : dt.interfaces) {
      const Cylinder &P = dt.cylinders[arc.cylinder_a], &Q = dt.cylinders[arc.cylinder_b];
      auto cut_vertex = [](const Cylinder& c, Vertex surface) {
        for (Vertex v : c.cut.far_loop) if (c.cut.surface_vertex[v.idx()] == surface) return v;
        return Mesh::null_vertex();
      };
      for (Halfedge h : arc.halfedges) {
        const Vertex s = tee.mesh.source(h), t = tee.mesh.target(h);
        if (s == P.seam.back() || t == P.seam.back() || s == Q.seam.back() || t == Q.seam.back()) continue; // two copies
        const Eigen::Vector2d dp = uv(P.label, cut_vertex(P, t)) - uv(P.label, cut_vertex(P, s));
        const Eigen::Vector2d dq = uv(Q.label, cut_vertex(Q, t)) - uv(Q.label, cut_vertex(Q, s));
        REQUIRE((dp + dq).norm() < 1e-9 * scale);
        REQUIRE(dp.norm() > 1e-6 * scale);
      }
    }
    CHECK(p.constraint_residual < 1e-9 * scale);
  }
}

TEST_CASE("parameterization: an auto-decomposed capsule parameterizes flip-free", "[param]") {
  const Mesh capsule = make_capsule({1.0, 4.0, 24});
  const AutoDecomposition a = auto_decompose(capsule, 3);
  const Parameterization p = parameterize(capsule, a.decomposition);
  CHECK(p.flipped == 0);
  CHECK(p.converged);
  CHECK(p.energy < p.initial_energy);
  CHECK(p.cylinders.size() == 3);
}

TEST_CASE("parameterization: a band-shaped cell split by auto_decompose starts flip-free", "[param][auto_decompose]") {
  // The middle Voronoi cell of a long capsule wraps around it (two transition loops). Cutting it
  // open with a one-face-wide strip handed to a neighbour gave that neighbour a tongue whose every
  // corner lies on its transition loop: the Tutte start squeezed it to degenerate triangles.
  const Mesh capsule = make_capsule({1.0, 8.0, 32});
  const AutoDecomposition a = auto_decompose(capsule, 3);
  REQUIRE(a.repairs > 0);
  CHECK(start_flips(a.decomposition) == 0);
  const Parameterization p = parameterize(capsule, a.decomposition);
  CHECK(p.flipped == 0);
  CHECK(p.converged);
  CHECK(p.energy < p.initial_energy);
}

TEST_CASE("parameterization: homer in six cylinders starts and ends flip-free", "[param][cgal]") {
  const std::optional<Mesh> homer = test::cgal_test_mesh("homer");
  if (!homer) return;
  const Mesh& mesh = *homer;
  const AutoDecomposition a = auto_decompose(mesh, 6);
  CHECK(start_flips(a.decomposition) == 0);
  const Parameterization p = parameterize(mesh, a.decomposition);
  CHECK(p.flipped == 0);
  CHECK(p.converged);
  CHECK(std::isfinite(p.initial_energy));
  CHECK(p.energy < p.initial_energy);
  // With the shear-and-stretch start and the longer steps: start 418 (3141 from the Tutte layouts
  // alone) and 29 iterations (67); with the heights evened out, the exact-Hessian refinement and
  // the vertex sweeps: start 98 and 9 iterations.
  CHECK(p.initial_energy < 200);
  CHECK(p.iterations <= 15);
}

TEST_CASE("parameterization: Newton with the exact-Hessian refinement and vertex sweeps ends no higher than plain "
          "projected Newton, flip-free, in at most 15 iterations",
          "[param][cgal]") {
  for (const char* name : {"cow", "homer", "camel"}) {
    const std::optional<Mesh> found = test::cgal_test_mesh(name);
    if (!found) continue;
    INFO(name);
    const Mesh& mesh = *found;
    const AutoDecomposition a = auto_decompose(mesh, 6);
    const ConstraintSystem system = build_constraints(mesh, a.decomposition);
    const ReducedBasis basis = eliminate(system);
    ParamStart start = parameterization_start(a.decomposition, system.layout);
    Eigen::VectorXd z(Eigen::Index(basis.free_variables.size()));
    for (std::size_t j = 0; j < basis.free_variables.size(); ++j) {
      z[Eigen::Index(j)] = start.X[Eigen::Index(basis.free_variables[j])];
    }
    const SymmetricDirichletProblem problem{std::move(start.rest), basis.N, {}};
    auto run = [&](SolverOptions options, bool check_each_step) {
      SymmetricDirichletSolver solver(problem, z, options);
      while (solver.iterations() < options.max_iterations) {
        const double before = solver.energy();
        const SolverStep step = solver.step();
        if (check_each_step && step.moved) {
          CHECK(step.energy < before);
          CHECK(flipped_triangles(problem.rest, solver.uv()) == 0);
          CHECK((problem.uv(solver.z()) - solver.uv()).cwiseAbs().maxCoeff() < 1e-9);
        }
        if (step.stop) break;
      }
      return std::pair<int, double>(solver.iterations(), solver.energy());
    };
    SolverOptions plain;
    plain.exact_hessian_iterations = 0;
    plain.vertex_sweeps = false;
    const auto [plain_iterations, plain_energy] = run(plain, false);
    const auto [iterations, energy] = run(SolverOptions{}, true);
    // cow 12 iterations (14 without the patch Newton in the tail; plain projected Newton: 51 from
    // this start, 33 from the Tutte heights), homer 9 (18, 29), camel 11 (20 without the patch,
    // 65 from the Tutte heights); energies cow 9.113520 (plain 9.113564, 9.115100), homer
    // 5.743761. Every step, the patch's included, lowers the energy and flips nothing.
    CHECK(iterations <= 15);
    CHECK(iterations < plain_iterations);
    CHECK(energy <= plain_energy * (1 + 1e-6));
  }
}

TEST_CASE("parameterization: auto-decomposed CGAL meshes start and end flip-free for k = 2..8", "[param][cgal][slow]") {
  for (const char* name : {"homer", "cow", "mushroom"}) {
    const std::optional<Mesh> found = test::cgal_test_mesh(name);
    if (!found) continue;
    const Mesh& mesh = *found;
    for (int k = 2; k <= 8; ++k) {
      INFO(name << ", k = " << k);
      const AutoDecomposition a = auto_decompose(mesh, k);
      CHECK(start_flips(a.decomposition) == 0);
      const Parameterization p = parameterize(mesh, a.decomposition);
      CHECK(p.flipped == 0);
      CHECK(p.converged);
    }
  }
}

TEST_CASE("parameterization: a long thin strip along a loop is refused naming the cylinder", "[param][errors]") {
  // An open tube whose last rings are removed except one column of quads: a strip two triangles
  // wide sticking out of the tube, every corner on the open loop. Split at its chords it still
  // squeezes flat against the loop's line once it is a dozen rings long; a short one is fine.
  const Mesh tube = make_tube({1.0, 10.0, 16, 41, false});
  auto labels_with_strip_from = [&](double z0) {
    std::vector<int> labels;
    for (Face f : tube.faces()) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (Vertex v : CGAL::vertices_around_face(tube.halfedge(f), tube)) {
        c += Eigen::Vector3d(tube.point(v).x(), tube.point(v).y(), tube.point(v).z()) / 3;
      }
      const double angle = std::atan2(c.y(), c.x());
      const bool strip = angle > 0 && angle < 2 * pi / 16;
      labels.push_back(c.z() > z0 && !strip ? -1 : 0);
    }
    return labels;
  };
  const Decomposition short_strip = decompose(tube, labels_with_strip_from(9.0));
  CHECK(start_flips(short_strip) == 0);
  CHECK(parameterize(tube, short_strip).flipped == 0);
  const Decomposition long_strip = decompose(tube, labels_with_strip_from(6.0));
  REQUIRE_THROWS_AS(parameterize(tube, long_strip), Error);
  REQUIRE_THROWS_WITH(parameterize(tube, long_strip),
                      Catch::Matchers::Contains("cylinder 0") && Catch::Matchers::Contains("squeezed flat") &&
                          Catch::Matchers::Contains("strip"));
}

TEST_CASE("parameterization: bad options are refused by the library's option names", "[param][errors]") {
  const Mesh tube = make_tube({1.0, 2.0, 8});
  const Decomposition d = decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
  ParamOptions negative;
  negative.max_iterations = -1;
  REQUIRE_THROWS_AS(parameterize(tube, d, negative), OptionError);
  REQUIRE_THROWS_WITH(parameterize(tube, d, negative), "param.max_iterations: must be >= 0");
  ParamOptions zero;
  zero.relative_tolerance = 0;
  try {
    zero.validate();
    FAIL("relative_tolerance = 0 accepted");
  } catch (const OptionError& e) {
    CHECK(e.option() == "param.relative_tolerance");
    CHECK(e.problem() == "must be positive");
  }
}
