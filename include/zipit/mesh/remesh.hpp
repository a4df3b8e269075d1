#pragma once
// Isotropic remeshing for meshes too coarse or too uneven for a ribbon (a 12-face cube, CAD
// exports with long thin triangles): CGAL's isotropic_remeshing with the sharp edges (found by
// detect_sharp_edges) and the open boundaries held as constraints, so a cube stays a cube and a
// hole keeps its outline. remesh_need() says when a mesh needs it and to what edge length.
#include <cstddef>
#include <string>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

enum class RemeshMode {
  automatic,  ///< remesh only when remesh_need() says the mesh is too coarse or uneven
  off,        ///< never
  edge_length ///< always, to RemeshOptions::edge_length
};

struct RemeshOptions {
  RemeshMode mode = RemeshMode::automatic;
  /// Target edge length in the mesh's units (mode edge_length; the pipeline's are mm).
  double edge_length = 0;
  /// An edge whose faces meet at a dihedral angle above this (degrees) is sharp and kept.
  double sharp_angle_degrees = 60;
  /// Rounds of split, collapse, flip and smoothing.
  int iterations = 3;
  /// At most this many faces after remeshing (a smaller edge length is refused).
  double max_faces = 2e6;

  /// Throws zipit::OptionError("remesh.edge_length", ...) for a mode edge_length without a
  /// positive finite length, and ("remesh.<field>") for the other fields out of range.
  void validate() const;
};

/// What a surface must offer the later stages.
struct RemeshNeeds {
  std::size_t min_faces = 0; ///< fewer faces than this is too coarse
  double max_edge = 0;       ///< an edge longer than this (0: no bound) makes the mesh uneven
  double edge_length = 0;    ///< the edge length to remesh to when either holds
};

/// Why and to what edge length a mesh needs remeshing; `reason` is empty when it does not.
struct RemeshDecision {
  double edge_length = 0;
  std::string reason;
};

RemeshDecision remesh_need(const Mesh& mesh, const RemeshNeeds& needs);

/// The edge length that gives about `faces` near-equilateral triangles on `area`.
double edge_length_for_faces(double area, double faces);

struct RemeshResult {
  Mesh mesh;                     ///< contiguous indices, validated like build_mesh()'s output
  std::size_t sharp_edges = 0;   ///< input edges kept as sharp features
  std::size_t corners = 0;       ///< input vertices held fixed (where sharp edges meet or end)
};

/// Remeshes `mesh` to triangles with edges of about `edge_length`, its sharp edges and borders
/// held (split along themselves, never flipped or moved off), corners fixed, and vertices
/// projected back onto the input surface. Throws zipit::Error if the result is not a valid mesh.
RemeshResult remesh_isotropic(const Mesh& mesh, double edge_length, const RemeshOptions& options = {});

} // namespace zipit

namespace zipit {

/// What remeshing at intake did, for the report.
struct RemeshReport {
  bool remeshed = false;
  std::string reason;            ///< why it remeshed (or why not, when asked to and it could not)
  double edge_length = 0;        ///< the target edge length used
  std::size_t faces_before = 0, faces_after = 0;
  std::size_t sharp_edges = 0;   ///< input edges held as sharp features
};

} // namespace zipit
