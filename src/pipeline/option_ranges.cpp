#include "zipit/pipeline/detail/option_ranges.hpp"

#include <cmath>
#include <string>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::detail {

namespace {

// The largest size, width and bed side accepted (mm): far beyond any model that can be cut, and
// small enough that nothing downstream overflows.
constexpr double largest_mm = 1e5, smallest_size_mm = 1;
// A seam allowance is a sewing margin: wider ones swallow the markers and the ribbon's turns.
constexpr double widest_seam_allowance_mm = 10;

void check_range(double value, const std::string& option, double lo, double hi, const std::string& what) {
  if (!(value >= lo && value <= hi)) {
    throw OptionError(option, "must be " + what + " between " + short_number(lo) + " and " + short_number(hi) +
                                  " (got " + short_number(value) + ")");
  }
}

} // namespace

void check_option_ranges(const PipelineOptions& o) {
  check_range(o.size_mm, "size_mm", smallest_size_mm, largest_mm, "a size in mm");
  if (o.width_mm != 0 && !(o.width_mm >= o.limits.min_width_mm && o.width_mm <= largest_mm)) {
    throw OptionError("width_mm", "must be 0 (pick one) or between " + short_number(o.limits.min_width_mm) +
                                      " mm (limits.min_width_mm: the narrowest ribbon that can be cut) and " +
                                      short_number(largest_mm) + " mm (got " + short_number(o.width_mm) + ")");
  }
  // How many windings fit is a matter of the mesh: check_windings_work() and check_ribbon_widths().
  for (double w : o.spiral.windings) {
    if (!(w >= 0) || !std::isfinite(w)) {
      throw OptionError("spiral.windings", "must be 0 (from the width) or a positive number (got " + short_number(w) + ")");
    }
  }
  check_range(o.unfold.bed_width, "unfold.bed_width", 0, largest_mm, "a bed width in mm");
  check_range(o.unfold.bed_height, "unfold.bed_height", 0, largest_mm, "a bed height in mm");
  check_range(o.plan.seam_allowance, "plan.seam_allowance", 0, widest_seam_allowance_mm, "a seam allowance in mm");
  check_range(o.fill_holes_mm, "fill_holes_mm", 0, largest_mm, "a perimeter in mm (0: no hole filled)");
  if (o.fill_holes_mm > 0 && !o.labels.empty()) {
    throw OptionError("fill_holes_mm", "cannot be combined with a labels file: the faces that close a hole would have no "
                                       "label (fill the holes in your mesh and label it again)");
  }
  if (o.simplify == Simplify::to_faces) {
    check_range(double(o.simplify_faces), "simplify_faces", 4, o.limits.max_faces, "a face count");
  }
}

} // namespace zipit::detail
