#pragma once
// The one checked hand-off from the parameterization to the curve, the ribbon and the views:
// per cylinder a chart (atlas_chart.hpp), between charts the interfaces with their edges paired
// across the two charts, and the junctions. A CylinderAtlas is made only by make_cylinder_atlas()
// (from charts a caller supplies) or cylinder_atlas_from_param() (param module, from zipit's own
// decomposition and parameterization), which check the paper's invariants, so the stages after
// it rely on them without checking again.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "zipit/atlas/atlas_chart.hpp"

namespace zipit {

/// One edge of an interface in both charts. In chart_a it runs a[0] -> a[1], a step of that
/// chart's far loop; b[0] and b[1] are the copies of a[0] and a[1] in chart_b, whose far loop
/// walks the edge the other way (b[1] -> b[0]).
/// Invariants: the copies' 3D positions agree within tol_3d (of chart_a), and the two copies are
/// related by a rotation by pi (paper eq. 4, Int): uv_b[b[1]] - uv_b[b[0]] = -(uv_a[a[1]] -
/// uv_a[a[0]]) within tol_uv = relative_tolerance * the larger of the two charts' max(l, h).
struct InterfaceEdge {
  std::array<Vertex, 2> a, b;
};

/// An arc (or a whole loop) of the far loops shared by two charts.
struct AtlasInterface {
  int chart_a = 0, chart_b = 0;     ///< chart_a < chart_b
  std::vector<InterfaceEdge> edges; ///< consecutive along the arc, in chart_a's far-loop order
  bool closed = false;              ///< the arc is a whole loop
  /// Set by the factory (input ignored): its 3D length, summed over the edges in chart_a.
  double length = 0;
  /// Set by the factory (input ignored): the arc's points as (copy in chart_a, copy in chart_b),
  /// edges' starts then, unless closed, the last edge's end. A point with two copies in a chart
  /// (the far loop's seam end, seam_a.back() and seam_b.back()) is named by its seam_a copy.
  std::vector<std::array<Vertex, 2>> points;
};

/// A point where three or more charts meet (for the views: it is marked in every chart).
/// Invariant: its copies' 3D positions agree within tol_3d (of the first copy's chart).
struct AtlasJunction {
  std::vector<std::pair<int, Vertex>> copies; ///< (chart, vertex), every copy in every chart
};

/// Everything a caller hands to make_cylinder_atlas().
struct AtlasParts {
  std::vector<AtlasChart> charts;
  std::vector<AtlasInterface> interfaces;
  std::vector<AtlasJunction> junctions;
  /// How the uv were made, shown in captions (e.g. "solver newton"); may be empty.
  std::string source;
};

struct AtlasOptions {
  /// Allowed error of the invariants, relative to each chart's size: in uv times max(l, h), in
  /// 3D times the chart's bounding-box diagonal. zipit's own parameterizations meet them to
  /// round-off (about 1e-13); this leaves room for a caller's single-precision data.
  double relative_tolerance = 1e-6;

  /// Throws zipit::OptionError("atlas.relative_tolerance", ...) unless it is finite and in [0, 1).
  void validate() const;
};

class CylinderAtlas;

/// Checks every invariant documented in atlas_chart.hpp and above, then fills the derived fields
/// (AtlasInterface::length and points) and the adjacency. Throws zipit::Error naming the chart
/// (and interface) and the vertex or triangle that breaks one, with the values found.
CylinderAtlas make_cylinder_atlas(AtlasParts parts, const AtlasOptions& options = {});

/// A set of charts whose invariants hold. Read-only: build one with make_cylinder_atlas().
class CylinderAtlas {
public:
  CylinderAtlas() = default; ///< no charts

  std::size_t size() const { return parts_.charts.size(); }
  const AtlasChart& chart(int i) const { return parts_.charts[std::size_t(i)]; }
  const std::vector<AtlasChart>& charts() const { return parts_.charts; }
  const std::vector<AtlasInterface>& interfaces() const { return parts_.interfaces; }
  const std::vector<AtlasJunction>& junctions() const { return parts_.junctions; }
  const std::string& source() const { return parts_.source; }
  /// Per chart: the charts it shares an interface with, sorted, no repeats.
  const std::vector<std::vector<int>>& adjacency() const { return adjacency_; }

private:
  friend CylinderAtlas make_cylinder_atlas(AtlasParts parts, const AtlasOptions& options);
  AtlasParts parts_;
  std::vector<std::vector<int>> adjacency_;
};

} // namespace zipit
