#pragma once
// unfold()'s two halves: growing the pieces along the ribbon's dual tree, and nesting them
// onto sheets. Both work on plain arrays; unfold() turns the result into FlatPiece meshes.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "zipit/unfold/unfold.hpp"

namespace zipit::detail {

/// A flat piece before it becomes a FlatPiece: per local vertex its ribbon vertex and position,
/// per local triangle its ribbon face and corners (local indices, counter-clockwise).
struct PieceDraft {
  std::vector<Vertex> vertices;
  std::vector<Eigen::Vector2d> positions;
  std::vector<Face> faces;
  std::vector<std::array<int, 3>> triangles;
  double area = 0; ///< mm^2
  int sheet = 0;
};

/// The pieces in their own frames (each turned to fit the bed and moved to the origin), and
/// where the ribbon was cut between them.
struct Growth {
  std::vector<PieceDraft> pieces;
  std::vector<PieceCut> cuts;
  int overlap_cuts = 0, bed_cuts = 0;
};

/// Lays the ribbon's triangles out depth first along its dual tree (walking opposite
/// halfedges from face 0), starting a piece where the next triangle would overlap its piece or
/// leave the bed, cut back to a ruling where one is near. Throws zipit::OptionError naming
/// "unfold.bed_width" when one triangle does not fit the bed.
Growth grow_pieces(const Ribbon& ribbon, const UnfoldOptions& options);

/// Places the pieces on sheets, largest area first, each at the lowest then leftmost free place
/// of the first sheet where it fits, in any quarter turn; sets their sheet and positions (sheet
/// mm, inside the margin). Returns the number of sheets.
int nest_pieces(std::vector<PieceDraft>& pieces, const UnfoldOptions& options);

} // namespace zipit::detail
