#pragma once
// Where the words and numbers of a sheet go: each label takes the first of its candidate
// positions whose box meets no other label, no cut line and no engraved line, so nothing on a
// sheet is written over anything else.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "zipit/plan/cut_plan.hpp"

namespace zipit {

/// The box a label's text covers on the sheet, counter-clockwise corners, mm: as wide as its
/// characters (0.95 height_mm each, about the advance of sans-serif capitals) plus a quarter
/// height of clearance all round, turned by angle_deg about the position.
std::array<Eigen::Vector2d, 4> label_box(const PlanText& label);

/// Whether two convex quadrilaterals overlap (separating axes; touching counts as apart).
bool boxes_overlap(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b);

/// Whether the segment pq meets the box (crosses it or lies inside it).
bool box_meets_segment(const std::array<Eigen::Vector2d, 4>& box, const Eigen::Vector2d& p, const Eigen::Vector2d& q);

/// A label to place: its candidates in order of preference (all with the same text). `keep`:
/// place it at its first candidate even if nothing is free (false: drop it instead).
struct LabelRequest {
  std::vector<PlanText> candidates;
  bool keep = false;
  /// The cut outline (index into PlanSheet::cut) the label must lie inside, -1: anywhere.
  int within = -1;
  /// Only the first this many candidates must lie `within`; the rest may go anywhere free.
  std::size_t within_count = std::size_t(-1);
};

/// Adds each request's first free candidate to sheet.labels, in the order given (earlier
/// requests win). Free: its box meets no label already on the sheet, no segment of a cut path
/// or a mark, lies inside the sheet and, for a request `within` an outline, inside that outline.
/// Returns how many requests were dropped.
int place_labels(PlanSheet& sheet, const std::vector<LabelRequest>& requests);

/// Collisions on a finished sheet: pairs of labels whose boxes overlap, and labels whose box
/// meets a cut line.
struct LabelCollisions {
  int label_label = 0;
  int label_cut = 0;
};
LabelCollisions count_label_collisions(const PlanSheet& sheet);

} // namespace zipit
