#pragma once
// zipit's command line: every subcommand's options, and the parsers zipit adds to CLI11's, in one
// place so the program and the option-parsing fuzzer use the same definitions.
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/remesh.hpp"

namespace zipit::cli {

// "600x400" -> {600, 400}.
inline std::pair<double, double> parse_bed(const std::string& text) {
  const auto x = text.find_first_of("xX");
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t used = 0;
    const double w = std::stod(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument("junk");
    const std::string rest = text.substr(x + 1);
    const double h = std::stod(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("junk");
    if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h)) throw std::invalid_argument("size");
    return {w, h};
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
  }
  throw zipit::Error("--bed '" + text + "' is not a bed size; write it as WIDTHxHEIGHT in mm, e.g. 600x400");
}

// "z", "-y", ... -> that unit axis: the model's up direction in the preview ("auto" is resolved
// with the mesh: up_choice.hpp).
inline Eigen::Vector3d parse_up(const std::string& text) {
  const bool minus = !text.empty() && text[0] == '-';
  const std::string axis = minus ? text.substr(1) : text;
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  if (axis == "x") up.x() = 1;
  else if (axis == "y") up.y() = 1;
  else if (axis == "z") up.z() = 1;
  else throw zipit::Error("--up '" + text + "' is not an axis; give auto, x, y or z, or -x, -y, -z for upside down");
  return minus ? Eigen::Vector3d(-up) : up;
}

// Where the command line differs from the library: a user who types `--width 0` or a winding
// count of 0 asked for no ribbon, while the library reads 0 as "pick one". Checked as parsed.
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && v > 0 && std::isfinite(v)) return {};
        } catch (const std::exception&) {
        }
        return "must be a positive number (got " + text + ")";
      },
      "POSITIVE");
}

// "auto", "off" or an edge length in mm -> the library's remeshing options.
inline zipit::RemeshOptions parse_remesh(const std::string& text) {
  zipit::RemeshOptions o;
  if (text == "auto") return o;
  o.mode = zipit::RemeshMode::off;
  if (text == "off") return o;
  try {
    std::size_t used = 0;
    const double edge = std::stod(text, &used);
    if (used == text.size() && edge > 0 && std::isfinite(edge)) {
      o.mode = zipit::RemeshMode::edge_length;
      o.edge_length = edge;
      return o;
    }
  } catch (const std::exception&) {
  }
  throw zipit::Error("--remesh '" + text + "' is not auto, off or an edge length in mm (e.g. 10)");
}

/// The flag that sets a library option (OptionError::option(): "spiral.windings", ...), or the
/// option's own name when the command line has no flag for it.
inline std::string flag_for_option(const std::string& option) {
  static const std::pair<const char*, const char*> flags[] = {
      {"size_mm", "--size"},
      {"width_mm", "--width"},
      {"labels", "--labels"},
      {"auto_k", "--auto"},
      {"cuts", "--labels"},
      {"spiral.width", "--width"},
      {"spiral.windings", "--windings"},
      {"spiral.order", "--order"},
      {"spiral.passing", "--passing"},
      {"spiral.heights", "--heights"},
      {"param.solver", "--solver"},
      {"unfold.bed_width", "--bed"},
      {"unfold.bed_height", "--bed"},
      {"unfold.roll_width", "--roll"},
      {"unfold.margin", "--margin"},
      {"unfold.clearance", "--clearance"},
      {"sewability.min_self_distance", "--clearance"},
      {"plan.seam_allowance", "--seam-allowance"},
      {"simplify", "--simplify"},
      {"simplify_faces", "--simplify"},
      {"remesh.edge_length", "--remesh"},
      {"fill_holes_mm", "--fill-holes"},
      {"repair.largest_component", "--largest-component"},
  };
  for (const auto& [name, flag] : flags) {
    if (option == name) return flag;
  }
  return option;
}

/// `zipit make`.
struct MakeArgs {
  std::string mesh, labels, solver = "newton", out = "zipit-out", bed = "600x400", stop_after;
  int auto_k = 0;
  double size = 500, width = 0, seam_allowance = 0;
  double roll = 0, margin = 5; // --roll WIDTH (0: sheets of --bed), --margin MM
  double clearance = 2;         // --clearance MM
  std::string up = "auto"; // the model's up axis for the pictures; auto: detect_up_axis()
  std::vector<int> order;
  std::vector<double> windings, passing;
  bool quiet = false;
  std::string heights = "parameter";
  std::string paper;  // "", "a4" or "letter": how plans.pdf prints the sheets
  bool force = false; // write into an --out that holds files zipit did not write
  std::string simplify = "auto"; // auto, off or a face count (parse_simplify)
  std::string remesh = "auto"; // auto, off or an edge length in mm
  double fill_holes = 0;       // --fill-holes MM: close boundary loops at most MM long (0: none)
  bool no_viewer = false; // --no-viewer: no viewer.html
  std::string pieces = "fewest"; // fewest (seams) or packed (sheets): --pieces
};

struct Options {
  CLI::App *info_cmd = nullptr, *shape_cmd = nullptr, *decompose_cmd = nullptr, *param_cmd = nullptr,
           *make_cmd = nullptr;
  std::string mesh_path;
  bool as_json = false;
  std::string shape_name, shape_out;
  int resolution = 16;
  bool closed = false;
  std::string decompose_mesh, decompose_labels_in, decompose_out;
  int auto_k = 0;
  std::string param_mesh, param_labels, param_solver = "newton", param_out = "zipit-out";
  int param_k = 0;
  bool param_quiet = false;
  bool param_force = false;
  MakeArgs make_args;
  bool largest_component = false; // every subcommand that reads a mesh: keep its largest part
};

/// `--auto [K]`: K cylinders, or without K (-1) as many as the shape asks for. 0 stays "not given".
inline CLI::Option* add_auto_option(CLI::App& cmd, int& k) {
  return cmd.add_option("--auto", k, "automatic decomposition into K cylinders; without K, K from the shape "
                                     "(its boundaries, cut handles and tips)")
      ->expected(0, 1)
      ->default_str("-1")
      ->check(CLI::Range(-1, 1000));
}

/// Declares every subcommand and option on `app`, bound to `o`.
inline void add_options(CLI::App& app, Options& o) {
  app.require_subcommand(1);
  o.info_cmd = app.add_subcommand("info", "Read and validate a mesh, print its statistics");
  o.info_cmd->add_option("MESH", o.mesh_path, "mesh file (.off, .obj, .ply, .stl)")->required();
  o.info_cmd->add_flag("--json", o.as_json, "print the statistics as JSON");
  o.info_cmd->add_flag("--largest-component", o.largest_component, "keep the largest connected part of the mesh");

  o.shape_cmd = app.add_subcommand("shape", "Write one of zipit's procedural test shapes");
  o.shape_cmd->add_option("NAME", o.shape_name, "tube, capsule, torus or t")->required();
  o.shape_cmd->add_option("-o,--output", o.shape_out, "output mesh (.off or .obj)")->required();
  // 256 keeps every shape under about 3 million faces (the T has about 42 resolution^2).
  o.shape_cmd->add_option("--resolution", o.resolution, "segments around (tube, capsule, torus) or cells across an arm (t), 2 to 256")
      ->check(CLI::Range(2, 256));
  o.shape_cmd->add_flag("--closed", o.closed, "t shape: close the arm ends");

  o.decompose_cmd = app.add_subcommand("decompose", "Split a mesh into cylinders; write an editable labels file and pictures");
  o.decompose_cmd->add_option("MESH", o.decompose_mesh, "mesh file")->required();
  add_auto_option(*o.decompose_cmd, o.auto_k);
  o.decompose_cmd->add_option("--labels", o.decompose_labels_in, "check an existing labels file instead");
  o.decompose_cmd->add_flag("--largest-component", o.largest_component, "keep the largest connected part of the mesh");
  o.decompose_cmd->add_option("-o,--output", o.decompose_out,
                               "write NAME.labels (editable) and NAME.labels.svg, NAME.labels.ply (the regions), "
                               "creating NAME's folder; never over an input. Without -o, --auto writes beside the mesh "
                               "as MESH.labels (or MESH-2.labels, ...: the first name not taken) and --labels writes nothing");

  o.param_cmd = app.add_subcommand("param", "Parameterize the cylinders; write param.obj, param.svg and report.json");
  o.param_cmd->add_option("MESH", o.param_mesh, "mesh file")->required();
  auto* param_labels_opt = o.param_cmd->add_option("--labels", o.param_labels, "labels file naming the cylinders");
  add_auto_option(*o.param_cmd, o.param_k)->excludes(param_labels_opt);
  o.param_cmd->add_option("--solver", o.param_solver, "newton (default) or slim")
      ->check(CLI::IsMember({"newton", "slim"}));
  o.param_cmd->add_option("--out", o.param_out, "output folder (default zipit-out)");
  o.param_cmd->add_flag("--quiet", o.param_quiet, "no progress display and no summary");
  o.param_cmd->add_flag("--force", o.param_force, "write into --out even if it holds files zipit did not write (they are left alone)");
  o.param_cmd->add_flag("--largest-component", o.largest_component, "keep the largest connected part of the mesh");

  o.make_cmd = app.add_subcommand("make", "The whole job: cut plans (sheet-NN.svg/.dxf, plans.pdf), sewing.svg, tape.svg, ribbon.obj, flat.obj, preview.svg, viewer.html, report.json");
  o.make_cmd->add_option("MESH", o.make_args.mesh, "mesh file")->required();
  auto* make_labels = o.make_cmd->add_option("--labels", o.make_args.labels, "labels file naming the cylinders");
  add_auto_option(*o.make_cmd, o.make_args.auto_k)->excludes(make_labels);
  o.make_cmd->add_option("--size", o.make_args.size, "largest side of the model's bounding box, mm (default 500)");
  o.make_cmd->add_option("--width", o.make_args.width, "ribbon width, mm (default: about 10 m of zipper at 500 mm)")
      ->check(positive_number());
  o.make_cmd->add_option("--order", o.make_args.order, "traversal of the cylinders, e.g. 2,0,1")->delimiter(',');
  o.make_cmd->add_option("--windings", o.make_args.windings, "windings per cylinder, e.g. 3,4.5,3")
      ->delimiter(',')
      ->check(positive_number());
  o.make_cmd->add_option("--passing", o.make_args.passing, "where the curve crosses each interface, fractions in [0,1]")
      ->delimiter(',');
  o.make_cmd->add_option("--heights", o.make_args.heights,
                         "parameter (default) or surface: what the lines are straight in besides x")
      ->check(CLI::IsMember({"parameter", "surface"}));
  auto* make_bed = o.make_cmd->add_option("--bed", o.make_args.bed, "laser bed WIDTHxHEIGHT in mm (default 600x400)");
  o.make_cmd->add_option("--roll", o.make_args.roll, "roll-fed cutter: a roll WIDTH mm wide, any length (instead of --bed)")
      ->check(positive_number())
      ->excludes(make_bed);
  o.make_cmd->add_option("--pieces", o.make_args.pieces,
                         "fewest (default: the fewest pieces, so seams) or packed (the fewest sheets, with more pieces where that saves one)")
      ->check(CLI::IsMember({"fewest", "packed"}));
  o.make_cmd->add_option("--margin", o.make_args.margin, "mm kept free at the sheet's edges and between pieces (default 5)");
  o.make_cmd->add_option("--clearance", o.make_args.clearance,
                         "mm a piece's outline keeps from itself; closer is cut like an overlap (default 2, 0: only overlaps)");
  o.make_cmd->add_option("--seam-allowance", o.make_args.seam_allowance, "mm added around every outline (default 0)");
  o.make_cmd->add_option("--simplify", o.make_args.simplify,
                         "auto (default: a mesh far finer than the ribbon needs is simplified, with a note), "
                         "off, or a face count to simplify to");
  o.make_cmd->add_option("--solver", o.make_args.solver, "newton (default) or slim")->check(CLI::IsMember({"newton", "slim"}));
  o.make_cmd->add_option("--up", o.make_args.up, "the model's up axis in preview.svg: auto (default: the side it stands on most stably), x, y, z, -x, -y, -z");
  o.make_cmd->add_option("--stop-after", o.make_args.stop_after, "spiral: write only the curve (spiral.obj, spiral.svg)")
      ->check(CLI::IsMember({"spiral"}));
  o.make_cmd->add_option("--out", o.make_args.out, "output folder (default zipit-out)");
  o.make_cmd->add_flag("--quiet", o.make_args.quiet, "no progress display and no summary");
  o.make_cmd->add_option("--paper", o.make_args.paper, "plans.pdf: tile every sheet onto a4 or letter pages (default: one page per sheet, 1:1)");
  o.make_cmd->add_flag("--force", o.make_args.force, "write into --out even if it holds files zipit did not write (they are left alone)");
  o.make_cmd->add_option("--remesh", o.make_args.remesh,
                         "auto (default: only a mesh too coarse or uneven for the ribbon), off, or an edge length in mm");
  o.make_cmd->add_option("--fill-holes", o.make_args.fill_holes,
                         "close every hole (boundary loop) at most MM mm around, after scaling to --size (default 0: none)");
  o.make_cmd->add_flag("--largest-component", o.largest_component, "keep the largest connected part of the mesh");
  o.make_cmd->add_flag("--no-viewer", o.make_args.no_viewer, "write no viewer.html (the interactive 3D and plan page)");
}

} // namespace zipit::cli
