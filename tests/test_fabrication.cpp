#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "option_checks.hpp"
#include "ribbon_support.hpp"
#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/plan/fabrication.hpp"

using namespace zipit;

namespace {

using test::straight_strip;

std::size_t lines_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

TEST_CASE("fabrication: bad plan options are named by their field", "[fabrication]") {
  test::check_rejected<PlanOptions>({
      {[](PlanOptions& o) { o.marker_spacing = 0; }, "plan.marker_spacing"},
      {[](PlanOptions& o) { o.seam_allowance = -1; }, "plan.seam_allowance"},
      {[](PlanOptions& o) { o.tick_mm = std::nan(""); }, "plan.tick_mm"},
      {[](PlanOptions& o) { o.text_mm = -4; }, "plan.text_mm"},
  });
}

TEST_CASE("fabrication: markers every marker_spacing mm on both sides, and the spacing in the plan",
          "[fabrication]") {
  const Ribbon ribbon = straight_strip();
  const Layout layout = unfold(ribbon);
  REQUIRE(layout.pieces.size() == 1);
  PlanOptions o;
  o.marker_spacing = 40;
  const CutPlan plan = make_cut_plan(ribbon, layout, o);
  CHECK(plan.zipper_length == 300);
  CHECK(plan.marker_spacing == 40);
  CHECK(plan.markers == 2 * 7 + 4); // 40 .. 280 on both sides, START and END on both
  REQUIRE(plan.sheets.size() == 1);
  REQUIRE(plan.sheets[0].cut.size() == 1);
  CHECK(plan.sheets[0].cut[0].points.size() == ribbon.mesh().number_of_vertices());
}

TEST_CASE("fabrication: the OBJ files list the ribbon's and the pieces' vertices and faces", "[fabrication]") {
  const Ribbon ribbon = straight_strip();
  UnfoldOptions bed;
  bed.bed_width = bed.bed_height = 200; // the 300 mm strip fits no rotation: two pieces at least
  const Layout layout = unfold(ribbon, bed);
  REQUIRE(layout.pieces.size() > 1);
  test::ScratchDir dir;
  write_ribbon_obj(dir / "ribbon.obj", ribbon);
  write_flat_obj(dir / "flat.obj", layout);
  const std::string curved = read(dir / "ribbon.obj"), flat = read(dir / "flat.obj");
  CHECK(lines_starting(curved, "v ") == ribbon.mesh().number_of_vertices());
  CHECK(lines_starting(curved, "f ") == ribbon.mesh().number_of_faces());
  CHECK(curved.find("\nf 1 2 ") != std::string::npos); // corners in their order, from 1
  std::size_t vertices = 0, faces = 0;
  for (const FlatPiece& p : layout.pieces) vertices += p.mesh().number_of_vertices(), faces += p.mesh().number_of_faces();
  CHECK(lines_starting(flat, "o piece_") == layout.pieces.size());
  CHECK(lines_starting(flat, "v ") == vertices);
  CHECK(lines_starting(flat, "f ") == faces);
  CHECK(faces == ribbon.mesh().number_of_faces());
}
