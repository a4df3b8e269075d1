#pragma once
// Stage 7: the ribbon laid flat, cut into pieces that do not overlap and fit the cutter's bed,
// packed onto sheets.
//
// A triangulated disk without interior vertices unfolds exactly: its dual graph is a tree, and
// laying the triangles out one by one along it keeps every edge length (to round-off). Pieces
// grow along the tree's longest path (the spine) from the zipper's start; a triangle that would
// overlap its piece (CGAL's exact orientation predicate against nearby triangles from a grid)
// or leave no rotation, at any angle, in which the piece fits the bed ends the piece at the last
// ruling it reached, so cuts are straight, equally long on both sides, and sewn flat. Each
// piece is as long as it can be, which gives the fewest pieces (see piece_growth.cpp for why);
// slivers are avoided by moving cuts where that keeps the count.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "zipit/ribbon/ribbon.hpp"

namespace zipit {

/// What the cutting of the ribbon aims at first when the two conflict: pieces as long as the
/// bed allows lie across it and nest poorly, shorter ones fill sheets in rows.
enum class PieceGoal {
  fewest, ///< the fewest pieces (seams to sew); among those, the ones that nest on the fewest sheets
  packed, ///< the fewest sheets (material), with more pieces where that saves a sheet
};

struct UnfoldOptions {
  double bed_width = 600, bed_height = 400; ///< mm
  /// > 0: a roll this wide (mm) with no length limit instead of the bed; the layout is one
  /// sheet as long as the roll it uses.
  double roll_width = 0;
  double margin = 5;  ///< free border of every sheet and gap between pieces, mm
  /// Parts of a piece far apart along the ribbon are kept at least this far apart (mm): closer
  /// is treated as an overlap and cut, since a laser kerf (0.1-0.3 mm) would join them and a
  /// stitch needs material. 0: only true overlaps are cut. check_sewability() measures the plan
  /// against the same bound unless told otherwise (SewabilityBounds::min_self_distance).
  double clearance = 2;
  PieceGoal pieces = PieceGoal::fewest;
  /// Throws zipit::OptionError naming the field ("unfold.bed_width", "unfold.margin", ...).
  void validate() const;
};

/// One flat piece, placed on its sheet (mm, sheet origin lower left): a zipit::Mesh whose points
/// lie in z = 0 (vertices in the order they were laid out, faces in the order they were
/// unfolded, each counter-clockwise with its corners in the order of the ribbon face it copies)
/// with named property maps back to the ribbon:
///
///   "v:ribbon_vertex"  Vertex  the ribbon vertex a vertex copies
///   "f:ribbon_face"    Face    the ribbon face a face copies
///
/// Like the ribbon it is a disk with every vertex on its boundary, and it never changes once
/// made (copies share one mesh).
class FlatPiece {
public:
  /// No vertex, no face.
  FlatPiece();
  /// positions and ribbon_vertices per vertex (#V each), triangles (local corner indices) and
  /// ribbon_faces per face (#F each). Throws zipit::Error when the sizes differ or the
  /// triangles do not form a disk with every vertex on its boundary.
  FlatPiece(const std::vector<Eigen::Vector2d>& positions, const std::vector<Vertex>& ribbon_vertices,
            const std::vector<std::array<int, 3>>& triangles, const std::vector<Face>& ribbon_faces);

  int sheet = 0;   ///< the sheet it is placed on
  double area = 0; ///< mm^2
  /// Degrees counter-clockwise, in [0, 360), that the piece was turned from its unfolding frame
  /// (its first cut edge, or the ribbon's first edge, along +x) to its place on the sheet.
  double rotation = 0;

  const Mesh& mesh() const { return *mesh_; }
  Eigen::Vector2d position(Vertex v) const;
  Vertex ribbon_vertex(Vertex v) const { return ribbon_vertex_[v]; }
  Face ribbon_face(Face f) const { return ribbon_face_[f]; }
  /// The corners of f in the order they were given.
  std::array<Vertex, 3> corners(Face f) const;
  /// The piece's vertex copying `ribbon_vertex`, or Mesh::null_vertex() if it has none.
  Vertex vertex_of(Vertex ribbon_vertex) const;
  /// The border walked counter-clockwise (the piece on the left) from vertex 0: the piece's own
  /// halfedges along it (the face of each is the piece's triangle there), target(h[i]) ==
  /// source(h[i + 1]), each vertex once.
  std::vector<Halfedge> outline() const;

private:
  std::shared_ptr<const Mesh> mesh_;
  Mesh::Property_map<Vertex, Vertex> ribbon_vertex_;
  Mesh::Property_map<Face, Face> ribbon_face_;
};

/// An edge where the ribbon was cut into two pieces.
struct PieceCut {
  Vertex a, b;                 ///< ribbon vertices of the edge
  int piece_a = 0, piece_b = 0;
  bool ruling = false;
};

struct Layout {
  std::vector<FlatPiece> pieces;
  std::vector<PieceCut> cuts;
  int sheets = 0;
  double sheet_width = 0, sheet_height = 0; ///< a roll: its width and the length used
  double roll_length = 0;      ///< on a roll, the length used (mm, margins included); else 0
  /// The pieces on an unbounded bed (only overlaps cut): no bed can give fewer.
  int pieces_unbounded_bed = 0;
  PieceGoal goal = PieceGoal::fewest; ///< what the cutting aimed at (UnfoldOptions::pieces)
  double clearance = 0;        ///< what the cutting kept pieces from themselves (UnfoldOptions::clearance), mm
  double utilization = 0;      ///< piece area / sheet area, over all sheets
  double max_edge_error = 0;   ///< largest |flat - 3D| edge length, mm
  int flipped = 0;             ///< flat triangles with negative orientation: 0 (unfold() throws otherwise)
  /// Flat triangles without area (to round-off): copies of ribbon triangles with collinear
  /// corners, which have no orientation; harmless in the plan (the outline runs straight on).
  int degenerate = 0;
  int overlap_cuts = 0, bed_cuts = 0;
};

/// Throws zipit::OptionError("unfold.bed_width", ...) if a single triangle does not fit the bed,
/// zipit::Error for a ribbon without triangles, and std::logic_error ("unfold: ...") when a flat
/// triangle comes out flipped beyond round-off (Layout::degenerate counts those without area).
Layout unfold(const Ribbon& ribbon, const UnfoldOptions& options = {});

/// Whether two triangles' interiors overlap, decided with exact predicates.
bool triangles_overlap(const std::array<Eigen::Vector2d, 3>& a, const std::array<Eigen::Vector2d, 3>& b);

} // namespace zipit
