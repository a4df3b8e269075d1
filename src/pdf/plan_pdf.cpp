#include "zipit/pdf/plan_pdf.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <cairo-pdf.h>
#include <cairo.h>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

namespace {

constexpr double points_per_mm = 72 / 25.4;
constexpr double cap_height_em = 0.729; // DejaVu Sans: capitals are 0.729 of the font size

bool finite_positive(double v) { return v > 0 && std::isfinite(v); }

struct Paper {
  double width, height; // portrait, mm
};

Paper paper_size(PdfPaper p) { return p == PdfPaper::letter ? Paper{215.9, 279.4} : Paper{210, 297}; }

int tiles_along(double length, double window, double step) {
  if (length <= window + 1e-9) return 1;
  return 1 + int(std::ceil((length - window) / step - 1e-9));
}

SheetTiling tiling_on(double width, double height, double page_w, double page_h, const PlanPdfOptions& o) {
  SheetTiling t;
  t.page_width = page_w;
  t.page_height = page_h;
  t.window_width = page_w - 2 * o.margin_mm;
  t.window_height = page_h - 2 * o.margin_mm;
  t.step_x = t.window_width - o.overlap_mm;
  t.step_y = t.window_height - o.overlap_mm;
  t.columns = tiles_along(width, t.window_width, t.step_x);
  t.rows = tiles_along(height, t.window_height, t.step_y);
  return t;
}

} // namespace

void PlanPdfOptions::validate() const {
  if (!(margin_mm >= 0) || !std::isfinite(margin_mm)) throw OptionError("pdf.margin_mm", "must be a number of mm >= 0");
  if (!finite_positive(overlap_mm)) throw OptionError("pdf.overlap_mm", "must be a positive number of mm");
  if (!finite_positive(line_mm)) throw OptionError("pdf.line_mm", "must be a positive number of mm");
  if (paper != PdfPaper::sheet) {
    const Paper p = paper_size(paper);
    if (std::min(p.width, p.height) - 2 * margin_mm < 3 * overlap_mm) {
      throw OptionError("pdf.overlap_mm", "with the margins leaves less than 3 overlaps of a page to print on");
    }
  }
}

SheetTiling tile_sheet(double width_mm, double height_mm, const PlanPdfOptions& o) {
  o.validate();
  if (!finite_positive(width_mm) || !finite_positive(height_mm)) {
    throw Error("pdf: a sheet of " + detail::short_number(width_mm) + " x " + detail::short_number(height_mm) +
                " mm cannot be tiled");
  }
  if (o.paper == PdfPaper::sheet) {
    SheetTiling t;
    t.page_width = t.window_width = t.step_x = width_mm;
    t.page_height = t.window_height = t.step_y = height_mm;
    return t;
  }
  const Paper p = paper_size(o.paper);
  const SheetTiling portrait = tiling_on(width_mm, height_mm, p.width, p.height, o);
  const SheetTiling landscape = tiling_on(width_mm, height_mm, p.height, p.width, o);
  return landscape.pages() < portrait.pages() ? landscape : portrait;
}

std::string tile_name(int row, int column) {
  std::string letters;
  for (int r = row + 1; r > 0; r = (r - 1) / 26) letters.insert(letters.begin(), char('A' + (r - 1) % 26));
  return letters + std::to_string(column + 1);
}

namespace {

using Point = Eigen::Vector2d;

// Page millimetres, y down, from sheet millimetres, y up, for one tile.
struct TileFrame {
  double margin, x0, top;
  Point operator()(const Point& p) const { return {margin + p.x() - x0, margin + top - p.y()}; }
};

struct Colour {
  double r, g, b;
};
constexpr Colour cut_red{1, 0, 0}, mark_blue{0, 0, 1}, guide_black{0, 0, 0}, guide_grey{0.55, 0.55, 0.55};

void set_colour(cairo_t* cr, Colour c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

void polyline(cairo_t* cr, const TileFrame& f, const PlanPath& path) {
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const Point q = f(path.points[i]);
    i == 0 ? cairo_move_to(cr, q.x(), q.y()) : cairo_line_to(cr, q.x(), q.y());
  }
  if (path.closed) cairo_close_path(cr);
}

// Text centred on `at` (page mm, y down), capitals `height` tall, turned `angle_deg`
// counter-clockwise as seen on the page.
void centred_text(cairo_t* cr, const Point& at, double height, double angle_deg, const std::string& text) {
  cairo_save(cr);
  cairo_translate(cr, at.x(), at.y());
  cairo_rotate(cr, -angle_deg * M_PI / 180);
  cairo_set_font_size(cr, height / cap_height_em);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_move_to(cr, -ext.x_bearing - ext.width / 2, height / 2);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

void draw_sheet(cairo_t* cr, const TileFrame& f, const PlanSheet& sheet, double line_mm) {
  cairo_set_line_width(cr, line_mm);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  set_colour(cr, mark_blue);
  for (const PlanPath& m : sheet.marks) {
    polyline(cr, f, m);
    cairo_stroke(cr);
  }
  for (const PlanText& t : sheet.labels) centred_text(cr, f(t.position), t.height_mm, t.angle_deg, t.text);
  set_colour(cr, cut_red);
  for (const PlanPath& c : sheet.cut) {
    polyline(cr, f, c);
    cairo_stroke(cr);
  }
}

// A target to align two overlapping tiles: a circle and a cross, drawn where both show it.
void alignment_mark(cairo_t* cr, const Point& q) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, q.x(), q.y(), 3, 0, 2 * M_PI);
  cairo_move_to(cr, q.x() - 5, q.y());
  cairo_line_to(cr, q.x() + 5, q.y());
  cairo_move_to(cr, q.x(), q.y() - 5);
  cairo_line_to(cr, q.x(), q.y() + 5);
}

struct TiledSheet {
  const PlanSheet* sheet;
  SheetTiling tiling;
  int number, sheets;
};

void draw_tile(cairo_t* cr, const TiledSheet& s, int r, int c, const PlanPdfOptions& o) {
  const SheetTiling& t = s.tiling;
  const double m = o.margin_mm, ww = t.window_width, wh = t.window_height, ov = o.overlap_mm;
  const TileFrame f{m, c * t.step_x, s.sheet->height_mm - r * t.step_y};
  const bool right = c + 1 < t.columns, below = r + 1 < t.rows, left = c > 0, above = r > 0;

  cairo_save(cr);
  cairo_rectangle(cr, m, m, ww, wh);
  cairo_clip(cr);
  // The strips the next tiles are glued over.
  cairo_set_source_rgb(cr, 0.92, 0.92, 0.92);
  if (right) cairo_rectangle(cr, m + ww - ov, m, ov, wh);
  if (below) cairo_rectangle(cr, m, m + wh - ov, ww, ov);
  cairo_fill(cr);
  // The sheet's own border (the bed), then its content.
  set_colour(cr, guide_grey);
  cairo_set_line_width(cr, 0.2);
  const Point lo = f({0, 0}), hi = f({s.sheet->width_mm, s.sheet->height_mm});
  cairo_rectangle(cr, lo.x(), hi.y(), hi.x() - lo.x(), lo.y() - hi.y());
  cairo_stroke(cr);
  draw_sheet(cr, f, *s.sheet, o.line_mm);
  // Alignment marks in the middle of every overlap strip of the sheet, at a quarter and three
  // quarters of each window: the same sheet points on both tiles of a strip.
  set_colour(cr, guide_black);
  cairo_set_line_width(cr, 0.25);
  for (int rr = 0; rr < t.rows; ++rr) {
    const double top = s.sheet->height_mm - rr * t.step_y;
    for (int cc = 0; cc < t.columns; ++cc) {
      const double x0 = cc * t.step_x;
      if (cc + 1 < t.columns) {
        const double x = x0 + t.step_x + ov / 2;
        for (double k : {0.25, 0.75}) alignment_mark(cr, f({x, top - k * wh}));
      }
      if (rr + 1 < t.rows) {
        const double y = top - t.step_y - ov / 2;
        for (double k : {0.25, 0.75}) alignment_mark(cr, f({x0 + k * ww, y}));
      }
    }
  }
  cairo_stroke(cr);
  cairo_restore(cr);

  // The window's frame: dashed where this page is trimmed (left, top) to go over its
  // neighbour, solid elsewhere.
  cairo_set_line_width(cr, 0.2);
  set_colour(cr, guide_black);
  const double dash[] = {3, 2};
  auto edge = [&](Point a, Point b, bool trimmed) {
    cairo_set_dash(cr, dash, trimmed ? 2 : 0, 0);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    cairo_stroke(cr);
  };
  edge({m, m}, {m + ww, m}, above);
  edge({m, m + wh}, {m + ww, m + wh}, false);
  edge({m, m}, {m, m + wh}, left);
  edge({m + ww, m}, {m + ww, m + wh}, false);
  cairo_set_dash(cr, dash, 0, 0);

  // Margin texts: the heading, what goes where, and a scale check.
  const std::string name = tile_name(r, c);
  const double text = std::min(3.0, 0.4 * m);
  if (text > 0.5) {
    std::string heading = o.title.empty() ? std::string() : o.title + " - ";
    heading += "sheet " + std::to_string(s.number) + " of " + std::to_string(s.sheets) + ", page " + name + " of A1-" +
               tile_name(t.rows - 1, t.columns - 1) + " - print at 100 %";
    centred_text(cr, {m + ww / 2, m / 2}, text, 0, heading);
    if (left) centred_text(cr, {m / 2, m + wh / 2}, text, 90, "trim here, lay over " + tile_name(r, c - 1));
    if (right) centred_text(cr, {m + ww + m / 2, m + wh / 2}, text, -90, tile_name(r, c + 1) + " goes over the grey strip");
    std::string foot = below ? tile_name(r + 1, c) + " goes over the grey strip   " : std::string();
    if (above) foot += "(trim the top edge to lay this page over " + tile_name(r - 1, c) + ")   ";
    centred_text(cr, {m + ww / 2 + 30, m + wh + m / 2}, text, 0, foot + name);
    // 50 mm check bar at the lower left: measure it on the print.
    const double y = m + wh + m / 2;
    cairo_move_to(cr, m, y);
    cairo_line_to(cr, m + 50, y);
    cairo_move_to(cr, m, y - 1.5);
    cairo_line_to(cr, m, y + 1.5);
    cairo_move_to(cr, m + 50, y - 1.5);
    cairo_line_to(cr, m + 50, y + 1.5);
    cairo_stroke(cr);
    centred_text(cr, {m + 60, y}, text, 0, "50 mm");
  }
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

void start_page(cairo_surface_t* surface, cairo_t* cr, double width_mm, double height_mm) {
  cairo_pdf_surface_set_size(surface, width_mm * points_per_mm, height_mm * points_per_mm);
  cairo_identity_matrix(cr);
  cairo_scale(cr, points_per_mm, points_per_mm);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

} // namespace

PlanPdfSummary write_plan_pdf(const std::filesystem::path& path, const std::vector<PlanSheet>& sheets,
                              const std::vector<PlanSheet>& extra_pages, const PlanPdfOptions& o) {
  o.validate();
  if (sheets.empty() && extra_pages.empty()) throw Error("pdf: nothing to write into " + path.string());
  PlanPdfSummary summary;
  for (const PlanSheet& s : sheets) {
    validate(s);
    summary.sheets.push_back(tile_sheet(s.width_mm, s.height_mm, o));
    summary.pages += summary.sheets.back().pages();
  }
  for (const PlanSheet& s : extra_pages) validate(s);
  summary.pages += int(extra_pages.size());

  std::string bytes;
  const PlanSheet& first = sheets.empty() ? extra_pages.front() : sheets.front();
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_pdf_surface_create_for_stream(
      append, &bytes, first.width_mm * points_per_mm, first.height_mm * points_per_mm));
  // A fixed date, so the same plan gives the same bytes.
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "zipit");
  if (!o.title.empty()) cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, o.title.c_str());
  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface.get()));
  cairo_t* cr = context.get();

  for (std::size_t k = 0; k < sheets.size(); ++k) {
    const TiledSheet s{&sheets[k], summary.sheets[k], int(k) + 1, int(sheets.size())};
    for (int r = 0; r < s.tiling.rows; ++r) {
      for (int c = 0; c < s.tiling.columns; ++c) {
        start_page(surface.get(), cr, s.tiling.page_width, s.tiling.page_height);
        if (o.paper == PdfPaper::sheet) {
          draw_sheet(cr, TileFrame{0, 0, sheets[k].height_mm}, sheets[k], o.line_mm);
        } else {
          draw_tile(cr, s, r, c, o);
        }
        cairo_show_page(cr);
      }
    }
  }
  for (const PlanSheet& page : extra_pages) {
    start_page(surface.get(), cr, page.width_mm, page.height_mm);
    draw_sheet(cr, TileFrame{0, 0, page.height_mm}, page, o.line_mm);
    cairo_show_page(cr);
  }
  context.reset();
  cairo_surface_finish(surface.get());
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw Error("pdf: cairo could not draw " + path.string() + ": " + cairo_status_to_string(status));
  }
  detail::write_file_atomically(path, bytes, "PDF file");
  return summary;
}

} // namespace zipit
