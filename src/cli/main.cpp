// The zipit command-line program. Exit codes: 0 success, 2 bad input or options, 1 internal failure.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "decompose_outputs.hpp"
#include "decomposition_input.hpp"
#include "interrupt.hpp"
#include "maker_outputs.hpp"
#include "make_options.hpp"
#include "make_warnings.hpp"
#include "options.hpp"
#include "output_folder.hpp"
#include "plural.hpp"
#include "progress_line.hpp"
#include "report.hpp"
#include "staged_output.hpp"
#include "up_choice.hpp"
#include "viewer_output.hpp"
#include "zipit/mesh/detail/stats.hpp"
#include "zipit/zipit.hpp"


namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using zipit::cli::StagedOutputDir;


json describe(const zipit::BuiltMesh& built) {
  const zipit::TopologySummary t = zipit::topology_summary(built.mesh);
  return json{{"vertices", t.vertices},       {"faces", t.faces},
              {"edges", t.edges},             {"components", t.components},
              {"boundary_loops", t.boundary_loops}, {"euler_characteristic", t.euler_characteristic},
              {"genus", t.genus},             {"closed", t.closed},
              {"notes", built.report.notes}};
}

json describe(const zipit::RepairedMesh& repaired) {
  json info = describe(repaired.built);
  info["repairs"] = repaired.repairs;
  return info;
}

int run_info(const std::string& mesh_path, bool as_json, const zipit::RepairOptions& repair) {
  const zipit::RepairedMesh repaired = zipit::read_repaired_mesh(mesh_path, repair);
  const zipit::BuiltMesh& built = repaired.built;
  const json info = describe(repaired);
  if (as_json) {
    std::cout << info.dump(2) << "\n";
    return 0;
  }
  std::cout << mesh_path << ": " << zipit::cli::count_of(info["vertices"].get<long long>(), "vertex", "vertices") << ", "
            << zipit::cli::count_of(info["faces"].get<long long>(), "face") << ", "
            << zipit::cli::count_of(info["boundary_loops"].get<long long>(), "boundary loop") << ", genus " << info["genus"]
            << (info["closed"].get<bool>() ? ", closed" : ", open") << "\n";
  for (const std::string& note : built.report.notes) std::cout << "  note: " << note << "\n";
  return 0;
}

// report.json's decomposition.cuts: per edge cut its edges and length (mesh units; mm in make).
json cuts_report(const std::vector<zipit::EdgeCut>& cuts) {
  json out = json::array();
  for (const zipit::EdgeCut& c : cuts) {
    out.push_back({{"name", c.origin}, {"edges", c.vertices.size()}, {"length_mm", c.length}});
  }
  return out;
}

// The cuts as closed 3D polylines on the (cut) mesh, whose first vertices are the input's.
std::vector<std::vector<Eigen::Vector3d>> cut_polylines(const zipit::Mesh& mesh, const std::vector<zipit::EdgeCut>& cuts) {
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (const zipit::EdgeCut& c : cuts) {
    out.emplace_back();
    for (zipit::Vertex v : c.vertices) {
      const zipit::Point_3& p = mesh.point(v);
      out.back().emplace_back(p.x(), p.y(), p.z());
    }
  }
  return out;
}

// Writes the labels and the pictures of a segmentation; on failure no output is left behind.
void write_decomposition_outputs(const zipit::cli::DecompositionOutputs& files, const zipit::Mesh& mesh,
                                 const std::vector<int>& labels, const std::string& comment,
                                 const std::vector<std::vector<std::size_t>>& cuts) {
  std::vector<fs::path> written;
  try {
    zipit::write_labels(files.labels, labels, comment, cuts);
    written.push_back(files.labels);
    zipit::write_segmentation_svg(files.svg, mesh, labels);
    written.push_back(files.svg);
    zipit::write_segmentation_ply(files.ply, mesh, labels);
    written.push_back(files.ply);
  } catch (...) {
    for (const fs::path& p : written) fs::remove(p);
    throw;
  }
  std::cout << "wrote " << files.labels.string() << ", " << files.svg.string() << ", " << files.ply.string() << "\n";
}

int run_decompose(const std::string& mesh_path, int k, const std::string& labels_in,
                  const std::string& labels_out, const zipit::RepairOptions& repair) {
  if ((k != 0) == !labels_in.empty()) throw zipit::Error("decompose: give either --auto [K] or --labels FILE");
  // --auto without -o writes beside the mesh under a name no file has yet; --labels without -o
  // only checks the labels.
  const std::string out_name =
      !labels_out.empty() || k == 0 ? labels_out : zipit::cli::free_decomposition_name(mesh_path).string();
  const zipit::cli::DecompositionOutputs outputs = zipit::cli::decomposition_outputs(out_name);
  if (!out_name.empty()) {
    for (const fs::path& output : {outputs.labels, outputs.svg, outputs.ply}) {
      zipit::cli::refuse_to_replace_inputs(output, {mesh_path, labels_in});
    }
  }
  const zipit::Mesh mesh = zipit::read_repaired_mesh(mesh_path, repair).built.mesh;
  const auto start = std::chrono::steady_clock::now();
  const zipit::SurfaceDecomposition s = zipit::cli::decompose_input(mesh, k, labels_in);
  const zipit::Decomposition& d = s.decomposition;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << mesh_path << ": " << zipit::cli::count_of(d.cylinders.size(), "cylinder") << ", "
            << zipit::cli::count_of(d.interfaces.size(), "interface") << ", "
            << zipit::cli::count_of(d.junctions.size(), "junction") << " (" << seconds << " s)\n";
  for (const std::string& note : s.notes) std::cout << "  note: " << note << "\n";
  for (const zipit::Cylinder& c : d.cylinders) {
    std::cout << "  cylinder " << c.label << ": " << zipit::cli::count_of(c.faces.size(), "face") << ", neighbours";
    for (int n : d.adjacency[c.label]) std::cout << " " << n;
    std::cout << ", seam " << zipit::cli::count_of(c.seam.size(), "vertex", "vertices") << "\n";
  }
  if (!out_name.empty()) {
    zipit::cli::create_folder_for(outputs.labels, "-o"); // only now: a refusal leaves no folder behind
    // The pictures show the input mesh (same faces); the labels file carries the cuts.
    write_decomposition_outputs(outputs, mesh, s.labels,
                                "zipit decompose " + fs::path(mesh_path).filename().string() +
                                    zipit::cli::decomposition_args(k, labels_in),
                                zipit::cut_vertex_indices(s.surface.cuts));
  }
  return 0;
}

int run_shape(const std::string& name, int resolution, bool closed, const std::string& out) {
  if (name != "tube" && name != "capsule" && name != "torus" && name != "t") {
    throw zipit::Error("unknown shape '" + name + "'; choose tube, capsule, torus or t");
  }
  zipit::cli::create_folder_for(out, "-o");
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

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void write_json_file(const fs::path& path, const json& value) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw zipit::Error("cannot write '" + path.string() + "'");
  out << value.dump(2) << "\n";
  out.close();
  if (!out) throw zipit::Error("failed while writing '" + path.string() + "' (disk full?)");
}

int run_param(const std::string& mesh_path, int k, const std::string& labels_path,
              const std::string& solver, const std::string& out_dir, bool quiet, bool force,
              const zipit::RepairOptions& repair) {
  if ((k != 0) == !labels_path.empty()) throw zipit::Error("param: give either --auto [K] or --labels FILE");
  if (out_dir.empty()) throw zipit::Error("param: --out needs a folder name");
  zipit::ParamOptions options;
  options.solver = solver == "slim" ? zipit::ParamSolver::slim : zipit::ParamSolver::newton;
  // Check the output folder before the work, so a wrong --out fails fast.
  {
    std::error_code ec;
    const fs::file_status st = fs::status(out_dir, ec);
    if (fs::exists(st) && !fs::is_directory(st)) {
      throw zipit::Error("output folder '" + out_dir + "' exists and is not a folder; choose another --out");
    }
  }

  const auto start = std::chrono::steady_clock::now();
  const zipit::Mesh input = zipit::read_repaired_mesh(mesh_path, repair).built.mesh;
  const double seconds_read = seconds_since(start);
  const auto start_decomposition = std::chrono::steady_clock::now();
  zipit::SurfaceDecomposition surface = zipit::cli::decompose_input(input, k, labels_path);
  const zipit::Mesh& mesh = surface.surface.mesh; // cut open along the edge cuts
  const zipit::Decomposition& d = surface.decomposition;
  const double seconds_decomposition = seconds_since(start_decomposition);

  const bool show_progress = !quiet && isatty(fileno(stderr));
  if (show_progress) {
    options.progress = [](const zipit::ParamProgress& p) {
      char line[96];
      std::snprintf(line, sizeof line, "param: iteration %4d  energy %.6f", p.iteration, p.energy);
      zipit::cli::show_progress_line(stderr, line);
    };
  }
  const auto start_param = std::chrono::steady_clock::now();
  zipit::Parameterization param;
  try {
    param = zipit::parameterize(mesh, d, options);
  } catch (...) {
    if (show_progress) std::fputc('\n', stderr);
    throw;
  }
  if (show_progress) std::fputc('\n', stderr);
  const double seconds_param = seconds_since(start_param);

  std::vector<int> order(d.cylinders.size());
  std::iota(order.begin(), order.end(), 0);
  json report{{"input", zipit::cli::input_report(input)},
              {"decomposition", zipit::cli::decomposition_report(d, order)},
              {"param", zipit::cli::param_report(param)}};
  report["decomposition"]["cuts"] = cuts_report(surface.surface.cuts);
  report["decomposition"]["holes"] =
      zipit::cli::holes_report(zipit::cli::classified_open_loops(mesh, d, surface.surface.cuts));
  report["decomposition"]["notes"] = surface.notes;
  report["input"]["file"] = fs::path(mesh_path).filename().string();

  StagedOutputDir out(out_dir, force);
  const zipit::CylinderAtlas atlas = zipit::cylinder_atlas_from_param(mesh, d, param);
  zipit::write_param_obj(out.file("param.obj"), atlas);
  zipit::write_param_svg(out.file("param.svg"), atlas);
  report["seconds"] = {{"read", seconds_read},
                       {"decomposition", seconds_decomposition},
                       {"param", seconds_param},
                       {"total", seconds_since(start)}};
  write_json_file(out.file("report.json"), report);
  out.commit();
  if (!quiet) {
    std::cout << mesh_path << ": " << zipit::cli::count_of(d.cylinders.size(), "cylinder") << ", " << param.solver << " "
              << zipit::cli::count_of(param.iterations, "iteration") << ", energy " << param.initial_energy << " -> "
              << param.energy << ", " << param.flipped << " flipped\n"
              << "wrote param.obj, param.svg, report.json into " << out_dir << "\n";
  }
  return 0;
}

// sheet-01 ... sheet-NN, zero-padded to the widest number so the names sort in order.
std::string sheet_name(int k, int sheets, const char* ext) {
  const std::size_t digits = std::max<std::size_t>(2, std::to_string(sheets).size());
  const std::string number = std::to_string(k + 1);
  return "sheet-" + std::string(digits - std::min(digits, number.size()), '0') + number + "." + ext;
}

// The stage and Newton iterations on stderr while `make` runs, when stderr is a terminal.
void show_progress(zipit::PipelineOptions& o) {
  o.stage_started = [](const std::string& stage) {
    static const char* const stages[] = {"decompose", "param", "spiral", "ribbon", "unfold", "plan"};
    int k = 0;
    while (k < 6 && stage != stages[k]) ++k;
    std::string bar(std::size_t(k), '#');
    bar.resize(6, '.');
    zipit::cli::show_progress_line(stderr, "[" + bar + "] " + stage);
  };
  o.param.progress = [](const zipit::ParamProgress& p) {
    char line[96];
    std::snprintf(line, sizeof line, "[#.....] param      iteration %4d  energy %.6f", p.iteration, p.energy);
    zipit::cli::show_progress_line(stderr, line);
  };
}

// input.repairs' line for --fill-holes: "closed 96 holes at most 500 mm around (3412 faces added),
// 10 longer kept open".
std::string filled_holes_note(const zipit::HoleFilling& h, double bound_mm) {
  std::string note = "closed " + zipit::cli::count_of(static_cast<long long>(h.filled), "hole") + " at most " +
                     std::to_string(std::lround(bound_mm)) + " mm around (--fill-holes; " +
                     zipit::cli::count_of(h.faces_added, "face") + " added)";
  if (h.failed > 0) note += ", " + std::to_string(h.failed) + " no triangulation could close";
  if (h.kept > h.failed) note += ", " + std::to_string(h.kept - h.failed) + " longer kept open";
  return note;
}

json make_report(const zipit::cli::MakeArgs& a, const zipit::Mesh& mesh, const zipit::PipelineResult& run,
                 bool whole_run) {
  json report;
  report["input"] = zipit::cli::input_report(mesh);
  report["input"]["file"] = fs::path(a.mesh).filename().string();
  report["input"]["scale_mm_per_unit"] = run.scale;
  if (run.simplified.faces_after != run.simplified.faces_before) {
    report["input"]["simplified"] = {{"from_faces", run.simplified.faces_before},
                                     {"to_faces", run.simplified.faces_after},
                                     {"seconds", run.simplified.seconds},
                                     {"note", run.simplified.note}};
  }
  report["decomposition"] = zipit::cli::decomposition_report(run.decomposition, run.spiral.order);
  report["decomposition"]["cuts"] = cuts_report(run.cuts);
  report["decomposition"]["holes"] =
      zipit::cli::holes_report(zipit::cli::classified_open_loops(run.mesh, run.decomposition, run.cuts));
  report["decomposition"]["notes"] = run.decomposition_notes;
  report["param"] = zipit::cli::param_report(run.param);
  report["spiral"] = zipit::cli::spiral_report(run.spiral);
  report["spiral"]["width_mm"] = run.width_mm;
  report["spiral"]["notes"] = run.spiral_notes;
  if (whole_run) {
    report["ribbon"] = zipit::cli::ribbon_report(run);
    report["unfold"] = zipit::cli::unfold_report(run);
    report["pieces"] = zipit::cli::pieces_report(run);
    report["zipper"] = zipit::cli::zipper_report(run);
    report["sewability"] = zipit::cli::sewability_report(run.sewability);
    report["plan"] = zipit::cli::plan_report(run.plan);
  }
  return report;
}

// spiral.svg and spiral.obj: the curve in the parameter domains and on the surface.
void write_curve_files(StagedOutputDir& out, const zipit::PipelineResult& run, std::vector<std::string>& written) {
  zipit::ParamSvgOptions svg;
  svg.curves = zipit::spiral_polylines(run.atlas, run.spiral);
  svg.title = "spiral: " + std::to_string(run.decomposition.cylinders.size()) + " cylinders, width " +
              std::to_string(int(std::lround(run.width_mm))) + " mm";
  zipit::write_param_svg(out.file("spiral.svg"), run.atlas, svg);
  zipit::write_spiral_obj(out.file("spiral.obj"), run.spiral);
  written.insert(written.end(), {"spiral.svg", "spiral.obj"});
}

// The sheets (SVG + DXF), ribbon.obj, flat.obj and preview.svg.
void write_plan_files(StagedOutputDir& out, const zipit::cli::MakeArgs& a, const zipit::PipelineResult& run,
                      const zipit::cli::UpChoice& up, std::vector<std::string>& written) {
  const int sheets = int(run.plan.sheets.size());
  for (int k = 0; k < sheets; ++k) {
    zipit::write_sheet_svg(out.file(sheet_name(k, sheets, "svg")), run.plan.sheets[std::size_t(k)]);
    zipit::write_sheet_dxf(out.file(sheet_name(k, sheets, "dxf")), run.plan.sheets[std::size_t(k)]);
    written.push_back(sheet_name(k, sheets, "svg/.dxf"));
  }
  zipit::write_ribbon_obj(out.file("ribbon.obj"), run.ribbon);
  zipit::write_flat_obj(out.file("flat.obj"), run.layout);
  zipit::PreviewOptions preview_options;
  preview_options.up = up.up;
  std::vector<Eigen::Vector3d> curve;
  for (const auto& p : run.spiral.points) curve.push_back(p.position);
  zipit::PreviewInput preview = zipit::preview_input(run.ribbon, curve, run.plan);
  preview.seams = cut_polylines(run.mesh, run.cuts);
  for (const zipit::cli::ClassifiedLoop& c : zipit::cli::classified_open_loops(run.mesh, run.decomposition, run.cuts)) {
    if (c.kind == "cut") continue; // drawn as a seam
    preview.holes.emplace_back();
    for (const zipit::Point_3& p : c.loop.points) preview.holes.back().emplace_back(p.x(), p.y(), p.z());
  }
  preview.title = fs::path(a.mesh).filename().string() + ": " + std::to_string(int(std::lround(run.plan.zipper_length / 10)) / 100.0).substr(0, 5) +
                  " m of zipper, " + zipit::cli::count_of(run.layout.pieces.size(), "piece") + " on " +
                  zipit::cli::count_of(run.layout.sheets, "sheet");
  zipit::write_preview_svg(out.file("preview.svg"), preview, preview_options);
  written.insert(written.end(), {"ribbon.obj", "flat.obj", "preview.svg"});
}

// "holes     6 left open, 14-19 mm across; 1 open end, 80 mm across" (cuts are listed as notes).
void print_holes(const std::vector<zipit::cli::ClassifiedLoop>& loops) {
  std::string line;
  for (const char* kind : {"hole", "open end"}) {
    int count = 0;
    double lo = HUGE_VAL, hi = 0;
    for (const zipit::cli::ClassifiedLoop& c : loops) {
      if (c.kind != kind) continue;
      ++count, lo = std::min(lo, c.loop.diameter), hi = std::max(hi, c.loop.diameter);
    }
    if (count == 0) continue;
    const std::string across = std::lround(lo) == std::lround(hi)
                                   ? std::to_string(std::lround(hi))
                                   : std::to_string(std::lround(lo)) + "-" + std::to_string(std::lround(hi));
    line += (line.empty() ? "" : "; ") +
            (std::string(kind) == "hole" ? std::to_string(count) + " left open" : zipit::cli::count_of(count, "open end")) +
            ", " + across + " mm across";
  }
  if (!line.empty()) std::cout << "  holes     " << line << " (report.json's decomposition.holes)\n";
}

void print_make_summary(const zipit::cli::MakeArgs& a, const zipit::PipelineResult& run, bool whole_run,
                        const std::vector<std::string>& written) {
  std::cout << a.mesh << ": " << zipit::cli::count_of(run.decomposition.cylinders.size(), "cylinder") << ", ribbon width "
            << run.width_mm << " mm\n";
  if (!run.simplified.note.empty()) std::cout << "  note      " << run.simplified.note << "\n";
  for (const std::string& note : run.decomposition_notes) std::cout << "  note      " << note << "\n";
  for (const std::string& note : run.spiral_notes) std::cout << "  note      " << note << "\n";
  print_holes(zipit::cli::classified_open_loops(run.mesh, run.decomposition, run.cuts));
  std::cout << "  zipper    " << run.spiral.length / 1000 << " m";
  if (whole_run) {
    std::cout << ", " << zipit::cli::count_of(run.plan.markers, "marker") << " every " << run.plan.marker_spacing << " mm\n"
              << "  pieces    " << run.layout.pieces.size() << " (no bed gives fewer than "
              << run.layout.pieces_unbounded_bed << ") on "
              << (a.roll > 0 ? "a roll " + std::to_string(std::lround(a.roll)) + " mm wide, " +
                                   std::to_string(std::lround(run.layout.roll_length)) + " mm of it"
                             : zipit::cli::count_of(run.layout.sheets, "sheet") + " of " + a.bed + " mm")
              << " (" << std::lround(100 * run.layout.utilization) << "% used)\n"
              << "  distance  " << run.ribbon_metrics.hausdorff << " mm at most from the input ("
              << 100 * run.ribbon_metrics.hausdorff / run.ribbon_metrics.bbox_diagonal << "% of its diagonal), "
              << run.ribbon_metrics.mean_distance << " mm on average\n";
  } else {
    std::cout << "\n";
  }
  std::cout << "  wrote into " << a.out << ": ";
  for (std::size_t i = 0; i < written.size(); ++i) std::cout << (i ? ", " : "") << written[i];
  std::cout << ", report.json\n";
}

// Any violation left is a warning, not a failure: the plan is still written (report.json lists
// every one).
void warn_unsewable(const zipit::Sewability& s) {
  if (s.violations.empty()) return;
  std::map<std::string, int> count;
  for (const zipit::SewabilityViolation& v : s.violations) ++count[v.kind];
  const zipit::SewabilityViolation& v = s.violations.front();
  std::cerr << "zipit: warning: " << zipit::cli::count_of(s.violations.size(), "sewability violation") << " (";
  bool first = true;
  for (const auto& [kind, n] : count) std::cerr << (first ? "" : ", ") << n << " " << kind, first = false;
  std::cerr << "), e.g. " << v.kind << " " << v.value << " mm < " << v.bound << " mm on P" << v.piece << ", sheet "
            << v.sheet << " at (" << std::lround(v.position.x()) << ", " << std::lround(v.position.y())
            << ") mm from its lower left; see report.json's sewability\n";
}

int run_make(const zipit::cli::MakeArgs& a, const zipit::RepairOptions& repair) {
  if ((a.auto_k != 0) == !a.labels.empty()) throw zipit::Error("make: give either --auto [K] or --labels FILE");
  if (a.out.empty()) throw zipit::Error("make: --out needs a folder name");
  zipit::PipelineOptions o = zipit::cli::pipeline_options(a);
  zipit::cli::check_up(a.up); // a bad --up fails now, not after the pipeline
  zipit::cli::check_paper(a.paper);
  const auto start = std::chrono::steady_clock::now();
  const zipit::RepairedMesh repaired = zipit::read_repaired_mesh(a.mesh, repair);
  const zipit::Mesh& mesh = repaired.built.mesh;
  const double seconds_read = seconds_since(start);
  if (!a.labels.empty()) {
    zipit::LabelsFile file = zipit::read_labels_file(a.labels, mesh.number_of_faces());
    o.labels = std::move(file.labels);
    o.cuts = zipit::make_edge_cuts(mesh, file.cuts);
  }
  o.validate();

  const bool progress = !a.quiet && isatty(fileno(stderr));
  if (progress) show_progress(o);
  // The output folder is opened (and its staging folder made) before the work, so a folder
  // that cannot be written fails in a second, not after the whole pipeline.
  StagedOutputDir out(a.out, a.force);
  zipit::PipelineResult run;
  try {
    run = zipit::run_pipeline(mesh, o);
  } catch (...) {
    if (progress) std::fputc('\n', stderr);
    throw;
  }
  if (progress) std::fputc('\n', stderr);

  const bool whole_run = o.stop_after == zipit::PipelineStage::plan;
  json report = make_report(a, mesh, run, whole_run);
  std::vector<std::string> repairs = repaired.repairs;
  if (run.filled_holes.filled + run.filled_holes.failed > 0) repairs.push_back(filled_holes_note(run.filled_holes, a.fill_holes));
  zipit::cli::add_intake_report(report["input"], repairs, run.remesh);
  const zipit::cli::UpChoice up = zipit::cli::choose_up(a.up, mesh);
  report["input"]["up"] = zipit::cli::up_report(up);
  std::vector<std::string> written;
  write_curve_files(out, run, written);
  if (whole_run) {
    write_plan_files(out, a, run, up, written);
    report.update(zipit::cli::write_maker_files(out, a, run, written));
    report["viewer"] = zipit::cli::write_viewer_file(out, a, run, up.up, cut_polylines(run.mesh, run.cuts), written);
  }
  json seconds{{"read", seconds_read}};
  for (const auto& [stage, secs] : run.seconds) seconds[stage] = secs;
  seconds["total"] = seconds_since(start);
  report["seconds"] = seconds;
  std::vector<std::string> files = out.names();
  files.push_back("report.json");
  std::sort(files.begin(), files.end());
  report["files"] = files; // every file of this run in --out (the manifest lists the same)
  write_json_file(out.file("report.json"), report);
  out.commit();
  if (!a.quiet) {
    for (const std::string& repair : repairs) std::cout << "repaired: " << repair << "\n";
    if (run.remesh.remeshed) {
      std::cout << "remeshed: " << run.remesh.faces_before << " -> " << run.remesh.faces_after << " faces, edges of "
                << run.remesh.edge_length << " mm, " << run.remesh.sharp_edges << " sharp edges kept (" << run.remesh.reason
                << ")\n";
    }
    print_make_summary(a, run, whole_run, written);
    std::cout << "  up        " << up.axis << (up.detected ? " (detected; --up AXIS to change)" : " (--up)") << "\n";
  }
  if (whole_run) warn_unsewable(run.sewability);
  for (const std::string& w : zipit::cli::make_warnings(a, run, whole_run)) std::cerr << "zipit: warning: " << w << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  zipit::cli::watch_interrupts(); // first: before any thread exists
  zipit::keep_freed_memory();
  CLI::App app{"zipit: cut plans for a single ribbon that zips up into your shape"};

  zipit::cli::Options o;
  zipit::cli::add_options(app, o);
  app.set_version_flag("--version", std::string("zipit ") + ZIPIT_VERSION);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "zipit: " << e.what() << "\n";
    return 2;
  }

  zipit::RepairOptions repair; // every subcommand reads its mesh through repair at intake
  repair.largest_component = o.largest_component;
  try {
    if (*o.info_cmd) return run_info(o.mesh_path, o.as_json, repair);
    if (*o.shape_cmd) return run_shape(o.shape_name, o.resolution, o.closed, o.shape_out);
    if (*o.decompose_cmd) return run_decompose(o.decompose_mesh, o.auto_k, o.decompose_labels_in, o.decompose_out, repair);
    if (*o.make_cmd) return run_make(o.make_args, repair);
    if (*o.param_cmd) return run_param(o.param_mesh, o.param_k, o.param_labels, o.param_solver, o.param_out, o.param_quiet, o.param_force, repair);
  } catch (const zipit::OptionError& e) {
    std::cerr << "zipit: " << zipit::cli::flag_for_option(e.option()) << ": " << e.problem() << "\n";
    return 2;
  } catch (const zipit::Error& e) {
    std::cerr << "zipit: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "zipit: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
