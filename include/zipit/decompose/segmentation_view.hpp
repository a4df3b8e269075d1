#pragma once
// Pictures of a mesh a person can open: a small SVG renderer (orthographic, painter's algorithm,
// flat shading) and, on top of it, views of a segmentation into cylinders as SVG and coloured PLY.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zipit/decompose/labels.hpp"
#include "zipit/mesh/mesh.hpp"

namespace zipit {

// ---- SVG renderer ---------------------------------------------------------------------------

/// An 8-bit sRGB colour.
struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// The base colour of each face, indexed by `f.idx()`; a face without a colour is not drawn.
using FaceColors = std::vector<std::optional<Rgb>>;

/// One orthographic view of a mesh, scaled to fit a width_px by height_px box (plus a caption line
/// under it when `caption` is set). Faces are sorted back to front by their centroids' depth and
/// flat-shaded by a light at the eye: a face's colour is its base colour times
/// ambient + (1 - ambient) |cos(normal, direction)|; faces seen from behind (the inside of an open
/// mesh) get a further factor back_face.
struct SvgView {
  Eigen::Vector3d direction{0, 0, -1}; ///< viewing direction, from the eye into the scene
  Eigen::Vector3d up{0, 1, 0};         ///< points up in the picture (not parallel to direction)
  double width_px = 360;               ///< the box; the whole mesh is scaled to fit, centred
  double height_px = 360;
  bool shrink_box = true;              ///< crop the box to the mesh's proportions (and the caption)
  double margin_px = 8;                ///< free space kept around the mesh inside the box
  std::string caption;                 ///< text under the box ("" for none)
  double ambient = 0.35;               ///< brightness of a face seen edge-on, in [0, 1]
  double back_face = 0.6;              ///< extra factor for faces seen from behind, in [0, 1]
  double outline = 0.75;               ///< outline stroke colour = shaded colour times this
  double stroke_px = 0.4;              ///< outline width (0 for none)

  /// Throws zipit::Error for a zero or non-finite direction or up, up parallel to direction,
  /// non-positive sizes or factors outside [0, 1].
  void validate() const;
};

/// Size (width, height) in pixels the view of `mesh` takes: its box, after shrink_box, plus the
/// caption line.
Eigen::Vector2d svg_view_size(const Mesh& mesh, const SvgView& view);

/// Writes one view of `mesh` as an SVG `<g>` element whose box has its top-left corner at
/// (x_px, y_px) of the enclosing SVG. One `<polygon>` per drawn face, coordinates with 2 decimals,
/// so the same input always gives the same bytes. Throws zipit::Error when `colors` does not have
/// one entry per face, the mesh has removed elements, or the view is invalid.
void write_svg_view(std::ostream& out, const Mesh& mesh, const FaceColors& colors,
                    const SvgView& view, double x_px, double y_px);

/// A legend row: a colour swatch and its text.
struct SvgLegendEntry {
  Rgb color;
  std::string text;
};

/// Several views of one mesh side by side, with an optional title above and legend to the right.
struct SvgFigure {
  std::vector<SvgView> views;         ///< drawn left to right (at least one)
  std::string title;                  ///< "" for none
  std::vector<SvgLegendEntry> legend; ///< empty for none
};

/// Writes a complete standalone SVG document (white background) of the figure.
void write_svg_figure(std::ostream& out, const Mesh& mesh, const FaceColors& colors,
                      const SvgFigure& figure);
/// The same into a file, which appears only once complete. Throws zipit::Error if it cannot be
/// written.
void write_svg_figure(const std::filesystem::path& path, const Mesh& mesh, const FaceColors& colors,
                      const SvgFigure& figure);

// ---- Segmentation views ---------------------------------------------------------------------

/// Fixed, well-separated colour of region `label`: ten hand-picked colours for 0..9, then hues
/// a golden angle apart; light grey for -1 (removed).
Rgb region_color(int label);

struct SegmentationViewOptions {
  double view_size_px = 360; ///< width and height of each of the two views
  bool draw_removed = false; ///< false: faces labelled -1 are not drawn, so holes show; true: light grey
  std::string title;         ///< "" gives "segmentation: K regions, F faces"

  /// Throws zipit::Error for a non-positive or non-finite view size.
  void validate() const;
};

/// Writes an SVG with two views of the mesh coloured by region, front and back, looking along
/// -a and +a for the mesh's shortest bounding-box axis a (up is +y, or +z when a is y), and a
/// legend with each region's colour and face count. Labels with gaps are drawn as they are (a
/// picture helps find them). Throws zipit::Error when `labels` does not have one entry per face,
/// holds a label below -1, or the file cannot be written; the file appears only once complete.
void write_segmentation_svg(const std::filesystem::path& path, const Mesh& mesh,
                            const FaceLabels& labels, const SegmentationViewOptions& options = {});

/// Writes an ASCII PLY (float x y z per vertex; per face the vertex indices and uchar red green
/// blue) that MeshLab, Blender or CGAL open. Every face is kept, in mesh order, so faces match the
/// labels file line for line: removed faces (-1) are light grey. Throws like
/// write_segmentation_svg().
void write_segmentation_ply(const std::filesystem::path& path, const Mesh& mesh,
                            const FaceLabels& labels);

} // namespace zipit
