#include "zipit/pipeline/detail/finite_output.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace zipit::detail {

namespace {

[[noreturn]] void not_finite(PipelineStage stage, const std::string& what) {
  throw std::logic_error(std::string(stage_name(stage)) + ": " + what + " is not finite");
}

void check_param(const Parameterization& param) {
  if (!param.X.allFinite()) not_finite(PipelineStage::param, "a uv coordinate");
  for (std::size_t c = 0; c < param.cylinders.size(); ++c) {
    if (!std::isfinite(param.cylinders[c].width) || !std::isfinite(param.cylinders[c].height)) {
      not_finite(PipelineStage::param, "the width or height of cylinder " + std::to_string(c));
    }
  }
}

void check_spiral(const Spiral& spiral) {
  for (std::size_t i = 0; i < spiral.points.size(); ++i) {
    if (!spiral.points[i].position.allFinite() || !spiral.points[i].uv.allFinite()) {
      not_finite(PipelineStage::spiral, "curve point " + std::to_string(i));
    }
  }
  if (!std::isfinite(spiral.length)) not_finite(PipelineStage::spiral, "the curve length");
}

void check_ribbon(const Ribbon& ribbon) {
  for (Vertex v : ribbon.mesh().vertices()) {
    if (!ribbon.position(v).allFinite()) not_finite(PipelineStage::ribbon, "ribbon vertex " + std::to_string(v.idx()));
  }
}

void check_layout(const Layout& layout) {
  for (std::size_t p = 0; p < layout.pieces.size(); ++p) {
    for (Vertex v : layout.pieces[p].mesh().vertices()) {
      if (!layout.pieces[p].position(v).allFinite()) {
        not_finite(PipelineStage::unfold, "a flat position of piece " + std::to_string(p));
      }
    }
  }
}

void check_plan(const CutPlan& plan) {
  for (std::size_t s = 0; s < plan.sheets.size(); ++s) {
    for (const auto* paths : {&plan.sheets[s].cut, &plan.sheets[s].marks}) {
      for (const PlanPath& path : *paths) {
        for (const Eigen::Vector2d& x : path.points) {
          if (!x.allFinite()) not_finite(PipelineStage::plan, "a point on sheet " + std::to_string(s + 1));
        }
      }
    }
  }
}

} // namespace

void check_finite_output(PipelineStage stage, const PipelineResult& r) {
  switch (stage) {
  case PipelineStage::decompose: return; // labels and topology only
  case PipelineStage::param: return check_param(r.param);
  case PipelineStage::spiral: return check_spiral(r.spiral);
  case PipelineStage::ribbon: return check_ribbon(r.ribbon);
  case PipelineStage::unfold: return check_layout(r.layout);
  case PipelineStage::plan: return check_plan(r.plan);
  }
}

} // namespace zipit::detail
