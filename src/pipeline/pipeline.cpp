#include "zipit/pipeline/pipeline.hpp"

#include <chrono>
#include <cmath>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/mesh/detail/stats.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

const char* stage_name(PipelineStage stage) {
  switch (stage) {
  case PipelineStage::decompose: return "decompose";
  case PipelineStage::param: return "param";
  case PipelineStage::spiral: return "spiral";
  case PipelineStage::ribbon: return "ribbon";
  case PipelineStage::unfold: return "unfold";
  case PipelineStage::plan: return "plan";
  }
  return "?";
}

void PipelineOptions::validate() const {
  if (!(size_mm > 0) || !std::isfinite(size_mm)) {
    throw OptionError("size_mm", "must be a positive number of mm (got " + detail::short_number(size_mm) + ")");
  }
  if (!(width_mm >= 0) || !std::isfinite(width_mm)) {
    throw OptionError("width_mm", "must be a positive number of mm, or 0 to pick one (got " +
                                      detail::short_number(width_mm) + ")");
  }
  if (labels.empty() == (auto_k <= 0)) throw OptionError("labels", "give either labels or auto_k > 0, not both");
  param.validate();
  unfold.validate();
  plan.validate();
}

void scale_mesh(Mesh& mesh, double factor) {
  for (Vertex v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    mesh.point(v) = Point_3(p.x() * factor, p.y() * factor, p.z() * factor);
  }
}

double default_width(const Mesh& mesh, const Decomposition& d, const Parameterization& param,
                     const std::vector<int>& order) {
  const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh));
  double width = area / 10000.0; // 10 m of zipper, in mm
  const std::size_t n = d.cylinders.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int c = order[k];
    const bool fermat = n > 1 && k > 0 && k + 1 < n;
    // At most 40% of what the cylinder could hold: keeps at least a few windings everywhere.
    width = std::min(width, 0.4 * param.cylinders[std::size_t(c)].width / (fermat ? 2 : 1));
  }
  return width;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The input scaled so the largest side of its bounding box is `size_mm`.
void scale_to_size(const Mesh& input, double size_mm, PipelineResult& r) {
  r.mesh = input;
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(r.mesh);
  const double largest = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  if (!(largest > 0)) throw Error("the mesh has no extent");
  r.scale = size_mm / largest;
  scale_mesh(r.mesh, r.scale);
}

void decompose_stage(const PipelineOptions& o, PipelineResult& r) {
  r.decomposition = o.labels.empty() ? auto_decompose(r.mesh, o.auto_k).decomposition : decompose(r.mesh, o.labels);
  // Order, windings and passing points can be checked before the long parameterization; a bad
  // order is named as such, before a width is picked from it.
  SpiralOptions early = o.spiral;
  early.width = o.width_mm > 0 ? o.width_mm : 1;
  early.validate(r.decomposition.adjacency);
}

void param_stage(const PipelineOptions& o, PipelineResult& r) {
  r.param = parameterize(r.mesh, r.decomposition, o.param);
  r.atlas = cylinder_atlas_from_param(r.mesh, r.decomposition, r.param);
}

void spiral_stage(const PipelineOptions& o, PipelineResult& r) {
  SpiralOptions so = o.spiral;
  so.order = so.order.empty() ? default_order(r.atlas) : so.order;
  r.width_mm = o.width_mm > 0 ? o.width_mm : default_width(r.mesh, r.decomposition, r.param, so.order);
  so.width = r.width_mm;
  r.spiral = make_spiral(r.atlas, so);
}

void ribbon_stage(PipelineResult& r) {
  r.ribbon = make_ribbon(r.mesh, r.atlas, r.spiral);
  r.ribbon_metrics = measure_ribbon(r.ribbon, r.mesh, 20000, r.decomposition.face_cylinder);
}

void unfold_stage(const PipelineOptions& o, PipelineResult& r) {
  UnfoldOptions uo = o.unfold;
  uo.margin += 2 * offset_outline_reach * o.plan.seam_allowance; // room for both neighbours' allowance
  r.layout = unfold(r.ribbon, uo);
}

} // namespace

PipelineResult run_pipeline(const Mesh& input, const PipelineOptions& o) {
  o.validate();
  const auto t0 = Clock::now();
  PipelineResult r;
  scale_to_size(input, o.size_mm, r);

  // Runs one stage, timed under `key`; false once the stage after which to stop has run.
  auto run = [&](PipelineStage stage, const char* key, auto&& work) {
    if (o.stage_started) o.stage_started(stage_name(stage));
    const auto t = Clock::now();
    work();
    r.seconds[key] = seconds_since(t);
    return stage != o.stop_after;
  };
  [&] {
    if (!run(PipelineStage::decompose, "decomposition", [&] { decompose_stage(o, r); })) return;
    if (!run(PipelineStage::param, "param", [&] { param_stage(o, r); })) return;
    if (!run(PipelineStage::spiral, "spiral", [&] { spiral_stage(o, r); })) return;
    if (!run(PipelineStage::ribbon, "ribbon", [&] { ribbon_stage(r); })) return;
    if (!run(PipelineStage::unfold, "unfold", [&] { unfold_stage(o, r); })) return;
    run(PipelineStage::plan, "plan", [&] { r.plan = make_cut_plan(r.ribbon, r.layout, o.plan); });
  }();
  r.seconds["total"] = seconds_since(t0);
  return r;
}

} // namespace zipit
