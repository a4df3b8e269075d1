#pragma once
// Pictures and files of a CylinderAtlas a person can open: the charts' flattened domains as SVG
// (the paper's figure of the T's parameterization) and the charts as an OBJ with the uv as
// texture coordinates.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "zipit/atlas/cylinder_atlas.hpp"
#include "zipit/spiral/spiral.hpp"

namespace zipit {

struct ParamSvgOptions {
  /// Pixels per uv unit, common to all domains; 0 picks the one that makes the tallest domain
  /// `domain_height_px` tall (less if the widest would not fit into `max_width_px`).
  double scale_px = 0;
  double domain_height_px = 320; ///< used when scale_px is 0
  double max_width_px = 1600;    ///< domains go on to a new row beyond this width
  double gap_px = 32;            ///< free space between two domains
  double triangle_px = 0.3;      ///< triangle outline width (0: no outlines)
  double boundary_px = 2.5;      ///< width of the open loop, seam and interface lines
  double junction_px = 4;        ///< radius of the junction dots
  std::string title;             ///< "" gives "parameterization: K cylinders, F faces, <source>"
  /// Per cylinder, polylines in its uv to draw on top (e.g. spiral_polylines()); may be empty.
  std::vector<std::vector<std::vector<Eigen::Vector2d>>> curves;
  double curve_px = 1.5;         ///< width of those polylines

  /// Throws zipit::Error for negative, non-finite or (where a size is needed) zero values.
  void validate() const;
};

/// Writes a standalone SVG of every chart's mesh drawn with its uv (y up), all to one scale, left
/// to right in chart order with a gap (in rows when they are many): one `<polygon>` per triangle
/// (filled with a pale tint of the chart's region_color(); the atlas has no flipped triangle),
/// the open loop in blue, both seam copies in one grey, both copies of each interface in that
/// interface's colour, junction copies as red dots, a caption "cylinder i: l = ..., h = ..."
/// under each domain and a legend. The default title is "parameterization: K cylinders, F faces"
/// followed by the atlas's source. Coordinates have 2 decimals, so the same input always gives
/// the same bytes. Throws zipit::Error when the options are invalid.
void write_param_svg(std::ostream& out, const CylinderAtlas& atlas, const ParamSvgOptions& options = {});
/// The same into a file, which appears only once complete. Also throws zipit::Error if the file
/// cannot be written.
void write_param_svg(const std::filesystem::path& path, const CylinderAtlas& atlas,
                     const ParamSvgOptions& options = {});

/// Writes an OBJ of the charts: per chart i a group `o cylinder_i` with its mesh's 3D positions
/// as `v`, its uv as `vt` (one per vertex, same order) and its triangles as `f v/vt v/vt v/vt`
/// (1-based, counted over the whole file). Numbers are written in their shortest round-trip form,
/// so the bytes are deterministic. The file appears only once complete. Throws zipit::Error when
/// the file cannot be written.
void write_param_obj(const std::filesystem::path& path, const CylinderAtlas& atlas);

/// The lines of a spiral made on `atlas` folded into each chart's domain, split where they wrap
/// around the seam: per chart a list of polylines, ready for ParamSvgOptions::curves.
std::vector<std::vector<std::vector<Eigen::Vector2d>>> spiral_polylines(const CylinderAtlas& atlas,
                                                                        const Spiral& spiral);

/// The spiral as an OBJ polyline: `v` per sample, one `l` element per run between turns. The
/// file appears only once complete; throws zipit::Error if it cannot be written.
void write_spiral_obj(const std::filesystem::path& path, const Spiral& spiral);

} // namespace zipit
