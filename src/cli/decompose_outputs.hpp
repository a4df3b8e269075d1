#pragma once
// The files `zipit decompose -o NAME` writes, named so they cannot collide with the mesh: the
// labels file NAME.labels and its pictures NAME.labels.svg and NAME.labels.ply (the old scheme,
// NAME.svg / NAME.ply beside NAME.labels, wrote mushroom.ply over the input mushroom.ply).
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "zipit/mesh/error.hpp"

namespace zipit::cli {

struct DecompositionOutputs {
  std::filesystem::path labels, svg, ply;
};

/// NAME.labels, NAME.labels.svg, NAME.labels.ply; a NAME that already ends in ".labels" is the
/// labels file itself (`-o mushroom.labels` and `-o mushroom` write the same files).
inline DecompositionOutputs decomposition_outputs(const std::filesystem::path& name) {
  DecompositionOutputs out;
  out.labels = name;
  if (name.extension() != ".labels") out.labels += ".labels";
  out.svg = out.labels;
  out.svg += ".svg";
  out.ply = out.labels;
  out.ply += ".ply";
  return out;
}

/// Where `decompose --auto` without -o writes: beside the mesh, STEM.labels, else STEM-2.labels,
/// STEM-3.labels, ...: the first name none of whose three files exists yet, so nothing is replaced.
inline std::filesystem::path free_decomposition_name(const std::filesystem::path& mesh) {
  const std::filesystem::path folder = mesh.parent_path();
  const std::string stem = mesh.stem().string();
  for (int k = 1;; ++k) {
    const std::filesystem::path name = folder / (stem + (k == 1 ? "" : "-" + std::to_string(k)) + ".labels");
    const DecompositionOutputs files = decomposition_outputs(name);
    std::error_code ec;
    const bool taken = std::filesystem::exists(std::filesystem::symlink_status(files.labels, ec)) ||
                       std::filesystem::exists(std::filesystem::symlink_status(files.svg, ec)) ||
                       std::filesystem::exists(std::filesystem::symlink_status(files.ply, ec));
    if (!taken) return name;
  }
}

/// Throws zipit::Error when `output` is the same file as one of `inputs` (fs::equivalent, so
/// links and other spellings of the path count): nothing zipit writes may replace its input.
inline void refuse_to_replace_inputs(const std::filesystem::path& output,
                                     const std::vector<std::filesystem::path>& inputs) {
  for (const std::filesystem::path& input : inputs) {
    std::error_code ec;
    if (!input.empty() && std::filesystem::equivalent(output, input, ec)) {
      throw Error("decompose: writing '" + output.string() + "' would replace the input '" + input.string() +
                  "'; choose another -o");
    }
  }
}

} // namespace zipit::cli
