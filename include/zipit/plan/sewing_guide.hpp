#pragma once
// The order in which a maker assembles the cut pieces, and which zipper markers each piece
// carries: the data of the sewing guide (sewing.svg and its pages in plans.pdf).
//
// Marker numbers follow make_cut_plan(): marker k sits at zipper arc length k * marker_spacing
// on both sides of the curve, and an edge of the outline from arc length s0 to s1 carries the
// markers with s0 < k * marker_spacing <= s1 (so a marker that falls on a cut belongs to the
// piece before it along the zipper).
#include <string>
#include <vector>

#include "zipit/plan/cut_plan.hpp"
#include "zipit/ribbon/ribbon.hpp"
#include "zipit/unfold/unfold.hpp"

namespace zipit {

/// A stretch of one zipper side along a piece's outline, in zipper arc length (mm).
struct ZipperSpan {
  double from_mm = 0, to_mm = 0;
  /// The numbered markers on it; first_marker > last_marker when none falls on the span.
  int first_marker = 1, last_marker = 0;
};

/// Where a piece is sewn to another: the cut "Cn" engraved on both.
struct SewingJoin {
  int cut = 0;   ///< n of Cn (1-based, the order of Layout::cuts)
  int piece = 0; ///< the other piece's number (1-based, as engraved "Pn")
};

struct SewingStep {
  int piece = 0; ///< the piece's number (1-based, as engraved "Pn")
  int sheet = 0; ///< its sheet (1-based)
  /// The stretches of each zipper side on its outline, in zipper order (usually one each).
  std::vector<ZipperSpan> left, right;
  std::vector<SewingJoin> joins; ///< by cut number
  bool start = false;            ///< it carries the zipper's start (arc length 0)
  bool end = false;              ///< it carries the zipper's end
};

struct SewingGuide {
  /// One step per piece, in zipper order: by the smallest arc length on its outline (pieces
  /// without a zipper edge last, by number).
  std::vector<SewingStep> steps;
  double zipper_length = 0;  ///< mm
  double marker_spacing = 0; ///< mm
  int last_marker = 0;       ///< the highest marker number
};

/// The guide for a layout of `ribbon`. Throws zipit::OptionError("plan.marker_spacing", ...)
/// unless marker_spacing is positive and finite.
SewingGuide make_sewing_guide(const Ribbon& ribbon, const Layout& layout, double marker_spacing);

/// "12-27" for a span's markers, "none" without one.
std::string marker_range_text(const ZipperSpan& span);

/// The guide drawn as pages of `page_width_mm` x `page_height_mm` (engraved lines and text, no
/// cut): a title, how to assemble, and one row per step with the piece, its sheet, its marker
/// ranges on each side and its joins. page_height_mm <= 0 gives one page as tall as the guide
/// (for sewing.svg). Throws zipit::Error for a page too small to hold a row (under 150 x 60 mm).
std::vector<PlanSheet> sewing_guide_pages(const SewingGuide& guide, const std::string& title,
                                          double page_width_mm, double page_height_mm);

} // namespace zipit
