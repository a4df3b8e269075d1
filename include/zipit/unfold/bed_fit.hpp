#pragma once
// Whether a flat point set fits a width x height box in some rotation, any angle.
//
// Exact up to round-off: over the convex hull, the box's width and height as functions of the
// turn are, between the angles where a hull edge becomes parallel to a box side, each one
// fixed vector projected on a turning axis (|d| cos(theta - phi)). So the set of turns that fit
// is bounded by those angles and by the roots of |d| cos(theta - phi) = width (or height); each
// such candidate and the midpoints between them are tested.
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace zipit {

/// The counter-clockwise rotation (radians, in [0, pi)) that brings `points` (#P) into a box of
/// width (along x) by height (along y), with the smallest box area among the rotations that
/// fit; nullopt when none fits. An infinite width or height is allowed (a roll, no bed).
std::optional<double> bed_fit_rotation(const std::vector<Eigen::Vector2d>& points, double width, double height);

/// The extents (along x, along y) of `points` rotated counter-clockwise by `rotation` radians.
Eigen::Vector2d turned_extents(const std::vector<Eigen::Vector2d>& points, double rotation);

} // namespace zipit
