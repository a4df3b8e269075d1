// zipit's symmetric Dirichlet Newton against CGAL's ARAP parameterizer on one cut disk: a bumpy
// tube (radius 1 + 0.15 sin(4 theta) sin(2 pi z / length), so not developable) cut open along its
// seam by decompose(). Three runs, one each:
//   zipit       parameterize() on the tube: the seamless cylinder (Cyl and Str constraints), start
//               and elimination included;
//   zipit_free  the same Newton on the cut disk with a free boundary (one vertex and one
//               coordinate pinned), from zipit's own start: ARAP's problem, zipit's solver;
//   cgal_arap   ARAP_parameterizer_3 with CGAL's defaults on the cut disk (free boundary).
// ARAP's uv scale is arbitrary, so its uv is rescaled by the uniform factor minimizing the
// symmetric Dirichlet energy before that energy is measured. Prints one JSON line with every
// run's wall and CPU seconds (this process's CPU time: the machine may be shared), final normalized energy (4 = isometry) and flipped triangles, and the ratios.
//
// Usage: bench_compare [faces]   (default 30000)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include <Eigen/Geometry>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include "bench_util.hpp"
#include "uv_fit.hpp"
#include "zipit/zipit.hpp"
#include "zipit/param/initial_parameterization.hpp"
#include "zipit/param/symmetric_dirichlet.hpp"
#include "zipit/param/symmetric_dirichlet_problem.hpp"
#include "zipit/param/symmetric_dirichlet_solver.hpp"

namespace {

namespace SMP = CGAL::Surface_mesh_parameterization;
using zipit::bench::Stopwatch;
constexpr double pi = 3.14159265358979323846;

struct Run {
  double seconds = 0, cpu_seconds = 0, energy = 0;
  int flipped = 0, iterations = -1;
};

zipit::Mesh bumpy_tube(double faces) {
  zipit::TubeOptions o;
  o.segments = int(std::lround(std::sqrt(faces / 1.47)));
  zipit::Mesh mesh = zipit::make_tube(o);
  for (zipit::Vertex v : mesh.vertices()) {
    const zipit::Point_3 p = mesh.point(v);
    const double theta = std::atan2(p.y(), p.x());
    const double s = 1 + 0.15 * std::sin(4 * theta) * std::sin(2 * pi * p.z() / o.length);
    mesh.point(v) = zipit::Point_3(s * p.x(), s * p.y(), p.z());
  }
  return mesh;
}

Eigen::VectorXd uv_vector(const zipit::Mesh& disk, const std::vector<Eigen::Vector2d>& uv) {
  Eigen::VectorXd X(2 * Eigen::Index(disk.number_of_vertices()));
  for (std::size_t i = 0; i < uv.size(); ++i) X.segment<2>(2 * Eigen::Index(i)) = uv[i];
  return X;
}

double cpu_since(std::clock_t start) { return double(std::clock() - start) / CLOCKS_PER_SEC; }

Run run_zipit(const zipit::Mesh& tube, const zipit::Decomposition& d) {
  const std::clock_t cpu = std::clock();
  Stopwatch clock;
  const zipit::Parameterization p = zipit::parameterize(tube, d);
  Run r;
  r.seconds = clock.seconds();
  r.cpu_seconds = cpu_since(cpu);
  r.energy = p.energy;
  r.flipped = p.flipped;
  r.iterations = p.iterations;
  return r;
}

// Free boundary: pin vertex a and the y of vertex b after turning the start so b is level with a
// (the energy ignores translations and rotations).
Run run_zipit_free(const zipit::Decomposition& d) {
  const std::clock_t cpu = std::clock();
  Stopwatch clock;
  const zipit::UvLayout layout = zipit::uv_layout(d);
  zipit::ParamStart start = zipit::parameterization_start(d, layout);
  Eigen::VectorXd& X = start.X;
  const Eigen::Index a = 0, b = X.size() / 2 - 1;
  const Eigen::Vector2d origin = X.segment<2>(2 * a), ab = X.segment<2>(2 * b) - origin;
  const Eigen::Matrix2d turn = Eigen::Rotation2Dd(-std::atan2(ab.y(), ab.x())).toRotationMatrix();
  for (Eigen::Index i = 0; i < X.size() / 2; ++i) X.segment<2>(2 * i) = origin + turn * (X.segment<2>(2 * i) - origin);
  const zipit::SymmetricDirichletProblem problem =
      zipit::problem_with_fixed_coordinates(std::move(start.rest), X, {2 * a, 2 * a + 1, 2 * b + 1});
  zipit::SymmetricDirichletSolver solver(problem, problem.N.transpose() * X);
  const zipit::SolverResult result = solver.solve();
  Run r;
  r.seconds = clock.seconds();
  r.cpu_seconds = cpu_since(cpu);
  r.energy = result.energy;
  r.flipped = zipit::flipped_triangles(problem.rest, solver.uv());
  r.iterations = result.iterations;
  return r;
}

Run run_arap(const zipit::Mesh& cut) {
  zipit::Mesh disk = cut; // ARAP writes a uv property into the mesh
  auto uvmap = disk.add_property_map<zipit::Vertex, zipit::Point_2>("v:arap_uv").first;
  Run r;
  const std::clock_t cpu = std::clock();
  Stopwatch clock;
  const zipit::Halfedge border = CGAL::Polygon_mesh_processing::longest_border(disk).first;
  const SMP::Error_code err = SMP::parameterize(disk, SMP::ARAP_parameterizer_3<zipit::Mesh>(), border, uvmap);
  r.seconds = clock.seconds();
  r.cpu_seconds = cpu_since(cpu);
  if (err != SMP::OK) {
    std::fprintf(stderr, "bench_compare: CGAL ARAP failed: %s\n", SMP::get_error_message(err));
    r.energy = HUGE_VAL;
    return r;
  }
  std::vector<Eigen::Vector2d> uv(disk.number_of_vertices());
  for (zipit::Vertex v : disk.vertices()) uv[v.idx()] = Eigen::Vector2d(uvmap[v].x(), uvmap[v].y());
  zipit::RestTriangles rest;
  zipit::append_rest_triangles(disk, 0, rest);
  Eigen::VectorXd X = uv_vector(disk, uv);
  zipit::bench::unmirror(rest, X);
  X *= zipit::bench::best_uniform_scale(rest, X);
  r.flipped = zipit::flipped_triangles(rest, X);
  r.energy = zipit::symmetric_dirichlet_energy(rest, X);
  return r;
}

// A JSON number, or null for infinity / NaN (JSON has neither).
std::string number(double v, const char* format) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

} // namespace

int main(int argc, char** argv) {
  zipit::keep_freed_memory(); // as the command line does
  const double faces = argc > 1 ? std::atof(argv[1]) : 3e4;
  try {
    const zipit::Mesh tube = bumpy_tube(faces);
    const zipit::Decomposition d = zipit::decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
    const zipit::Mesh& disk = d.cylinders.front().cut.mesh;
    const Run zipit_run = run_zipit(tube, d), free_run = run_zipit_free(d), arap = run_arap(disk);
    std::printf("{\"bench\":\"compare\",\"mesh\":\"bumpy_tube\",\"faces\":%zu,\"disk_vertices\":%zu,"
                "\"linear_solver\":\"%s\","
                "\"zipit_seconds\":%s,\"zipit_cpu_seconds\":%s,\"zipit_iterations\":%d,\"zipit_energy\":%s,\"zipit_flipped\":%d,"
                "\"zipit_free_seconds\":%s,\"zipit_free_cpu_seconds\":%s,\"zipit_free_iterations\":%d,\"zipit_free_energy\":%s,"
                "\"zipit_free_flipped\":%d,"
                "\"arap_seconds\":%s,\"arap_cpu_seconds\":%s,\"arap_energy\":%s,\"arap_flipped\":%d,"
                "\"ratio_zipit_arap\":%s,\"ratio_zipit_free_arap\":%s,\"cpu_ratio_zipit_arap\":%s,"
                "\"cpu_ratio_zipit_free_arap\":%s}\n",
                tube.number_of_faces(), disk.number_of_vertices(), zipit::SparseCholesky::backend(),
                number(zipit_run.seconds, "%.4f").c_str(), number(zipit_run.cpu_seconds, "%.4f").c_str(), zipit_run.iterations,
                number(zipit_run.energy, "%.6f").c_str(), zipit_run.flipped, number(free_run.seconds, "%.4f").c_str(),
                number(free_run.cpu_seconds, "%.4f").c_str(), free_run.iterations, number(free_run.energy, "%.6f").c_str(), free_run.flipped,
                number(arap.seconds, "%.4f").c_str(), number(arap.cpu_seconds, "%.4f").c_str(), number(arap.energy, "%.6f").c_str(), arap.flipped,
                number(zipit_run.seconds / arap.seconds, "%.4f").c_str(),
                number(free_run.seconds / arap.seconds, "%.4f").c_str(),
                number(zipit_run.cpu_seconds / arap.cpu_seconds, "%.4f").c_str(),
                number(free_run.cpu_seconds / arap.cpu_seconds, "%.4f").c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_compare: %s\n", e.what());
    return 1;
  }
}
