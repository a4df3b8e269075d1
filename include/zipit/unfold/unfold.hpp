#pragma once
// Stage 7: the ribbon laid flat, cut into pieces that do not overlap and fit the cutter's bed,
// packed onto sheets.
//
// A triangulated disk without interior vertices unfolds exactly: its dual graph is a tree, and
// laying the triangles out one by one along it keeps every edge length (to round-off). Pieces
// grow depth-first along that tree; a triangle that would overlap its piece (tested with CGAL's
// exact orientation predicate against nearby triangles from a grid) or push the piece beyond
// the bed starts a new piece. The cut is moved back to the nearest ruling when one is close, so
// cuts are straight, equally long on both sides, and sewn flat.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "zipit/ribbon/ribbon.hpp"

namespace zipit {

struct UnfoldOptions {
  double bed_width = 600, bed_height = 400; ///< mm
  double margin = 5;  ///< free border of every sheet and gap between pieces, mm
  /// How many triangles a cut may move back towards the piece's start to land on a ruling.
  int ruling_search = 64;
  /// Pieces grow until their turned bounding box no longer fits bed width x (this fraction of
  /// the bed height): curved strips as long as the bed but only part of its height nest several
  /// to a sheet, where pieces spanning the bed's diagonal would each take a sheet of their own.
  double piece_height = 0.25;
  /// Throws zipit::OptionError naming the field ("unfold.bed_width", "unfold.margin", ...).
  void validate() const;
};

/// One flat piece, placed on its sheet (mm, sheet origin lower left).
struct FlatPiece {
  int sheet = 0;
  std::vector<int> triangles;            ///< ribbon triangle indices
  std::vector<int> vertices;             ///< local vertex -> ribbon vertex
  std::vector<Eigen::Vector2d> positions;///< local vertex positions on the sheet
  std::vector<std::array<int, 3>> local_triangles; ///< same triangles in local indices
  std::vector<int> outline;              ///< local vertices around the piece, counter-clockwise
  double area = 0;                       ///< mm^2
};

/// An edge where the ribbon was cut into two pieces.
struct PieceCut {
  int a = 0, b = 0;            ///< ribbon vertices of the edge
  int piece_a = 0, piece_b = 0;
  bool ruling = false;
};

struct Layout {
  std::vector<FlatPiece> pieces;
  std::vector<PieceCut> cuts;
  int sheets = 0;
  double sheet_width = 0, sheet_height = 0;
  double utilization = 0;      ///< piece area / sheet area, over all sheets
  double max_edge_error = 0;   ///< largest |flat - 3D| edge length, mm
  int flipped = 0;             ///< flat triangles with negative orientation
  int overlap_cuts = 0, bed_cuts = 0;
};

/// Throws zipit::OptionError("unfold.bed_width", ...) if a single triangle does not fit the bed,
/// zipit::Error for a ribbon without triangles.
Layout unfold(const Ribbon& ribbon, const UnfoldOptions& options = {});

/// Whether two triangles' interiors overlap, decided with exact predicates.
bool triangles_overlap(const std::array<Eigen::Vector2d, 3>& a, const std::array<Eigen::Vector2d, 3>& b);

} // namespace zipit
