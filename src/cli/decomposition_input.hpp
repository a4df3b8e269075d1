#pragma once
// The decomposition the `decompose`, `param` and `make` commands share: `--labels FILE` (with
// its `cut` lines) or `--auto [K]` (handles cut, K from the shape when not given).
#include <string>

#include "zipit/decompose/surface_decomposition.hpp"
#include "zipit/pipeline/budget.hpp"

namespace zipit::cli {

/// `k` as the command line gives it: -1 for `--auto` without K, K > 0, or 0 for `--labels`.
inline SurfaceDecomposition decompose_input(const Mesh& mesh, int k, const std::string& labels_path) {
  if (k == 0) {
    const LabelsFile file = read_labels_file(labels_path, mesh.number_of_faces());
    return decompose_surface(mesh, file.labels, make_edge_cuts(mesh, file.cuts));
  }
  if (k > 0) check_auto_k(mesh, k, WorkLimits{});
  AutoSurfaceOptions options;
  options.k = k > 0 ? k : 0;
  options.max_k = max_auto_k(mesh, WorkLimits{});
  return auto_decompose_surface(mesh, options);
}

/// "--auto 3", "--auto" or "--labels FILE", for comments and messages.
inline std::string decomposition_args(int k, const std::string& labels_path) {
  return k > 0 ? " --auto " + std::to_string(k) : k < 0 ? " --auto" : " --labels " + labels_path;
}

} // namespace zipit::cli
