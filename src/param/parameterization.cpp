#include "zipit/param/parameterization.hpp"

#include <chrono>
#include <string>
#include <utility>

#include <Eigen/LU>

#include "zipit/mesh/error.hpp"
#include "zipit/param/sparse_cholesky.hpp"
#include "zipit/param/symmetric_dirichlet.hpp"
#include "zipit/param/symmetric_dirichlet_problem.hpp"
#include "zipit/param/symmetric_dirichlet_solver.hpp"

namespace zipit {

void ParamOptions::validate() const { solver_options().validate("param"); }

SolverOptions ParamOptions::solver_options() const {
  SolverOptions o;
  o.method = solver;
  o.max_iterations = max_iterations;
  o.relative_tolerance = relative_tolerance;
  o.progress = progress;
  return o;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void require_cut_meshes(const Decomposition& d) {
  for (const Cylinder& c : d.cylinders) {
    if (c.cut.mesh.number_of_faces() == 0) {
      throw Error("parameterization needs the cut cylinders: decompose with build_cut_meshes = true");
    }
  }
}

// What to tell the user when the Tutte start squeezed triangles flat. The uniform Tutte
// embedding of a cut cylinder is flip-free in exact arithmetic; in double precision it
// degenerates only where a long, thin strip of faces has every corner on one loop, which is laid
// out as one straight line: the strip is squeezed against it exponentially in its length.
std::string squeezed_message(const Decomposition& d, const RestTriangles& rest, const Eigen::VectorXd& X) {
  int count = 0;
  std::size_t first = 0;
  for (std::size_t t = 0; t < rest.area.size(); ++t) {
    if (!(triangle_jacobian(rest, t, X).determinant() > 0)) {
      if (count++ == 0) first = t;
    }
  }
  std::size_t local = first;
  const Cylinder* where = &d.cylinders.front();
  for (const Cylinder& c : d.cylinders) {
    where = &c;
    if (local < c.cut.mesh.number_of_faces()) break;
    local -= c.cut.mesh.number_of_faces();
  }
  return "parameterization: cylinder " + std::to_string(where->label) + " cannot be laid out flip-free: " +
         std::to_string(count) + " triangle" + (count == 1 ? " is" : "s are") + " squeezed flat, first near face " +
         std::to_string(where->cut.surface_face[local].idx()) +
         " of the mesh, where a long strip of the cylinder's faces, one or two faces wide, has all its "
         "corners on one of its boundary loops (each loop is laid out on a straight line); relabel the strip "
         "(give it to the region or hole beside it) or make it wider";
}

// The free variables' values in a feasible X: X[free_variables[j]] = z_j.
Eigen::VectorXd free_values(const ReducedBasis& basis, const Eigen::VectorXd& X) {
  Eigen::VectorXd z(Eigen::Index(basis.free_variables.size()));
  for (std::size_t j = 0; j < basis.free_variables.size(); ++j) z[Eigen::Index(j)] = X[Eigen::Index(basis.free_variables[j])];
  return z;
}

// Every cylinder's uv, strip width (the seam translation) and height.
std::vector<CylinderParam> cylinder_params(const Decomposition& d, const UvLayout& layout, const Eigen::VectorXd& X) {
  std::vector<CylinderParam> cylinders;
  for (const Cylinder& c : d.cylinders) {
    CylinderParam p;
    const std::size_t base = layout.offset[c.label];
    for (std::size_t v = 0; v < c.cut.mesh.number_of_vertices(); ++v) p.uv.push_back(X.segment<2>(2 * Eigen::Index(base + v)));
    p.width = p.uv[c.cut.seam_a[0].idx()].x() - p.uv[c.cut.seam_b[0].idx()].x();
    p.height = p.uv[c.cut.far_loop[0].idx()].y() - p.uv[c.cut.open_loop[0].idx()].y();
    cylinders.push_back(std::move(p));
  }
  return cylinders;
}

void record_solve(const SymmetricDirichletSolver& solver, const SolverResult& solved, Parameterization& result) {
  result.iterations = solved.iterations;
  result.converged = solved.converged;
  result.initial_energy = solved.initial_energy;
  result.energy = solved.energy;
  result.energy_history = solved.energy_history;
  result.X = solver.uv();
  result.flipped = flipped_triangles(solver.problem().rest, result.X);
}

} // namespace

Parameterization parameterize(const Mesh& mesh, const Decomposition& d, const ParamOptions& options) {
  options.validate();
  require_cut_meshes(d);
  Parameterization result;
  result.solver = options.solver == ParamSolver::newton ? "newton" : "slim";
  result.linear_solver = SparseCholesky::backend();

  auto clock = Clock::now();
  const ConstraintSystem system = build_constraints(mesh, d);
  ReducedBasis basis = eliminate(system);
  result.layout = system.layout;
  result.constraint_rows = system.rows.size();
  result.redundant_rows = basis.redundant_rows;
  result.free_variables = basis.free_variables.size();
  result.seconds_elimination = since(clock);

  clock = Clock::now();
  ParamStart start = parameterization_start(d, system.layout);
  if (flipped_triangles(start.rest, start.X) > 0) throw Error(squeezed_message(d, start.rest, start.X));
  const Eigen::VectorXd z = free_values(basis, start.X);
  const SymmetricDirichletProblem problem{std::move(start.rest), std::move(basis.N), {}}; // X = N z, exactly feasible
  result.seconds_init = since(clock);

  clock = Clock::now();
  SymmetricDirichletSolver solver(problem, z, options.solver_options());
  record_solve(solver, solver.solve(), result);
  result.seconds_solve = since(clock);

  result.constraint_residual = (system.matrix() * result.X).cwiseAbs().maxCoeff();
  result.cylinders = cylinder_params(d, system.layout, result.X);
  return result;
}

} // namespace zipit
