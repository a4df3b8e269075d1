#include "zipit/pipeline/detail/intake_remesh.hpp"

#include <algorithm>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/mesh/error.hpp"

namespace zipit::detail {

namespace {
constexpr double default_zipper_mm = 10000; // the default width's rule: area / 10 m (default_width())
constexpr double most_faces_at_intake = 1e5;
} // namespace

RemeshNeeds ribbon_needs(double area_mm2, int auto_k, double width_mm, const WorkLimits& limits) {
  RemeshNeeds needs;
  const double width = width_mm > 0 ? width_mm : area_mm2 / default_zipper_mm;
  needs.min_faces = std::size_t(std::max(2000, 2 * limits.faces_per_auto_cylinder * std::max(auto_k, 1)));
  needs.max_edge = 0.5 * width;
  const double for_faces = edge_length_for_faces(area_mm2, 1.25 * double(needs.min_faces));
  needs.edge_length = std::max(std::min(for_faces, 0.25 * width), edge_length_for_faces(area_mm2, most_faces_at_intake));
  return needs;
}

RemeshReport remesh_at_intake(Mesh& mesh, const PipelineOptions& o) {
  RemeshReport report;
  report.faces_before = report.faces_after = mesh.number_of_faces();
  const RemeshOptions& ro = o.remesh;
  if (ro.mode == RemeshMode::off) return report;
  if (!o.labels.empty()) {
    if (ro.mode == RemeshMode::edge_length) {
      throw OptionError("remesh.edge_length", "cannot remesh a mesh given with labels: the labels name the input's faces");
    }
    report.reason = "not remeshed: the labels name the input's faces";
    return report;
  }
  double edge = ro.edge_length;
  if (ro.mode == RemeshMode::automatic) {
    if (o.auto_k > o.limits.max_auto_k) return report; // refused by check_auto_k(), not remeshed into range
    const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh));
    const RemeshDecision d = remesh_need(mesh, ribbon_needs(area, o.auto_k, o.width_mm, o.limits));
    if (d.reason.empty()) return report;
    report.reason = d.reason;
    edge = d.edge_length;
  } else {
    report.reason = "asked for";
  }
  RemeshResult r = remesh_isotropic(mesh, edge, ro);
  mesh = std::move(r.mesh);
  report.remeshed = true;
  report.edge_length = edge;
  report.sharp_edges = r.sharp_edges;
  report.faces_after = mesh.number_of_faces();
  return report;
}

} // namespace zipit::detail
