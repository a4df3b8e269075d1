#pragma once
// Stage 2 (paper section 3.1): a surface split into topological cylinders.
//
// Input: one label per face (-1 removes the face, 0..K-1 name the cylinders). Output: for every
// cylinder its faces, its two boundary loops (open: a boundary of the surface once removed faces
// are gone; transition: shared with other cylinders), a seam from the open loop to the other loop
// and the cylinder cut open along it (disk topology). Between cylinders: the interfaces (maximal
// shared arcs), the junction vertices where three or more cylinders meet, and the adjacency graph.
#include <cstddef>
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

enum class LoopKind { open, transition };

/// A boundary loop of one cylinder, walked with the cylinder on the left: `halfedges[i]` has its
/// face in the cylinder and goes from `vertices[i]` to `vertices[i + 1]` (cyclically).
struct CylinderLoop {
  LoopKind kind = LoopKind::open;
  std::vector<Halfedge> halfedges;
  std::vector<Vertex> vertices;
  double length = 0;
};

/// A cylinder cut open along its seam: a disk whose boundary is, in order, seam side A, the far
/// loop, seam side B (reversed), the open loop. Vertex and face indices are the cut mesh's own.
/// Inner edges joining two vertices of one loop are split at their midpoints (the loops become
/// straight lines in the parameterization, which would flatten the triangles beside such an edge);
/// the vertices so added have no input vertex.
struct CutCylinder {
  Mesh mesh;
  std::vector<Vertex> surface_vertex; ///< cut vertex index -> input vertex (null for added ones)
  std::vector<Face> surface_face;     ///< cut face index -> face of the input mesh it lies in
  std::size_t split_edges = 0;        ///< inner edges split as described above
  /// The seam's two copies, from the open loop to the far loop: `seam_a[i]` and `seam_b[i]` are
  /// the two cut vertices of seam vertex i. Side A lies to the left of the seam walked that way.
  std::vector<Vertex> seam_a, seam_b;
  /// The open loop in the cut mesh from its seam-B copy to its seam-A copy, the far loop from
  /// its seam-A copy to its seam-B copy (both included), each walked with the cylinder on the
  /// left, like CylinderLoop.
  std::vector<Vertex> open_loop, far_loop;
};

struct Cylinder {
  int label = 0;
  std::vector<Face> faces;  ///< in increasing index order
  CylinderLoop open_loop;   ///< where the spiral turns (a hole or an open end)
  CylinderLoop far_loop;    ///< the transition loop, or for a lone tube its second open loop
  /// Shortest edge path inside the cylinder from a vertex of open_loop to one of far_loop;
  /// its inner vertices lie off both loops.
  std::vector<Vertex> seam;
  double seam_length = 0;
  CutCylinder cut;
};

/// A maximal arc (or a whole loop) shared by two cylinders. `halfedges` lie on `cylinder_a`'s
/// side (their faces are in cylinder_a), in cylinder_a's loop order; `vertices` has one more
/// entry than `halfedges` unless `closed`.
struct Interface {
  int cylinder_a = 0, cylinder_b = 0; ///< cylinder_a < cylinder_b
  std::vector<Halfedge> halfedges;
  std::vector<Vertex> vertices;
  bool closed = false;
  double length = 0;
};

struct Decomposition {
  std::vector<int> face_cylinder;          ///< per face: its cylinder, or -1 when removed
  std::vector<Cylinder> cylinders;         ///< cylinder i has label i
  std::vector<Interface> interfaces;
  std::vector<std::vector<int>> adjacency; ///< per cylinder: neighbours, sorted, no repeats
  std::vector<Vertex> junctions;           ///< vertices where three or more cylinders meet, sorted
};

struct DecompositionOptions {
  /// Also build each cylinder's cut mesh (CutCylinder). Off only for quick validity checks.
  bool build_cut_meshes = true;
};

/// Builds the decomposition of `mesh` given one label per face. Throws zipit::Error naming the
/// region and what to do when a label does not describe a valid cylinder: every cylinder must be
/// one connected annulus with one open and one transition boundary, or - when it is the only
/// cylinder - a tube with two open boundaries.
Decomposition decompose(const Mesh& mesh, const std::vector<int>& labels,
                        const DecompositionOptions& options = {});

} // namespace zipit
