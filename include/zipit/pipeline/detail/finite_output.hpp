#pragma once
// Valid options never make a stage produce a non-finite number; if one does, that is a bug in
// the stage, reported as such (std::logic_error naming the stage: the CLI's "internal error",
// exit 1) rather than as bad input further down the line.
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::detail {

/// Throws std::logic_error "<stage>: <what> is not finite" when the output `stage` just wrote
/// into `result` holds a NaN or an infinity.
void check_finite_output(PipelineStage stage, const PipelineResult& result);

} // namespace zipit::detail
