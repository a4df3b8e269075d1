#pragma once
// `zipit make`'s viewer.html: the interactive page (zipit/plan/viewer_page.hpp) of this run.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "options.hpp"
#include "staged_output.hpp"
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::cli {

/// Writes viewer.html into `out` (unless --no-viewer), adds it to `written` and returns the
/// report's "viewer" section: {"file", "bytes", "pieces", "ghost_faces", "seconds"}, or null when
/// skipped. `up` is the axis this run chose (given or detected), the same as preview.svg's.
nlohmann::json write_viewer_file(StagedOutputDir& out, const MakeArgs& args, const PipelineResult& run,
                                 const Eigen::Vector3d& up,
                                 const std::vector<std::vector<Eigen::Vector3d>>& handle_cuts,
                                 std::vector<std::string>& written);

} // namespace zipit::cli
