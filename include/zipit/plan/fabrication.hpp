#pragma once
// Stage 8: a Layout of ribbon pieces turned into what a laser cutter and a tailor need — cut
// outlines, zipper markers, piece numbers, matching marks on the cuts, the zipper's start and an
// optional seam allowance — one PlanSheet per sheet (write them with write_sheet_svg/_dxf).
#include <filesystem>
#include <string>
#include <vector>

#include "zipit/plan/cut_plan.hpp"
#include "zipit/ribbon/ribbon.hpp"
#include "zipit/unfold/unfold.hpp"

namespace zipit {

struct PlanOptions {
  double marker_spacing = 50; ///< mm of zipper arc length between two numbered markers
  double seam_allowance = 0;  ///< mm added around every outline (0: cut on the sewing line)
  double tick_mm = 3;         ///< length of a marker tick, drawn into the piece
  double text_mm = 4;         ///< height of marker and piece numbers
  std::string model = "zipit"; ///< the model's name, in every sheet's title
  /// Throws zipit::OptionError naming the field ("plan.seam_allowance", ...).
  void validate() const;
};

struct CutPlan {
  std::vector<PlanSheet> sheets;
  /// Numbered zipper markers drawn (both sides count), plus the START and END ticks (one on
  /// each side of the zipper: four).
  int markers = 0;
  /// Labels that found no free place and were left out (a marker number crowded by its
  /// neighbours, ...), and sheet titles, scale bars or legends that found no room.
  int labels_dropped = 0, furniture_missing = 0;
  double zipper_length = 0; ///< mm, along the curve (the zipper to buy)
  double marker_spacing = 0; ///< mm between two numbered markers (PlanOptions::marker_spacing)
};

/// Marker k sits at arc length k * marker_spacing on both copies of the curve, so the two ticks
/// carrying number k are sewn to the same point of the zipper. Each cut between two pieces gets
/// the label "Cn" and a tick on both pieces; each piece its number "Pn". The curve's left side
/// is sewn to tape A, its right side to tape B: "START A", "START B", "END A", "END B" mark the
/// zipper's ends on both sides, and every run of zipper edges says "tape A" or "tape B". Each
/// sheet gets a title, a 100 mm scale bar and a legend (sheet_furniture.hpp); every label is
/// placed where it meets no line and no other label (label_layout.hpp).
CutPlan make_cut_plan(const Ribbon& ribbon, const Layout& layout, const PlanOptions& options = {});

/// The zipped ribbon as OBJ (3D, mm). Deterministic bytes; the file appears only when complete.
void write_ribbon_obj(const std::filesystem::path& path, const Ribbon& ribbon);
/// The flat pieces as OBJ, z = 0, one `o piece_N` group each; sheet k is shifted right by
/// k * (sheet width + 50 mm) so the sheets lie side by side.
void write_flat_obj(const std::filesystem::path& path, const Layout& layout);

} // namespace zipit
