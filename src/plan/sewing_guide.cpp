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

constexpr double margin = 10, text_mm = 3.5, line_pitch = 5.5, row_padding = 2.5;

std::string mm_text(double v) { return std::to_string(long(std::lround(v))); }

// Marker numbers are what the maker matches; mm only where a span carries no marker.
std::string side_text(const std::vector<ZipperSpan>& spans) {
  if (spans.empty()) return "-";
  std::string text;
  for (const ZipperSpan& s : spans) {
    if (!text.empty()) text += ", ";
    text += marker_range_text(s);
    if (s.first_marker > s.last_marker) text += " (" + mm_text(s.from_mm) + "-" + mm_text(s.to_mm) + " mm)";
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

// About 0.8 cap heights a character in the sans-serif fonts the writers use.
std::size_t characters_fitting(double width, double height) {
  return std::max<std::size_t>(1, std::size_t(width / (0.8 * height)));
}

// The text broken after `separator`s into lines that fit `width` at `height`.
std::vector<std::string> wrap(const std::string& text, double width, double height, const std::string& separator) {
  const std::size_t fit = characters_fitting(width, height);
  std::vector<std::string> lines{""};
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t next = text.find(separator, at);
    const std::string part = text.substr(at, next == std::string::npos ? std::string::npos : next + separator.size() - at);
    if (!lines.back().empty() && lines.back().size() + part.size() > fit + separator.size()) lines.emplace_back();
    lines.back() += part;
    if (next == std::string::npos) break;
    at = next + separator.size();
  }
  for (std::string& l : lines) {
    while (!l.empty() && l.back() == ' ') l.pop_back();
  }
  return lines;
}

// Text centred on (x, y), shrunk when it still would not fit `width`.
PlanText centred(const std::string& text, double x, double width, double y, double height = text_mm) {
  const double fit = width / (0.8 * double(std::max<std::size_t>(1, text.size())));
  return {Eigen::Vector2d(x, y), std::min(height, fit), 0, text};
}

struct Column {
  const char* title;
  double fraction;
};
constexpr Column columns[] = {{"step", 0.06}, {"piece", 0.07}, {"sheet", 0.07},
                              {"left side: markers", 0.25}, {"right side: markers", 0.25}, {"sewn to", 0.30}};

// One row of the table: each cell's lines, and its height.
struct Row {
  std::vector<std::vector<std::string>> cells;
  std::size_t lines = 1;
  double height() const { return double(lines) * line_pitch + row_padding; }
};

Row make_row(const std::vector<std::string>& texts, double width) {
  Row row;
  for (std::size_t c = 0; c < texts.size(); ++c) {
    row.cells.push_back(wrap(texts[c], columns[c].fraction * width - 2, text_mm, ", "));
    row.lines = std::max(row.lines, row.cells.back().size());
  }
  return row;
}

Row step_row(std::size_t k, const SewingStep& s, double width) {
  return make_row({std::to_string(k + 1), "P" + std::to_string(s.piece), std::to_string(s.sheet), side_text(s.left),
                   side_text(s.right), joins_text(s)},
                  width);
}

// Draws the row below `top`; returns the height used.
double add_row(PlanSheet& page, const Row& row, double top, double width) {
  double x = margin;
  for (std::size_t c = 0; c < row.cells.size(); ++c) {
    const double w = columns[c].fraction * width;
    const std::vector<std::string>& lines = row.cells[c];
    const double first = top - (row.height() - double(lines.size()) * line_pitch) / 2 - line_pitch / 2;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      page.labels.push_back(centred(lines[i], x + w / 2, w - 2, first - double(i) * line_pitch));
    }
    x += w;
  }
  const double bottom = top - row.height();
  page.marks.push_back({{Eigen::Vector2d(margin, bottom), Eigen::Vector2d(margin + width, bottom)}, false});
  return row.height();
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
  std::string start_piece = "-";
  for (const SewingStep& s : guide.steps) {
    if (s.start) start_piece = "P" + std::to_string(s.piece);
  }
  std::vector<std::string> intro;
  for (const std::string& text :
       {std::string("1. Sew the pieces in the order below, each cut Cn to the Cn engraved on the other piece, edge to edge."),
        std::string("2. Sew the zipper's left tape along the left side, its right tape along the right side: "
                    "tape marker k meets piece marker k."),
        "Zipper " + mm_text(guide.zipper_length) + " mm, markers every " + detail::short_number(guide.marker_spacing) +
            " mm (1 to " + std::to_string(guide.last_marker) + "), START on " + start_piece + "."}) {
    for (const std::string& line : wrap(text, width, text_mm, " ")) intro.push_back(line);
  }
  std::vector<std::string> titles;
  for (const Column& col : columns) titles.push_back(col.title);
  const Row header = make_row(titles, width);
  std::vector<Row> rows;
  double total = 0;
  for (std::size_t k = 0; k < guide.steps.size(); ++k) {
    rows.push_back(step_row(k, guide.steps[k], width));
    total += rows.back().height();
  }
  const double head = 10 + double(intro.size()) * line_pitch + 4 + header.height();
  const double height = page_height_mm > 0 ? page_height_mm : 2 * margin + head + total;
  if (height - 2 * margin - head < line_pitch + row_padding) {
    throw Error("sewing guide: a page " + detail::short_number(page_height_mm) + " mm high holds no row");
  }

  // Rows onto pages, each page as full as it goes.
  std::vector<std::vector<std::size_t>> page_rows{{}};
  double used = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!page_rows.back().empty() && used + rows[k].height() > height - 2 * margin - head) {
      page_rows.emplace_back();
      used = 0;
    }
    page_rows.back().push_back(k);
    used += rows[k].height();
  }
  std::vector<PlanSheet> out;
  for (std::size_t p = 0; p < page_rows.size(); ++p) {
    PlanSheet page;
    page.width_mm = page_width_mm;
    page.height_mm = height;
    double y = height - margin - 4;
    std::string heading = "Sewing guide: " + title;
    if (page_rows.size() > 1) heading += " (page " + std::to_string(p + 1) + " of " + std::to_string(page_rows.size()) + ")";
    page.labels.push_back(centred(heading, page_width_mm / 2, width, y, 6));
    y -= 6;
    for (const std::string& line : intro) {
      y -= line_pitch;
      page.labels.push_back(centred(line, page_width_mm / 2, width, y));
    }
    y -= line_pitch / 2 + 4;
    y -= add_row(page, header, y, width);
    for (std::size_t k : page_rows[p]) y -= add_row(page, rows[k], y, width);
    out.push_back(std::move(page));
  }
  return out;
}

} // namespace zipit
