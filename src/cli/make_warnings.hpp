#pragma once
// Choices `zipit make` accepts but that make a poor model: each is one line on stderr
// ("zipit: warning: ..."), naming the option to change; the run still exits 0.
#include <string>
#include <vector>

#include "options.hpp"
#include "zipit/pipeline/pipeline.hpp"

namespace zipit::cli {

/// The thresholds, in one place so the README and the tests quote the same figures.
struct WarningBounds {
  double min_windings = 1;       ///< a cylinder the ribbon winds round fewer times hardly follows it
  double max_zipper_factor = 3;  ///< zipper this many times the default width's: that much more sewing
  double max_hausdorff_rel = 0.05; ///< zipped shape further than this fraction of the diagonal from the mesh
};

/// The warnings for a run (`whole_run`: the ribbon was built, so its distance is known).
std::vector<std::string> make_warnings(const MakeArgs& args, const PipelineResult& run, bool whole_run,
                                       const WarningBounds& bounds = {});

} // namespace zipit::cli
