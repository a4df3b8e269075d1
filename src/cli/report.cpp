#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <set>

#include "zipit/decompose/open_loops.hpp"
#include "zipit/mesh/topology.hpp"
#include "zipit/plan/label_layout.hpp"
#include "zipit/plan/zipper_metrics.hpp"

namespace zipit::cli {
using nlohmann::json;

json input_report(const Mesh& mesh) {
  const TopologySummary t = topology_summary(mesh);
  return json{{"vertices", t.vertices},   {"faces", t.faces},
              {"edges", t.edges},         {"components", t.components},
              {"boundary_loops", t.boundary_loops}, {"genus", t.genus}};
}

void add_intake_report(json& input, const std::vector<std::string>& repairs, const RemeshReport& remesh) {
  input["repairs"] = repairs;
  input["remeshed_faces"] = remesh.remeshed ? remesh.faces_after : 0;
  input["remesh"] = json{{"remeshed", remesh.remeshed},          {"reason", remesh.reason},
                         {"edge_length_mm", remesh.edge_length}, {"faces_before", remesh.faces_before},
                         {"faces_after", remesh.faces_after},    {"sharp_edges", remesh.sharp_edges}};
}

json decomposition_report(const Decomposition& d, const std::vector<int>& order) {
  json faces = json::array();
  for (const Cylinder& c : d.cylinders) faces.push_back(c.faces.size());
  const auto removed = std::count(d.face_cylinder.begin(), d.face_cylinder.end(), -1);
  return json{{"cylinders", d.cylinders.size()},
              {"interfaces", d.interfaces.size()},
              {"junctions", d.junctions.size()},
              {"order", order},
              {"faces_per_cylinder", faces},
              {"removed_faces", removed}};
}

std::vector<ClassifiedLoop> classified_open_loops(const Mesh& mesh, const Decomposition& d,
                                                const std::vector<EdgeCut>& cuts) {
  // A boundary loop along a cut is told apart by position: the cut's copies share its points.
  std::set<std::array<double, 3>> on_cut;
  for (const EdgeCut& c : cuts) {
    for (Vertex v : c.vertices) on_cut.insert({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  }
  std::vector<ClassifiedLoop> out;
  for (OpenLoopSummary& s : open_loops(mesh, d)) {
    const bool cut = !s.punched && std::all_of(s.points.begin(), s.points.end(), [&](const Point_3& p) {
      return on_cut.count({p.x(), p.y(), p.z()}) > 0;
    });
    const char* kind = s.punched ? "hole" : cut ? "cut" : "open end";
    out.push_back({std::move(s), kind});
  }
  return out;
}

json holes_report(const std::vector<ClassifiedLoop>& loops) {
  json out = json::array();
  for (const ClassifiedLoop& c : loops) {
    const OpenLoopSummary& s = c.loop;
    out.push_back({{"cylinder", s.cylinder},
                   {"kind", c.kind},
                   {"centre_mm", {s.centre.x(), s.centre.y(), s.centre.z()}},
                   {"diameter_mm", s.diameter},
                   {"perimeter_mm", s.perimeter},
                   {"removed_faces", s.removed_faces}});
  }
  return out;
}

json param_report(const Parameterization& p) {
  json cylinders = json::array();
  for (const CylinderParam& c : p.cylinders) cylinders.push_back({{"width", c.width}, {"height", c.height}});
  return json{{"solver", p.solver},
              {"linear_solver", p.linear_solver},
              {"iterations", p.iterations},
              {"converged", p.converged},
              {"seconds", p.seconds_elimination + p.seconds_init + p.seconds_solve},
              {"seconds_elimination", p.seconds_elimination},
              {"seconds_init", p.seconds_init},
              {"seconds_solve", p.seconds_solve},
              {"energy", p.energy},
              {"initial_energy", p.initial_energy},
              {"energy_history", p.energy_history},
              {"flipped", p.flipped},
              {"constraint_residual", p.constraint_residual},
              {"constraint_rows", p.constraint_rows},
              {"redundant_rows", p.redundant_rows},
              {"free_variables", p.free_variables},
              {"cylinders", cylinders}};
}

json spiral_report(const Spiral& s) {
  return json{{"length_mm", s.length},
              {"windings", s.windings},
              {"spacing_mean_mm", s.spacing_mean},
              {"spacing_cv", s.spacing_cv},
              {"passing", s.passing},
              {"kink_degrees", s.kink_degrees},
              {"crossing_turn_degrees", s.crossing_turn_degrees},
              {"samples", s.points.size()},
              {"lines", s.lines.size()},
              {"heights", s.heights == SpiralHeights::surface ? "surface" : "parameter"}};
}

json ribbon_report(const PipelineResult& run) {
  const RibbonMetrics& m = run.ribbon_metrics;
  return json{{"triangles", m.triangles},
              {"vertices", run.ribbon.mesh().number_of_vertices()},
              {"interior_vertices", m.interior_vertices},
              {"rulings", run.ribbon.rulings().size()},
              {"fill_regions", run.ribbon.fill_regions},
              {"fill_regions_uv", run.ribbon.fill_regions_uv},
              {"width_mm", run.width_mm},
              {"width_mean_mm", m.width_mean},
              {"width_cv", m.width_cv},
              {"min_turn_radius_mm", measure_zipper(run.ribbon, run.layout).min_turn_radius},
              {"hausdorff_mm", m.hausdorff},
              {"hausdorff_rel", m.hausdorff / m.bbox_diagonal},
              {"ribbon_to_surface_mm", m.ribbon_to_surface},
              {"surface_to_ribbon_mm", m.surface_to_ribbon},
              {"mean_distance_rel", m.mean_distance / m.bbox_diagonal}};
}

json unfold_report(const PipelineResult& run) {
  const Layout& l = run.layout;
  int ruling_cuts = 0;
  for (const PieceCut& c : l.cuts) ruling_cuts += c.ruling;
  return json{{"max_edge_error_mm", l.max_edge_error},
              {"pieces", l.pieces.size()},
              {"pieces_unbounded_bed", l.pieces_unbounded_bed},
              {"pieces_goal", l.goal == PieceGoal::packed ? "packed" : "fewest"},
              {"pieces_per_m", run.spiral.length > 0 ? 1000.0 * double(l.pieces.size()) / run.spiral.length : 0.0},
              {"roll_length_mm", l.roll_length},
              {"sheets", l.sheets},
              {"utilization", l.utilization},
              {"bed_mm", {l.sheet_width, l.sheet_height}},
              {"cuts", l.cuts.size()},
              {"cuts_at_rulings", ruling_cuts},
              {"overlap_cuts", l.overlap_cuts},
              {"bed_cuts", l.bed_cuts},
              {"flipped", l.flipped},
              {"degenerate_triangles", l.degenerate}};
}

json zipper_report(const PipelineResult& run) {
  // Whole millimetres as an integer, as the report has always written the default 50.
  const double spacing = run.plan.marker_spacing;
  const bool whole = spacing == std::floor(spacing) && std::abs(spacing) < 1e15;
  const json spacing_mm = whole ? json(std::int64_t(spacing)) : json(spacing);
  return json{{"length_mm", run.plan.zipper_length},
              {"markers", run.plan.markers},
              {"marker_spacing_mm", spacing_mm},
              {"side_mismatch_mm", measure_zipper(run.ribbon, run.layout).side_mismatch}};
}

json plan_report(const CutPlan& plan) {
  std::size_t labels = 0;
  int label_label = 0, label_cut = 0;
  for (const PlanSheet& sheet : plan.sheets) {
    labels += sheet.labels.size();
    const LabelCollisions c = count_label_collisions(sheet);
    label_label += c.label_label;
    label_cut += c.label_cut;
  }
  return json{{"sheets", plan.sheets.size()},
              {"labels", labels},
              {"labels_dropped", plan.labels_dropped},
              {"label_collisions", label_label + label_cut},
              {"labels_on_cut_lines", label_cut},
              {"furniture_missing", plan.furniture_missing}};
}

json sewability_report(const Sewability& s) {
  const SewabilityBounds& b = s.bounds;
  json violations = json::array();
  for (const SewabilityViolation& v : s.violations) {
    violations.push_back({{"kind", v.kind},
                          {"piece", v.piece},
                          {"sheet", v.sheet},
                          {"position", {v.position.x(), v.position.y()}},
                          {"value_mm", v.value},
                          {"bound_mm", v.bound}});
    if (!v.edge.empty()) violations.back()["edge"] = v.edge;
    if (std::isfinite(v.arc)) violations.back()["arc_mm"] = v.arc;
  }
  return json{{"bounds",
               {{"min_turn_radius_mm", b.min_turn_radius},
                {"turn_window_mm", b.turn_window},
                {"end_guard_mm", b.end_guard},
                {"min_self_distance_mm", b.min_self_distance},
                {"self_neighbourhood_mm", b.self_neighbourhood},
                {"tip_guard_mm", b.tip_guard},
                {"sliver_widths", b.sliver_widths}}},
              {"min_turn_radius_mm", s.min_turn_radius},
              {"min_self_distance_mm", s.min_self_distance},
              {"violations", violations}};
}

} // namespace zipit::cli
