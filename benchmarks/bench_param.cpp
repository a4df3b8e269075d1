// Times parameterize() (Newton and SLIM) on the open tube and the paper's T at about 10k, 30k,
// 100k, 300k and 1M faces, and on CGAL's bunny00 and homer split by auto_decompose(mesh, 6).
// For comparison, CGAL's ARAP parameterizer on the same cut cylinders (free-boundary disks, so
// without zipit's seam, straight-loop and interface constraints), up to ~30k faces and on the two
// real meshes; its uv scale is arbitrary, so each cylinder's uv is rescaled uniformly by the
// factor minimizing the symmetric Dirichlet energy before that energy is measured.
// Prints one JSON line per run.
//
// Usage: bench_param [max_faces [mesh_dir [min_faces]]]
//   max_faces  skip the procedural sizes above it (default 1e6; 0 runs only the real meshes)
//   mesh_dir   defaults to $ZIPIT_DATA_DIR or ~/.cache/zipit/cgal-meshes (scripts/fetch-test-data.sh)
//   min_faces  skip the procedural sizes below it (default 0), to resume a long run
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include "bench_util.hpp"
#include "uv_fit.hpp"
#include "zipit/zipit.hpp"
#include "zipit/param/symmetric_dirichlet.hpp"

namespace {

namespace fs = std::filesystem;
namespace SMP = CGAL::Surface_mesh_parameterization;
using zipit::bench::peak_memory_mib;
using zipit::bench::Stopwatch;

// A JSON number, or null for infinity / NaN (JSON has neither).
std::string number(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string json_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += (static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
  }
  return out;
}

void run_zipit(const std::string& name, const zipit::Mesh& mesh, const zipit::Decomposition& d,
               double seconds_decompose, zipit::ParamSolver solver) {
  zipit::ParamOptions options;
  options.solver = solver;
  Stopwatch clock;
  const zipit::Parameterization p = zipit::parameterize(mesh, d, options);
  const double wall = clock.seconds();
  std::printf("{\"bench\":\"param\",\"method\":\"zipit\",\"mesh\":\"%s\",\"faces\":%zu,\"cylinders\":%zu,"
              "\"solver\":\"%s\",\"linear_solver\":\"%s\",\"seconds_decompose\":%s,"
              "\"seconds_elimination\":%s,\"seconds_init\":%s,\"seconds_solve\":%s,\"seconds_wall\":%s,"
              "\"iterations\":%d,\"converged\":%s,\"initial_energy\":%s,\"energy\":%s,\"flipped\":%d,"
              "\"constraint_residual\":%s,\"constraint_rows\":%zu,\"redundant_rows\":%zu,"
              "\"free_variables\":%zu,\"peak_mib\":%.1f}\n",
              name.c_str(), mesh.number_of_faces(), d.cylinders.size(), p.solver.c_str(),
              p.linear_solver.c_str(), number(seconds_decompose, "%.4f").c_str(),
              number(p.seconds_elimination, "%.4f").c_str(), number(p.seconds_init, "%.4f").c_str(),
              number(p.seconds_solve, "%.4f").c_str(), number(wall, "%.4f").c_str(), p.iterations,
              p.converged ? "true" : "false", number(p.initial_energy, "%.8f").c_str(),
              number(p.energy, "%.8f").c_str(), p.flipped, number(p.constraint_residual, "%.3g").c_str(),
              p.constraint_rows, p.redundant_rows, p.free_variables, peak_memory_mib());
  std::fflush(stdout);
}

// CGAL's ARAP on every cut cylinder. Energies are combined over the cylinders with area weights;
// cylinders ARAP fails on are left out (measured_faces says how many faces the energy covers).
void run_arap(const std::string& name, const zipit::Mesh& mesh, const zipit::Decomposition& d) {
  double seconds = 0, weighted_energy = 0, total_area = 0;
  int flipped = 0, failures = 0, mirrored = 0;
  std::size_t measured_faces = 0;
  std::string status = "ok";
  for (const zipit::Cylinder& c : d.cylinders) {
    zipit::Mesh disk = c.cut.mesh; // ARAP writes a uv property into the mesh
    auto uvmap = disk.add_property_map<zipit::Vertex, zipit::Point_2>("v:arap_uv").first;
    const zipit::Halfedge border = CGAL::Polygon_mesh_processing::longest_border(disk).first;
    Stopwatch clock;
    const SMP::Error_code err = SMP::parameterize(disk, SMP::ARAP_parameterizer_3<zipit::Mesh>(), border, uvmap);
    seconds += clock.seconds();
    if (err != SMP::OK) {
      // Typically: ARAP's result had flipped triangles and CGAL's MVC post-processor, which
      // should repair them, could not solve its system. Such a cylinder is left out of the energy.
      ++failures;
      status = SMP::get_error_message(err);
      continue;
    }
    measured_faces += disk.number_of_faces();

    zipit::RestTriangles rest;
    zipit::append_rest_triangles(disk, 0, rest);
    Eigen::VectorXd X(2 * Eigen::Index(disk.number_of_vertices()));
    for (zipit::Vertex v : disk.vertices()) {
      X[2 * Eigen::Index(v.idx())] = uvmap[v].x();
      X[2 * Eigen::Index(v.idx()) + 1] = uvmap[v].y();
    }
    if (zipit::bench::unmirror(rest, X)) ++mirrored;
    const double s = zipit::bench::best_uniform_scale(rest, X);
    std::vector<Eigen::Vector2d> uv(disk.number_of_vertices());
    for (std::size_t i = 0; i < uv.size(); ++i) uv[i] = s * Eigen::Vector2d(X[2 * Eigen::Index(i)], X[2 * Eigen::Index(i) + 1]);
    Eigen::VectorXd Xs = s * X;
    flipped += zipit::flipped_triangles(rest, Xs);
    weighted_energy += rest.total_area * zipit::symmetric_dirichlet_energy(disk, uv);
    total_area += rest.total_area;
  }
  const double energy = total_area > 0 ? weighted_energy / total_area : HUGE_VAL;
  std::printf("{\"bench\":\"param\",\"method\":\"cgal_arap\",\"mesh\":\"%s\",\"faces\":%zu,\"cylinders\":%zu,"
              "\"constraints\":\"none (free-boundary disks)\",\"lambda\":1000,\"max_iterations\":50,"
              "\"uv_rescaled\":\"per cylinder uniformly by s, s^4 = sum(A|J^-1|^2)/sum(A|J|^2)\","
              "\"seconds\":%s,\"energy\":%s,\"measured_faces\":%zu,\"flipped\":%d,\"mirrored_cylinders\":%d,"
              "\"failed_cylinders\":%d,\"status\":\"%s\",\"peak_mib\":%.1f}\n",
              name.c_str(), mesh.number_of_faces(), d.cylinders.size(), number(seconds, "%.4f").c_str(),
              number(energy, "%.8f").c_str(), measured_faces, flipped, mirrored, failures, status.c_str(),
              peak_memory_mib());
  std::fflush(stdout);
}

void run_all(const std::string& name, const zipit::Mesh& mesh, const zipit::Decomposition& d,
             double seconds_decompose, bool with_arap) {
  for (zipit::ParamSolver solver : {zipit::ParamSolver::newton, zipit::ParamSolver::slim}) {
    try {
      run_zipit(name, mesh, d, seconds_decompose, solver);
    } catch (const std::exception& e) { // recorded as a line of its own, then on to the next run
      std::printf("{\"bench\":\"param\",\"method\":\"zipit\",\"mesh\":\"%s\",\"faces\":%zu,\"cylinders\":%zu,"
                  "\"solver\":\"%s\",\"error\":\"%s\"}\n",
                  name.c_str(), mesh.number_of_faces(), d.cylinders.size(),
                  solver == zipit::ParamSolver::newton ? "newton" : "slim", json_escape(e.what()).c_str());
      std::fflush(stdout);
    }
  }
  if (with_arap) run_arap(name, mesh, d);
}

} // namespace

int main(int argc, char** argv) {
  zipit::keep_freed_memory(); // as the command line does
  const double max_faces = argc > 1 ? std::atof(argv[1]) : 1e6;
  const fs::path dir = argc > 2                       ? fs::path(argv[2])
                       : std::getenv("ZIPIT_DATA_DIR") ? fs::path(std::getenv("ZIPIT_DATA_DIR"))
                                                       : fs::path(std::getenv("HOME")) / ".cache/zipit/cgal-meshes";
  const double min_faces = argc > 3 ? std::atof(argv[3]) : 0;
  constexpr double arap_max_faces = 3.5e4; // ARAP is slow: only the small sizes
  for (double target : {1e4, 3e4, 1e5, 3e5, 1e6}) {
    if (target > max_faces) break;
    if (target < min_faces) continue;
    {
      zipit::TubeOptions o;
      o.segments = int(std::lround(std::sqrt(target / 1.47)));
      const zipit::Mesh tube = zipit::make_tube(o);
      Stopwatch clock;
      const zipit::Decomposition d =
          zipit::decompose(tube, std::vector<int>(tube.number_of_faces(), 0)); // one tube, two open ends
      run_all("tube", tube, d, clock.seconds(), double(tube.number_of_faces()) <= arap_max_faces);
    }
    {
      zipit::TShapeOptions o;
      o.resolution = int(std::lround(std::sqrt(target / 42)));
      const zipit::TShape tee = zipit::make_t_shape(o);
      Stopwatch clock;
      const zipit::Decomposition d = zipit::decompose(tee.mesh, tee.labels);
      run_all("t_shape", tee.mesh, d, clock.seconds(), double(tee.mesh.number_of_faces()) <= arap_max_faces);
    }
  }
  for (const char* name : {"bunny00", "homer"}) {
    const fs::path file = dir / (std::string(name) + ".off");
    if (!fs::exists(file)) {
      std::fprintf(stderr, "bench_param: %s not found, skipped (run scripts/fetch-test-data.sh)\n", file.c_str());
      continue;
    }
    const zipit::Mesh mesh = zipit::read_mesh(file).mesh;
    Stopwatch clock;
    const zipit::AutoDecomposition a = zipit::auto_decompose(mesh, 6);
    run_all(name, mesh, a.decomposition, clock.seconds(), true);
  }
  return 0;
}
