#pragma once
// Stage 6 (paper section 3.4): the surface cut along the curve, remeshed as a developable ribbon.
//
// The ribbon is a topological disk; its boundary is the two sides of the curve and the open
// loops. zipit triangulates it using only boundary vertices, so it has no interior vertex and is
// developable: rulings (segments joining adjacent windings at the same parameter x) split it
// into quads, each quad gets the diagonal closer to the input surface, and whatever has no
// ruling correspondence (around interfaces, open loops, Fermat turns) is filled by a 2D
// constrained Delaunay triangulation in a flat uv chart where the polygon has one, otherwise by
// the polygon triangulation whose diagonals stay closest to the surface (detail/polygon_fill.hpp)
// - never with an added vertex, never with a degenerate triangle that can be avoided. Last,
// interior non-ruling edges are flipped where that spreads the flat outline's turn more evenly
// (detail/outline_flips.hpp), so the cut has no V-notch or zigzag at a fill.
//
// The first half of the interface is generic: any curve on any surface, given as the ribbon's
// boundary cycle (two-sided samples and open-boundary points) plus its rulings, becomes a ribbon
// with triangulate_ribbon(). ribbon_boundary() (ribbon_boundary.hpp) builds that input from a
// Spiral.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

enum class RibbonSide : signed char {
  left = 1,   ///< the left side of the curve (walking along it, surface normal up)
  right = -1, ///< its right side
  open = 0    ///< a point of an open boundary of the surface, not on the zipper
};

/// One boundary vertex of the ribbon.
struct RibbonVertex {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  RibbonSide side = RibbonSide::open;
  int curve_point = -1;  ///< the curve sample it is a copy of (-1 on an open boundary)
  double arc_length = 0; ///< the zipper correspondence: the two copies of a sample share it
  /// Where it lies in a parameter domain, if known: fill regions whose vertices all lie in one
  /// cylinder are triangulated there (CDT in uv) rather than in 3D.
  int cylinder = -1;
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
};

/// The ribbon's boundary walked once, ribbon on the left, and chords across it.
struct RibbonBoundary {
  std::vector<RibbonVertex> cycle;
  /// Rulings as pairs of cycle indices. They must not cross each other.
  std::vector<std::array<std::size_t, 2>> rulings;
  /// Per cylinder its period l (the uv domain repeats every l in x); empty without uv charts.
  std::vector<double> periods;
  /// Points shared by two cylinders' domains (their interfaces), with both uv: across an
  /// interface one domain continues the other turned by pi (the Int constraints), so a fill that
  /// spans two cylinders is triangulated in one flat chart. Empty: such fills are filled in 3D.
  struct SharedPoint {
    int cylinder_a = -1, cylinder_b = -1;
    Eigen::Vector2d uv_a, uv_b;
    Eigen::Vector3d position;
  };
  std::vector<SharedPoint> shared_points;
};

/// A developable triangle mesh whose vertices are exactly the boundary cycle: a zipit::Mesh
/// (vertex i = cycle vertex i; faces in the order they were made, from triangulate_ribbon()
/// each with its corners in increasing index order, the cycle's orientation) carrying the zipper
/// correspondence in named property maps, one per RibbonVertex field:
///
///   "v:arc_length"   double           arc_length
///   "v:side"         RibbonSide       side
///   "v:curve_point"  int              curve_point
///   "v:cylinder"     int              cylinder
///   "v:uv"           Eigen::Vector2d  uv
///   "e:ruling"       bool             whether the edge is a ruling
///
/// The mesh is a topological disk with every vertex on its one boundary loop (checked when it
/// is made), so its dual graph is a tree. A Ribbon never changes once made: copies share one
/// mesh, and mesh() can be copied (with its properties) to edit.
class Ribbon {
public:
  /// No vertex, no face.
  Ribbon();
  /// The ribbon with these vertices (vertex i = vertices[i]), triangles (corner indices, all
  /// oriented alike) and rulings (vertex index pairs, each an edge of the triangles). Throws
  /// zipit::Error unless the triangles form a disk with every vertex on its boundary and every
  /// ruling is one of its edges.
  Ribbon(const std::vector<RibbonVertex>& vertices, const std::vector<std::array<int, 3>>& triangles,
         const std::vector<std::array<std::size_t, 2>>& rulings);

  const Mesh& mesh() const { return *mesh_; }

  Eigen::Vector3d position(Vertex v) const;
  double arc_length(Vertex v) const { return arc_length_[v]; }
  RibbonSide side(Vertex v) const { return side_[v]; }
  int curve_point(Vertex v) const { return curve_point_[v]; }
  int cylinder(Vertex v) const { return cylinder_[v]; }
  Eigen::Vector2d uv(Vertex v) const { return uv_[v]; }
  /// All of the above at once.
  RibbonVertex vertex(Vertex v) const;
  bool is_ruling(Edge e) const { return ruling_[e]; }

  /// The corners of f in the order the face was made with.
  std::array<Vertex, 3> corners(Face f) const;
  /// Each ruling as the halfedge from its lower- to its higher-indexed vertex, in the order
  /// given (triangulate_ribbon(): the chords' order along the boundary cycle).
  const std::vector<Halfedge>& rulings() const { return rulings_; }

  std::size_t quads = 0;         ///< regions between two consecutive rulings
  std::size_t fill_regions = 0;  ///< regions without ruling correspondence
  std::size_t fill_triangles = 0;
  std::size_t fill_regions_uv = 0; ///< of those, triangulated by a CDT in a parameter domain

  /// 3D positions (#V x 3) and triangles (#F x 3, corners() as indices), libigl style.
  Eigen::MatrixXd V() const;
  Eigen::MatrixXi F() const;

private:
  std::shared_ptr<const Mesh> mesh_;
  Mesh::Property_map<Vertex, double> arc_length_;
  Mesh::Property_map<Vertex, RibbonSide> side_;
  Mesh::Property_map<Vertex, int> curve_point_, cylinder_;
  Mesh::Property_map<Vertex, Eigen::Vector2d> uv_;
  Mesh::Property_map<Edge, bool> ruling_;
  std::vector<Halfedge> rulings_;
};

/// The zipper's length: the largest arc length of a ribbon vertex (0 for none).
double zipper_length(const Ribbon& ribbon);

/// Triangulates the disk bounded by `boundary.cycle`. When `surface` is given, each quad between
/// two rulings gets the diagonal whose midpoint lies closer to it; otherwise the shorter one.
/// Throws zipit::Error for fewer than three vertices, non-finite positions, chords out of range
/// or crossing each other.
Ribbon triangulate_ribbon(const RibbonBoundary& boundary, const Mesh* surface = nullptr);

/// Figures for the report's `ribbon` section.
struct RibbonMetrics {
  std::size_t triangles = 0, interior_vertices = 0;
  double width_mean = 0, width_cv = 0;   ///< ruling lengths in 3D
  double hausdorff = 0, mean_distance = 0; ///< between ribbon and surface, both directions sampled
  /// The two one-sided parts of `hausdorff`: how far the zipped ribbon strays from the surface,
  /// and how far a point of the surface is from the ribbon (gaps: turns, fills, open ends).
  double ribbon_to_surface = 0, surface_to_ribbon = 0;
  double bbox_diagonal = 0;              ///< of the surface, for the relative figures
};

/// Distances are sampled at about `samples` points on each of the two meshes. Faces of `surface`
/// with `face_cylinder[f] < 0` (removed by the decomposition: holes the user opened) are not
/// sampled, since the ribbon is not meant to cover them; empty means every face counts.
RibbonMetrics measure_ribbon(const Ribbon& ribbon, const Mesh& surface, std::size_t samples = 20000,
                             const std::vector<int>& face_cylinder = {});

} // namespace zipit
