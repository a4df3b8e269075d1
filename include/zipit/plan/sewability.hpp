#pragma once
// Whether the flat pieces can be cut and sewn as they are: the outline's tight turns, places
// where it comes close to itself, and slivers.
//
// A zipper tape bends in its own plane only so far, a hem cannot follow a V-notch, and two
// parts of an outline closer than a few laser kerfs burn into each other. These checks measure
// each flat piece's outline (FlatPiece::outline()) and list every place that breaks a bound;
// the plan is still made, the caller decides what to tell the user.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zipit/ribbon/ribbon.hpp"
#include "zipit/unfold/unfold.hpp"

namespace zipit {

struct SewabilityBounds {
  /// Smallest in-plane turn radius of the outline, mm; 0: turn_radius_per_width * width.
  double min_turn_radius = 0;
  /// The default turn-radius bound per mm of ribbon width.
  double turn_radius_per_width = 0.25;
  /// Turns are measured on chords at least this long on each side of a vertex, mm, so a
  /// densely sampled smooth curve is not read as tight.
  double turn_window = 1;
  /// Turns closer than this to the ends of a run of zipper (or open-boundary) edges are not
  /// measured (the curve's ends and its Fermat turns), mm; 0: the ribbon width.
  double end_guard = 0;
  /// Smallest distance between two parts of one outline, mm (a laser kerf is 0.1-0.3 mm; 2 mm
  /// leaves material to hold a stitch); 0: the clearance the layout was cut with
  /// (Layout::clearance), or 2 mm if it kept none.
  double min_self_distance = 0;
  /// Where the zipper meets the open boundary (its START and END, its Fermat turns) the curve
  /// runs into the boundary at a shallow angle, so the ribbon tapers to a point by design; the
  /// self-distance is not checked within this far of such a point along the outline, mm;
  /// 0: twice the ribbon width.
  double tip_guard = 0;
  /// Parts of the outline closer than this along it are neighbours, not an approach, mm;
  /// 0: 5 * min_self_distance.
  double self_neighbourhood = 0;
  /// A piece is a sliver when it carries less zipper than this many ribbon widths (on its
  /// longer side) or is thinner (2 area / perimeter) than half a width; a piece running a width
  /// or more along the open boundary, where the ribbon tapers by design, is thinner than half a
  /// width at its widest (its longest ruling; without one, twice its mean thickness).
  double sliver_widths = 2;
  /// Throws zipit::OptionError naming the field ("sewability.min_self_distance", ...).
  void validate() const;
};

/// One place that breaks a bound.
struct SewabilityViolation {
  std::string kind;   ///< "turn_radius", "self_approach" or "sliver"
  int piece = 0;      ///< 1-based, as the plan's "Pn" labels
  int sheet = 0;      ///< 1-based
  Eigen::Vector2d position = Eigen::Vector2d::Zero(); ///< on the sheet, mm
  double value = 0;   ///< the measured radius, distance or length, mm
  double bound = 0;   ///< the bound it breaks, mm
  /// For a turn: the outline it is on, "zipper left", "zipper right" or "open boundary";
  /// empty for the other kinds.
  std::string edge;
  /// For a turn on the zipper: the zipper's arc length there, mm (the tape's marker numbers
  /// count it); NaN elsewhere.
  double arc = std::numeric_limits<double>::quiet_NaN();
};

struct Sewability {
  SewabilityBounds bounds;  ///< as applied (defaults resolved from the width)
  double min_turn_radius = 0;   ///< smallest measured over all pieces, mm (0: nothing measured)
  double min_self_distance = 0; ///< smallest measured, mm (0: nothing measured)
  std::vector<SewabilityViolation> violations;
};

/// Checks every piece of `layout`, which must be unfold(ribbon, ...), for a ribbon `width_mm`
/// wide. Throws zipit::OptionError for bad bounds or a width that is not positive.
Sewability check_sewability(const Ribbon& ribbon, const Layout& layout, double width_mm,
                            const SewabilityBounds& bounds = {});

// ---- the measures on plain polylines, usable for any outline ----------------------------------

/// A vertex of an open polyline whose turn is tighter than a bound.
struct TightTurn {
  std::size_t vertex = 0;
  double radius = 0; ///< mm
};

/// Radius of the circle through each vertex b and the nearest vertices a before and c after it
/// at least `window` away along the polyline (infinity at a straight vertex and where the
/// polyline is too short on one side or within `guard` of its ends); per vertex.
std::vector<double> turn_radii(const std::vector<Eigen::Vector2d>& polyline, double window, double guard);

/// The local minima of turn_radii() below `bound`, at most one per `spacing` mm of polyline.
std::vector<TightTurn> tight_turns(const std::vector<Eigen::Vector2d>& polyline, double window, double guard,
                                   double bound, double spacing);

/// Two edges of a closed outline that come closer than a bound.
struct SelfApproach {
  std::size_t edge_a = 0, edge_b = 0; ///< edge i runs from point i to point i + 1
  double distance = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero(); ///< midway between the closest points
  double at_a = 0, at_b = 0; ///< the closest points' distances along the outline from point 0
};

/// Pairs of edges of the closed outline `points` closer than `bound` whose closest points'
/// shorter way round the outline is longer than `neighbourhood` and which `exempt(edge_a, edge_b)` does not
/// excuse (may be empty); the closest pair per cluster (pairs within `neighbourhood` of a
/// reported one on both edges are not listed again), closest first.
std::vector<SelfApproach> self_approaches(const std::vector<Eigen::Vector2d>& points, double bound,
                                          double neighbourhood,
                                          const std::function<bool(std::size_t, std::size_t)>& exempt = {});

} // namespace zipit
