#pragma once
// `zipit make`'s arguments as the library's PipelineOptions: shared by the program and the
// option fuzzer, so both hand the library the same values.
#include <cstddef>
#include <filesystem>
#include <string>
#include <tuple>

#include "options.hpp"
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::cli {

// "auto", "off" or a face count -> the library's Simplify and target.
inline std::pair<Simplify, std::size_t> parse_simplify(const std::string& text) {
  if (text == "auto") return {Simplify::automatic, 0};
  if (text == "off") return {Simplify::off, 0};
  if (!text.empty() && text.size() <= 12 && text.find_first_not_of("0123456789") == std::string::npos) {
    return {Simplify::to_faces, std::size_t(std::stoull(text))};
  }
  throw Error("--simplify '" + text + "' is not auto, off or a face count");
}

/// The library's options for `zipit make`'s arguments; the values are checked by the library's
/// validate() (its messages are mapped onto the flags by flag_for_option()).
inline PipelineOptions pipeline_options(const MakeArgs& a) {
  PipelineOptions o;
  o.size_mm = a.size;
  o.width_mm = a.width;
  o.auto_k = a.auto_k;
  o.spiral.order = a.order;
  o.spiral.windings = a.windings;
  o.spiral.passing = a.passing;
  o.spiral.heights = a.heights == "surface" ? SpiralHeights::surface : SpiralHeights::parameter;
  o.param.solver = a.solver == "slim" ? ParamSolver::slim : ParamSolver::newton;
  std::tie(o.unfold.bed_width, o.unfold.bed_height) = parse_bed(a.bed);
  o.unfold.roll_width = a.roll;
  o.unfold.margin = a.margin;
  o.unfold.clearance = a.clearance;
  o.unfold.pieces = a.pieces == "packed" ? PieceGoal::packed : PieceGoal::fewest;
  o.plan.seam_allowance = a.seam_allowance;
  o.plan.model = std::filesystem::path(a.mesh).stem().string(); // the sheets' titles
  o.remesh = parse_remesh(a.remesh);
  o.fill_holes_mm = a.fill_holes;
  std::tie(o.simplify, o.simplify_faces) = parse_simplify(a.simplify);
  if (a.stop_after == "spiral") o.stop_after = PipelineStage::spiral;
  return o;
}

} // namespace zipit::cli
