#include "zipit/plan/sewing_guide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

namespace {

// The zipper edges of a piece's outline, as arc-length intervals per side (as the cut plan's
// markers find them: both ends on the same side, consecutive curve samples).
void collect_spans(const Ribbon& ribbon, const FlatPiece& piece, std::vector<ZipperSpan>& left,
                   std::vector<ZipperSpan>& right) {
  for (Halfedge h : piece.outline()) {
    const Vertex a = piece.ribbon_vertex(piece.mesh().source(h)), b = piece.ribbon_vertex(piece.mesh().target(h));
    if (ribbon.side(a) == RibbonSide::open || ribbon.side(a) != ribbon.side(b) ||
        std::abs(ribbon.curve_point(a) - ribbon.curve_point(b)) != 1) {
      continue;
    }
    const double s0 = std::min(ribbon.arc_length(a), ribbon.arc_length(b));
    const double s1 = std::max(ribbon.arc_length(a), ribbon.arc_length(b));
    if (!(s1 > s0)) continue;
    (ribbon.side(a) == RibbonSide::left ? left : right).push_back({s0, s1});
  }
}

// Touching intervals merged, in zipper order, with their marker numbers.
void merge_spans(std::vector<ZipperSpan>& spans, double spacing) {
  std::sort(spans.begin(), spans.end(), [](const ZipperSpan& x, const ZipperSpan& y) { return x.from_mm < y.from_mm; });
  std::vector<ZipperSpan> merged;
  for (const ZipperSpan& s : spans) {
    // Consecutive edges share an exact arc length; the tolerance only absorbs round-off.
    if (!merged.empty() && s.from_mm <= merged.back().to_mm + 1e-9 * std::max(1.0, s.from_mm)) {
      merged.back().to_mm = std::max(merged.back().to_mm, s.to_mm);
    } else {
      merged.push_back(s);
    }
  }
  for (ZipperSpan& s : merged) {
    s.first_marker = int(std::floor(s.from_mm / spacing)) + 1;
    s.last_marker = int(std::floor(s.to_mm / spacing));
  }
  spans = std::move(merged);
}

double first_arc(const SewingStep& s) {
  double first = std::numeric_limits<double>::infinity();
  if (!s.left.empty()) first = std::min(first, s.left.front().from_mm);
  if (!s.right.empty()) first = std::min(first, s.right.front().from_mm);
  return first;
}

} // namespace

SewingGuide make_sewing_guide(const Ribbon& ribbon, const Layout& layout, double marker_spacing) {
  if (!(marker_spacing > 0) || !std::isfinite(marker_spacing)) {
    throw OptionError("plan.marker_spacing", "must be a positive number of mm");
  }
  SewingGuide guide;
  guide.zipper_length = zipper_length(ribbon);
  guide.marker_spacing = marker_spacing;
  guide.last_marker = int(std::floor(guide.zipper_length / marker_spacing));
  const double end_tolerance = 1e-9 * std::max(1.0, guide.zipper_length);
  for (std::size_t pi = 0; pi < layout.pieces.size(); ++pi) {
    SewingStep step;
    step.piece = int(pi) + 1;
    step.sheet = layout.pieces[pi].sheet + 1;
    collect_spans(ribbon, layout.pieces[pi], step.left, step.right);
    merge_spans(step.left, marker_spacing);
    merge_spans(step.right, marker_spacing);
    for (const auto* side : {&step.left, &step.right}) {
      for (const ZipperSpan& s : *side) {
        step.start = step.start || s.from_mm <= end_tolerance;
        step.end = step.end || s.to_mm >= guide.zipper_length - end_tolerance;
      }
    }
    guide.steps.push_back(std::move(step));
  }
  for (std::size_t ci = 0; ci < layout.cuts.size(); ++ci) {
    const PieceCut& cut = layout.cuts[ci];
    if (cut.piece_a == cut.piece_b) continue;
    guide.steps[std::size_t(cut.piece_a)].joins.push_back({int(ci) + 1, cut.piece_b + 1});
    guide.steps[std::size_t(cut.piece_b)].joins.push_back({int(ci) + 1, cut.piece_a + 1});
  }
  std::stable_sort(guide.steps.begin(), guide.steps.end(),
                   [](const SewingStep& x, const SewingStep& y) { return first_arc(x) < first_arc(y); });
  return guide;
}

std::string marker_range_text(const ZipperSpan& span) {
  if (span.first_marker > span.last_marker) return "none";
  if (span.first_marker == span.last_marker) return std::to_string(span.first_marker);
  return std::to_string(span.first_marker) + "-" + std::to_string(span.last_marker);
}

namespace {

constexpr double margin = 10, row_pitch = 8, text_mm = 3.5;

std::string mm_text(double v) { return std::to_string(long(std::lround(v))); }

std::string side_text(const std::vector<ZipperSpan>& spans) {
  if (spans.empty()) return "-";
  std::string text;
  for (const ZipperSpan& s : spans) {
    if (!text.empty()) text += ", ";
    text += marker_range_text(s) + " (" + mm_text(s.from_mm) + "-" + mm_text(s.to_mm) + " mm)";
  }
  return text;
}

std::string joins_text(const SewingStep& s) {
  std::string text;
  for (const SewingJoin& j : s.joins) {
    if (!text.empty()) text += ", ";
    text += "P" + std::to_string(j.piece) + " at C" + std::to_string(j.cut);
  }
  if (s.start) text += text.empty() ? "START" : ", START";
  if (s.end) text += text.empty() ? "END" : ", END";
  return text.empty() ? "-" : text;
}

// Text centred in a column, shrunk when its estimated width (about 0.8 cap heights a
// character in the sans-serif fonts the writers use) would not fit.
PlanText cell(const std::string& text, double x_centre, double width, double y, double height = text_mm) {
  const double fit = width / (0.8 * std::max<std::size_t>(1, text.size()));
  return {Eigen::Vector2d(x_centre, y), std::min(height, fit), 0, text};
}

struct Column {
  const char* title;
  double fraction;
};
constexpr Column columns[] = {{"step", 0.06}, {"piece", 0.07}, {"sheet", 0.07},
                              {"left side: markers", 0.26}, {"right side: markers", 0.26}, {"sewn to", 0.28}};

std::vector<std::string> row_cells(std::size_t k, const SewingStep& s) {
  return {std::to_string(k + 1), "P" + std::to_string(s.piece), std::to_string(s.sheet),
          side_text(s.left), side_text(s.right), joins_text(s)};
}

void add_row(PlanSheet& page, const std::vector<std::string>& cells, double y, double width) {
  double x = margin;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const double w = columns[c].fraction * width;
    page.labels.push_back(cell(cells[c], x + w / 2, w - 2, y));
    x += w;
  }
  page.marks.push_back({{Eigen::Vector2d(margin, y - row_pitch / 2), Eigen::Vector2d(margin + width, y - row_pitch / 2)}, false});
}

} // namespace

std::vector<PlanSheet> sewing_guide_pages(const SewingGuide& guide, const std::string& title, double page_width_mm,
                                          double page_height_mm) {
  if (!(page_width_mm >= 150) || !std::isfinite(page_width_mm) ||
      (page_height_mm > 0 && (page_height_mm < 60 || !std::isfinite(page_height_mm)))) {
    throw Error("sewing guide: a page of " + detail::short_number(page_width_mm) + " x " +
                detail::short_number(page_height_mm) + " mm is too small (at least 150 x 60 mm)");
  }
  const double width = page_width_mm - 2 * margin;
  const double head = 6 * row_pitch; // title, three lines of instructions, the column titles
  const std::size_t n = guide.steps.size();
  const std::size_t per_page = page_height_mm > 0
      ? std::max<std::size_t>(1, std::size_t((page_height_mm - 2 * margin - head) / row_pitch))
      : std::max<std::size_t>(1, n);
  const std::size_t pages = std::max<std::size_t>(1, (n + per_page - 1) / per_page);
  const double height = page_height_mm > 0 ? page_height_mm : 2 * margin + head + double(per_page) * row_pitch;

  std::string start_piece = "-";
  for (const SewingStep& s : guide.steps) {
    if (s.start) start_piece = "P" + std::to_string(s.piece);
  }
  const std::vector<std::string> intro{
      "1. Sew the pieces in the order below, each cut Cn to the Cn engraved on the other piece, edge to edge.",
      "2. Sew the zipper's left tape along the left side, its right tape along the right side: tape marker k meets piece marker k.",
      "Zipper " + mm_text(guide.zipper_length) + " mm, markers every " + detail::short_number(guide.marker_spacing) +
          " mm (1 to " + std::to_string(guide.last_marker) + "), START on " + start_piece + "."};

  std::vector<PlanSheet> out;
  for (std::size_t p = 0; p < pages; ++p) {
    PlanSheet page;
    page.width_mm = page_width_mm;
    page.height_mm = height;
    double y = height - margin - row_pitch / 2;
    std::string heading = "Sewing guide: " + title;
    if (pages > 1) heading += " (page " + std::to_string(p + 1) + " of " + std::to_string(pages) + ")";
    page.labels.push_back(cell(heading, page_width_mm / 2, width, y, 6));
    for (const std::string& line : intro) {
      y -= row_pitch;
      page.labels.push_back(cell(line, page_width_mm / 2, width, y));
    }
    y -= row_pitch;
    std::vector<std::string> titles;
    for (const Column& c : columns) titles.push_back(c.title);
    y -= row_pitch;
    add_row(page, titles, y, width);
    for (std::size_t k = p * per_page; k < std::min(n, (p + 1) * per_page); ++k) {
      y -= row_pitch;
      add_row(page, row_cells(k, guide.steps[k]), y, width);
    }
    out.push_back(std::move(page));
  }
  return out;
}

} // namespace zipit
