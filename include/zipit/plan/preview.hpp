#pragma once
// Stage 8 (fabrication): one picture of the result a person can open, the zipped ribbon in 3D
// beside its flat cutting plan (the make command's preview.svg).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zipit/plan/cut_plan.hpp"
#include "zipit/plan/fabrication.hpp"
#include "zipit/ribbon/ribbon.hpp"

namespace zipit {

/// What the preview shows. Every part may be empty; an empty part's panel is left out and the
/// other one takes the whole width.
struct PreviewInput {
  Eigen::MatrixXd V;                  ///< #V by 3 vertex positions of the zipped ribbon, mm
  Eigen::MatrixXi F;                  ///< #F by 3 triangles, indices into V
  Eigen::VectorXd face_param;         ///< #F values in [0, 1]: where along the zipper each face
                                      ///< lies (its colour), or empty for one plain colour
  std::vector<Eigen::Vector3d> curve; ///< the zipper curve in 3D, mm, drawn over the ribbon
  std::vector<PlanSheet> sheets;      ///< the flat plan, drawn beside the 3D view
  /// Closed curves (mm) where the surface was cut open along edges (handle cuts): seams closed
  /// by a second zipper or tape, drawn dashed in red over the ribbon, seen through it.
  std::vector<std::vector<Eigen::Vector3d>> seams;
  /// Closed curves (mm): the rims of the holes the zipped shape keeps open (where a cylinder's
  /// spiral turns). One the eye sees is drawn as a white disk with a dark outline, one behind the
  /// ribbon as a dashed outline; the colour key then shows "hole (left open)".
  std::vector<std::vector<Eigen::Vector3d>> holes;
  std::string title;                  ///< caption on top ("" gives "zipit preview")
};

/// The preview of a ribbon and its plan: the ribbon's V() and F(); per face the mean arc length
/// of its corners over the zipper's length (zipper_length(ribbon)), clamped to [0, 1]; `curve`
/// (the zipper curve in 3D, mm) and the plan's sheets. The title is left for the caller.
PreviewInput preview_input(const Ribbon& ribbon, const std::vector<Eigen::Vector3d>& curve, const CutPlan& plan);

struct PreviewOptions {
  double width_px = 1600;     ///< picture width: the 3D view takes the left half, the sheets the right
  double height_px = 800;     ///< height of the two panels; the caption and colour key add ~70 px
  /// The view: orthographic, the eye turned by azimuth_deg counter-clockwise about `up` (seen from
  /// above) from the front, and raised by elevation_deg. At azimuth 0 and elevation 0, `up`
  /// points up and +x to the right (for z up the eye is on the -y side, for y up on the +z side).
  double azimuth_deg = 30;
  double elevation_deg = 20;  ///< in [-90, 90]
  Eigen::Vector3d up{0, 0, 1}; ///< the model's up axis (zipit's shapes are z-up)
  double ambient = 0.35;      ///< brightness of a face seen edge-on, in [0, 1]; the light comes
                              ///< from the upper left behind the eye, both sides of a face lit
  double edge_px = 0.6;       ///< width of each face's outline, in its own colour: closes the
                              ///< hairline gaps between neighbours (0 for none)
  double curve_px = 1.6;      ///< width of the zipper curve

  /// Throws zipit::Error for a width under 200 px, a height under 100 px, non-finite angles, an
  /// elevation outside [-90, 90], a zero or non-finite up, ambient outside [0, 1] or negative
  /// widths.
  void validate() const;
};

/// Writes a standalone SVG (pixel units, white background): the title on top; on the left the
/// ribbon seen from the options' view, triangles painted back to front (farthest centroid first,
/// ties by face index), each filled by its face_param on a ramp from blue (the zipper's start)
/// through green and yellow to red (its end) and shaded by |n . light| plus ambient, with a
/// colour key below; the curve on top as a dark polyline with a dot at its start. On the right
/// the sheets, all at one scale in a grid chosen to make them largest: the sheet in light grey,
/// cuts red, marks and (when at least 4 px tall) labels blue, "sheet N" under each.
/// Numbers have 2 decimals, so the same input always gives the same bytes.
/// Throws zipit::Error, naming the problem, when V or F is not n by 3, an index is out of range,
/// face_param has neither F.rows() entries nor none or a value outside [0, 1], a coordinate is
/// not finite, a sheet is invalid (see validate(const PlanSheet&)), or the options are invalid.
void write_preview_svg(std::ostream& out, const PreviewInput& input, const PreviewOptions& options = {});
/// The same into a file, which appears only once complete. Throws zipit::Error if it cannot be
/// written.
void write_preview_svg(const std::filesystem::path& path, const PreviewInput& input,
                       const PreviewOptions& options = {});

} // namespace zipit
