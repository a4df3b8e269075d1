#include "zipit/pipeline/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/decompose/surface_decomposition.hpp"
#include "zipit/mesh/detail/stats.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"
#include "zipit/pipeline/detail/finite_output.hpp"
#include "zipit/pipeline/detail/option_ranges.hpp"
#include "zipit/pipeline/detail/intake_remesh.hpp"
#include "zipit/pipeline/detail/unsmoothed_fallback.hpp"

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
  limits.validate();
  detail::check_option_ranges(*this);
  if (auto_k < -1) throw OptionError("auto_k", "must be -1 (pick from the shape) or positive");
  if (labels.empty() == (auto_k == 0)) throw OptionError("labels", "give either labels or auto_k > 0, not both");
  if (labels.empty() && !cuts.empty()) throw OptionError("cuts", "edge cuts go with labels; the automatic decomposition cuts handles itself");
  param.validate();
  remesh.validate();
  unfold.validate();
  plan.validate();
  sewability.validate();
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

double surface_area(const Mesh& mesh) { return CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh)); }

[[noreturn]] void refuse_simplify(const std::string& problem) { throw OptionError("simplify", problem); }

// The mesh brought to the resolution the work needs (Simplify), or refused when it is far above
// it and may not be simplified. Labels name the input's faces, so a labelled mesh is never
// simplified.
void simplify_stage(const PipelineOptions& o, PipelineResult& r) {
  const WorkLimits& limits = o.limits;
  const std::size_t faces = r.mesh.number_of_faces();
  const std::string has = "the mesh has " + std::to_string(faces) + " faces";
  const std::string most = detail::short_number(limits.max_faces);
  std::size_t target = 0;
  if (o.simplify == Simplify::to_faces) {
    if (faces <= o.simplify_faces) return;
    if (!o.labels.empty()) refuse_simplify("a labels file names the faces of the mesh as it is, so it cannot be simplified; "
                                           "simplify it and label it again, or use an automatic decomposition");
    target = o.simplify_faces;
  } else {
    const double area = surface_area(r.mesh);
    const double width = estimate_work(area, faces, o.width_mm).width_mm;
    const std::size_t working = working_faces(area, width, limits);
    const bool over = double(faces) > limits.max_faces;
    if (o.simplify == Simplify::off || !o.labels.empty()) {
      if (!over) return;
      refuse_simplify(has + ", more than the " + most + " zipit works through (limits.max_faces)" +
                      (o.labels.empty() ? "; let zipit simplify it (automatic, or to a face count such as " +
                                              std::to_string(working) + ")"
                                        : ", and a labels file names its faces as they are, so it cannot be simplified; "
                                          "simplify it and label it again, or use an automatic decomposition"));
    }
    if (!over && !(double(faces) > limits.far_above_factor * double(working))) return;
    if (over) {
      // Simplifying millions of faces takes minutes (a 5M-face sphere: about 2 min of CPU), more
      // than a run should spend unasked: a count given with --simplify asks for it.
      refuse_simplify(has + ", more than the " + most + " zipit works through (limits.max_faces); simplifying it " +
                      "takes minutes, so zipit does that only when asked: give a face count such as " +
                      std::to_string(working));
    }
    target = working;
  }
  if (double(faces) > limits.max_input_faces) {
    throw Error(has + ", more than the " + detail::short_number(limits.max_input_faces) +
                " zipit simplifies in reasonable time (limits.max_input_faces); simplify it to at most " + most +
                " faces with another tool first");
  }
  r.simplified = simplify_mesh(r.mesh, target);
}

// When the automatic decomposition fails on a mesh with holes, the refusal names the intake
// step that closes them, with a bound that closes every one: a mesh riddled with holes (a
// damaged scan) needs a cylinder per hole, and a hole beside a handle can leave a cell partly
// on the open boundary (double-torus-3-holes), which a closed surface does not. `lengths` are
// the holes' perimeters at intake, where --fill-holes measures them (remeshing changes them).
std::string holes_hint(std::vector<double> lengths, const PipelineOptions& o) {
  constexpr std::size_t many = 8;
  if (lengths.empty()) return "";
  std::sort(lengths.begin(), lengths.end());
  const auto mm = [](double x) { return std::to_string(std::lround(std::ceil(x))); };
  const std::size_t n = lengths.size();
  std::string sizes = n == 1 ? "1 hole, " + mm(lengths.front()) + " mm around"
                             : std::to_string(n) + " holes (" + mm(lengths.front()) + " to " + mm(lengths.back()) + " mm around";
  if (n >= many) sizes += ", half of them under " + mm(lengths[n / 2]) + " mm), each needing a cylinder";
  else if (n > 1) sizes += ")";
  if (o.fill_holes_mm > 0) return "; the mesh has " + sizes + ": a --fill-holes larger than " + mm(o.fill_holes_mm) + " closes more of them";
  return "; the mesh has " + sizes + ": --fill-holes " + mm(lengths.back()) + " closes " + (n == 1 ? "it" : "them all") +
         " (if " + (n == 1 ? "it needs" : "they need") + " not stay open)" + (n >= many ? ", a smaller bound the smaller ones" : "");
}

// `auto_k` overrides o.auto_k (0: K from the shape); `hole_lengths` name --fill-holes's bound
// if it fails.
void decompose_stage(const PipelineOptions& o, int auto_k, const std::vector<double>& hole_lengths, PipelineResult& r) {
  SurfaceDecomposition s;
  if (o.labels.empty()) {
    AutoSurfaceOptions a;
    a.k = std::max(0, auto_k);
    a.max_k = max_auto_k(r.mesh, o.limits);
    try {
      s = auto_decompose_surface(r.mesh, a);
    } catch (const OptionError&) {
      throw;
    } catch (const Error& e) {
      throw Error(e.what() + holes_hint(hole_lengths, o));
    }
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

void spiral_stage(const PipelineOptions& o, PipelineResult& r, bool smoothed = true) {
  SpiralOptions so = o.spiral;
  if (!smoothed) so.smoothing_steps = 0;
  so.order = so.order.empty() ? default_order(r.atlas) : so.order;
  r.width_mm = o.width_mm > 0 ? o.width_mm : default_width(r.mesh, r.decomposition, r.param, so.order);
  so.width = r.width_mm;
  r.spiral = make_spiral(r.atlas, so);
}

void ribbon_stage(const PipelineOptions& o, PipelineResult& r) {
  const auto note = detail::with_unsmoothed_fallback(
      o.spiral.smoothing_steps > 0, [&] { r.ribbon = make_ribbon(r.mesh, r.atlas, r.spiral); },
      [&] {
        spiral_stage(o, r, false);
        r.ribbon = make_ribbon(r.mesh, r.atlas, r.spiral);
      });
  if (note) r.spiral_notes.push_back(*note);
  r.ribbon_metrics = measure_ribbon(r.ribbon, r.mesh, 20000, r.decomposition.face_cylinder);
}

// The margin the unfolding keeps around every piece: its own and room for the seam allowance.
double unfold_margin(const PipelineOptions& o) { return o.unfold.margin + 2 * offset_outline_reach * o.plan.seam_allowance; }

void unfold_stage(const PipelineOptions& o, PipelineResult& r) {
  UnfoldOptions uo = o.unfold;
  uo.margin = unfold_margin(o); // room for both neighbours' allowance
  r.layout = unfold(r.ribbon, uo);
  check_sheets(r.layout.sheets, uo.bed_width, uo.bed_height, o.limits);
}

} // namespace

PipelineResult run_pipeline(const Mesh& input, const PipelineOptions& o) {
  o.validate();
  const auto t0 = Clock::now();
  PipelineResult r;
  scale_to_size(input, o.size_mm, r);
  if (o.fill_holes_mm > 0) r.filled_holes = fill_holes(r.mesh, o.fill_holes_mm);
  std::vector<double> hole_lengths; // the holes still open, as --fill-holes measures them (for --auto's refusals)
  if (o.labels.empty()) {
    for (const BoundaryLoop& l : boundary_loops(r.mesh)) hole_lengths.push_back(l.length);
  }
  simplify_stage(o, r);
  const bool simplified = r.simplified.faces_after != r.simplified.faces_before;
  if (simplified) r.seconds["simplify"] = r.simplified.seconds;
  const auto t_remesh = Clock::now();
  if (simplified && o.remesh.mode == RemeshMode::automatic) {
    // Simplified to the count the ribbon needs: remeshing would undo it.
    r.remesh.faces_before = r.remesh.faces_after = r.mesh.number_of_faces();
    r.remesh.reason = "not remeshed: simplified to the working resolution";
  } else {
    r.remesh = detail::remesh_at_intake(r.mesh, o);
  }
  if (r.remesh.remeshed) r.seconds["remesh"] = seconds_since(t_remesh);
  if (o.labels.empty() && o.auto_k > 0) check_auto_k(r.mesh, o.auto_k, o.limits);
  const WorkEstimate estimate = check_work_before_decomposition(r.mesh, o.size_mm, o.width_mm, o.limits);
  UnfoldOptions bed = o.unfold; // a bed the seam allowance leaves no room on fails now, not after the work
  bed.margin = unfold_margin(o);
  bed.validate();
  if (!(o.unfold.roll_width > 0)) { // a roll has no sheets to count
    check_sheets_before_decomposition(surface_area(r.mesh), o.unfold.bed_width, o.unfold.bed_height, unfold_margin(o),
                                      o.limits);
  }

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
    // With K from the shape, cylinders that cannot be flattened (a thin handle or limb inside a
    // larger one) are tried again with two more cylinders, twice, which gives them their own.
    const bool may_retry = o.labels.empty() && o.auto_k <= 0;
    const Mesh undecomposed = may_retry ? r.mesh : Mesh();
    std::vector<std::string> retry_notes;
    for (int attempt = 0, k = std::max(0, o.auto_k);; ++attempt) {
      if (!run(PipelineStage::decompose, "decomposition", [&] { decompose_stage(o, k, hole_lengths, r); })) return;
      r.decomposition_notes.insert(r.decomposition_notes.begin(), retry_notes.begin(), retry_notes.end());
      check_windings_work(r.decomposition, o.spiral, estimate.width_mm, o.limits);
      if (!run(PipelineStage::param, "param", [&] { param_stage(o, r); })) return;
      const int used = int(r.decomposition.cylinders.size());
      if (!may_retry || attempt == 2 || !(r.param.energy > o.limits.max_param_energy) || used + 2 > max_auto_k(undecomposed, o.limits)) {
        check_param_stretch(r.decomposition, r.param, o.limits);
        break;
      }
      retry_notes.push_back("k = " + std::to_string(used) + " cylinders could not be flattened without stretching them (energy " +
                            detail::short_number(r.param.energy) + "); tried k = " + std::to_string(used + 2));
      k = used + 2;
      r.mesh = undecomposed;
    }
    check_ribbon_widths(r.mesh, r.decomposition, r.param, o.spiral, o.size_mm, o.width_mm, o.limits);
    if (!run(PipelineStage::spiral, "spiral", [&] { spiral_stage(o, r); })) return;
    if (!run(PipelineStage::ribbon, "ribbon", [&] { ribbon_stage(o, r); })) return;
    if (!run(PipelineStage::unfold, "unfold", [&] { unfold_stage(o, r); })) return;
    run(PipelineStage::plan, "plan", [&] {
      r.plan = make_cut_plan(r.ribbon, r.layout, o.plan);
      r.sewability = check_sewability(r.ribbon, r.layout, r.width_mm, o.sewability);
    });
  }();
  r.seconds["total"] = seconds_since(t0);
  return r;
}

} // namespace zipit
