#pragma once
// Turning a polygon soup (points + index lists) into a validated zipit::Mesh.
//
// Every reader and adapter goes through build_mesh(), so all of them refuse the same bad
// input with the same messages: the message names the problem and the offending element
// (vertex/face indices are 0-based, in input order).
#include <cstddef>
#include <string>
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

/// Input as it comes from a file: positions and polygons (any size >= 3) indexing them.
struct PolygonSoup {
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  /// What the reader skipped (e.g. an OBJ file's `l` elements); build_mesh() passes it on as notes.
  std::vector<std::string> notes;
};

struct MeshCheckOptions {
  /// A triangle whose area is below this fraction of (bounding-box diagonal)^2 is refused as
  /// degenerate (exactly collinear corners are always refused).
  double degenerate_area_tolerance = 1e-14;
  /// zipit's pipeline needs one connected surface; set to accept several (e.g. to inspect them).
  bool allow_several_components = false;
};

/// What build_mesh() changed on the way, for the user to see (nothing is changed silently).
struct BuildReport {
  std::size_t triangulated_polygons = 0;   ///< polygons with more than 3 corners split into triangles
  std::size_t reoriented_faces = 0;        ///< faces flipped to make the orientation consistent
  std::size_t dropped_unused_vertices = 0; ///< points no face refers to
  std::vector<std::string> notes;          ///< one human-readable line per change above
};

struct BuiltMesh {
  Mesh mesh;
  BuildReport report;
};

/// Validates `soup` and builds a triangle mesh from it. Throws zipit::Error naming the problem for:
/// an empty soup, non-finite coordinates, coordinates beyond 1e30 in size or a mesh less than
/// 1e-30 across (where areas overflow or vanish), polygons with fewer than 3 corners, indices out of range,
/// repeated corners, duplicate faces, non-manifold edges and vertices, non-orientable surfaces,
/// degenerate (zero-area) triangles and, unless allowed, several connected components.
/// Non-triangles are triangulated and inconsistent orientations fixed; both are reported.
BuiltMesh build_mesh(PolygonSoup soup, const MeshCheckOptions& options = {});

} // namespace zipit
