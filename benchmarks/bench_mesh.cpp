// Times building the procedural shapes and an OFF write/read round trip at growing sizes.
// Prints one JSON line per case. Usage: bench_mesh [max_faces]   (default 1000000)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_util.hpp"
#include "zipit/zipit.hpp"

namespace {

void report(const char* shape, const zipit::Mesh& mesh, double build_s, const std::string& file) {
  zipit::bench::Stopwatch write_clock;
  zipit::write_mesh(file, mesh);
  const double write_s = write_clock.seconds();
  zipit::bench::Stopwatch read_clock;
  const zipit::BuiltMesh back = zipit::read_mesh(file);
  const double read_s = read_clock.seconds();
  std::filesystem::remove(file);
  std::printf("{\"bench\":\"mesh\",\"shape\":\"%s\",\"faces\":%zu,\"build_seconds\":%.4f,"
              "\"write_off_seconds\":%.4f,\"read_validate_seconds\":%.4f,\"peak_mib\":%.1f}\n",
              shape, back.mesh.number_of_faces(), build_s, write_s, read_s,
              zipit::bench::peak_memory_mib());
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  zipit::keep_freed_memory(); // as the command line does
  const double max_faces = argc > 1 ? std::atof(argv[1]) : 1e6;
  const std::string file = (std::filesystem::temp_directory_path() / "zipit_bench_mesh.off").string();
  for (double target : {1e4, 3e4, 1e5, 3e5, 1e6}) {
    if (target > max_faces) break;
    // Tube of length 4 and radius 1: faces ~ 2 * segments * rings ~ 1.47 * segments^2.
    zipit::TubeOptions tube;
    tube.segments = int(std::sqrt(target / 1.47));
    zipit::bench::Stopwatch tube_clock;
    zipit::Mesh t = zipit::make_tube(tube);
    report("tube", t, tube_clock.seconds(), file);

    // T shape: about 42 resolution^2 faces when open.
    zipit::TShapeOptions tee;
    tee.resolution = int(std::sqrt(target / 42.0));
    zipit::bench::Stopwatch tee_clock;
    zipit::TShape s = zipit::make_t_shape(tee);
    report("t_shape", s.mesh, tee_clock.seconds(), file);
  }
  return 0;
}
