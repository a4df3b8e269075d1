#include "zipit/pipeline/pipeline.hpp"

#include <chrono>
#include <cmath>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/decompose/auto_decompose.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

void PipelineOptions::validate() const {
  if (!(size_mm > 0) || !std::isfinite(size_mm)) throw Error("--size must be a positive number of mm");
  if (!(width_mm >= 0) || !std::isfinite(width_mm)) {
    throw Error("--width must be a positive number of mm (got " + std::to_string(width_mm) + ")");
  }
  if (labels.empty() == (auto_k <= 0)) throw Error("give either a labels file or --auto K");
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

PipelineResult run_pipeline(const Mesh& input, const PipelineOptions& o) {
  o.validate();
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto lap = [](clock::time_point since) { return std::chrono::duration<double>(clock::now() - since).count(); };
  auto start = [&](const char* stage) {
    if (o.stage_started) o.stage_started(stage);
    return clock::now();
  };
  PipelineResult r;
  r.mesh = input;
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(r.mesh);
  const double largest = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  if (!(largest > 0)) throw Error("the mesh has no extent");
  r.scale = o.size_mm / largest;
  scale_mesh(r.mesh, r.scale);

  auto t = start("decompose");
  if (!o.labels.empty()) {
    r.decomposition = decompose(r.mesh, o.labels);
  } else {
    r.decomposition = auto_decompose(r.mesh, o.auto_k).decomposition;
  }
  r.seconds["decomposition"] = lap(t);
  {
    // Order, windings and passing points can be checked before the long parameterization.
    SpiralOptions early = o.spiral;
    early.width = o.width_mm > 0 ? o.width_mm : 1;
    early.validate(r.decomposition.adjacency);
  }

  t = start("param");
  r.param = parameterize(r.mesh, r.decomposition, o.param);
  r.atlas = cylinder_atlas_from_param(r.mesh, r.decomposition, r.param);
  r.seconds["param"] = lap(t);

  t = start("spiral");
  SpiralOptions so = o.spiral;
  so.width = o.width_mm > 0 ? o.width_mm : 1; // checked for real once the default is known
  so.validate(r.atlas); // before picking a width: a bad order is named as such
  const std::vector<int> order = so.order.empty() ? default_order(r.atlas) : so.order;
  so.order = order;
  r.width_mm = o.width_mm > 0 ? o.width_mm : default_width(r.mesh, r.decomposition, r.param, order);
  so.width = r.width_mm;
  r.spiral = make_spiral(r.atlas, so);
  r.seconds["spiral"] = lap(t);

  t = start("ribbon");
  r.ribbon = make_ribbon(r.mesh, r.atlas, r.spiral);
  r.ribbon_metrics = measure_ribbon(r.ribbon, r.mesh, 20000, r.decomposition.face_cylinder);
  r.seconds["ribbon"] = lap(t);

  t = start("unfold");
  UnfoldOptions uo = o.unfold;
  // Room for the seam allowance of both neighbours.
  uo.margin += 2 * offset_outline_reach * o.plan.seam_allowance;
  r.layout = unfold(r.ribbon, uo);
  r.seconds["unfold"] = lap(t);

  t = start("plan");
  r.plan = make_cut_plan(r.ribbon, r.layout, o.plan);
  r.seconds["plan"] = lap(t);
  r.seconds["total"] = lap(t0);
  return r;
}

} // namespace zipit
