#include "zipit/pipeline/pipeline.hpp"

#include <chrono>
#include <cmath>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/decompose/surface_decomposition.hpp"
#include "zipit/mesh/detail/stats.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/pipeline/detail/finite_output.hpp"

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

namespace {

// The largest size, width and bed side accepted (mm): far beyond any model that can be cut, and
// small enough that nothing downstream overflows.
constexpr double largest_mm = 1e5, smallest_size_mm = 1;

void check_range(double value, const std::string& option, double lo, double hi, const std::string& what) {
  if (!(value >= lo && value <= hi)) {
    throw OptionError(option, "must be " + what + " between " + detail::short_number(lo) + " and " +
                                  detail::short_number(hi) + " (got " + detail::short_number(value) + ")");
  }
}

} // namespace

void PipelineOptions::validate() const {
  limits.validate();
  check_range(size_mm, "size_mm", smallest_size_mm, largest_mm, "a size in mm");
  if (width_mm != 0 && !(width_mm >= limits.min_width_mm && width_mm <= largest_mm)) {
    throw OptionError("width_mm", "must be 0 (pick one) or between " + detail::short_number(limits.min_width_mm) +
                                      " mm (limits.min_width_mm: the narrowest ribbon that can be cut) and " +
                                      detail::short_number(largest_mm) + " mm (got " + detail::short_number(width_mm) + ")");
  }
  if (auto_k < -1) throw OptionError("auto_k", "must be -1 (pick from the shape) or positive");
  if (labels.empty() == (auto_k == 0)) throw OptionError("labels", "give either labels or auto_k > 0, not both");
  if (labels.empty() && !cuts.empty()) throw OptionError("cuts", "edge cuts go with labels; the automatic decomposition cuts handles itself");
  // How many windings fit is a matter of the mesh: check_windings_work() and check_ribbon_widths().
  for (double w : spiral.windings) {
    if (!(w >= 0) || !std::isfinite(w)) {
      throw OptionError("spiral.windings", "must be 0 (from the width) or a positive number (got " +
                                               detail::short_number(w) + ")");
    }
  }
  check_range(unfold.bed_width, "unfold.bed_width", 0, largest_mm, "a bed width in mm");
  check_range(unfold.bed_height, "unfold.bed_height", 0, largest_mm, "a bed height in mm");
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
  return std::min(area / 10000.0, widest_default_width(d, param, order)); // 10 m of zipper, in mm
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
  SurfaceDecomposition s;
  if (o.labels.empty()) {
    AutoSurfaceOptions a;
    a.k = std::max(0, o.auto_k);
    a.max_k = max_auto_k(r.mesh, o.limits);
    s = auto_decompose_surface(r.mesh, a);
  } else {
    s = decompose_surface(r.mesh, o.labels, o.cuts);
  }
  r.mesh = std::move(s.surface.mesh); // the same faces; cut vertices doubled
  r.cuts = std::move(s.surface.cuts);
  r.decomposition = std::move(s.decomposition);
  r.decomposition_notes = std::move(s.notes);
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
  if (o.labels.empty() && o.auto_k > 0) check_auto_k(r.mesh, o.auto_k, o.limits);
  const WorkEstimate estimate = check_work_before_decomposition(r.mesh, o.size_mm, o.width_mm, o.limits);

  // Runs one stage, timed under `key`; false once the stage after which to stop has run.
  auto run = [&](PipelineStage stage, const char* key, auto&& work) {
    if (o.stage_started) o.stage_started(stage_name(stage));
    const auto t = Clock::now();
    work();
    detail::check_finite_output(stage, r);
    r.seconds[key] = seconds_since(t);
    return stage != o.stop_after;
  };
  [&] {
    if (!run(PipelineStage::decompose, "decomposition", [&] { decompose_stage(o, r); })) return;
    check_windings_work(r.decomposition, o.spiral, estimate.width_mm, o.limits);
    if (!run(PipelineStage::param, "param", [&] { param_stage(o, r); })) return;
    check_ribbon_widths(r.mesh, r.decomposition, r.param, o.spiral, o.size_mm, o.width_mm, o.limits);
    if (!run(PipelineStage::spiral, "spiral", [&] { spiral_stage(o, r); })) return;
    if (!run(PipelineStage::ribbon, "ribbon", [&] { ribbon_stage(r); })) return;
    if (!run(PipelineStage::unfold, "unfold", [&] { unfold_stage(o, r); })) return;
    run(PipelineStage::plan, "plan", [&] { r.plan = make_cut_plan(r.ribbon, r.layout, o.plan); });
  }();
  r.seconds["total"] = seconds_since(t0);
  return r;
}

} // namespace zipit
