#pragma once
// Which way is up in a mesh file: scans and exports are mostly y-up, CAD files and zipit's own
// shapes z-up. Only the pictures depend on it (preview.svg, the viewer), so a wrong guess costs
// a view from the side, and `--up` overrides it.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

/// One candidate: the model stood on the plane below it with `up` pointing up.
struct UpAxisCandidate {
  std::string name;       ///< "z", "y", "x", "-z", "-y" or "-x" (as the command line writes them)
  Eigen::Vector3d up;     ///< the unit axis
  double support = 0;     ///< area of the footprint's convex hull / area of the bounding box's base
  bool stable = false;    ///< the surface's centroid lies over the footprint
};

struct UpAxisChoice {
  UpAxisCandidate chosen;
  std::vector<UpAxisCandidate> candidates; ///< all six, in the order of preference below
};

struct UpAxisOptions {
  /// Vertices within this fraction of the bounding box's largest side above the ground plane
  /// make up the footprint.
  double ground_band = 0.02;
  /// A candidate replaces an earlier one only when its support is larger by this fraction (so
  /// symmetric shapes, whose two opposite sides stand equally well, keep the earlier: +z before -z).
  double tie_margin = 0.02;
};

/// The rule: the model stands the way it stands most stably. For each of the six axis
/// directions (in the order z, y, x, -z, -y, -x), the footprint is the convex hull of the
/// vertices near the ground plane below the model; a direction is stable when the surface's
/// area-weighted centroid lies over its footprint. Up is the stable direction with the largest
/// footprint (relative to the bounding box's base), or the largest footprint when none is
/// stable. A bunny stands on its base, a cow on its four legs, a figure on its feet, a flat T or
/// a torus on its flat side. Throws zipit::Error for an empty mesh.
UpAxisChoice detect_up_axis(const Mesh& mesh, const UpAxisOptions& options = {});

} // namespace zipit
