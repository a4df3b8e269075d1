#pragma once
// Curve cuts (the paper's kitten, section 3.1): a surface opened along closed edge cycles.
//
// A cut duplicates the vertices of its cycle, so the surface gets two new boundary loops along
// the same edges; no face is removed and every face keeps its index, so per-face labels stay
// valid on the cut surface. On the finished model a cut is a seam closed by a second zipper or
// hook-and-loop tape. find_handle_cuts() picks one short cut per handle of a surface of genus g:
// the shortest non-contractible cycle (CGAL's Curves_on_surface_topology), g times, each on the
// surface cut by the ones before.
#include <cstddef>
#include <string>
#include <vector>

#include "zipit/decompose/labels.hpp"
#include "zipit/mesh/mesh.hpp"

namespace zipit {

/// A closed cycle of mesh edges: vertices[i] -> vertices[i + 1] and the last back to the first
/// are edges of the mesh; no vertex repeats.
struct EdgeCut {
  std::vector<Vertex> vertices;
  double length = 0;  ///< sum of its edge lengths, in mesh units
  std::string origin; ///< where it came from, for messages ("cut 1", "labels file 'x', line 9")
};

/// A surface cut open along edge cycles.
struct CutSurface {
  /// The cut surface: the input's faces in the input's order; vertex i < input vertex count is
  /// input vertex i, the copies made by the cuts follow.
  Mesh mesh;
  std::vector<EdgeCut> cuts;        ///< the cuts, in the input's vertex indices
  std::vector<Vertex> input_vertex; ///< per vertex of `mesh`: the input vertex it stands for
};

/// Cuts `mesh` open along every cut. Throws zipit::Error naming the cut (its origin) for a cycle
/// of fewer than 3 vertices, a vertex index out of range, two consecutive vertices not joined by
/// an edge ("not on a mesh edge"), a repeated vertex, a vertex on the mesh's border or on another
/// cut (the cut surface would touch itself there), and for a mesh with removed elements.
CutSurface cut_along(const Mesh& mesh, const std::vector<EdgeCut>& cuts);

/// Edge cuts from vertex indices (e.g. read from a labels file): each entry's `vertices` are
/// checked and its length measured as cut_along() does, without cutting.
EdgeCut make_edge_cut(const Mesh& mesh, const std::vector<long long>& vertex_indices, const std::string& origin);

/// make_edge_cut() for every `cut` line of a labels file, named by its file and line.
std::vector<EdgeCut> make_edge_cuts(const Mesh& mesh, const std::vector<LabelsCut>& cuts);

/// Each cut's vertex indices, as write_labels() takes them.
std::vector<std::vector<std::size_t>> cut_vertex_indices(const std::vector<EdgeCut>& cuts);

struct HandleCutOptions {
  /// Meshes with more vertices search for the shortest cycle through this many base vertices
  /// (spread by farthest-point sampling) instead of through every vertex, which is quadratic.
  std::size_t exhaustive_vertices = 6000;
  std::size_t base_points = 96;
};

/// One cut per handle of a connected surface of genus g (none for genus 0): each a shortest
/// non-contractible, non-separating edge cycle, off the border and off the cuts before it, so
/// that cut_along(mesh, cuts) is connected, of genus 0, with 2 g more boundary loops. Throws
/// zipit::Error for several components and when a handle cannot be cut that way (the message
/// says to cut it with a labels file).
std::vector<EdgeCut> find_handle_cuts(const Mesh& mesh, const HandleCutOptions& options = {});

/// cut_along(mesh, find_handle_cuts(mesh, options)).
CutSurface cut_handles(const Mesh& mesh, const HandleCutOptions& options = {});

} // namespace zipit
