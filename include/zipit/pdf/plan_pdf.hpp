#pragma once
// plans.pdf: the cut-plan sheets for people without a laser cutter, drawn with cairo.
//
// Each sheet is either one page of exactly the sheet's size (print it on a plotter, or open it
// at 100 %), or tiled onto A4 or US Letter pages that overlap, to be printed at 100 %, trimmed
// and glued into the full-size sheet. Extra pages (the sewing guide, the tape strip) follow,
// each on a page of its own size. Lines and text keep the sheet writers' colours: cut red,
// engraved marks blue; the tiling's own guides are grey and black.
//
// This module (target zipit::pdf) is built only where cairo is found (pkg-config "cairo");
// nothing else in zipit depends on it.
#include <filesystem>
#include <string>
#include <vector>

#include "zipit/plan/cut_plan.hpp"

namespace zipit {

enum class PdfPaper {
  sheet,  ///< one page per sheet, of the sheet's size
  a4,     ///< 210 x 297 mm pages, portrait or landscape (whichever needs fewer)
  letter  ///< 8.5 x 11 in (215.9 x 279.4 mm) pages, likewise
};

struct PlanPdfOptions {
  PdfPaper paper = PdfPaper::sheet;
  double margin_mm = 10;  ///< tiled pages: unprinted border (most printers cannot print closer)
  double overlap_mm = 15; ///< tiled pages: the strip two neighbouring tiles both show, to glue
  double line_mm = 0.3;   ///< width of cut and mark lines (a hairline would not print)
  std::string title;      ///< tiled pages: named in each page's heading
  /// Throws zipit::OptionError naming the field ("pdf.margin_mm", ...): sizes finite, margin
  /// >= 0, overlap > 0, line > 0, and a page that leaves at least 3 overlaps between its margins.
  void validate() const;
};

/// Where one sheet goes on the tiled pages: `rows` x `columns` pages of page_width x
/// page_height mm; tile (r, c) shows the window of the sheet whose left edge is at x =
/// c * step_x and whose top edge is at y = sheet height - r * step_y, window_width x
/// window_height mm, placed inside the margins. Neighbouring windows share overlap_mm.
/// Rows are lettered from the top (A, B, ...), columns numbered from the left (1, 2, ...).
struct SheetTiling {
  double page_width = 0, page_height = 0;
  double window_width = 0, window_height = 0;
  double step_x = 0, step_y = 0;
  int rows = 1, columns = 1;
  int pages() const { return rows * columns; }
};

/// The tiling of a sheet of width x height mm (PdfPaper::sheet: one page of the sheet's size,
/// window = sheet). Throws zipit::Error for a size that is not positive and finite.
SheetTiling tile_sheet(double width_mm, double height_mm, const PlanPdfOptions& options);

/// "A1", "B3", ...: the name of tile (row, column) as printed on it.
std::string tile_name(int row, int column);

struct PlanPdfSummary {
  int pages = 0;
  std::vector<SheetTiling> sheets; ///< per sheet
};

/// Writes `sheets` (tiled as the options say) and then `extra_pages` (one page each, of their
/// own size) as a PDF. The file appears only once complete. Deterministic bytes (the creation
/// date is fixed). Throws zipit::Error for no page at all, an invalid sheet (validate()), or
/// when the file cannot be written.
PlanPdfSummary write_plan_pdf(const std::filesystem::path& path, const std::vector<PlanSheet>& sheets,
                              const std::vector<PlanSheet>& extra_pages, const PlanPdfOptions& options = {});

} // namespace zipit
