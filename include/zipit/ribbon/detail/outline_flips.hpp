#pragma once
// Smoothing the ribbon's flat outline by flipping the diagonals it is free to choose.
//
// The ribbon has no interior vertex, so each boundary vertex's flat turn is pi minus the sum of
// its triangles' 3D angles there: which diagonal a quad between two rulings takes, and how a
// fill polygon is cut into triangles, decide where along the outline a turn lands. A poor choice
// concentrates the turn of a whole region at one vertex (a V-notch) or alternates it between
// neighbours (a zigzag); a polygon's angle sum is fixed, so the turn can only be moved, and
// spread thin it is the curve's own bend. The flips never touch a ruling or a boundary edge and
// never make a degenerate triangle, so the result is still a triangulation of the same disk.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace zipit::detail {

/// Flips interior non-ruling edges of the disk triangulation `triangles` (corner indices into
/// `positions`, the boundary cycle in order; each triangle's corners increasing) while that
/// lowers the sum over boundary vertices of (turn / edge length)^2 - the squared discrete
/// curvature of the flat outline - where a vertex in `corners` (the curve's ends, its Fermat
/// turns: corners by design) counts its change of turn instead. `rulings` (index pairs) stay edges. Returns
/// the number of flips; the triangles keep increasing corners.
std::size_t flip_for_smooth_outline(const std::vector<Eigen::Vector3d>& positions,
                                    std::vector<std::array<int, 3>>& triangles,
                                    const std::vector<std::array<std::size_t, 2>>& rulings,
                                    const std::vector<char>& corners);

} // namespace zipit::detail
