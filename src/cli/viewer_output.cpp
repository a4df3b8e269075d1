#include "viewer_output.hpp"

#include <chrono>
#include <filesystem>

#include "zipit/plan/viewer_page.hpp"

namespace zipit::cli {

nlohmann::json write_viewer_file(StagedOutputDir& out, const MakeArgs& a, const PipelineResult& run,
                                 const Eigen::Vector3d& up,
                                 const std::vector<std::vector<Eigen::Vector3d>>& handle_cuts,
                                 std::vector<std::string>& written) {
  if (a.no_viewer) return nullptr;
  const auto start = std::chrono::steady_clock::now();
  ViewerInput in = viewer_input(run.ribbon, run.layout, run.plan);
  set_viewer_ghost(in, run.mesh);
  in.handle_cuts = handle_cuts;
  set_viewer_holes(in, run.mesh, run.decomposition.face_cylinder, handle_cuts);
  in.up = up;
  in.title = std::filesystem::path(a.mesh).filename().string();
  const std::filesystem::path path = out.file("viewer.html");
  write_viewer_html(path, in);
  written.push_back("viewer.html");
  return {{"file", "viewer.html"},
          {"bytes", std::filesystem::file_size(path)},
          {"pieces", in.pieces.size()},
          {"ghost_faces", in.ghost_F.rows()},
          {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
}

} // namespace zipit::cli
