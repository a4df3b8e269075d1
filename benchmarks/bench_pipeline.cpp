// `zipit make` end to end, stage by stage: one JSON line per model with the seconds of every
// stage, the total and the peak memory. Usage: bench_pipeline [MESH_DIR] (default: the cached
// CGAL meshes); models missing from MESH_DIR are skipped with a note on stderr.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_models.hpp"
#include "bench_util.hpp"
#include "zipit/zipit.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  zipit::keep_freed_memory(); // as the command line does
  fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path(std::getenv("HOME") ? std::getenv("HOME") : "") / ".cache/zipit/cgal-meshes";
  for (const zipit::bench::BenchModel& c :
       {zipit::bench::BenchModel{"t_shape", 0}, {"bunny00", 6}, {"homer", 6}, {"cow", 6}}) {
    zipit::PipelineOptions o;
    zipit::Mesh mesh;
    zipit::bench::Stopwatch read;
    try {
      if (!zipit::bench::load_bench_model(c, dir, "bench_pipeline", mesh, o)) continue;
      const double seconds_read = read.seconds();
      const zipit::PipelineResult r = zipit::run_pipeline(mesh, o);
      nlohmann::json line{{"mesh", c.name},
                          {"faces", mesh.number_of_faces()},
                          {"cylinders", r.decomposition.cylinders.size()},
                          {"read_s", seconds_read},
                          {"width_mm", r.width_mm},
                          {"zipper_m", r.spiral.length / 1000},
                          {"pieces", r.layout.pieces.size()},
                          {"pieces_unbounded_bed", r.layout.pieces_unbounded_bed},
                          {"pieces_per_m", 1000.0 * double(r.layout.pieces.size()) / r.spiral.length},
                          {"sheets", r.layout.sheets},
                          {"utilization", r.layout.utilization},
                          {"hausdorff_rel", r.ribbon_metrics.hausdorff / r.ribbon_metrics.bbox_diagonal},
                          {"peak_mib", zipit::bench::peak_memory_mib()}};
      for (const auto& [stage, s] : r.seconds) line[stage + "_s"] = s;
      std::cout << line.dump() << std::endl;
    } catch (const std::exception& e) {
      std::cout << nlohmann::json{{"mesh", c.name}, {"error", e.what()}}.dump() << std::endl;
    }
  }
}
