// The zipit command-line program. Exit codes: 0 success, 2 bad input or options, 1 internal failure.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "zipit/zipit.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json describe(const zipit::BuiltMesh& built) {
  const zipit::TopologySummary t = zipit::topology_summary(built.mesh);
  return json{{"vertices", t.vertices},       {"faces", t.faces},
              {"edges", t.edges},             {"components", t.components},
              {"boundary_loops", t.boundary_loops}, {"euler_characteristic", t.euler_characteristic},
              {"genus", t.genus},             {"closed", t.closed},
              {"notes", built.report.notes}};
}

int run_info(const std::string& mesh_path, bool as_json) {
  const zipit::BuiltMesh built = zipit::read_mesh(mesh_path);
  const json info = describe(built);
  if (as_json) {
    std::cout << info.dump(2) << "\n";
    return 0;
  }
  std::cout << mesh_path << ": " << info["vertices"] << " vertices, " << info["faces"] << " faces, "
            << info["boundary_loops"] << " boundary loops, genus " << info["genus"]
            << (info["closed"].get<bool>() ? ", closed" : ", open") << "\n";
  for (const std::string& note : built.report.notes) std::cout << "  note: " << note << "\n";
  return 0;
}

int run_shape(const std::string& name, int resolution, bool closed, const std::string& out) {
  zipit::Mesh mesh;
  if (name == "tube") mesh = zipit::make_tube({1.0, 4.0, resolution});
  else if (name == "capsule") mesh = zipit::make_capsule({1.0, 2.0, resolution});
  else if (name == "torus") mesh = zipit::make_torus({2.0, 0.7, resolution});
  else if (name == "t") {
    zipit::TShapeOptions o;
    o.resolution = resolution;
    o.closed = closed;
    mesh = zipit::make_t_shape(o).mesh;
  } else {
    throw zipit::Error("unknown shape '" + name + "'; choose tube, capsule, torus or t");
  }
  zipit::write_mesh(out, mesh);
  std::cout << "wrote " << out << " (" << mesh.number_of_faces() << " faces)\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"zipit: cut plans for a single ribbon that zips up into your shape"};
  app.require_subcommand(1);

  std::string mesh_path;
  bool as_json = false;
  auto* info = app.add_subcommand("info", "Read and validate a mesh, print its statistics");
  info->add_option("MESH", mesh_path, "mesh file (.off, .obj, .ply, .stl)")->required();
  info->add_flag("--json", as_json, "print the statistics as JSON");

  std::string shape_name, shape_out;
  int resolution = 16;
  bool closed = false;
  auto* shape = app.add_subcommand("shape", "Write one of zipit's procedural test shapes");
  shape->add_option("NAME", shape_name, "tube, capsule, torus or t")->required();
  shape->add_option("-o,--output", shape_out, "output mesh (.off or .obj)")->required();
  shape->add_option("--resolution", resolution, "segments around (tube, capsule, torus) or cells across an arm (t)")
      ->check(CLI::Range(2, 4096));
  shape->add_flag("--closed", closed, "t shape: close the arm ends");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "zipit: " << e.what() << "\n";
    return 2;
  }

  try {
    if (*info) return run_info(mesh_path, as_json);
    if (*shape) return run_shape(shape_name, resolution, closed, shape_out);
  } catch (const zipit::Error& e) {
    std::cerr << "zipit: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "zipit: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
