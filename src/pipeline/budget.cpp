#include "zipit/pipeline/budget.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

namespace {

using detail::short_number;

// Measured per unit of work (README "Limits"): the whole run's peak memory per input face and
// per curve sample, and what every run needs anyway.
constexpr double bytes_per_face = 2000, bytes_per_sample = 1600, bytes_base = 50e6;
// The spiral samples about four times per ribbon width along the curve.
constexpr double samples_per_width = 4;
// The default width's rule: area / 10 m.
constexpr double default_zipper_mm = 10000;

// Two significant digits, rounded away from the refused side, for suggested values.
double round_up(double x) {
  if (!(x > 0) || !std::isfinite(x)) return x;
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 1);
  return std::ceil(x / unit - 1e-9) * unit;
}
double round_down(double x) {
  if (!(x > 0) || !std::isfinite(x)) return x;
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 1);
  return std::floor(x / unit + 1e-9) * unit;
}

// A count for messages: "118000", not "1.18e+05".
std::string count(double x) { return x < 1e15 ? std::to_string(std::llround(x)) : short_number(x); }

// Lines per cylinder in the traversal: two on the Fermat ones (all but the two ends).
std::vector<int> lines_per_cylinder(const Decomposition& d, const std::vector<int>& given_order) {
  const std::vector<int> order = given_order.empty() ? default_order(d.adjacency) : given_order;
  const std::size_t n = d.cylinders.size();
  std::vector<int> lines(n, 1);
  for (std::size_t k = 1; k + 1 < n; ++k) lines[std::size_t(order[k])] = 2;
  return lines;
}

double surface_area(const Mesh& mesh) { return CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh)); }

[[noreturn]] void refuse_default_width(double size_mm, double width, double min_width, double scale_needed) {
  throw OptionError("size_mm", "at " + short_number(size_mm) + " mm the default ribbon is " + short_number(width) +
                                   " mm wide, narrower than the " + short_number(min_width) +
                                   " mm that can be cut (limits.min_width_mm); give a size of at least " +
                                   short_number(round_up(size_mm * scale_needed)) + " mm, or an explicit width");
}

} // namespace

void WorkLimits::validate() const {
  auto positive = [](double v, const char* field) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw OptionError(std::string("limits.") + field, "must be a positive number (got " + short_number(v) + ")");
    }
  };
  positive(min_width_mm, "min_width_mm");
  positive(max_samples, "max_samples");
  positive(max_memory_bytes, "max_memory_bytes");
  positive(max_auto_k, "max_auto_k");
  positive(faces_per_auto_cylinder, "faces_per_auto_cylinder");
  positive(max_spacing_fraction, "max_spacing_fraction");
  positive(max_faces, "max_faces");
  positive(faces_per_width_squared, "faces_per_width_squared");
  positive(far_above_factor, "far_above_factor");
  positive(min_simplified_faces, "min_simplified_faces");
  positive(max_input_faces, "max_input_faces");
  positive(max_sheets, "max_sheets");
  positive(max_param_energy, "max_param_energy");
  if (max_spacing_fraction > 1) {
    throw OptionError("limits.max_spacing_fraction", "must be at most 1 (got " + short_number(max_spacing_fraction) + ")");
  }
}

WorkEstimate estimate_work(double area_mm2, std::size_t faces, double width_mm) {
  WorkEstimate e;
  e.width_mm = width_mm > 0 ? width_mm : area_mm2 / default_zipper_mm;
  e.zipper_length_mm = area_mm2 / e.width_mm;
  e.samples = samples_per_width * e.zipper_length_mm / e.width_mm;
  e.ribbon_triangles = 2 * e.samples;
  e.memory_bytes = bytes_base + bytes_per_face * double(faces) + bytes_per_sample * e.samples;
  return e;
}

int max_auto_k(const Mesh& mesh, const WorkLimits& limits) {
  const int by_faces = int(std::min<std::size_t>(mesh.number_of_faces() / std::size_t(limits.faces_per_auto_cylinder),
                                                 std::size_t(limits.max_auto_k)));
  return std::max(1, by_faces);
}

void check_auto_k(const Mesh& mesh, int k, const WorkLimits& limits) {
  const int bound = max_auto_k(mesh, limits);
  if (k > bound) {
    throw OptionError("auto_k", std::to_string(k) + " cylinders are more than this mesh of " +
                                    std::to_string(mesh.number_of_faces()) + " faces can be split into: at most " +
                                    std::to_string(bound) + " (one per " + std::to_string(limits.faces_per_auto_cylinder) +
                                    " faces, limits.faces_per_auto_cylinder, and at most " +
                                    std::to_string(limits.max_auto_k) + ", limits.max_auto_k)");
  }
}

WorkEstimate check_work_before_decomposition(const Mesh& mesh_mm, double size_mm, double width_mm,
                                             const WorkLimits& limits) {
  const double area = surface_area(mesh_mm);
  const WorkEstimate e = estimate_work(area, mesh_mm.number_of_faces(), width_mm);
  // The default width is at most area / 10 m, which grows with the square of the size.
  if (width_mm == 0 && e.width_mm < limits.min_width_mm) {
    refuse_default_width(size_mm, e.width_mm, limits.min_width_mm, std::sqrt(limits.min_width_mm / e.width_mm));
  }
  if (e.samples > limits.max_samples) {
    const double width = round_up(std::sqrt(samples_per_width * area / limits.max_samples));
    throw OptionError("width_mm", "a " + short_number(e.width_mm) + " mm ribbon on this surface (" +
                                      short_number(area / 1e6) + " m2) is about " +
                                      short_number(e.zipper_length_mm / 1000) + " m long: " + count(e.samples) +
                                      " curve samples, more than the " + count(limits.max_samples) +
                                      " zipit works through in reasonable time (limits.max_samples); give a width of at least " +
                                      short_number(width) + " mm");
  }
  if (e.memory_bytes > limits.max_memory_bytes) {
    const double faces = (limits.max_memory_bytes - bytes_base - bytes_per_sample * e.samples) / bytes_per_face;
    throw Error("the mesh has " + std::to_string(mesh_mm.number_of_faces()) + " faces: about " +
                short_number(round_up(e.memory_bytes / 1e9)) + " GB of work, more than the " +
                short_number(limits.max_memory_bytes / 1e9) +
                " GB allowed (limits.max_memory_bytes); simplify it to at most " + count(round_down(std::max(0.0, faces))) +
                " faces first");
  }
  return e;
}

std::size_t working_faces(double area_mm2, double width_mm, const WorkLimits& limits) {
  const double faces = limits.faces_per_width_squared * area_mm2 / (width_mm * width_mm);
  return std::size_t(std::clamp(faces, std::min(limits.min_simplified_faces, limits.max_faces), limits.max_faces));
}

namespace {

[[noreturn]] void refuse_sheets(const std::string& how_many, double side_mm, const WorkLimits& limits) {
  throw OptionError("unfold.bed_width", "the ribbon takes " + how_many + " sheets of this bed, more than the " +
                                            count(limits.max_sheets) +
                                            " a cut plan may have (limits.max_sheets); give a bed of at least " +
                                            short_number(round_up(side_mm)) + "x" + short_number(round_up(side_mm)) +
                                            " mm, or a smaller size");
}

} // namespace

void check_sheets_before_decomposition(double area_mm2, double bed_width_mm, double bed_height_mm, double margin_mm,
                                       const WorkLimits& limits) {
  const double usable = (bed_width_mm - 2 * margin_mm) * (bed_height_mm - 2 * margin_mm);
  if (!(usable > 0)) return; // UnfoldOptions::validate() names a bed with no room inside its margins
  const double sheets = area_mm2 / usable;
  if (!(sheets > limits.max_sheets)) return;
  // A square bed whose usable part holds the area on max_sheets sheets, with the same margins.
  refuse_sheets("at least " + count(std::ceil(sheets)), std::sqrt(area_mm2 / limits.max_sheets) + 2 * margin_mm, limits);
}

void check_sheets(int sheets, double bed_width_mm, double bed_height_mm, const WorkLimits& limits) {
  if (!(double(sheets) > limits.max_sheets)) return;
  // The same pieces on bigger sheets: about sheets / max_sheets times the area.
  const double grow = std::sqrt(double(sheets) / limits.max_sheets);
  refuse_sheets(std::to_string(sheets), grow * std::max(bed_width_mm, bed_height_mm), limits);
}

void check_windings_work(const Decomposition& d, const SpiralOptions& spiral, double width_mm, const WorkLimits& limits) {
  if (spiral.windings.size() != d.cylinders.size() || !(width_mm > 0)) return; // the spiral names a wrong count
  const std::vector<int> lines = lines_per_cylinder(d, spiral.order);
  const std::size_t n = d.cylinders.size();
  // Samples per winding on each cylinder: its lines go once around a loop per winding.
  std::vector<double> per_winding(n), samples(n);
  for (std::size_t c = 0; c < n; ++c) {
    const Cylinder& cyl = d.cylinders[c];
    per_winding[c] = samples_per_width * (cyl.open_loop.length + cyl.far_loop.length) / 2 * lines[c] / width_mm;
    samples[c] = spiral.windings[c] * per_winding[c];
  }
  double total = 0;
  for (double s : samples) total += s;
  if (!(total > limits.max_samples)) return;
  const std::size_t worst = std::size_t(std::max_element(samples.begin(), samples.end()) - samples.begin());
  double others = 0;
  for (std::size_t c = 0; c < n; ++c) others += c == worst ? 0 : samples[c];
  // A value that works: within the samples left, and (estimated from the cylinder's area, its
  // height being about area / loop length) not narrower than the cuttable width.
  const Cylinder& cyl = d.cylinders[worst];
  const double loop = (cyl.open_loop.length + cyl.far_loop.length) / 2, height = surface_area(cyl.cut.mesh) / loop;
  const double widest = limits.min_width_mm * lines[worst];
  const double cuttable = widest < loop ? std::sqrt(std::pow(loop * height / widest, 2) - height * height) / loop : 0;
  const double fits = std::min(std::max(0.0, limits.max_samples - others) / per_winding[worst], cuttable);
  throw OptionError("spiral.windings", "cylinder " + std::to_string(worst) + ": " + short_number(spiral.windings[worst]) +
                                           " windings make about " + count(total) + " curve samples, more than the " +
                                           count(limits.max_samples) +
                                           " zipit works through in reasonable time (limits.max_samples); give it at most " +
                                           short_number(round_down(fits)) + " windings");
}

double widest_default_width(const Decomposition& d, const Parameterization& param, const std::vector<int>& order) {
  double width = HUGE_VAL;
  const std::size_t n = d.cylinders.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int c = order[k];
    const bool fermat = n > 1 && k > 0 && k + 1 < n;
    // At most 40% of what the cylinder could hold: keeps at least a few windings everywhere.
    width = std::min(width, 0.4 * param.cylinders[std::size_t(c)].width / (fermat ? 2 : 1));
  }
  return width;
}

void check_param_stretch(const Decomposition& d, const Parameterization& param, const WorkLimits& limits) {
  if (!(param.energy > limits.max_param_energy) && std::isfinite(param.energy)) return;
  // The cylinder whose rectangle l x h is largest against its surface area is the one stretched.
  std::size_t worst = 0;
  double worst_ratio = 0;
  for (std::size_t c = 0; c < d.cylinders.size() && c < param.cylinders.size(); ++c) {
    const double area = surface_area(d.cylinders[c].cut.mesh);
    const double ratio = param.cylinders[c].width * param.cylinders[c].height / std::max(area, 1e-300);
    if (ratio > worst_ratio) worst = c, worst_ratio = ratio;
  }
  throw Error("the cylinders could not be flattened without stretching them (energy " + short_number(param.energy) +
              " after " + std::to_string(param.iterations) + " iterations" + (param.converged ? "" : ", not converged") +
              "; 4 is no stretch, more than " + short_number(limits.max_param_energy) +
              " is unusable); cylinder " + std::to_string(worst) + " is laid out on " + short_number(worst_ratio) +
              " times its area; try --auto with another K, or a labels file (zipit decompose writes one to edit)");
}

void check_ribbon_widths(const Mesh& mesh_mm, const Decomposition& d, const Parameterization& param,
                         const SpiralOptions& spiral, double size_mm, double width_mm, const WorkLimits& limits) {
  const double min_width = limits.min_width_mm;
  if (width_mm == 0) {
    // The smaller of area / 10 m (grows with size^2) and the cylinders' limit (grows with size).
    const std::vector<int> order = spiral.order.empty() ? default_order(d.adjacency) : spiral.order;
    const double by_area = surface_area(mesh_mm) / default_zipper_mm, by_cylinders = widest_default_width(d, param, order);
    const double width = std::min(by_area, by_cylinders);
    if (width < min_width) {
      refuse_default_width(size_mm, width, min_width, std::max(std::sqrt(min_width / by_area), min_width / by_cylinders));
    }
  }
  if (spiral.windings.size() != d.cylinders.size()) return;
  const std::vector<int> lines = lines_per_cylinder(d, spiral.order);
  for (std::size_t c = 0; c < d.cylinders.size(); ++c) {
    const double w = spiral.windings[c], l = param.cylinders[c].width, h = param.cylinders[c].height;
    if (!(w > 0)) continue;
    const std::string which = "cylinder " + std::to_string(c) + ": " + short_number(w) + " windings ";
    const double spacing = l * h / std::sqrt(w * w * l * l + h * h), width = spacing / lines[c];
    if (width < min_width) {
      const double widest = min_width * lines[c];
      const double most = widest < l ? round_down(std::sqrt(std::pow(l * h / widest, 2) - h * h) / l) : 0;
      throw OptionError("spiral.windings", which + "make its ribbon " + short_number(width) + " mm wide, narrower than the " +
                                               short_number(min_width) + " mm that can be cut (limits.min_width_mm); give it at most " +
                                               short_number(most) + " windings");
    }
    if (spacing > limits.max_spacing_fraction * l) {
      const double f = limits.max_spacing_fraction;
      const double least = round_up(h / l * std::sqrt(1 / (f * f) - 1));
      throw OptionError("spiral.windings", which + "hardly wind: its lines would be " + short_number(spacing) +
                                               " mm apart, more than " + short_number(100 * f) + "% of its loop length " +
                                               short_number(l) + " mm (limits.max_spacing_fraction); give it at least " +
                                               short_number(least) + " windings");
    }
  }
}

} // namespace zipit
