#pragma once
// Stage 8 (fabrication): viewer.html, one self-contained page a maker opens offline to turn the
// zipped ribbon in 3D beside its flat plan, find a piece in both, and watch the zipper close.
//
// The page is the template src/plan/viewer/viewer.html (plain WebGL and a 2D canvas, no library,
// no network) with the data of one run embedded as JSON. Its JavaScript API, for scripts and
// tests: window.zipit.select(n) (piece Pn, 0 clears), window.zipit.setZip(t) (t in [0, 1] of the
// zipper), window.zipit.play(), window.zipit.state(); the same commands are read from the URL's
// hash ("viewer.html#zip=0.5&select=3"). The state (and any script error) is kept in the element
// #zipit-state as JSON and summarized in document.title.
#include <array>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zipit/mesh/mesh.hpp"
#include "zipit/plan/cut_plan.hpp"
#include "zipit/plan/fabrication.hpp"
#include "zipit/plan/sewing_guide.hpp"
#include "zipit/ribbon/ribbon.hpp"
#include "zipit/unfold/unfold.hpp"

namespace zipit {

/// One flat piece as the viewer shows it.
struct ViewerPiece {
  int sheet = 0;                        ///< 0-based index into ViewerInput::sheets
  std::vector<Eigen::Vector2d> outline; ///< closed border on its sheet, mm (y up)
  std::vector<ZipperSpan> left, right;  ///< its stretches of each zipper side (marker ranges)
};

/// Everything the page draws. Lengths in mm.
struct ViewerInput {
  Eigen::MatrixXd V;            ///< #V by 3 zipped ribbon vertices
  Eigen::MatrixXi F;            ///< #F by 3 triangles into V
  /// #F: the zipper arc length at which the face is in place: the smallest of its corners on the
  /// zipper (0 for a face with none). A strip between two windings hangs from the one zipped
  /// before it as soon as the zipper reaches its first side, so the animation at s shows the
  /// faces with zip_at <= s, and the zipper up to s runs along the shown part's border.
  Eigen::VectorXd zip_at;
  Eigen::VectorXi face_piece;   ///< #F: the piece (0-based into pieces) each face is cut into
  Eigen::MatrixXd ghost_V;      ///< the input surface, drawn faint (may be empty)
  Eigen::MatrixXi ghost_F;
  /// The zipper curve (the ribbon's left side in zipper order) and its arc lengths: START is
  /// its first point, END its last.
  std::vector<Eigen::Vector3d> curve;
  std::vector<double> curve_arc;
  /// Open boundaries of the ribbon (the surface's holes, opened by the labels or the shape).
  std::vector<std::vector<Eigen::Vector3d>> holes;
  /// Handle cuts: closed curves where the surface was cut open along edges.
  std::vector<std::vector<Eigen::Vector3d>> handle_cuts;
  std::vector<PlanSheet> sheets;  ///< the plan as in the sheet SVGs
  std::vector<ViewerPiece> pieces; ///< in piece order (P1 first)
  double zipper_length = 0, marker_spacing = 50;
  Eigen::Vector3d up{0, 0, 1};    ///< the model's up axis
  std::string title;
};

/// The viewer's data for a ribbon, its layout and plan: V, F from the ribbon, zip_at from its
/// arc lengths, face_piece from the layout, the pieces' outlines and marker ranges
/// (make_sewing_guide()), the curve and the holes from the ribbon's sides. The ghost, handle
/// cuts, up and title are left for the caller.
ViewerInput viewer_input(const Ribbon& ribbon, const Layout& layout, const CutPlan& plan);

/// The ghost of `surface` (mm): its faces, collapsed to about `max_faces` when it has more, so
/// the page stays small (a faint ghost needs no detail).
void set_viewer_ghost(ViewerInput& input, const Mesh& surface, std::size_t max_faces = 6000);

/// The holes of `surface` (mm) as closed loops: the border of its faces with
/// face_cylinder[f] >= 0 (all faces when empty), i.e. its own boundaries and the faces the
/// decomposition removed, less the edges that lie on one of `handle_cuts` (those are drawn as
/// cuts). Replaces the ribbon's open edges viewer_input() put there, one loop per hole.
void set_viewer_holes(ViewerInput& input, const Mesh& surface, const std::vector<int>& face_cylinder,
                      const std::vector<std::vector<Eigen::Vector3d>>& handle_cuts = {});

/// Writes the page: the template with `input` as JSON (big arrays as base64 little-endian
/// Float32 / Uint32). Deterministic bytes. Throws zipit::Error naming the problem when V or F is
/// not n by 3, an index is out of range, zip_at or face_piece has not F.rows() entries, a piece
/// index or sheet is out of range, a coordinate is not finite, or a sheet is invalid.
void write_viewer_html(std::ostream& out, const ViewerInput& input);
/// The same into a file, which appears only once complete.
void write_viewer_html(const std::filesystem::path& path, const ViewerInput& input);

/// The page template as built into the library (its data slot not filled).
const std::string& viewer_template();

} // namespace zipit
