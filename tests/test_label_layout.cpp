#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include "zipit/decompose/labels.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/pipeline/pipeline.hpp"
#include "zipit/plan/label_layout.hpp"
#include "zipit/plan/sewability.hpp"
#include "zipit/plan/sheet_furniture.hpp"

using namespace zipit;
using Eigen::Vector2d;

namespace {

// The bundled T as `zipit make` runs it by default (data/t_shape.off with its labels).
const PipelineResult& t_run() {
  static const PipelineResult run = [] {
    const std::string data = std::string(ZIPIT_SOURCE_DIR) + "/data/";
    const Mesh mesh = read_mesh(data + "t_shape.off").mesh;
    PipelineOptions o;
    o.labels = read_labels(data + "t_shape.labels", mesh.number_of_faces());
    o.plan.model = "t_shape";
    return run_pipeline(mesh, o);
  }();
  return run;
}

PlanPath square(double x, double y, double side) {
  return {{{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}}, true};
}

} // namespace

TEST_CASE("label layout: boxes overlap when they share area, and meet the segments through them", "[labels]") {
  const PlanText a{{10, 10}, 4, 0, "12"}, b{{10, 16}, 4, 0, "12"}, c{{10, 10}, 4, 90, "START"};
  CHECK_FALSE(boxes_overlap(label_box(a), label_box(b))); // a line apart
  CHECK(boxes_overlap(label_box(a), label_box(c)));       // crossing at the same centre
  const auto box = label_box(a);
  CHECK(box_meets_segment(box, {0, 10}, {20, 10}));   // through it
  CHECK(box_meets_segment(box, {9.9, 9.9}, {10.1, 10.1})); // inside it
  CHECK_FALSE(box_meets_segment(box, {0, 20}, {20, 20}));
  // A rotated label's box is turned with it: long along its direction.
  const auto turned = label_box(PlanText{{0, 0}, 2, 90, "ABCDEFGH"});
  CHECK(std::abs(turned[2].y() - turned[0].y()) > 4 * std::abs(turned[2].x() - turned[0].x()));
}

TEST_CASE("label layout: a label takes its first free candidate and is dropped when none is", "[labels]") {
  PlanSheet sheet;
  sheet.cut.push_back(square(0, 0, 50));
  LabelRequest crossing{{PlanText{{50, 25}, 4, 0, "7"}, PlanText{{25, 25}, 4, 0, "7"}}};
  LabelRequest same_place{{PlanText{{25, 25}, 4, 0, "8"}}};
  LabelRequest outside_sheet{{PlanText{{-10, 25}, 4, 0, "9"}}};
  CHECK(place_labels(sheet, {crossing, same_place, outside_sheet}) == 2);
  REQUIRE(sheet.labels.size() == 1);
  CHECK(sheet.labels[0].position == Vector2d(25, 25)); // the second candidate: the first is on the cut
  const LabelCollisions none = count_label_collisions(sheet);
  CHECK(none.label_label == 0);
  CHECK(none.label_cut == 0);
  sheet.labels.push_back({{50, 10}, 4, 0, "X"}); // on the cut line
  sheet.labels.push_back({{25, 25}, 4, 0, "Y"}); // over "7"
  const LabelCollisions two = count_label_collisions(sheet);
  CHECK(two.label_label == 1);
  CHECK(two.label_cut == 1);
}

TEST_CASE("label layout: on every sheet of the T no label meets another, a cut line or a mark", "[labels][plan]") {
  const PipelineResult& run = t_run();
  REQUIRE(!run.plan.sheets.empty());
  std::size_t labels = 0;
  for (std::size_t k = 0; k < run.plan.sheets.size(); ++k) {
    INFO("sheet " << k + 1);
    const PlanSheet& sheet = run.plan.sheets[k];
    const LabelCollisions c = count_label_collisions(sheet);
    CHECK(c.label_label == 0);
    CHECK(c.label_cut == 0);
    // Engraved lines too: no tick, scale bar or sewing line runs through a word.
    int on_marks = 0;
    for (const PlanText& t : sheet.labels) {
      const auto box = label_box(t);
      for (const PlanPath& m : sheet.marks) {
        for (std::size_t i = 0; i + 1 < m.points.size(); ++i) on_marks += box_meets_segment(box, m.points[i], m.points[i + 1]);
      }
    }
    CHECK(on_marks == 0);
    labels += sheet.labels.size();
  }
  CHECK(labels > 20);
  // Both ends of the zipper on both of its sides, every piece numbered.
  std::multiset<std::string> words;
  for (const PlanSheet& s : run.plan.sheets) {
    for (const PlanText& t : s.labels) words.insert(t.text);
  }
  for (const char* end : {"START A", "START B", "END A", "END B"}) CHECK(words.count(end) == 1);
  for (std::size_t p = 1; p <= run.layout.pieces.size(); ++p) CHECK(words.count("P" + std::to_string(p)) == 1);
  CHECK(words.count("tape A") >= 1);
  CHECK(words.count("tape B") >= 1);
  CHECK(run.plan.furniture_missing == 0);
}

TEST_CASE("label layout: each sheet of the T has its title and a scale bar 100 mm long in the SVG", "[labels][plan]") {
  const PipelineResult& run = t_run();
  const int n = int(run.plan.sheets.size());
  for (int k = 0; k < n; ++k) {
    INFO("sheet " << k + 1);
    const PlanSheet& sheet = run.plan.sheets[std::size_t(k)];
    REQUIRE(sheet.title >= 0);
    REQUIRE(sheet.scale_bar >= 0);
    const std::string title = sheet.labels[std::size_t(sheet.title)].text;
    CHECK(title == "t_shape - sheet " + std::to_string(k + 1) + " of " + std::to_string(n) + " - bed 600 x 400 mm");
    std::ostringstream out;
    write_sheet_svg(out, sheet);
    const std::string svg = out.str();
    CHECK(svg.find("<text id=\"title\"") != std::string::npos);
    CHECK(svg.find(">" + title + "</text>") != std::string::npos);
    std::smatch m;
    const std::regex bar("<path id=\"scale-bar\" d=\"M([-0-9.]+) ([-0-9.]+) L([-0-9.]+) ([-0-9.]+)\"/>");
    REQUIRE(std::regex_search(svg, m, bar));
    const double dx = std::stod(m[3]) - std::stod(m[1]), dy = std::stod(m[4]) - std::stod(m[2]);
    CHECK(std::hypot(dx, dy) == Approx(100).margin(1e-3)); // SVG user units are mm (viewBox = size)
    CHECK(svg.find("viewBox=\"0 0 600 400\"") != std::string::npos);
    CHECK(svg.find(">100 mm</text>") != std::string::npos);
    CHECK(svg.find("red: cut through") != std::string::npos); // the legend
  }
}

TEST_CASE("sewability: every violation's position lies on its piece's cut outline, on its sheet", "[sewability]") {
  // A bound no turn meets, so every zipper and open edge reports its tightest turns: the report's
  // positions must be where the plan cuts (sheet mm, y up), not in some other frame.
  const PipelineResult& run = t_run();
  SewabilityBounds strict;
  strict.min_turn_radius = 1e4;
  const Sewability s = check_sewability(run.ribbon, run.layout, run.width_mm, strict);
  REQUIRE(s.violations.size() >= run.layout.pieces.size());
  for (const SewabilityViolation& v : s.violations) {
    REQUIRE(v.sheet >= 1);
    REQUIRE(v.sheet <= int(run.plan.sheets.size()));
    double nearest = 1e300;
    for (const PlanPath& path : run.plan.sheets[std::size_t(v.sheet - 1)].cut) {
      for (std::size_t i = 0; i < path.points.size(); ++i) {
        const Vector2d& a = path.points[i];
        const Vector2d& b = path.points[(i + 1) % path.points.size()];
        const double t = std::clamp((v.position - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
        nearest = std::min(nearest, (a + t * (b - a) - v.position).norm());
      }
    }
    INFO(v.kind << " on P" << v.piece << ", sheet " << v.sheet << " at (" << v.position.transpose() << ")");
    CHECK(nearest < 0.1);
  }
}
