// The zipit command-line program. Exit codes: 0 success, 2 bad input or options, 1 internal failure.
#include <chrono>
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

// Writes the labels and the pictures of a segmentation; on failure no output is left behind.
void write_decomposition_outputs(const fs::path& labels_path, const zipit::Mesh& mesh,
                                 const std::vector<int>& labels, const std::string& comment) {
  fs::path svg = labels_path, ply = labels_path;
  svg.replace_extension(".svg");
  ply.replace_extension(".ply");
  std::vector<fs::path> written;
  try {
    zipit::write_labels(labels_path, labels, comment);
    written.push_back(labels_path);
    zipit::write_segmentation_svg(svg, mesh, labels);
    written.push_back(svg);
    zipit::write_segmentation_ply(ply, mesh, labels);
    written.push_back(ply);
  } catch (...) {
    for (const fs::path& p : written) fs::remove(p);
    throw;
  }
  std::cout << "wrote " << labels_path.string() << ", " << svg.string() << ", " << ply.string() << "\n";
}

int run_decompose(const std::string& mesh_path, int k, const std::string& labels_in,
                  const std::string& labels_out) {
  if ((k > 0) == !labels_in.empty()) throw zipit::Error("decompose: give either --auto K or --labels FILE");
  const zipit::Mesh mesh = zipit::read_mesh(mesh_path).mesh;
  const auto start = std::chrono::steady_clock::now();
  std::vector<int> labels;
  zipit::Decomposition d;
  if (k > 0) {
    zipit::AutoDecomposition a = zipit::auto_decompose(mesh, k);
    labels = std::move(a.labels);
    d = std::move(a.decomposition);
  } else {
    labels = zipit::read_labels(labels_in, mesh.number_of_faces());
    d = zipit::decompose(mesh, labels);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << mesh_path << ": " << d.cylinders.size() << " cylinders, " << d.interfaces.size()
            << " interfaces, " << d.junctions.size() << " junctions (" << seconds << " s)\n";
  for (const zipit::Cylinder& c : d.cylinders) {
    std::cout << "  cylinder " << c.label << ": " << c.faces.size() << " faces, neighbours";
    for (int n : d.adjacency[c.label]) std::cout << " " << n;
    std::cout << ", seam " << c.seam.size() << " vertices\n";
  }
  if (!labels_out.empty()) {
    write_decomposition_outputs(labels_out, mesh, labels,
                                "zipit decompose " + fs::path(mesh_path).filename().string() +
                                    (k > 0 ? " --auto " + std::to_string(k) : " --labels " + labels_in));
  }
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
    zipit::TShape tee = zipit::make_t_shape(o);
    fs::path labels = out;
    labels.replace_extension(".labels");
    zipit::write_labels(labels, tee.labels, "the paper's T labelling: 0 left arm, 1 right arm, 2 stem");
    std::cout << "wrote " << labels.string() << " (the paper's three-cylinder labelling)\n";
    mesh = std::move(tee.mesh);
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

  std::string decompose_mesh, decompose_labels_in, decompose_out;
  int auto_k = 0;
  auto* decompose = app.add_subcommand("decompose", "Split a mesh into cylinders; write an editable labels file and pictures");
  decompose->add_option("MESH", decompose_mesh, "mesh file")->required();
  decompose->add_option("--auto", auto_k, "automatic decomposition into K cylinders")->check(CLI::Range(1, 1000));
  decompose->add_option("--labels", decompose_labels_in, "check an existing labels file instead");
  decompose->add_option("-o,--output", decompose_out,
                        "labels file to write; LABELS.svg and LABELS.ply beside it show the regions");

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
    if (*decompose) return run_decompose(decompose_mesh, auto_k, decompose_labels_in, decompose_out);
  } catch (const zipit::Error& e) {
    std::cerr << "zipit: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "zipit: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
