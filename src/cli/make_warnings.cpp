#include "make_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

namespace zipit::cli {
namespace {

// Short numbers for messages: 0.14, 31, 2.5.
std::string figure(double v) {
  std::ostringstream s;
  s.precision(v < 10 ? 2 : 3);
  s << v;
  return s.str();
}

std::string width_flag(const MakeArgs& a) {
  return a.width > 0 ? "--width " + figure(a.width) + " mm" : "the default width (" + std::string("--width") + ")";
}

// Area of the faces the cylinders cover (mm^2): the removed faces carry no ribbon.
double cylinder_area(const PipelineResult& run) {
  double area = 0;
  for (const Cylinder& c : run.decomposition.cylinders) {
    for (Face f : c.faces) {
      const Halfedge h = run.mesh.halfedge(f);
      const Point_3 &a = run.mesh.point(run.mesh.source(h)), &b = run.mesh.point(run.mesh.target(h)),
                    &p = run.mesh.point(run.mesh.target(run.mesh.next(h)));
      const Eigen::Vector3d u(b.x() - a.x(), b.y() - a.y(), b.z() - a.z()), v(p.x() - a.x(), p.y() - a.y(), p.z() - a.z());
      area += 0.5 * u.cross(v).norm();
    }
  }
  return area;
}

void check_windings(const MakeArgs& a, const PipelineResult& run, const WarningBounds& bounds,
                    std::vector<std::string>& out) {
  const std::vector<double>& w = run.spiral.windings;
  if (w.empty()) return;
  const auto least = std::min_element(w.begin(), w.end());
  if (!(*least < bounds.min_windings)) return;
  const std::size_t cylinder = std::size_t(least - w.begin());
  std::string message = (a.windings.empty() ? width_flag(a) : "--windings") + " gives cylinder " +
                        std::to_string(cylinder) + " only " + figure(*least) +
                        " windings (fewer than one turn, so the ribbon hardly follows it); ";
  if (a.windings.empty()) {
    // Windings grow as the width shrinks: this width gives that cylinder one turn.
    message += "a --width of " + figure(run.width_mm * *least / bounds.min_windings) + " mm or less winds it at least once";
  } else {
    message += "give it at least " + figure(bounds.min_windings) + " in --windings";
  }
  out.push_back(message);
}

void check_zipper_length(const MakeArgs& a, const PipelineResult& run, const WarningBounds& bounds,
                         std::vector<std::string>& out) {
  if (run.spiral.length <= 0 || run.decomposition.cylinders.empty()) return;
  const double default_w = default_width(run.mesh, run.decomposition, run.param, run.spiral.order);
  const double default_length = cylinder_area(run) / default_w; // the zipper is about area / width long
  if (!(default_length > 0) || run.spiral.length <= bounds.max_zipper_factor * default_length) return;
  out.push_back((a.windings.empty() ? width_flag(a) : std::string("--windings")) + " makes " +
                figure(run.spiral.length / 1000) + " m of zipper, " + figure(run.spiral.length / default_length) +
                " times the default width's (" + figure(default_w) + " mm, about " + figure(default_length / 1000) +
                " m): that much more to sew; a wider --width shortens it");
}

void check_distance(const MakeArgs& a, const PipelineResult& run, const WarningBounds& bounds,
                    std::vector<std::string>& out) {
  const RibbonMetrics& m = run.ribbon_metrics;
  if (!(m.bbox_diagonal > 0)) return;
  const double rel = m.hausdorff / m.bbox_diagonal;
  if (!(rel > bounds.max_hausdorff_rel)) return;
  out.push_back("the zipped shape is up to " + figure(100 * rel) + "% of the model's diagonal (" + figure(m.hausdorff) +
                " mm) away from the mesh (ribbon.hausdorff_rel); " +
                (a.width > 0 ? "a narrower --width than " + figure(a.width) + " mm" : std::string("a narrower --width")) +
                (a.auto_k != 0 ? " or a larger --auto K" : "") + " follows it closer");
}

} // namespace

std::vector<std::string> make_warnings(const MakeArgs& args, const PipelineResult& run, bool whole_run,
                                       const WarningBounds& bounds) {
  std::vector<std::string> out;
  check_windings(args, run, bounds, out);
  check_zipper_length(args, run, bounds, out);
  if (whole_run) check_distance(args, run, bounds, out);
  return out;
}

} // namespace zipit::cli
