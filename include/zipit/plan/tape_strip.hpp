#pragma once
// A marking strip for the zipper tape: printed at 1:1, laid along the tape, it shows where each
// numbered marker goes (marker k at k * marker_spacing mm from the start, the numbers of the
// cut plan), so the tape can be marked before it is sewn to the pieces.
#include <vector>

#include "zipit/plan/cut_plan.hpp"

namespace zipit {

struct TapeStripOptions {
  double zipper_length = 0;  ///< mm, the whole zipper (CutPlan::zipper_length)
  double marker_spacing = 50; ///< mm (CutPlan::marker_spacing)
  double page_width = 210, page_height = 297; ///< mm; page_height <= 0: one page as tall as needed
  double margin = 10;       ///< mm of blank border on every page
  double row_pitch = 20;    ///< mm from one row of the strip to the next
  /// Throws zipit::OptionError naming the field ("tape.zipper_length", ...): lengths positive and
  /// finite, a page wide enough for one marker spacing and high enough for one row.
  void validate() const;
};

/// How the strip is cut into rows: each row but the last is `row_length` mm of zipper, a whole
/// number of marker spacings when the page allows one, so every row starts at a marker.
struct TapeStripLayout {
  double row_length = 0;
  int rows = 0, rows_per_page = 0, pages = 0;
};
TapeStripLayout tape_strip_layout(const TapeStripOptions& options);

/// The strip's pages (engraved lines and text, no cut). Each row is a line along the tape from
/// arc length a to b with a long tick and its number at every marker, short ticks every 10 mm,
/// the row's start in mm at its left end, START at 0 and END at the zipper's end; each page has
/// a heading with the zipper's length, the page number and "print at 100 %", and a 100 mm bar
/// to check the print's scale.
std::vector<PlanSheet> tape_strip_pages(const TapeStripOptions& options);

} // namespace zipit
