#pragma once
// Procedural test shapes, built in code so tests and benchmarks need no files.
// Every shape comes out validated (see build_mesh()) and oriented with outward normals.
#include <cstddef>
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

/// Open tube around the z axis from z = 0 to z = length: two boundary loops, genus 0.
struct TubeOptions {
  double radius = 1.0;
  double length = 4.0;
  int segments = 32; ///< vertices around the tube (>= 3)
  int rings = 0;     ///< vertex rings along the tube (>= 2); 0 picks near-equilateral triangles
  /// Turn every other ring by half a segment (near-equilateral triangles). Off: rings aligned,
  /// quads split into two triangles, so the tube is exactly developable (isometric to a rectangle).
  bool staggered = true;
};
Mesh make_tube(const TubeOptions& options = {});

/// Closed capsule: a tube of `length` capped by two hemispheres of `radius`. Genus 0.
struct CapsuleOptions {
  double radius = 1.0;
  double length = 2.0; ///< length of the cylindrical part (>= 0)
  int segments = 32;   ///< vertices around (>= 3); rings follow for near-equilateral triangles
};
Mesh make_capsule(const CapsuleOptions& options = {});

/// Torus around the z axis. Genus 1.
struct TorusOptions {
  double major_radius = 2.0; ///< distance from the axis to the tube's centre
  double minor_radius = 0.7; ///< tube radius (< major_radius)
  int major_segments = 48;   ///< vertices around the axis (>= 3)
  int minor_segments = 0;    ///< vertices around the tube (>= 3); 0 picks near-equilateral triangles
};
Mesh make_torus(const TorusOptions& options = {});

/// The paper's T shape: a horizontal bar along x and a stem hanging down (-y) from its middle,
/// both of round cross-section, joined into one surface. Built as the boundary of a voxel T,
/// rounded and smoothed.
struct TShapeOptions {
  double arm_radius = 1.0;
  double arm_length = 1.5;     ///< length of each arm beyond the junction, in arm diameters
  int resolution = 16;         ///< grid cells across an arm (even, >= 2; rounded up to even)
  bool closed = false;         ///< false: the three arm ends are open boundaries
  int smoothing_iterations = 10; ///< Taubin smoothing steps that round the junction's creases
};

/// The mesh and the paper's three-region labelling, one label per face: 0 = left arm,
/// 1 = right arm, 2 = stem; when `closed`, a small hole at each arm end is labelled -1 (removed),
/// so that every region has one open and one transition boundary either way.
struct TShape {
  Mesh mesh;
  std::vector<int> labels;
};
TShape make_t_shape(const TShapeOptions& options = {});

} // namespace zipit
