#pragma once
// The one thickness rule for slivers, shared by the plan's check (check_sewability) and the
// layout's cut moves (grow_pieces), so both call the same pieces thin.

#include <cmath>

namespace zipit::detail {

/// The thickness a piece is held to half a ribbon `width` by: 2 area / perimeter; but a piece
/// running `width` or more along the open boundary (`open`, mm) tapers there by design (where
/// the zipper meets the boundary the ribbon widens from nothing over a winding, so a whole
/// winding's taper is only about a quarter width thick on average), so it counts its widest
/// instead: its longest ruling `widest`, or without one (all fill) twice its mean thickness, a
/// straight taper's widest end.
inline double sliver_thickness(double area, double perimeter, double open, double widest, double width) {
  const double mean = perimeter > 0 ? 2 * std::abs(area) / perimeter : 0;
  if (open < width) return mean;
  return widest > 0 ? widest : 2 * mean;
}

} // namespace zipit::detail
