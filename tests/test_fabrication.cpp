#include <catch2/catch.hpp>

#include <cmath>

#include "option_checks.hpp"
#include "zipit/plan/fabrication.hpp"

using namespace zipit;

TEST_CASE("fabrication: bad plan options are named by their field", "[fabrication]") {
  test::check_rejected<PlanOptions>({
      {[](PlanOptions& o) { o.marker_spacing = 0; }, "plan.marker_spacing"},
      {[](PlanOptions& o) { o.seam_allowance = -1; }, "plan.seam_allowance"},
      {[](PlanOptions& o) { o.tick_mm = std::nan(""); }, "plan.tick_mm"},
      {[](PlanOptions& o) { o.text_mm = -4; }, "plan.text_mm"},
  });
}
