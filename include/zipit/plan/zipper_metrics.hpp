#pragma once
// How well the flat pieces zip up: the two copies of the curve compared on the cutting plan.
//
// The zipper is sewn along both sides of the curve; a span between two turns zips flat only if
// its two sides are equally long on the plan, and a tape cannot follow an
// outline that turns tighter than it bends in its own plane.
#include "zipit/ribbon/ribbon.hpp"
#include "zipit/unfold/unfold.hpp"

namespace zipit {

struct ZipperMetrics {
  /// Largest |left - right| flat length over the zipped spans, mm. A zipped span is a run of
  /// consecutive curve samples whose left and right copies are both joined to the next
  /// sample's by an outline edge; it ends where one copy is not (at the curve's turns, where
  /// the open boundary comes between).
  double side_mismatch = 0;
  /// Flat length of the left copies of all zipped spans, mm.
  double zipped_length = 0;
  /// Smallest radius of the circle through three consecutive outline points of one side of the
  /// curve, mm; 0 when no side turns.
  double min_turn_radius = 0;
};

/// The figures of `layout`, which must be unfold(ribbon, ...).
ZipperMetrics measure_zipper(const Ribbon& ribbon, const Layout& layout);

} // namespace zipit
