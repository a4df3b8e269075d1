#include "maker_outputs.hpp"

#include <filesystem>

#include "zipit/mesh/error.hpp"
#include "zipit/plan/sewing_guide.hpp"
#include "zipit/plan/tape_strip.hpp"
#ifdef ZIPIT_HAVE_PDF
#include "zipit/pdf/plan_pdf.hpp"
#endif

namespace zipit::cli {
using nlohmann::json;

namespace {

// Pages for the guide and the strip: the paper when one is asked for, else the bed.
std::pair<double, double> page_size(const std::string& paper, const PipelineResult& run) {
  if (paper == "a4") return {210, 297};
  if (paper == "letter") return {215.9, 279.4};
  return {run.layout.sheet_width, run.layout.sheet_height};
}

// The SVG writer's default hairline is for lasers; printed pages need a visible line.
SheetSvgOptions printed_lines() {
  SheetSvgOptions o;
  o.stroke_mm = 0.3;
  return o;
}

json ranges(const std::vector<ZipperSpan>& spans) {
  json out = json::array();
  for (const ZipperSpan& s : spans) {
    out.push_back({{"from_mm", s.from_mm}, {"to_mm", s.to_mm}, {"markers", {s.first_marker, s.last_marker}}});
  }
  return out;
}

} // namespace

bool can_write_pdf() {
#ifdef ZIPIT_HAVE_PDF
  return true;
#else
  return false;
#endif
}

void check_paper(const std::string& paper) {
  if (paper.empty()) return;
  if (paper != "a4" && paper != "letter") {
    throw zipit::Error("--paper '" + paper + "' is not a paper size; give a4 or letter");
  }
  if (!can_write_pdf()) {
    throw zipit::Error("--paper: this zipit was built without cairo (Debian libcairo2-dev), so it writes no plans.pdf");
  }
}

json write_maker_files(StagedOutputDir& out, const MakeArgs& a, const PipelineResult& run,
                       std::vector<std::string>& written) {
  const std::string title = std::filesystem::path(a.mesh).filename().string();
  const auto [page_w, page_h] = page_size(a.paper, run);
  json report;

  const SewingGuide guide = make_sewing_guide(run.ribbon, run.layout, run.plan.marker_spacing);
  write_sheet_svg(out.file("sewing.svg"), sewing_guide_pages(guide, title, page_w, 0).front(), printed_lines());
  json steps = json::array();
  for (const SewingStep& s : guide.steps) {
    json joins = json::array();
    for (const SewingJoin& j : s.joins) joins.push_back({{"cut", j.cut}, {"piece", j.piece}});
    steps.push_back({{"piece", s.piece}, {"sheet", s.sheet}, {"left", ranges(s.left)}, {"right", ranges(s.right)},
                     {"joins", joins}, {"start", s.start}, {"end", s.end}});
  }
  report["sewing"] = {{"file", "sewing.svg"}, {"steps", steps}};

  TapeStripOptions tape;
  tape.zipper_length = run.plan.zipper_length;
  tape.marker_spacing = run.plan.marker_spacing;
  tape.page_width = page_w;
  tape.page_height = 0;
  write_sheet_svg(out.file("tape.svg"), tape_strip_pages(tape).front(), printed_lines());
  tape.page_height = page_h;
  const TapeStripLayout tape_layout = tape_strip_layout(tape);
  report["tape"] = {{"file", "tape.svg"},          {"length_mm", tape.zipper_length},
                    {"marker_spacing_mm", tape.marker_spacing}, {"rows", tape_layout.rows},
                    {"row_length_mm", tape_layout.row_length}};
  written.insert(written.end(), {"sewing.svg", "tape.svg"});

#ifdef ZIPIT_HAVE_PDF
  PlanPdfOptions pdf;
  pdf.paper = a.paper == "a4" ? PdfPaper::a4 : a.paper == "letter" ? PdfPaper::letter : PdfPaper::sheet;
  pdf.title = title;
  std::vector<PlanSheet> extra = sewing_guide_pages(guide, title, page_w, page_h);
  const std::size_t guide_pages = extra.size();
  const std::vector<PlanSheet> tape_pages = tape_strip_pages(tape);
  extra.insert(extra.end(), tape_pages.begin(), tape_pages.end());
  const PlanPdfSummary summary = write_plan_pdf(out.file("plans.pdf"), run.plan.sheets, extra, pdf);
  json per_sheet = json::array();
  for (const SheetTiling& t : summary.sheets) per_sheet.push_back({t.rows, t.columns});
  const SheetTiling& t = summary.sheets.front();
  report["pdf"] = {{"file", "plans.pdf"},
                   {"paper", a.paper.empty() ? "sheet" : a.paper},
                   {"pages", summary.pages},
                   {"sheet_page_mm", {t.page_width, t.page_height}},
                   {"tiles_per_sheet", per_sheet},
                   {"guide_pages", guide_pages},
                   {"tape_pages", tape_pages.size()},
                   {"overlap_mm", pdf.paper == PdfPaper::sheet ? 0.0 : pdf.overlap_mm}};
  written.push_back("plans.pdf");
#else
  report["pdf"] = nullptr; // built without cairo
#endif
  return report;
}

} // namespace zipit::cli
