#pragma once
// One cylinder of a CylinderAtlas: the cylinder cut open along its seam into a disk, and its
// seamless map to a strip of the plane (paper section 3.2).
#include <vector>

#include <Eigen/Core>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

/// A chart: a disk-shaped triangle mesh with a uv per vertex. In uv the chart is a strip of
/// width `period` (l) and height `height` (h), periodic in x: the open loop at the bottom, the
/// far loop at the top, and the seam's two copies at its left (seam_b) and right (seam_a) sides.
///
/// Invariants (make_cylinder_atlas() checks every one; tol_uv = AtlasOptions::relative_tolerance
/// times max(period, height), tol_3d = the same times the diagonal of the chart's 3D bounding box):
/// - `mesh` has triangles only, no removed elements, finite positions, and disk topology; its
///   boundary, walked with the chart on its left, is open_loop, seam_a, far_loop, seam_b
///   reversed (each list's last vertex is the next one's first).
/// - `uv` has one finite point per vertex, and every triangle keeps the mesh's orientation in uv
///   (signed area > 0, no tolerance): the map is flip-free.
/// - `period` > 0 and `height` > 0, finite.
/// - seam_a and seam_b have the same length (>= 2) and run from the open loop to the far loop;
///   seam_a[i] and seam_b[i] are the two copies of one point: 3D positions within tol_3d, and
///   uv[seam_a[i]] - uv[seam_b[i]] = (period, 0) within tol_uv (paper eq. 2, Cyl).
/// - open_loop runs from seam_b[0] to seam_a[0], far_loop from seam_a.back() to seam_b.back(),
///   both with the chart on their left (open loop towards +x, far loop towards -x). Every vertex
///   of the open loop has y = uv[open_loop[0]].y() and every vertex of the far loop
///   y = uv[open_loop[0]].y() + height, within tol_uv (paper eq. 3, Str).
/// - `surface_vertex` is empty or has one entry per vertex, `surface_face` empty or one per face.
struct AtlasChart {
  Mesh mesh;                          ///< the cut cylinder, 3D positions on the input surface
  std::vector<Vertex> surface_vertex; ///< vertex -> input-surface vertex (null for added ones)
  std::vector<Face> surface_face;     ///< face -> input-surface face it lies in
  std::vector<Eigen::Vector2d> uv;    ///< per vertex
  double period = 0;                  ///< l: the seam translation, uv x of seam_a minus seam_b
  double height = 0;                  ///< h: uv y of the far loop minus that of the open loop
  std::vector<Vertex> seam_a, seam_b; ///< the seam's two copies, open loop to far loop
  std::vector<Vertex> open_loop, far_loop;
  /// The far loop is a boundary of the surface too (a lone tube), not shared with other charts.
  bool far_loop_open = false;
};

} // namespace zipit
