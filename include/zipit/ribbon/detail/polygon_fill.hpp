#pragma once
// Triangulating one fill polygon of the ribbon using only its vertices, by dynamic programming
// over all triangulations (the classic optimal polygon triangulation, cubic in the vertex count).
//
// Fills are where the ribbon has no ruling correspondence: around junctions, open boundaries and
// Fermat turns. Their triangles decide the flat outline's turn at each zipper vertex (pi minus
// the sum of the triangles' angles there), so a triangle that cuts through the shape instead of
// lying on it shows up as a V-notch or a zigzag in the cut. The weight therefore charges every
// new edge by how far it leaves the surface, and a degenerate triangle (a zero-length edge, as
// the two copies of a curve sample where a short winding meets its loop, or three collinear
// corners) is taken only when no triangulation avoids it.
#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace zipit::detail {

/// How far the segment from a to b strays from the surface (mm); empty: only lengths count.
using SegmentDeviation = std::function<double(const Eigen::Vector3d& a, const Eigen::Vector3d& b)>;

/// Whether a triangle is degenerate: an edge shorter than `min_edge`, or twice its area below
/// `flat` times its longest edge squared (about the sine of its largest angle).
bool degenerate_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                         double min_edge = 1e-9, double flat = 1e-6);

/// The triangulation of the closed polygon `poly` (k >= 3 vertices, in order) into k - 2
/// triangles of its vertices (local indices, each in polygon order) that minimizes the sum over
/// its k - 3 diagonals of length x (1 + deviation / length) (the shortest-diagonal triangulation
/// when `deviation` is empty), among those without a degenerate triangle when there is one.
/// Cubic time and quadratic memory in k.
std::vector<std::array<int, 3>> optimal_polygon_fill(const std::vector<Eigen::Vector3d>& poly,
                                                     const SegmentDeviation& deviation = {});

} // namespace zipit::detail
