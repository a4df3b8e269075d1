#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include "test_support.hpp"
#include "zipit/plan/cut_plan.hpp"
#include "zipit/mesh/error.hpp"
#include "dxf_reader.hpp"

using namespace zipit;
using Eigen::Vector2d;
using zipit::test::count;

namespace {

using zipit::test::parses_as_xml;
using zipit::test::python_with;
using zipit::test::svg_group;

using zipit::test::dxf::Entity;
using zipit::test::dxf::Groups;
using zipit::test::dxf::read_entities;
using zipit::test::dxf::read_groups;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polygon = CGAL::Polygon_2<K>;
constexpr double pi = 3.14159265358979323846;

PlanPath closed_path(std::vector<Vector2d> points) { return {std::move(points), true}; }

PlanPath rectangle(double x0, double y0, double x1, double y1) {
  return closed_path({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// Two rectangles to cut, a tick and a closed mark to engrave, two labels (one rotated).
PlanSheet sample_sheet() {
  PlanSheet s;
  s.width_mm = 600;
  s.height_mm = 400;
  s.cut.push_back(rectangle(0, 0, 100, 50));
  s.cut.push_back(closed_path({{200, 100}, {300, 100}, {250, 180}}));
  s.marks.push_back({{{10, 25}, {20, 25}}, false});
  s.marks.push_back(rectangle(220, 110, 230, 120));
  s.labels.push_back({{50, 25}, 5, 0, "12"});
  s.labels.push_back({{250, 130}, 4, 90, "A&B <START>"});
  return s;
}

std::string svg_of(const PlanSheet& s) {
  std::ostringstream out;
  write_sheet_svg(out, s);
  return out.str();
}

std::string dxf_of(const PlanSheet& s) {
  std::ostringstream out;
  write_sheet_dxf(out, s);
  return out.str();
}



// ---- polygons ------------------------------------------------------------------------------

Polygon to_polygon(const PlanPath& p) {
  Polygon poly;
  for (const Vector2d& q : p.points) poly.push_back({q.x(), q.y()});
  return poly;
}

double distance_to_boundary(const Vector2d& p, const PlanPath& path) {
  double best = HUGE_VAL;
  const std::size_t n = path.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d a = path.points[i], b = path.points[(i + 1) % n];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

// Squared distance from p to the nearest vertex of the path.
double distance_to_corners(const Vector2d& p, const PlanPath& path) {
  double best = HUGE_VAL;
  for (const Vector2d& q : path.points) best = std::min(best, (p - q).squaredNorm());
  return best;
}

// Checks what an outward offset must satisfy and returns the offset outline.
PlanPath check_offset(const PlanPath& original, double d, double tolerance = 0.01) {
  const std::vector<PlanPath> result = offset_outline(original, d, tolerance);
  REQUIRE(!result.empty());
  const PlanPath& outer = result.front();
  CHECK(outer.closed);
  const Polygon out_poly = to_polygon(outer), in_poly = to_polygon(original);
  REQUIRE(out_poly.is_simple());
  CHECK(out_poly.orientation() == CGAL::COUNTERCLOCKWISE);
  CHECK(std::abs(out_poly.area()) > std::abs(in_poly.area()));
  for (const Vector2d& p : original.points) {
    REQUIRE(out_poly.bounded_side({p.x(), p.y()}) == CGAL::ON_BOUNDED_SIDE);
    // The offset lies distance d away; simplification may move it closer by the tolerance.
    CHECK(distance_to_boundary(p, outer) >= d - tolerance - 1e-9);
  }
  return outer;
}

// r = 100 + amplitude sin(waves t): a star-like polygon with n vertices.
PlanPath wiggly(std::size_t n, double amplitude = 10, int waves = 40) {
  PlanPath p;
  p.closed = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * pi * double(i) / double(n), r = 100 + amplitude * std::sin(waves * t);
    p.points.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return p;
}

// A piece of ribbon: a 30 mm wide strip along a wave, 3 m long, n vertices on its outline.
PlanPath ribbon_strip(std::size_t n) {
  PlanPath p;
  p.closed = true;
  const std::size_t half = n / 2;
  for (std::size_t i = 0; i < half; ++i) {
    const double x = 3000.0 * double(i) / double(half - 1);
    p.points.emplace_back(x, 20 * std::sin(x / 50));
  }
  for (std::size_t i = half; i-- > 0;) {
    const double x = 3000.0 * double(i) / double(half - 1);
    p.points.emplace_back(x, 30 + 20 * std::sin(x / 50));
  }
  return p;
}

} // namespace

// ---- SVG -----------------------------------------------------------------------------------

TEST_CASE("cut_plan: sheet SVG is in millimetres with a matching viewBox", "[cut_plan]") {
  const std::string svg = svg_of(sample_sheet());
  CHECK(svg.find("width=\"600mm\" height=\"400mm\" viewBox=\"0 0 600 400\"") != std::string::npos);

  PlanSheet odd = sample_sheet();
  odd.width_mm = 210.5;
  odd.height_mm = 297;
  CHECK(svg_of(odd).find("width=\"210.5mm\" height=\"297mm\" viewBox=\"0 0 210.5 297\"") != std::string::npos);
  CHECK(zipit::test::tags_balanced(svg));
}

TEST_CASE("cut_plan: sheet SVG has one path per outline and mark, in red and blue layers", "[cut_plan]") {
  PlanSheet s = sample_sheet();
  for (int extra = 0; extra < 3; ++extra) {
    s.cut.push_back(rectangle(400 + 50 * extra, 300, 440 + 50 * extra, 340));
    const std::string svg = svg_of(s);
    const std::string cut = svg_group(svg, "cut"), mark = svg_group(svg, "mark");
    CHECK(count(cut, "<path") == s.cut.size());
    CHECK(count(cut, "<polyline") == 0);
    CHECK(count(cut, " Z\"") == s.cut.size()); // every outline is closed
    CHECK(cut.find("stroke=\"#ff0000\"") != std::string::npos);
    CHECK(cut.find("fill=\"none\"") != std::string::npos);
    CHECK(count(mark, "<path") == s.marks.size());
    CHECK(count(mark, " Z\"") == 1); // only the closed mark
    CHECK(mark.find("stroke=\"#0000ff\"") != std::string::npos);
    CHECK(count(mark, "<text") == s.labels.size());
    CHECK(count(svg, "<text") == s.labels.size()); // no text outside the mark layer
    // Engraving comes before cutting in the file.
    CHECK(svg.find("<g id=\"mark\"") < svg.find("<g id=\"cut\""));
  }
}

TEST_CASE("cut_plan: sheet SVG flips y so the sheet's bottom edge is at the bottom", "[cut_plan]") {
  PlanSheet s;
  s.width_mm = 600;
  s.height_mm = 400;
  s.cut.push_back(closed_path({{0, 0}, {10, 0}, {10, 400}}));
  const std::string cut = svg_group(svg_of(s), "cut");
  // (0, 0) is the lower-left corner: SVG (0, 400). (10, 400) is on the top edge: SVG y 0.
  CHECK(cut.find("d=\"M0 400 L10 400 10 0 Z\"") != std::string::npos);
}

TEST_CASE("cut_plan: sheet SVG labels are centred, sized in mm, rotated and escaped", "[cut_plan]") {
  const std::string mark = svg_group(svg_of(sample_sheet()), "mark");
  // Capitals 5 mm tall: font-size 5 / 0.72; baseline half a capital below the centre.
  CHECK(mark.find("<text transform=\"translate(50 375)\" y=\"2.5\" font-size=\"6.944\">12</text>") !=
        std::string::npos);
  // 90 degrees counter-clockwise on the sheet is rotate(-90) in SVG's y-down frame.
  CHECK(mark.find("translate(250 270) rotate(-90)") != std::string::npos);
  CHECK(mark.find("A&amp;B &lt;START&gt;") != std::string::npos);
  CHECK(mark.find("text-anchor=\"middle\"") != std::string::npos);
}

TEST_CASE("cut_plan: sheet SVG is well-formed XML and deterministic", "[cut_plan]") {
  zipit::test::ScratchDir dir;
  const PlanSheet s = sample_sheet();
  write_sheet_svg(dir / "a.svg", s);
  write_sheet_svg(dir / "b.svg", s);
  const std::string a = zipit::test::read_text(dir / "a.svg");
  CHECK(a == zipit::test::read_text(dir / "b.svg"));
  CHECK(a == svg_of(s));
  CHECK(parses_as_xml(dir / "a.svg"));
  CHECK_FALSE(std::filesystem::exists(dir / "a.svg.tmp"));
  CHECK_THROWS_AS(write_sheet_svg(dir / "missing" / "x.svg", s), zipit::Error);
}

TEST_CASE("cut_plan: coordinates are rounded to 0.001 mm without -0", "[cut_plan]") {
  PlanSheet s;
  s.cut.push_back(closed_path({{-0.0001, 399.9996}, {1.23456, 0.5}, {2, 3}}));
  const std::string cut = svg_group(svg_of(s), "cut");
  CHECK(cut.find("d=\"M0 0 L1.235 399.5 2 397 Z\"") != std::string::npos);
}

TEST_CASE("cut_plan: validate names what is wrong with a sheet", "[cut_plan]") {
  CHECK_NOTHROW(validate(sample_sheet()));
  {
    PlanSheet s = sample_sheet();
    s.width_mm = 0;
    CHECK_THROWS_WITH(validate(s), Catch::Contains("width_mm and height_mm"));
    s.width_mm = std::nan("");
    CHECK_THROWS_AS(validate(s), zipit::Error);
    s.width_mm = 600;
    s.height_mm = HUGE_VAL;
    CHECK_THROWS_AS(validate(s), zipit::Error);
  }
  {
    PlanSheet s = sample_sheet();
    s.cut[1].points[2].y() = std::nan("");
    CHECK_THROWS_WITH(validate(s), Catch::Contains("cut[1], point 2 is not finite"));
  }
  {
    PlanSheet s = sample_sheet();
    s.marks[0].points[1].x() = HUGE_VAL;
    CHECK_THROWS_WITH(validate(s), Catch::Contains("marks[0], point 1"));
  }
  {
    PlanSheet s = sample_sheet();
    s.cut[0].closed = false;
    CHECK_THROWS_WITH(validate(s), Catch::Contains("cut[0] is open"));
  }
  {
    PlanSheet s = sample_sheet();
    s.cut[0].points.resize(2);
    CHECK_THROWS_WITH(validate(s), Catch::Contains("at least 3"));
  }
  {
    PlanSheet s = sample_sheet();
    s.marks[0].points.resize(1);
    CHECK_THROWS_WITH(validate(s), Catch::Contains("at least 2"));
  }
  {
    PlanSheet s = sample_sheet();
    s.labels[0].height_mm = 0;
    CHECK_THROWS_WITH(validate(s), Catch::Contains("height_mm"));
    s.labels[0].height_mm = 3;
    s.labels[0].text = "1\n2";
    CHECK_THROWS_WITH(validate(s), Catch::Contains("line break"));
    s.labels[0].text = "1";
    s.labels[0].angle_deg = std::nan("");
    CHECK_THROWS_WITH(validate(s), Catch::Contains("angle_deg"));
    s.labels[0].angle_deg = 0;
    s.labels[0].position.x() = -HUGE_VAL;
    CHECK_THROWS_WITH(validate(s), Catch::Contains("position"));
  }
  PlanSheet bad = sample_sheet();
  bad.cut[0].closed = false;
  std::ostringstream out;
  CHECK_THROWS_AS(write_sheet_svg(out, bad), zipit::Error);
  CHECK_THROWS_AS(write_sheet_dxf(out, bad), zipit::Error);
  SheetSvgOptions thick;
  thick.stroke_mm = 0;
  CHECK_THROWS_WITH(write_sheet_svg(out, sample_sheet(), thick), Catch::Contains("stroke_mm"));
}

// ---- DXF -----------------------------------------------------------------------------------

TEST_CASE("cut_plan: DXF is R12 in mm with CUT and MARK layers", "[cut_plan]") {
  const Groups g = read_groups(dxf_of(sample_sheet()));
  REQUIRE(g.size() > 10);
  CHECK(g.front() == std::make_pair(0, std::string("SECTION")));
  CHECK(g.back() == std::make_pair(0, std::string("EOF")));
  std::map<std::string, std::string> header; // variable -> first value
  std::map<std::string, int> layer_color;
  for (std::size_t i = 0; i + 1 < g.size(); ++i) {
    if (g[i].first == 9) header[g[i].second] = g[i + 1].second;
    if (g[i].first == 0 && g[i].second == "LAYER") {
      std::string name;
      int color = 0;
      for (std::size_t k = i + 1; k < g.size() && g[k].first != 0; ++k) {
        if (g[k].first == 2) name = g[k].second;
        if (g[k].first == 62) color = std::stoi(g[k].second);
      }
      layer_color[name] = color;
    }
  }
  CHECK(header["$ACADVER"] == "AC1009");
  CHECK(header["$INSUNITS"] == "4");
  CHECK(layer_color["CUT"] == 1);
  CHECK(layer_color["MARK"] == 5);
  CHECK(layer_color.count("0") == 1);
}

TEST_CASE("cut_plan: DXF outlines are closed polylines with all their vertices", "[cut_plan]") {
  PlanSheet s = sample_sheet();
  s.cut.push_back(offset_outline(wiggly(200), 2).front()); // a long outline
  const std::vector<Entity> entities = read_entities(read_groups(dxf_of(s)));
  std::vector<const Entity*> cuts, marks, texts;
  for (const Entity& e : entities) {
    if (e.type == "POLYLINE" && e.value(8) == "CUT") cuts.push_back(&e);
    if (e.type == "POLYLINE" && e.value(8) == "MARK") marks.push_back(&e);
    if (e.type == "TEXT") texts.push_back(&e);
  }
  CHECK(entities.size() == cuts.size() + marks.size() + texts.size()); // nothing else
  REQUIRE(cuts.size() == s.cut.size());
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    CHECK(cuts[i]->value(70) == "1");
    CHECK(cuts[i]->value(66) == "1");
    REQUIRE(cuts[i]->vertices.size() == s.cut[i].points.size());
    for (std::size_t k = 0; k < s.cut[i].points.size(); ++k) {
      CHECK((cuts[i]->vertices[k] - s.cut[i].points[k]).norm() < 1e-6); // plan y up, not flipped
    }
  }
  REQUIRE(marks.size() == s.marks.size());
  for (std::size_t i = 0; i < marks.size(); ++i) {
    CHECK(marks[i]->value(70) == (s.marks[i].closed ? "1" : "0"));
    CHECK(marks[i]->vertices.size() == s.marks[i].points.size());
  }
  REQUIRE(texts.size() == s.labels.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const PlanText& t = s.labels[i];
    CHECK(texts[i]->value(8) == "MARK");
    CHECK(texts[i]->value(1) == t.text);
    CHECK(texts[i]->number(40) == Approx(t.height_mm));
    CHECK(texts[i]->value(72) == "1");
    CHECK(texts[i]->value(73) == "2");
    CHECK(texts[i]->number(11) == Approx(t.position.x()));
    CHECK(texts[i]->number(21) == Approx(t.position.y()));
    CHECK((texts[i]->value(50).empty() ? 0.0 : texts[i]->number(50)) == Approx(t.angle_deg));
  }
}

TEST_CASE("cut_plan: DXF text beyond ASCII is escaped, output deterministic", "[cut_plan]") {
  PlanSheet s = sample_sheet();
  s.labels[0].text = "Nähte 5°";
  const std::string dxf = dxf_of(s);
  CHECK(dxf.find("\nN\\U+00E4hte 5\\U+00B0\n") != std::string::npos);
  CHECK(std::none_of(dxf.begin(), dxf.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; }));
  zipit::test::ScratchDir dir;
  write_sheet_dxf(dir / "a.dxf", s);
  write_sheet_dxf(dir / "b.dxf", s);
  CHECK(zipit::test::read_text(dir / "a.dxf") == zipit::test::read_text(dir / "b.dxf"));
  CHECK(zipit::test::read_text(dir / "a.dxf") == dxf);
}

TEST_CASE("cut_plan: ezdxf reads the DXF back", "[cut_plan]") {
  const std::string py = python_with("ezdxf");
  if (py.empty()) {
    WARN("python3 with ezdxf not found (Debian package python3-ezdxf): independent DXF check skipped");
    return;
  }
  zipit::test::ScratchDir dir;
  PlanSheet s = sample_sheet();
  s.cut.push_back(offset_outline(wiggly(120), 1.5).front());
  write_sheet_dxf(dir / "sheet.dxf", s);
  zipit::test::write_text(dir / "check.py", R"(import sys, ezdxf
doc = ezdxf.readfile(sys.argv[1])
assert doc.dxfversion == "AC1009", doc.dxfversion
auditor = doc.audit()
assert not auditor.has_errors, [str(e) for e in auditor.errors]
msp = doc.modelspace()
cuts = [e for e in msp.query("POLYLINE") if e.dxf.layer == "CUT"]
marks = [e for e in msp.query("POLYLINE") if e.dxf.layer == "MARK"]
texts = list(msp.query("TEXT"))
assert all(p.is_closed for p in cuts), "an open CUT polyline"
assert [len(p) for p in cuts] == [int(n) for n in sys.argv[2].split(",")], [len(p) for p in cuts]
assert doc.layers.get("CUT").color == 1 and doc.layers.get("MARK").color == 5
assert all(t.dxf.layer == "MARK" for t in texts)
print(len(cuts), len(marks), len(texts))
)");
  std::string counts;
  for (const PlanPath& p : s.cut) counts += (counts.empty() ? "" : ",") + std::to_string(p.points.size());
  const std::string out = (dir / "out.txt").string();
  const std::string cmd = py + " '" + (dir / "check.py").string() + "' '" + (dir / "sheet.dxf").string() + "' " +
                          counts + " >'" + out + "' 2>&1";
  const int status = std::system(cmd.c_str());
  INFO(zipit::test::read_text(out));
  REQUIRE(status == 0);
  CHECK(zipit::test::read_text(out) == std::to_string(s.cut.size()) + " " + std::to_string(s.marks.size()) + " " +
                                          std::to_string(s.labels.size()) + "\n");
}

// ---- offset --------------------------------------------------------------------------------

TEST_CASE("cut_plan: sharp corners are cut at the mitre limit, so the offset stays near the outline",
          "[cut_plan]") {
  // A thin wedge with a 10 degree tip: a full mitre would reach 1 / sin(5 degrees) = 11.5 times
  // the distance beyond it.
  for (double tip_degrees : {10.0, 40.0, 59.0}) {
    INFO("tip " << tip_degrees << " degrees");
    const double half = tip_degrees / 2 * pi / 180, d = 2;
    PlanPath wedge;
    wedge.closed = true;
    wedge.points = {{0, 0}, {100, -100 * std::tan(half)}, {100, 100 * std::tan(half)}};
    const PlanPath out = check_offset(wedge, d);
    double farthest = 0;
    for (const Vector2d& q : out.points) farthest = std::max(farthest, std::sqrt(distance_to_corners(q, wedge)));
    CHECK(farthest <= 2.31 * d);
    CHECK(out.points.size() > 3); // the tip (at least) was cut
  }
  // Blunter corners (a hexagon's 120 degrees) keep their exact mitre: no extra vertex.
  PlanPath hexagon;
  hexagon.closed = true;
  for (int k = 0; k < 6; ++k) hexagon.points.emplace_back(50 * std::cos(k * pi / 3), 50 * std::sin(k * pi / 3));
  CHECK(check_offset(hexagon, 2).points.size() == 6);
}

TEST_CASE("cut_plan: offset of a square is the square grown by the distance", "[cut_plan]") {
  for (bool clockwise : {false, true}) {
    PlanPath square = rectangle(0, 0, 10, 10);
    if (clockwise) std::reverse(square.points.begin(), square.points.end());
    const PlanPath out = check_offset(square, 1);
    REQUIRE(out.points.size() == 4);
    CHECK(std::abs(to_polygon(out).area()) == Approx(144).epsilon(1e-12));
    for (const Vector2d& p : out.points) {
      CHECK(std::abs(p.x()) == Approx(p.x() < 5 ? 1 : 11).margin(1e-9));
      CHECK(std::abs(p.y()) == Approx(p.y() < 5 ? 1 : 11).margin(1e-9));
    }
    for (const Vector2d& p : square.points) CHECK(distance_to_boundary(p, out) == Approx(1).margin(1e-6));
  }
}

TEST_CASE("cut_plan: offset of an L-shape keeps every vertex at the distance", "[cut_plan]") {
  const PlanPath ell = closed_path({{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 40}, {0, 40}});
  for (double d : {0.5, 2.0, 3.0}) {
    const PlanPath out = check_offset(ell, d);
    CHECK(out.points.size() == 6); // the concave corner stays a corner
    // Convex corners are exactly d from the offset; the concave corner (10, 10) is d from both
    // offset edges' lines but those stop at their meeting point (10 + d, 10 + d).
    for (const Vector2d& p : ell.points) {
      const double expected = p == Vector2d(10, 10) ? d * std::sqrt(2.0) : d;
      CHECK(distance_to_boundary(p, out) == Approx(expected).margin(1e-6));
    }
    // Area of the grown L: the original plus the swept band, mitred at the convex corners.
    const double grown = (30 + 2 * d) * (10 + 2 * d) + (10 + 2 * d) * (30);
    CHECK(std::abs(to_polygon(out).area()) == Approx(grown).epsilon(1e-9));
  }
}

TEST_CASE("cut_plan: offset of a wiggly polygon encloses it", "[cut_plan]") {
  const PlanPath star = wiggly(600);
  const PlanPath out = check_offset(star, 2);
  // The mitred offset is never closer than the distance to the polygon's convex parts ...
  double nearest = HUGE_VAL;
  for (const Vector2d& p : star.points) nearest = std::min(nearest, distance_to_boundary(p, out));
  CHECK(nearest == Approx(2).margin(0.01));
  // ... and keeping every vertex (tolerance 0) gives the exact distance.
  const PlanPath exact = check_offset(star, 2, 0);
  nearest = HUGE_VAL;
  for (const Vector2d& p : star.points) nearest = std::min(nearest, distance_to_boundary(p, exact));
  CHECK(nearest == Approx(2).margin(1e-6));
}

TEST_CASE("cut_plan: offset ignores repeated points, returns closed-off bays as holes", "[cut_plan]") {
  PlanPath square = rectangle(0, 0, 10, 10);
  square.points.insert(square.points.begin() + 1, square.points[0]);
  square.points.push_back(square.points[0]);
  CHECK(check_offset(square, 1).points.size() == 4);

  // A C: a 20 x 20 block with a 12 x 12 chamber opening through a 1 mm slot on the right.
  const PlanPath c = closed_path({{0, 0}, {20, 0}, {20, 9.5}, {16, 9.5}, {16, 4}, {4, 4}, {4, 16}, {16, 16},
                                  {16, 10.5}, {20, 10.5}, {20, 20}, {0, 20}});
  const std::vector<PlanPath> result = offset_outline(c, 1);
  REQUIRE(result.size() == 2);
  CHECK(std::abs(to_polygon(result[0]).area()) == Approx(22 * 22).epsilon(1e-9)); // the slot is bridged
  const Polygon cavity = to_polygon(result[1]);
  CHECK(cavity.orientation() == CGAL::CLOCKWISE);
  CHECK(cavity.bounded_side({10, 10}) == CGAL::ON_BOUNDED_SIDE);
  CHECK(std::abs(cavity.area()) < 10.0 * 10.0 + 1e-9); // the chamber shrunk by the distance
  CHECK(std::abs(cavity.area()) > 9.0 * 9.0);
}

TEST_CASE("cut_plan: offset refuses bad arguments with a clear message", "[cut_plan]") {
  const PlanPath square = rectangle(0, 0, 10, 10);
  for (double d : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    CHECK_THROWS_WITH(offset_outline(square, d), Catch::Contains("distance must be positive"));
  }
  CHECK_THROWS_WITH(offset_outline(square, 1, -0.1), Catch::Contains("tolerance"));
  // A tolerance larger than the distance is capped: the offset still encloses the outline.
  check_offset(wiggly(300), 0.05, 0.025);
  const std::vector<PlanPath> coarse = offset_outline(wiggly(300), 0.05, 10);
  const Polygon coarse_poly = to_polygon(coarse.front());
  for (const Vector2d& p : wiggly(300).points) {
    CHECK(coarse_poly.bounded_side({p.x(), p.y()}) == CGAL::ON_BOUNDED_SIDE);
  }
  CHECK_THROWS_WITH(offset_outline(closed_path({{0, 0}, {1, 0}}), 1), Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(offset_outline(closed_path({{0, 0}, {1, 0}, {1, 0}, {0, 0}}), 1), Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(offset_outline(closed_path({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), 1),
                    Catch::Contains("crosses or touches itself"));
  CHECK_THROWS_WITH(offset_outline(closed_path({{0, 0}, {1, 0}, {2, 0}}), 1), Catch::Contains("itself"));
  CHECK_THROWS_WITH(offset_outline(closed_path({{0, 0}, {1, std::nan("")}, {1, 1}}), 1),
                    Catch::Contains("point 1 is not finite"));
  PlanPath open = square;
  open.closed = false;
  CHECK_THROWS_WITH(offset_outline(open, 1), Catch::Contains("open"));
}

TEST_CASE("cut_plan: offset of 5000-vertex outlines", "[cut_plan][slow]") {
  for (const PlanPath& outline : {ribbon_strip(5000), wiggly(5000)}) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<PlanPath> result = offset_outline(outline, 3);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(!result.empty());
    const Polygon out_poly = to_polygon(result.front());
    REQUIRE(out_poly.is_simple());
    for (const Vector2d& p : outline.points) REQUIRE(out_poly.bounded_side({p.x(), p.y()}) == CGAL::ON_BOUNDED_SIDE);
    UNSCOPED_INFO("5000 vertices offset in " << seconds << " s, " << result.front().points.size() << " vertices out");
    CHECK(seconds < 30); // only catches a pathological slowdown; about 1-2 s expected
  }
}
