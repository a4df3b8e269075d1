#pragma once
// The range of every number a user types into PipelineOptions, checked where it enters and
// without touching a mesh, so the command line, PipelineOptions::validate() and the option
// fuzzer (fuzz/fuzz_cli_options.cpp, which links only this and error.cpp) check the same ranges.
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::detail {

/// Throws zipit::OptionError naming the field: size_mm 1 to 100000; width_mm 0 or
/// limits.min_width_mm to 100000; each of spiral.windings 0 or positive and finite;
/// unfold.bed_width and bed_height up to 100000; plan.seam_allowance 0 to 10 mm;
/// simplify_faces (Simplify::to_faces) 4 to limits.max_faces. NaN is out of every range.
void check_option_ranges(const PipelineOptions& options);

} // namespace zipit::detail
