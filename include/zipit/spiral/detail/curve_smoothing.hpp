#pragma once
// Smoothing the sampled curve on the surface, so the zipper has no kinks.
//
// A line straight in a cylinder's domain is smooth on the surface only where the
// parameterization is: where it squeezes or turns (near junctions, cone points, sharp ridges)
// the lifted curve kinks, and the flat ribbon's outline turns there tighter than a zipper tape
// can follow. A Gaussian in arc length (for densely sampled stretches, where a kink is a corner
// at one sample) and then Taubin's lambda/mu smoothing (a shrink step and an inflate step, so
// long windings keep their place) remove such short-wavelength kinks; each step moves a sample
// only across the curve (never along it, so rulings stay where they are), projects it back
// onto its cylinder's surface and keeps it within a bound of where it was sampled (so adjacent
// windings keep their spacing).
#include "zipit/atlas/cylinder_atlas.hpp"
#include "zipit/spiral/spiral.hpp"

namespace zipit::detail {

/// Smooths sp.points in place over `steps` Gaussian passes and `steps` lambda/mu pairs, only
/// within six samples or 0.4 `spacing` of a kink (a turn in the tangent plane tighter than 0.35
/// of the windings' `spacing`); the lines' end points (on the loops and interfaces) and the
/// samples next to a crossing stay fixed, and the Gaussian's moves fade out near them.
/// Updates each moved sample's position and uv (located on the chart it belongs to); a sample
/// whose move would leave more than `shift` * `spacing` from its sampled place, or jump across
/// the chart (to another sheet of a thin part), stays where it was.
void smooth_curve_on_surface(const CylinderAtlas& atlas, Spiral& sp, int steps, double spacing, double shift);

} // namespace zipit::detail
