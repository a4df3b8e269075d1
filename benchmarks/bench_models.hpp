#pragma once
// The models the plan figures are quoted on (the T with its labels, CGAL's demo meshes with
// --auto K), loaded the same way by every benchmark that runs the whole pipeline.
#include <filesystem>
#include <iostream>
#include <string>

#include "zipit/zipit.hpp"

namespace zipit::bench {

struct BenchModel {
  std::string name; ///< "t_shape", or a CGAL demo mesh's file name without ".off"
  int auto_k;       ///< 0: the T with its own labels
};

/// Fills `mesh` and the decomposition part of `options` for `model`. Returns false, with a note
/// on stderr naming `program`, when the model's file is not in `mesh_dir`.
inline bool load_bench_model(const BenchModel& model, const std::filesystem::path& mesh_dir, const char* program,
                             Mesh& mesh, PipelineOptions& options) {
  if (model.auto_k == 0) {
    TShape tee = make_t_shape();
    mesh = tee.mesh;
    options.labels = tee.labels;
    return true;
  }
  const std::filesystem::path file = mesh_dir / (model.name + ".off");
  if (!std::filesystem::exists(file)) {
    std::cerr << program << ": " << file << " missing, skipped (scripts/fetch-test-data.sh)\n";
    return false;
  }
  mesh = read_mesh(file).mesh;
  options.auto_k = model.auto_k;
  return true;
}

} // namespace zipit::bench
