#pragma once
// Stage 5 (paper section 3.3): one connected spiralling curve over all cylinders.
//
// In every cylinder's parameter domain (a strip of width l, periodic in x, open loop at the
// bottom, far loop at the top) the curve is made of straight lines folded by the seam
// translation (straight in x and either the parameter height or one measured on the surface:
// see SpiralHeights). The first and the last cylinder of the traversal get one line each (open loop to
// interface); every other cylinder a Fermat pair: one line from the entry point on its far loop
// down to its open loop and a parallel one back up to the exit point. The lines are continued
// across interfaces by the rotation by pi that relates the two copies of an interface, so the
// curve is connected. A lone tube with two open loops gets one plain spiral.
//
// Input: a CylinderAtlas (atlas/cylinder_atlas.hpp), zipit's own (cylinder_atlas_from_param())
// or one a caller made from their own seamless parameterization; cylinder i is chart i.
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "zipit/atlas/cylinder_atlas.hpp"

namespace zipit {

/// What a line is straight in, besides the domain's x.
enum class SpiralHeights {
  /// The parameterization's own height y, as in the paper.
  parameter,
  /// s = h d_open / (d_open + d_far), d the distance on the surface to the cylinder's open and
  /// far loop. s equals y on both loops, so the curve meets the loops and crosses the interfaces
  /// at the same points, and on an isometric tube s = y. Where the parameterization squeezes
  /// heights (a loop straight in the domain but not equidistant on the surface from the other
  /// loop, as on the T's arms: 3 radii below the junction, 4 above) adjacent windings stay
  /// apart: the T's curve comes no closer to itself than 0.64 of the mean spacing instead of
  /// 0.46. Not the default: the rulings still follow the domain's x columns, which can cross
  /// such windings obliquely, and the zipped shape can move further from the surface (cow,
  /// auto k = 6, 25 mm: Hausdorff 4.3% -> 11%; bunny00 2.0% -> 3.5%; the T 1.37% -> 1.22%).
  surface
};

struct SpiralOptions {
  /// Target ribbon width: the spacing of adjacent windings on the surface, in mesh units. Used
  /// for the cylinders without an explicit winding count.
  double width = 0;
  /// Windings per cylinder (index = cylinder). Empty, or 0 for one cylinder, means "from width".
  /// A Fermat cylinder's value counts the windings of each of its two lines.
  std::vector<double> windings;
  /// Traversal order: every cylinder once, consecutive ones adjacent. Empty: a Hamiltonian path
  /// of the adjacency graph, starting at a cylinder with one neighbour when there is one.
  std::vector<int> order;
  /// Where the curve crosses from order[k] to order[k+1]: a fraction in [0, 1] of the arc
  /// length of the shared interface (in the interface's own vertex order; when two cylinders
  /// share several interfaces, the longest is used). Empty: chosen so that every Fermat pair's
  /// two lines are as close to half the cylinder width apart as the interfaces allow.
  std::vector<double> passing;
  /// The heights each cylinder's lines are straight in (see SpiralHeights).
  SpiralHeights heights = SpiralHeights::parameter;
  /// Curve samples per unit of parameter x (0: about four per `width`). Samples of all lines of
  /// a cylinder share one x grid, so samples of adjacent windings line up (the rulings).
  double sample_spacing = 0;
  /// Smoothing passes of the lifted curve on the surface (detail/curve_smoothing.hpp):
  /// a line straight in the domain kinks on the surface where the parameterization does, and
  /// the flat outline then turns too tightly for a zipper. 0: the curve as lifted.
  int smoothing_steps = 8;
  /// How far smoothing may move a sample from where it was lifted, as a fraction of the mean
  /// spacing of adjacent windings (so the spacing stays within that fraction).
  double smoothing_shift = 0.15;

  /// Checks the options against a cylinder graph (per cylinder its neighbours, sorted) before
  /// there is an atlas. Throws zipit::OptionError naming the field ("spiral.width",
  /// "spiral.windings", "spiral.order", "spiral.passing", "spiral.sample_spacing",
  /// "spiral.smoothing_steps", "spiral.smoothing_shift").
  void validate(const std::vector<std::vector<int>>& adjacency) const;
  /// The same against the atlas's charts and their adjacency.
  void validate(const CylinderAtlas& atlas) const;
};

/// One curve sample.
struct SpiralPoint {
  int cylinder = 0;
  int line = 0;                  ///< index into Spiral::lines
  Eigen::Vector2d uv;            ///< in the cylinder's cut domain (folded by the seam translation)
  Eigen::Vector3d position;      ///< on the input surface
  double arc_length = 0;         ///< along the curve from its start, in 3D
  int column = -1;               ///< x grid column in the cylinder (-1 for off-grid end points)
};

/// One line in a cylinder's unwrapped domain, straight in (x, height) (see SpiralHeights); its
/// ends lie on the loops, where both heights agree, so they are uv.
///
/// A Fermat pair's second line may bend once: its windings lie half a period from the first
/// line's, so adjacent windings are evenly spaced, and its last stretch (at most one winding)
/// turns to reach the exit the interfaces allow. Without a bend, `bend` is NaN.
struct SpiralLine {
  int cylinder = 0;
  Eigen::Vector2d start, end;    ///< unwrapped uv: end.x - start.x = +-windings * width
  double windings = 0;
  std::size_t first = 0, last = 0; ///< its samples in Spiral::points, both included
  /// Where the line bends (between start and end in x), or NaN: straight from start to end.
  Eigen::Vector2d bend = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// A segment of a cylinder's grid column joining two vertically adjacent curve samples: the
/// line of shortest distance between two adjacent windings, a ruling of the ribbon.
struct SpiralRuling {
  std::size_t lower = 0, upper = 0; ///< curve sample indices (lower has the smaller y)
};

struct Spiral {
  std::vector<int> order;             ///< traversal of the cylinders
  std::vector<double> windings;       ///< per cylinder
  std::vector<double> passing;        ///< per crossing, as in SpiralOptions::passing
  std::vector<int> crossing_interface;///< per crossing: index into CylinderAtlas::interfaces()
  std::vector<SpiralLine> lines;      ///< in curve order
  /// The samples of all lines in curve order. Where the curve crosses an interface the last
  /// sample of one line is the first of the next. Between the two lines of a Fermat pair the
  /// curve runs along the open loop ("turn"): the segment from the one to the other is not zipped.
  std::vector<SpiralPoint> points;
  std::vector<SpiralRuling> rulings;
  std::vector<double> period;         ///< per cylinder: l_i
  std::vector<double> grid_step;      ///< per cylinder: x distance of sample columns
  double length = 0;                  ///< total length of the lines in 3D (the zipper)
  /// Per crossing: the angle between the 3D chords to the samples either side. It includes the
  /// surface's own bending over one sample step and any crease crossed (a curve straight across
  /// a cube's edge kinks by 90 degrees here), so it overstates what the flat ribbon shows.
  std::vector<double> kink_degrees;
  /// Per crossing: how far the curve turns within the surface there, degrees: the angle between
  /// its tangents (the lines' uv directions mapped by each side's triangle) once the triangle
  /// beyond the interface is hinged onto the one before it: the curve's own turn, however finely
  /// it is sampled; 0 where the two sides' maps agree, crease or not. It comes from the maps'
  /// different distortion either side (itemb: both triangles stretched 1.75 : 1, 55 degrees).
  /// The flat outline's corners, which also depend on the sampling, are check_sewability()'s.
  std::vector<double> crossing_turn_degrees;
  double spacing_mean = 0, spacing_cv = 0; ///< over the rulings' 3D lengths
  SpiralHeights heights = SpiralHeights::parameter; ///< what the lines are straight in, as asked
  /// True when the segment from points[i] to points[i + 1] is a turn along an open loop.
  bool is_turn(std::size_t i) const;
};

/// A Hamiltonian path of the cylinder graph `adjacency` (per cylinder its neighbours; depth-first
/// search with backtracking, trying cylinders with few neighbours first). Throws zipit::Error
/// naming the graph if none exists.
std::vector<int> default_order(const std::vector<std::vector<int>>& adjacency);
/// The same for the atlas's adjacency.
std::vector<int> default_order(const CylinderAtlas& atlas);

/// Windings for one cylinder so that adjacent windings are `width` apart on the surface.
/// Throws zipit::OptionError("spiral.width", ...) when the cylinder is too narrow for that width.
double windings_for_width(double period, double height, double width, bool fermat, int cylinder);

/// The whole stage. Throws zipit::OptionError for options that do not fit the atlas (see
/// SpiralOptions::validate) and zipit::Error for an empty atlas or a lone chart whose far loop
/// is not open.
Spiral make_spiral(const CylinderAtlas& atlas, const SpiralOptions& options);

} // namespace zipit
