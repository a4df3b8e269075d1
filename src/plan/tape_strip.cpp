#include "zipit/plan/tape_strip.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

namespace {

constexpr double head = 16;  // mm under the top margin for the page heading and scale bar
constexpr double minor = 10; // mm between short ticks

bool positive(double v) { return v > 0 && std::isfinite(v); }

} // namespace

void TapeStripOptions::validate() const {
  if (!positive(zipper_length)) throw OptionError("tape.zipper_length", "must be a positive number of mm");
  if (!positive(marker_spacing)) throw OptionError("tape.marker_spacing", "must be a positive number of mm");
  if (!(margin >= 0) || !std::isfinite(margin)) throw OptionError("tape.margin", "must be a number of mm >= 0");
  if (!positive(row_pitch)) throw OptionError("tape.row_pitch", "must be a positive number of mm");
  if (!positive(page_width) || page_width - 2 * margin < std::max(100.0, std::min(marker_spacing, 200.0))) {
    throw OptionError("tape.page_width", "leaves less than 100 mm (or one marker spacing) between the margins");
  }
  if (!std::isfinite(page_height) || (page_height > 0 && page_height - 2 * margin - head < row_pitch)) {
    throw OptionError("tape.page_height", "leaves no room for a row between the margins");
  }
}

TapeStripLayout tape_strip_layout(const TapeStripOptions& o) {
  o.validate();
  TapeStripLayout l;
  const double usable = o.page_width - 2 * o.margin - 10; // room for the row's start text
  const double spacings = std::floor(usable / o.marker_spacing);
  l.row_length = spacings >= 1 ? spacings * o.marker_spacing : usable;
  l.rows = std::max(1, int(std::ceil(o.zipper_length / l.row_length - 1e-9)));
  l.rows_per_page = o.page_height > 0 ? int((o.page_height - 2 * o.margin - head) / o.row_pitch) : l.rows;
  l.pages = (l.rows + l.rows_per_page - 1) / l.rows_per_page;
  return l;
}

namespace {

void line(PlanSheet& s, Eigen::Vector2d a, Eigen::Vector2d b) { s.marks.push_back({{a, b}, false}); }

void add_row(PlanSheet& page, const TapeStripOptions& o, double a, double b, double x0, double y) {
  line(page, {x0, y}, {x0 + (b - a), y});
  line(page, {x0, y - 2}, {x0, y + 2}); // where the row takes over from the one above
  page.labels.push_back({{x0 - 5, y}, 2.5, 90, std::to_string(long(std::lround(a)))});
  for (long k = long(std::ceil(a / minor - 1e-9)); double(k) * minor <= b + 1e-9; ++k) {
    const double x = x0 + double(k) * minor - a;
    line(page, {x, y}, {x, y + 2});
  }
  // Markers in (a, b]: one that ends a row is not repeated at the next row's start.
  for (long k = long(std::floor(a / o.marker_spacing + 1e-9)) + 1; double(k) * o.marker_spacing <= b + 1e-9; ++k) {
    const double x = x0 + double(k) * o.marker_spacing - a;
    line(page, {x, y - 2}, {x, y + 6});
    page.labels.push_back({{x, y + 9}, 4, 0, std::to_string(k)});
  }
  if (a == 0) {
    line(page, {x0, y - 3}, {x0, y + 6});
    page.labels.push_back({{x0 + 8, y - 5}, 3, 0, "START"});
  }
  if (b >= o.zipper_length) {
    const double x = x0 + (b - a);
    line(page, {x, y - 3}, {x, y + 6});
    page.labels.push_back({{x + 7, y - 5}, 3, 0, "END"});
  }
}

} // namespace

std::vector<PlanSheet> tape_strip_pages(const TapeStripOptions& o) {
  const TapeStripLayout l = tape_strip_layout(o);
  const double height = o.page_height > 0 ? o.page_height : 2 * o.margin + head + l.rows * o.row_pitch;
  const double x0 = o.margin + 10;
  std::vector<PlanSheet> pages;
  for (int p = 0; p < l.pages; ++p) {
    PlanSheet page;
    page.width_mm = o.page_width;
    page.height_mm = height;
    const double top = height - o.margin;
    std::string heading = "Zipper tape: " + std::to_string(long(std::lround(o.zipper_length))) + " mm, marker every " +
                          detail::short_number(o.marker_spacing) + " mm - print at 100 %";
    if (l.pages > 1) heading += " - page " + std::to_string(p + 1) + " of " + std::to_string(l.pages);
    page.labels.push_back({{o.page_width / 2, top - 3}, 4, 0, heading});
    // The scale check: this bar measures 100 mm on a true-size print.
    const double bar_y = top - 11;
    line(page, {x0, bar_y}, {x0 + 100, bar_y});
    line(page, {x0, bar_y - 1.5}, {x0, bar_y + 1.5});
    line(page, {x0 + 100, bar_y - 1.5}, {x0 + 100, bar_y + 1.5});
    page.labels.push_back({{x0 + 125, bar_y}, 3, 0, "100 mm"});
    for (int r = p * l.rows_per_page; r < std::min(l.rows, (p + 1) * l.rows_per_page); ++r) {
      const double a = r * l.row_length, b = std::min(o.zipper_length, (r + 1) * l.row_length);
      const double y = top - head - (r - p * l.rows_per_page + 1) * o.row_pitch + 6;
      add_row(page, o, a, b, x0, y);
    }
    pages.push_back(std::move(page));
  }
  return pages;
}

} // namespace zipit
