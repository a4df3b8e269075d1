#pragma once
// Fewer faces for a mesh far finer than the work needs: CGAL's edge collapse
// (Surface_mesh_simplification) with cheap policies, shortest edge first, each collapsed to its
// midpoint. The costs Lindstrom-Turk computes per edge (quadrics, a small linear solve) took
// 340 s on a 5M-face sphere; edge lengths take a fraction of that (figures in the README,
// section "Limits").
#include <cstddef>
#include <string>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

struct SimplifyResult {
  std::size_t faces_before = 0, faces_after = 0;
  double seconds = 0;
  std::string note; ///< one line for the user: "simplified from N to M faces (...)"
};

/// Collapses edges of `mesh`, shortest first, until it has at most about `target_faces` faces
/// (a collapse that would fold a triangle over its neighbour or break the topology is skipped,
/// so a mesh with few collapsible edges may stay above it). The result is validated again like
/// a read mesh (build_mesh) and has contiguous indices. Does nothing when `mesh` already has at
/// most `target_faces` faces. Throws OptionError("simplify_faces") for a target below 4, and
/// zipit::Error when the simplified surface is no longer valid (naming what build_mesh found).
SimplifyResult simplify_mesh(Mesh& mesh, std::size_t target_faces);

} // namespace zipit
