// plans.pdf read back with poppler: page count, page sizes in points, rendered pages not blank.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "pdf_reader.hpp"
#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/pdf/plan_pdf.hpp"

using namespace zipit;
namespace pdf = zipit::test::pdf;

namespace {

// A sheet with a cut square, an engraved line and a label, so every page shows something.
PlanSheet sample_sheet(double w, double h) {
  PlanSheet s;
  s.width_mm = w;
  s.height_mm = h;
  s.cut.push_back({{{20, 20}, {w - 20, 20}, {w - 20, h - 20}, {20, h - 20}}, true});
  s.marks.push_back({{{30, 30}, {w - 30, h - 30}}, false});
  s.labels.push_back({{w / 2, h / 2}, 6, 30, "P1"});
  return s;
}

} // namespace

TEST_CASE("pdf: tiles cover the sheet with as few pages as either orientation allows", "[pdf]") {
  for (PdfPaper paper : {PdfPaper::a4, PdfPaper::letter}) {
    PlanPdfOptions o;
    o.paper = paper;
    const double short_side = paper == PdfPaper::a4 ? 210 : 215.9, long_side = paper == PdfPaper::a4 ? 297 : 279.4;
    for (auto [w, h] : {std::pair{600.0, 400.0}, {250.0, 250.0}, {100.0, 150.0}, {1200.0, 300.0}}) {
      INFO("sheet " << w << " x " << h);
      const SheetTiling t = tile_sheet(w, h, o);
      CHECK(std::min(t.page_width, t.page_height) == short_side);
      CHECK(std::max(t.page_width, t.page_height) == long_side);
      CHECK(t.window_width == t.page_width - 2 * o.margin_mm);
      CHECK(t.step_x == t.window_width - o.overlap_mm);
      // Covered, and one column or row fewer would not cover.
      CHECK((t.columns - 1) * t.step_x + t.window_width >= w);
      CHECK((t.rows - 1) * t.step_y + t.window_height >= h);
      if (t.columns > 1) CHECK((t.columns - 2) * t.step_x + t.window_width < w);
      if (t.rows > 1) CHECK((t.rows - 2) * t.step_y + t.window_height < h);
      // The other orientation needs at least as many pages.
      PlanPdfOptions turned = o;
      const double pw = t.page_height - 2 * o.margin_mm, ph = t.page_width - 2 * o.margin_mm;
      const auto along = [&](double length, double window) {
        return length <= window ? 1 : 1 + int(std::ceil((length - window) / (window - o.overlap_mm)));
      };
      CHECK(t.pages() <= along(w, pw) * along(h, ph));
    }
  }
  PlanPdfOptions sheet;
  const SheetTiling one = tile_sheet(600, 400, sheet);
  CHECK(one.pages() == 1);
  CHECK(one.page_width == 600);
  CHECK(one.page_height == 400);
  CHECK(tile_name(0, 0) == "A1");
  CHECK(tile_name(1, 2) == "B3");
  CHECK(tile_name(26, 0) == "AA1");
  CHECK_THROWS_AS(tile_sheet(0, 400, sheet), Error);
}

TEST_CASE("pdf: bad options are named by their field", "[pdf]") {
  PlanPdfOptions o;
  o.overlap_mm = 0;
  CHECK_THROWS_WITH(o.validate(), Catch::Matchers::Contains("pdf.overlap_mm"));
  o = {};
  o.margin_mm = -1;
  CHECK_THROWS_WITH(o.validate(), Catch::Matchers::Contains("pdf.margin_mm"));
  o = {};
  o.paper = PdfPaper::a4;
  o.overlap_mm = 80; // 190 mm between the margins is less than three overlaps
  CHECK_THROWS_WITH(o.validate(), Catch::Matchers::Contains("pdf.overlap_mm"));
}

TEST_CASE("pdf: sheets at 1:1 and extra pages, read back with poppler", "[pdf]") {
  if (!pdf::poppler_available()) {
    WARN("pdfinfo/pdftoppm not found (Debian poppler-utils): PDF read-back skipped");
    return;
  }
  test::ScratchDir dir;
  PlanSheet empty;
  empty.width_mm = 300;
  empty.height_mm = 200;
  const std::vector<PlanSheet> sheets{sample_sheet(600, 400), sample_sheet(500, 300), empty};
  PlanSheet guide = sample_sheet(210, 297);
  const PlanPdfSummary s = write_plan_pdf(dir / "plans.pdf", sheets, {guide});
  CHECK(s.pages == 4);
  const pdf::Info info = pdf::read_info(dir / "plans.pdf", dir);
  INFO(info.text);
  REQUIRE(info.ok);
  REQUIRE(info.pages == 4);
  const double expected[4][2] = {{600, 400}, {500, 300}, {300, 200}, {210, 297}};
  for (int p = 0; p < 4; ++p) {
    INFO("page " << p + 1);
    CHECK(info.sizes[std::size_t(p)].width_pt == Approx(pdf::pt(expected[p][0])).margin(0.01));
    CHECK(info.sizes[std::size_t(p)].height_pt == Approx(pdf::pt(expected[p][1])).margin(0.01));
  }
  // At 127 dpi a pixel is 0.2 mm: the page is the sheet at 1:1, drawn where it belongs.
  const pdf::Gray first = pdf::render(dir / "plans.pdf", 1, 127, dir);
  REQUIRE(std::abs(first.width - 3000) <= 1); // poppler rounds the pixel count up
  CHECK(std::abs(first.height - 2000) <= 1);
  CHECK(first.dark() > 1000);
  // The cut square's lower edge runs 20 mm above the sheet's bottom: dark there, white 5 mm above it.
  auto row_dark = [&](double y_mm) {
    const int y = first.height - int(std::lround(y_mm * 5));
    std::size_t n = 0;
    for (int x = 200; x < 2800; ++x) n += first.pixels[std::size_t(y) * std::size_t(first.width) + std::size_t(x)] < 200;
    return n;
  };
  CHECK(std::max(row_dark(20), row_dark(20.2)) > 2000);
  CHECK(row_dark(25) < 50);
  const pdf::Gray blank = pdf::render(dir / "plans.pdf", 3, 20, dir);
  REQUIRE(blank.width > 0);
  CHECK(blank.dark() == 0); // the empty sheet draws nothing (so the check above can fail)

  // The same plan gives the same bytes.
  write_plan_pdf(dir / "again.pdf", sheets, {guide});
  CHECK(test::read_text(dir / "plans.pdf") == test::read_text(dir / "again.pdf"));
}

TEST_CASE("pdf: --paper a4 tiles each sheet onto A4 pages, every page printed", "[pdf]") {
  if (!pdf::poppler_available()) {
    WARN("pdfinfo/pdftoppm not found (Debian poppler-utils): PDF read-back skipped");
    return;
  }
  test::ScratchDir dir;
  PlanPdfOptions o;
  o.paper = PdfPaper::a4;
  o.title = "sample";
  const std::vector<PlanSheet> sheets{sample_sheet(600, 400), sample_sheet(250, 250)};
  const PlanPdfSummary s = write_plan_pdf(dir / "tiled.pdf", sheets, {sample_sheet(210, 297)}, o);
  const int tiles = tile_sheet(600, 400, o).pages() + tile_sheet(250, 250, o).pages();
  CHECK(tiles > 2);
  CHECK(s.pages == tiles + 1);
  const pdf::Info info = pdf::read_info(dir / "tiled.pdf", dir);
  INFO(info.text);
  REQUIRE(info.ok);
  REQUIRE(info.pages == tiles + 1);
  for (int p = 0; p < info.pages; ++p) {
    INFO("page " << p + 1);
    const pdf::PageSize z = info.sizes[std::size_t(p)];
    CHECK(std::min(z.width_pt, z.height_pt) == Approx(pdf::pt(210)).margin(0.01));
    CHECK(std::max(z.width_pt, z.height_pt) == Approx(pdf::pt(297)).margin(0.01));
    const pdf::Gray g = pdf::render(dir / "tiled.pdf", p + 1, 20, dir);
    CHECK(g.dark() > 50);
  }
  CHECK_THROWS_AS(write_plan_pdf(dir / "none.pdf", {}, {}, o), Error);
  CHECK_FALSE(std::filesystem::exists(dir / "none.pdf"));
}
