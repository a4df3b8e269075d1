#pragma once
// `zipit make`'s files for the person who sews: plans.pdf, sewing.svg and tape.svg.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "options.hpp"
#include "staged_output.hpp"
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::cli {

/// Whether this zipit can write plans.pdf (it was built with cairo).
bool can_write_pdf();

/// Checks --paper before the work: throws zipit::Error naming it when it is not a4 or letter,
/// or when this zipit was built without cairo.
void check_paper(const std::string& paper);

/// Writes sewing.svg, tape.svg and (with cairo) plans.pdf into `out`, adds their names to
/// `written` and returns the report's "sewing", "tape" and "pdf" sections as one object.
nlohmann::json write_maker_files(StagedOutputDir& out, const MakeArgs& args, const PipelineResult& run,
                                 std::vector<std::string>& written);

} // namespace zipit::cli
