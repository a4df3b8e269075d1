#include "zipit/decompose/surface_decomposition.hpp"

#include <algorithm>
#include <cstdio>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/topology.hpp"

namespace zipit {
namespace {

std::string millimetres(double length) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", length);
  return buf;
}

// One note per cut: where the cut surface is closed again by a second zipper or tape.
void note_cuts(const CutSurface& s, std::vector<std::string>& notes) {
  for (const EdgeCut& c : s.cuts) {
    notes.push_back(c.origin + ": " + std::to_string(c.vertices.size()) + " edges, " + millimetres(c.length) +
                    " long; close it with a second zipper or hook-and-loop tape");
  }
}

} // namespace

SurfaceDecomposition decompose_surface(const Mesh& mesh, const FaceLabels& labels, const std::vector<EdgeCut>& cuts) {
  SurfaceDecomposition s;
  s.surface = cut_along(mesh, cuts);
  s.labels = labels;
  s.decomposition = decompose(s.surface.mesh, labels);
  s.k = int(s.decomposition.cylinders.size());
  note_cuts(s.surface, s.notes);
  return s;
}

SurfaceDecomposition auto_decompose_surface(const Mesh& mesh, const AutoSurfaceOptions& options) {
  if (options.k < 0) throw Error("auto decomposition: k must be 0 (pick from the shape) or positive");
  SurfaceDecomposition s;
  s.surface = cut_handles(mesh, options.handles);
  note_cuts(s.surface, s.notes);
  const Mesh& surface = s.surface.mesh;
  const int boundaries = int(boundary_loops(surface).size());
  int k = options.k;
  if (k == 0) {
    const ShapeExtremities e = shape_extremities(surface, options.extremities);
    const int by_faces = std::max(1, int(surface.number_of_faces() / 50));
    k = std::max(boundaries, std::min({e.cylinders(), options.max_k, by_faces}));
    s.notes.push_back("k = " + std::to_string(k) + " cylinders from the shape: " + std::to_string(e.boundaries) +
                      " open boundaries and " + std::to_string(e.tips) + " tips");
  } else if (k < boundaries && !(k == 1 && boundaries == 2)) {
    s.notes.push_back("k raised from " + std::to_string(k) + " to " + std::to_string(boundaries) + ": each of the " +
                      std::to_string(boundaries) + " open boundaries needs its own cylinder");
    k = boundaries;
  }
  AutoDecomposeOptions decompose_options = options.decompose;
  decompose_options.tips = options.extremities; // the tips counted get the holes first
  AutoDecomposition a;
  const int wanted = k;
  for (;;) {
    try {
      a = auto_decompose(surface, k, decompose_options);
      break;
    } catch (const Error&) {
      // K from the shape is an estimate: where its cells cannot be repaired into cylinders (a
      // cell ringed by the small cells of many nearby tips), the last tip picked (the nearest
      // to the other holes) goes without a hole of its own, one at a time, at most two (each try
      // is a whole decomposition).
      if (options.k != 0 || k <= std::max(1, boundaries) || wanted - k >= 2) throw;
      --k;
    }
  }
  if (k < wanted) {
    s.notes.push_back("the cells of k = " + std::to_string(wanted) + " could not be repaired into cylinders; used k = " +
                      std::to_string(k));
  }
  s.labels = std::move(a.labels);
  s.decomposition = std::move(a.decomposition);
  s.k = k;
  return s;
}

} // namespace zipit
