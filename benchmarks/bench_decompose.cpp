// Times decompose() on the paper's T and auto_decompose() on CGAL's demo meshes for k = 2..8.
// Prints one JSON line per call. Usage: bench_decompose [mesh_dir]
//   mesh_dir defaults to $ZIPIT_DATA_DIR or ~/.cache/zipit/cgal-meshes (scripts/fetch-test-data.sh)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_util.hpp"
#include "zipit/zipit.hpp"

int main(int argc, char** argv) {
  zipit::keep_freed_memory(); // as the command line does
  namespace fs = std::filesystem;
  fs::path dir = argc > 1 ? fs::path(argv[1])
                 : std::getenv("ZIPIT_DATA_DIR") ? fs::path(std::getenv("ZIPIT_DATA_DIR"))
                                                 : fs::path(std::getenv("HOME")) / ".cache/zipit/cgal-meshes";
  for (int resolution : {16, 48, 140}) {
    zipit::TShapeOptions o;
    o.resolution = resolution;
    const zipit::TShape tee = zipit::make_t_shape(o);
    zipit::bench::Stopwatch clock;
    const zipit::Decomposition d = zipit::decompose(tee.mesh, tee.labels);
    std::printf("{\"bench\":\"decompose\",\"mesh\":\"t_shape\",\"faces\":%zu,\"cylinders\":%zu,\"seconds\":%.4f,"
                "\"peak_mib\":%.1f}\n",
                tee.mesh.number_of_faces(), d.cylinders.size(), clock.seconds(), zipit::bench::peak_memory_mib());
    std::fflush(stdout);
  }
  for (const char* name : {"bunny00", "cow", "homer", "mushroom"}) {
    const fs::path file = dir / (std::string(name) + ".off");
    if (!fs::exists(file)) {
      std::fprintf(stderr, "bench_decompose: %s not found, skipped\n", file.c_str());
      continue;
    }
    const zipit::Mesh mesh = zipit::read_mesh(file).mesh;
    for (int k = 2; k <= 8; ++k) {
      zipit::bench::Stopwatch clock;
      const zipit::AutoDecomposition a = zipit::auto_decompose(mesh, k);
      std::printf("{\"bench\":\"auto_decompose\",\"mesh\":\"%s\",\"faces\":%zu,\"k\":%d,\"seconds\":%.4f,"
                  "\"repaired_faces\":%d,\"removed_faces\":%ld,\"peak_mib\":%.1f}\n",
                  name, mesh.number_of_faces(), k, clock.seconds(), a.repairs,
                  long(std::count(a.labels.begin(), a.labels.end(), -1)), zipit::bench::peak_memory_mib());
      std::fflush(stdout);
    }
  }
  return 0;
}
