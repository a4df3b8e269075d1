#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "ribbon_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/plan/fabrication.hpp"
#include "zipit/plan/sewing_guide.hpp"

using namespace zipit;

namespace {

using test::straight_strip;

Layout narrow_bed_layout(const Ribbon& ribbon) {
  UnfoldOptions bed;
  bed.bed_width = 90;
  bed.bed_height = 60;
  return unfold(ribbon, bed);
}

// The spans of one side over all steps, in zipper order.
std::vector<ZipperSpan> side_spans(const SewingGuide& g, bool left) {
  std::vector<ZipperSpan> all;
  for (const SewingStep& s : g.steps) {
    for (const ZipperSpan& z : left ? s.left : s.right) all.push_back(z);
  }
  std::sort(all.begin(), all.end(), [](const ZipperSpan& a, const ZipperSpan& b) { return a.from_mm < b.from_mm; });
  return all;
}

} // namespace

TEST_CASE("sewing guide: each side's spans tile the zipper and number its markers once, as the plan does",
          "[plan][sewing]") {
  const Ribbon ribbon = straight_strip();
  const Layout layout = narrow_bed_layout(ribbon);
  REQUIRE(layout.pieces.size() >= 3);
  const double spacing = 40;
  const SewingGuide g = make_sewing_guide(ribbon, layout, spacing);
  CHECK(g.steps.size() == layout.pieces.size());
  CHECK(g.zipper_length == 300);
  CHECK(g.last_marker == 7);
  PlanOptions po;
  po.marker_spacing = spacing;
  const CutPlan plan = make_cut_plan(ribbon, layout, po);
  int numbered = 0;
  for (bool left : {true, false}) {
    INFO((left ? "left" : "right") << " side");
    const std::vector<ZipperSpan> spans = side_spans(g, left);
    REQUIRE(!spans.empty());
    CHECK(spans.front().from_mm == 0);
    CHECK(spans.back().to_mm == 300);
    int next_marker = 1;
    for (std::size_t i = 0; i < spans.size(); ++i) {
      if (i > 0) CHECK(spans[i].from_mm == Approx(spans[i - 1].to_mm).margin(1e-9)); // no gap, no overlap
      CHECK(spans[i].first_marker == next_marker);
      for (int k = spans[i].first_marker; k <= spans[i].last_marker; ++k) {
        CHECK(k * spacing > spans[i].from_mm);
        CHECK(k * spacing <= spans[i].to_mm);
      }
      next_marker = std::max(next_marker, spans[i].last_marker + 1);
      numbered += std::max(0, spans[i].last_marker - spans[i].first_marker + 1);
    }
    CHECK(next_marker == g.last_marker + 1);
  }
  // The plan's numbered markers, and its START and END ticks: one per tape at each end, or one
  // where both tapes meet in a tip.
  CHECK(plan.markers >= numbered + 2);
  CHECK(plan.markers <= numbered + 4);
}

TEST_CASE("sewing guide: steps in zipper order, every cut joins its two pieces both ways", "[plan][sewing]") {
  const Ribbon ribbon = straight_strip();
  const Layout layout = narrow_bed_layout(ribbon);
  const SewingGuide g = make_sewing_guide(ribbon, layout, 50);
  std::set<int> pieces;
  double previous = -1;
  int starts = 0, ends = 0;
  std::map<int, std::vector<std::pair<int, int>>> by_cut; // cut -> (piece, other)
  for (const SewingStep& s : g.steps) {
    pieces.insert(s.piece);
    REQUIRE(!s.left.empty());
    CHECK(s.left.front().from_mm >= previous);
    previous = s.left.front().from_mm;
    CHECK(s.sheet == layout.pieces[std::size_t(s.piece - 1)].sheet + 1);
    starts += s.start;
    ends += s.end;
    for (const SewingJoin& j : s.joins) by_cut[j.cut].push_back({s.piece, j.piece});
  }
  CHECK(int(pieces.size()) == int(layout.pieces.size())); // each piece once
  CHECK(starts == 1);
  CHECK(ends == 1);
  CHECK(by_cut.size() == layout.cuts.size());
  for (const auto& [cut, ends_of_cut] : by_cut) {
    INFO("C" << cut);
    REQUIRE(ends_of_cut.size() == 2);
    CHECK(ends_of_cut[0].first == ends_of_cut[1].second);
    CHECK(ends_of_cut[0].second == ends_of_cut[1].first);
    const PieceCut& c = layout.cuts[std::size_t(cut - 1)];
    CHECK(std::set<int>{c.piece_a + 1, c.piece_b + 1} == std::set<int>{ends_of_cut[0].first, ends_of_cut[0].second});
  }
}

TEST_CASE("sewing guide: pages hold every step once, inside the page, and break when full", "[plan][sewing]") {
  const Ribbon ribbon = straight_strip();
  const Layout layout = narrow_bed_layout(ribbon);
  const SewingGuide g = make_sewing_guide(ribbon, layout, 50);
  const std::vector<PlanSheet> tall = sewing_guide_pages(g, "strip", 210, 0);
  const std::vector<PlanSheet> short_pages = sewing_guide_pages(g, "strip", 210, 80);
  CHECK(tall.size() == 1);
  CHECK(short_pages.size() > 1);
  for (const auto* pages : {&tall, &short_pages}) {
    std::map<std::string, int> piece_cells;
    for (const PlanSheet& p : *pages) {
      CHECK_NOTHROW(validate(p));
      for (const PlanText& t : p.labels) {
        INFO(t.text);
        CHECK(t.position.x() - 0.4 * t.height_mm * double(t.text.size()) >= 0); // estimated extent on the page
        CHECK(t.position.x() + 0.4 * t.height_mm * double(t.text.size()) <= p.width_mm);
        CHECK(t.position.y() > 0);
        CHECK(t.position.y() < p.height_mm);
        if (t.text.size() > 1 && t.text[0] == 'P' && std::all_of(t.text.begin() + 1, t.text.end(), ::isdigit)) {
          ++piece_cells[t.text];
        }
      }
    }
    CHECK(piece_cells.size() == g.steps.size());
    for (const SewingStep& s : g.steps) CHECK(piece_cells["P" + std::to_string(s.piece)] >= 1);
  }
  CHECK_THROWS_AS(sewing_guide_pages(g, "strip", 100, 0), Error);
  CHECK_THROWS_WITH(make_sewing_guide(ribbon, layout, 0), Catch::Matchers::Contains("marker_spacing"));
}

TEST_CASE("sewing guide: marker range text", "[plan][sewing]") {
  CHECK(marker_range_text({0, 120, 1, 2}) == "1-2");
  CHECK(marker_range_text({40, 60, 1, 1}) == "1");
  CHECK(marker_range_text({10, 40, 1, 0}) == "none");
}
