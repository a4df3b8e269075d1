#pragma once
// Stage 8 (fabrication): what goes onto one laser-cutter sheet, and its SVG and DXF files.
//
// A PlanSheet is plain geometry in millimetres, y up, origin at the sheet's lower-left corner:
// closed outlines to cut and lines and numbers to engrave. The unfolding stage fills it; the
// writers here only draw it, so they can be reused for any flat pattern.
//
// Both file formats keep the two kinds of work apart the way laser software expects: by layer
// ("cut" / "mark" in the SVG, CUT / MARK in the DXF) and by colour (cut pure red, mark pure
// blue). Engraving comes first in each file, so a cutter that follows file order does not cut a
// piece loose before marking it. The same sheet always gives the same bytes.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace zipit {

/// A polyline in sheet millimetres.
struct PlanPath {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
};

/// An engraved number or word, centred on `position`, `height_mm` tall, rotated by `angle_deg`
/// counter-clockwise.
struct PlanText {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double height_mm = 4;
  double angle_deg = 0;
  std::string text;
};

struct PlanSheet {
  double width_mm = 600, height_mm = 400;
  std::vector<PlanPath> cut;    ///< outlines the laser cuts through (closed)
  std::vector<PlanPath> marks;  ///< engraved lines: zipper ticks, ruling-cut marks, sewing lines
  std::vector<PlanText> labels; ///< engraved text: marker numbers, piece numbers, "START"
  /// The sheet's title among labels and its 100 mm scale bar among marks (-1: none); the SVG
  /// writer gives them the ids "title" and "scale-bar".
  int title = -1, scale_bar = -1;
};

/// Throws zipit::Error naming the element when the sheet cannot be written as it is: a width or
/// height that is not positive and finite; a non-finite point; a cut path that is open or has
/// fewer than 3 points; a mark with fewer than 2 points; a label whose height is not positive
/// and finite, whose angle or position is not finite, or whose text holds a line break or another
/// control character. Geometry outside the sheet is allowed (it is the packer's business).
void validate(const PlanSheet& sheet);

/// How the sheet SVG draws lines.
struct SheetSvgOptions {
  /// Stroke width of cut and mark lines, mm. 0.025 mm is under 0.001 in, the width below which
  /// Epilog and Universal laser drivers treat a line as a vector cut (a "hairline"); software
  /// that selects by colour (LightBurn, Glowforge, Inkscape plug-ins) ignores it.
  double stroke_mm = 0.025;

  /// Throws zipit::Error unless stroke_mm is positive and finite.
  void validate() const;
};

/// Writes the sheet as a standalone SVG in true millimetres: `width="600mm" height="400mm"
/// viewBox="0 0 600 400"`, so it opens at real size. Plan y points up, SVG y down: a point (x, y)
/// is drawn at (x, height_mm - y). Layers, in this order:
///   `<g id="mark">`  engraved lines (`<path>`, stroke #0000ff) and labels (`<text>`, fill
///                    #0000ff, font-size chosen so capitals and digits are height_mm tall, centred
///                    on the position, rotated counter-clockwise by angle_deg as seen on the sheet)
///                    (the title and the scale bar, if any, carry id="title" / id="scale-bar")
///   `<g id="cut">`   one `<path>` per outline, closed with Z, stroke #ff0000, fill none
/// (both also tagged as Inkscape layers). Coordinates are rounded to 0.001 mm. Throws
/// zipit::Error for an invalid sheet or options.
void write_sheet_svg(std::ostream& out, const PlanSheet& sheet, const SheetSvgOptions& options = {});
/// The same into a file, which appears only once complete. Throws zipit::Error if it cannot be
/// written.
void write_sheet_svg(const std::filesystem::path& path, const PlanSheet& sheet,
                     const SheetSvgOptions& options = {});

/// Writes the sheet as an ASCII DXF R12 (AC1009) drawing in millimetres ($INSUNITS 4), y up as in
/// the plan. Layers CUT (colour 1, red) and MARK (colour 5, blue). Each cut outline is a
/// POLYLINE with its VERTEX list and SEQEND, flag 70 = 1 (closed), on CUT; each mark a POLYLINE
/// on MARK (flag 1 when the mark is closed, 0 otherwise); each label a TEXT on MARK, of height
/// height_mm, rotated by angle_deg, aligned middle-centre on its position (72 = 1, 73 = 2, with
/// the position as alignment point 11/21). Characters outside ASCII are written as AutoCAD's
/// \U+XXXX escapes. Coordinates with 6 decimals. Throws zipit::Error for an invalid sheet.
void write_sheet_dxf(std::ostream& out, const PlanSheet& sheet);
/// The same into a file, which appears only once complete. Throws zipit::Error if it cannot be
/// written.
void write_sheet_dxf(const std::filesystem::path& path, const PlanSheet& sheet);

/// Outward offset of a simple closed polygon (either orientation) by `distance_mm`: the seam
/// allowance around a piece. Computed with CGAL's straight skeleton of the polygon's exterior
/// (Epick kernel), so offset edges are parallel to the original ones at exactly distance_mm
/// and convex corners are mitred, not rounded: a convex corner of angle a moves out by
/// distance_mm / sin(a / 2). Concave corners and notches narrower than twice the distance are
/// filled in.
///
/// The straight skeleton costs about quadratic time in the number of vertices (5000 vertices
/// take 8-20 s), so the outline is first simplified: vertices whose removal moves the outline
/// by at most `tolerance_mm` are dropped (Douglas-Peucker; 0 keeps every vertex; never more than
/// half the distance, so the offset always encloses the original outline). Densely
/// sampled smooth outlines lose half or more of their vertices at the default 0.01 mm, far below
/// a laser's kerf. If the simplified outline would cross itself the original is used.
/// Repeated consecutive points (also a last point equal to the first) are ignored.
///
/// Corners sharper than 60 degrees are cut off at 2 distance_mm beyond the corner instead of
/// mitred all the way (a mitre at a sharp corner reaches out many times the distance; this is
/// the mitre limit 2 of SVG strokes), so every point of the result is within 2.31 distance_mm of
/// the outline; square and blunter corners keep their exact mitre.
///
/// Result: the offset outline first, closed and counter-clockwise; then, when the offset closes
/// off a cavity of the outside (a bay whose mouth is narrower than 2 distance_mm), that cavity's
/// boundary, closed and clockwise (a hole; usually not worth cutting).
/// Throws zipit::Error for a distance that is not positive and finite, a tolerance that is
/// negative or not finite, fewer than 3 distinct points, a non-finite point, an outline that
/// crosses or touches itself or has no area, or when CGAL cannot build the skeleton.
std::vector<PlanPath> offset_outline(const PlanPath& closed_outline, double distance_mm,
                                     double tolerance_mm = 0.01);

/// How far offset_outline's result can reach from the outline, per unit of distance: 2.31
/// (its mitre limit), rounded up. A layout leaves this much room for every grown outline.
constexpr double offset_outline_reach = 2.35;

} // namespace zipit
