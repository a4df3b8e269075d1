#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "zipit/mesh/topology.hpp"

namespace zipit::cli {
using nlohmann::json;

json input_report(const Mesh& mesh) {
  const TopologySummary t = topology_summary(mesh);
  return json{{"vertices", t.vertices},   {"faces", t.faces},
              {"edges", t.edges},         {"components", t.components},
              {"boundary_loops", t.boundary_loops}, {"genus", t.genus}};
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
              {"samples", s.points.size()},
              {"lines", s.lines.size()},
              {"heights", s.heights == SpiralHeights::surface ? "surface" : "parameter"}};
}

namespace {

// Per (curve point, side): the flat outline edge to the next curve point of that side.
std::map<std::pair<int, int>, double> flat_side_edges(const Ribbon& r, const Layout& layout) {
  std::map<std::pair<int, int>, double> flat;
  for (const FlatPiece& piece : layout.pieces) {
    for (Halfedge h : piece.outline()) {
      const Vertex a = piece.mesh().source(h), b = piece.mesh().target(h);
      const RibbonVertex va = r.vertex(piece.ribbon_vertex(a)), vb = r.vertex(piece.ribbon_vertex(b));
      if (va.side == RibbonSide::open || va.side != vb.side || std::abs(va.curve_point - vb.curve_point) != 1) continue;
      flat[{std::min(va.curve_point, vb.curve_point), int(va.side)}] = (piece.position(a) - piece.position(b)).norm();
    }
  }
  return flat;
}

} // namespace

double side_mismatch(const Ribbon& r, const Layout& layout) {
  const auto flat = flat_side_edges(r, layout);
  double worst = 0, left = 0, right = 0;
  int last = -2;
  for (const auto& [key, len] : flat) {
    if (key.second != int(RibbonSide::left)) continue;
    const auto other = flat.find({key.first, int(RibbonSide::right)});
    if (other == flat.end()) continue;
    if (key.first != last + 1) {
      worst = std::max(worst, std::abs(left - right));
      left = right = 0;
    }
    left += len;
    right += other->second;
    last = key.first;
  }
  return std::max(worst, std::abs(left - right));
}

double min_turn_radius(const Ribbon& r, const Layout& layout) {
  double best = std::numeric_limits<double>::infinity();
  for (const FlatPiece& piece : layout.pieces) {
    const std::vector<Halfedge> outline = piece.outline();
    const std::size_t m = outline.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Vertex ia = piece.mesh().source(outline[(i + m - 1) % m]), ib = piece.mesh().source(outline[i]),
                   ic = piece.mesh().target(outline[i]);
      const RibbonSide side = r.side(piece.ribbon_vertex(ib));
      if (side == RibbonSide::open || r.side(piece.ribbon_vertex(ia)) != side || r.side(piece.ribbon_vertex(ic)) != side) continue;
      const Eigen::Vector2d a = piece.position(ia), b = piece.position(ib), c = piece.position(ic);
      const double cross = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      if (cross <= 0) continue;
      best = std::min(best, (b - a).norm() * (c - b).norm() * (c - a).norm() / (2 * cross));
    }
  }
  return std::isfinite(best) ? best : 0;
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
              {"min_turn_radius_mm", min_turn_radius(run.ribbon, run.layout)},
              {"hausdorff_mm", m.hausdorff},
              {"hausdorff_rel", m.hausdorff / m.bbox_diagonal},
              {"mean_distance_rel", m.mean_distance / m.bbox_diagonal}};
}

json unfold_report(const PipelineResult& run) {
  const Layout& l = run.layout;
  int ruling_cuts = 0;
  for (const PieceCut& c : l.cuts) ruling_cuts += c.ruling;
  return json{{"max_edge_error_mm", l.max_edge_error},
              {"pieces", l.pieces.size()},
              {"sheets", l.sheets},
              {"utilization", l.utilization},
              {"bed_mm", {l.sheet_width, l.sheet_height}},
              {"cuts", l.cuts.size()},
              {"cuts_at_rulings", ruling_cuts},
              {"overlap_cuts", l.overlap_cuts},
              {"bed_cuts", l.bed_cuts},
              {"flipped", l.flipped}};
}

json zipper_report(const PipelineResult& run) {
  return json{{"length_mm", run.plan.zipper_length},
              {"markers", run.plan.markers},
              {"marker_spacing_mm", 50},
              {"side_mismatch_mm", side_mismatch(run.ribbon, run.layout)}};
}

} // namespace zipit::cli
