#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <Eigen/Geometry>

#include "ribbon_support.hpp"
#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/plan/preview.hpp"

using namespace zipit;
using Eigen::Vector2d;
using Eigen::Vector3d;
using zipit::test::count;

namespace {

constexpr double pi = 3.14159265358979323846;

// The direction towards the eye for the default view (azimuth 30, elevation 20, z up), as
// documented in PreviewOptions.
Vector3d default_eye() {
  const double az = 30 * pi / 180, el = 20 * pi / 180;
  return {std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el)};
}

// A helical strip, a bit like a zipped ribbon: `turns` turns of a band on a cylinder of radius
// 100 mm, face_param running from 0 to 1 along it, the curve along its middle.
PreviewInput helix_ribbon(int segments = 120, double turns = 3) {
  PreviewInput in;
  in.V.resize(2 * (segments + 1), 3);
  for (int i = 0; i <= segments; ++i) {
    const double t = double(i) / segments, a = 2 * pi * turns * t, z = 150 * t;
    in.V.row(2 * i) << 100 * std::cos(a), 100 * std::sin(a), z;
    in.V.row(2 * i + 1) << 100 * std::cos(a), 100 * std::sin(a), z + 40;
    in.curve.emplace_back(100 * std::cos(a), 100 * std::sin(a), z + 20);
  }
  in.F.resize(2 * segments, 3);
  in.face_param.resize(2 * segments);
  for (int i = 0; i < segments; ++i) {
    in.F.row(2 * i) << 2 * i, 2 * i + 2, 2 * i + 3;
    in.F.row(2 * i + 1) << 2 * i, 2 * i + 3, 2 * i + 1;
    in.face_param[2 * i] = in.face_param[2 * i + 1] = (i + 0.5) / segments;
  }
  PlanSheet sheet;
  sheet.cut.push_back({{{10, 10}, {590, 10}, {590, 50}, {10, 50}}, true});
  sheet.marks.push_back({{{50, 10}, {50, 14}}, false});
  sheet.labels.push_back({{50, 20}, 5, 0, "1"});
  in.sheets = {sheet, sheet, sheet};
  in.title = "helix <test> & co";
  return in;
}

std::string preview_of(const PreviewInput& in, const PreviewOptions& o = {}) {
  std::ostringstream out;
  write_preview_svg(out, in, o);
  return out.str();
}

// The fill colours of the <polygon> elements, in file order.
std::vector<std::string> polygon_fills(const std::string& svg) {
  std::vector<std::string> fills;
  for (std::size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) {
    const std::size_t f = svg.find("fill=\"#", at);
    fills.push_back(svg.substr(f + 6, 7));
  }
  return fills;
}

int channel(const std::string& hex, int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16); }


} // namespace

TEST_CASE("preview: nearer triangles are painted later", "[preview]") {
  // Two triangles facing the eye, the nearer one first in F; face_param 0 (blue) for the near
  // one, 1 (red) for the far one. Same normal, so the same shading.
  const Vector3d eye = default_eye();
  const Vector3d s = Vector3d::UnitZ().cross(eye).normalized(), t = eye.cross(s);
  PreviewInput in;
  in.V.resize(6, 3);
  for (int k = 0; k < 2; ++k) {
    const Vector3d c = (k == 0 ? 10.0 : -10.0) * eye;
    in.V.row(3 * k) = (c - 5 * s - 5 * t).transpose();
    in.V.row(3 * k + 1) = (c + 5 * s - 5 * t).transpose();
    in.V.row(3 * k + 2) = (c + 5 * t).transpose();
  }
  in.F.resize(2, 3);
  in.F << 0, 1, 2, 3, 4, 5;
  in.face_param.resize(2);
  in.face_param << 0, 1;
  const std::vector<std::string> fills = polygon_fills(preview_of(in));
  REQUIRE(fills.size() == 2);
  CHECK(fills[0] != fills[1]);
  CHECK(channel(fills[0], 0) > channel(fills[0], 2)); // red, far: first
  CHECK(channel(fills[1], 2) > channel(fills[1], 0)); // blue, near: last

  // Swapping the faces in F does not change the order on screen.
  in.F << 3, 4, 5, 0, 1, 2;
  in.face_param << 1, 0;
  CHECK(polygon_fills(preview_of(in)) == fills);
}

TEST_CASE("preview: colours follow face_param along the zipper", "[preview]") {
  PreviewInput in = helix_ribbon();
  in.sheets.clear();
  const std::vector<std::string> ramp = polygon_fills(preview_of(in));
  REQUIRE(ramp.size() == std::size_t(in.F.rows()));
  // Without face_param every face gets one colour (shaded differently, so compare hue-ish:
  // blue dominates red everywhere for the plain colour).
  in.face_param.resize(0);
  const std::vector<std::string> plain = polygon_fills(preview_of(in));
  REQUIRE(plain.size() == ramp.size());
  CHECK(plain != ramp);
  // Start faces are blue, end faces red, whatever their shading.
  in = helix_ribbon();
  in.sheets.clear();
  for (Eigen::Index f = 0; f < in.face_param.size(); ++f) in.face_param[f] = f < in.face_param.size() / 2 ? 0 : 1;
  int blue = 0, red = 0;
  for (const std::string& c : polygon_fills(preview_of(in))) {
    if (channel(c, 2) > channel(c, 0)) ++blue;
    if (channel(c, 0) > channel(c, 2)) ++red;
  }
  CHECK(blue == in.F.rows() / 2);
  CHECK(red == in.F.rows() / 2);
}

TEST_CASE("preview: both panels, the curve and the sheets are drawn", "[preview]") {
  const PreviewInput in = helix_ribbon();
  const std::string svg = preview_of(in);
  CHECK(svg.find("width=\"1600.00\"") != std::string::npos);
  CHECK(svg.find("<g id=\"ribbon\"") != std::string::npos);
  CHECK(svg.find("<g id=\"curve\"") != std::string::npos);
  CHECK(svg.find("<g id=\"key\"") != std::string::npos);
  CHECK(count(svg, "<polyline") == 1 + in.sheets.size()); // the curve, one mark per sheet
  const std::string sheets = svg.substr(svg.find("<g id=\"sheets\""));
  CHECK(count(sheets, "<polygon") == in.sheets.size()); // one cut per sheet
  CHECK(count(sheets, "sheet 3 (600 x 400 mm)") == 1);
  CHECK(svg.find("helix &lt;test&gt; &amp; co") != std::string::npos);
  CHECK(zipit::test::tags_balanced(svg));

  // Every curve point lies in the left half, every sheet in the right half.
  const std::size_t pts = svg.find("points=\"", svg.find("<g id=\"curve\"")) + 8;
  std::istringstream curve(svg.substr(pts, svg.find('"', pts) - pts));
  std::string xy;
  while (curve >> xy) {
    const double x = std::stod(xy.substr(0, xy.find(',')));
    CHECK(x > 0);
    CHECK(x < 800);
  }
  const std::size_t rect = sheets.find("<rect x=\"") + 9;
  CHECK(std::stod(sheets.substr(rect)) > 800);

  // Without sheets the ribbon takes the whole width; without a ribbon the sheets do.
  PreviewInput only_ribbon = in;
  only_ribbon.sheets.clear();
  CHECK(preview_of(only_ribbon).find("<g id=\"sheets\"") == std::string::npos);
  PreviewInput only_sheets = in;
  only_sheets.V.resize(0, 3);
  only_sheets.F.resize(0, 3);
  only_sheets.face_param.resize(0);
  only_sheets.curve.clear();
  const std::string plan = preview_of(only_sheets);
  CHECK(plan.find("<g id=\"ribbon\"") == std::string::npos);
  CHECK(plan.find("<g id=\"key\"") == std::string::npos);
  const std::size_t first = plan.find("<rect x=\"", plan.find("<g id=\"sheets\"")) + 9;
  CHECK(std::stod(plan.substr(first)) < 800);
}

TEST_CASE("preview: the SVG is well-formed XML and deterministic", "[preview]") {
  zipit::test::ScratchDir dir;
  const PreviewInput in = helix_ribbon();
  write_preview_svg(dir / "a.svg", in);
  write_preview_svg(dir / "b.svg", in);
  const std::string a = zipit::test::read_text(dir / "a.svg");
  CHECK(a == zipit::test::read_text(dir / "b.svg"));
  CHECK(a == preview_of(in));
  CHECK(zipit::test::parses_as_xml(dir / "a.svg"));
  CHECK_THROWS_AS(write_preview_svg(dir / "missing" / "p.svg", in), zipit::Error);
}

TEST_CASE("preview: bad input is refused with a message", "[preview]") {
  {
    PreviewInput in = helix_ribbon();
    in.F(5, 1) = int(in.V.rows());
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("triangle 5 refers to vertex"));
    in.F(5, 1) = -1;
    CHECK_THROWS_AS(preview_of(in), zipit::Error);
  }
  {
    PreviewInput in = helix_ribbon();
    in.face_param.conservativeResize(in.face_param.size() - 1);
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("one per triangle"));
  }
  {
    PreviewInput in = helix_ribbon();
    in.face_param[3] = 1.5;
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("[0, 1]"));
    in.face_param[3] = std::nan("");
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("[0, 1]"));
  }
  {
    PreviewInput in = helix_ribbon();
    in.V(2, 2) = HUGE_VAL;
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("not finite"));
  }
  {
    PreviewInput in = helix_ribbon();
    in.V.conservativeResize(Eigen::NoChange, 2);
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("columns"));
  }
  {
    PreviewInput in = helix_ribbon();
    in.curve[4].x() = std::nan("");
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("curve point 4"));
  }
  {
    PreviewInput in = helix_ribbon();
    in.sheets[1].cut[0].closed = false;
    CHECK_THROWS_WITH(preview_of(in), Catch::Contains("sheet 2") && Catch::Contains("open"));
  }
  const PreviewInput in = helix_ribbon();
  PreviewOptions o;
  o.width_px = 10;
  CHECK_THROWS_WITH(preview_of(in, o), Catch::Contains("width_px"));
  o = {};
  o.elevation_deg = 91;
  CHECK_THROWS_WITH(preview_of(in, o), Catch::Contains("elevation_deg"));
  o = {};
  o.up = Vector3d::Zero();
  CHECK_THROWS_WITH(preview_of(in, o), Catch::Contains("up"));
  o = {};
  o.ambient = 1.5;
  CHECK_THROWS_WITH(preview_of(in, o), Catch::Contains("ambient"));
}

TEST_CASE("preview: preview_input colours each ribbon face by where along the zipper it lies", "[preview]") {
  // A strip along x whose arc length runs 0 .. n-1 on both sides.
  const int n = 9;
  const Ribbon ribbon = triangulate_ribbon(test::strip_boundary(
      n, [](int i) { return Vector3d(10 * i, 0, 0); }, [](int i) { return Vector3d(10 * i, 10, 0); }));
  const Layout layout = unfold(ribbon);
  const CutPlan plan = make_cut_plan(ribbon, layout);
  const std::vector<Vector3d> curve{{0, 5, 0}, {80, 5, 0}};
  const PreviewInput in = preview_input(ribbon, curve, plan);
  CHECK(in.V == ribbon.V());
  CHECK(in.F == ribbon.F());
  REQUIRE(in.face_param.size() == in.F.rows());
  for (Face f : ribbon.mesh().faces()) {
    double mean = 0;
    for (Vertex v : ribbon.corners(f)) mean += ribbon.arc_length(v) / 3;
    CHECK(in.face_param[Eigen::Index(f.idx())] == Approx(mean / (n - 1)).margin(1e-12));
  }
  CHECK(in.face_param.minCoeff() < 0.1);
  CHECK(in.face_param.maxCoeff() > 0.9);
  CHECK(in.curve == curve);
  CHECK(in.sheets.size() == plan.sheets.size());
  CHECK(in.title.empty());
  CHECK(preview_of(in).find("<g id=\"ribbon\"") != std::string::npos);
}

TEST_CASE("preview: a hole the eye sees is a white disk, one behind the ribbon only dashed", "[preview]") {
  // A square facing the eye with a small hole rim drawn on it (in front: seen) and the same rim
  // behind it (hidden by the square).
  const Vector3d eye = default_eye();
  const Vector3d s = Vector3d::UnitZ().cross(eye).normalized(), t = eye.cross(s);
  PreviewInput in;
  in.V.resize(4, 3);
  in.V.row(0) = (-10 * s - 10 * t).transpose();
  in.V.row(1) = (10 * s - 10 * t).transpose();
  in.V.row(2) = (10 * s + 10 * t).transpose();
  in.V.row(3) = (-10 * s + 10 * t).transpose();
  in.F.resize(2, 3);
  in.F << 0, 1, 2, 0, 2, 3;
  in.face_param = Eigen::VectorXd::Constant(2, 0.5);
  for (const double offset : {1.0, -5.0}) { // towards the eye, then behind the square
    in.holes.emplace_back();
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * 3.14159265358979 * i / 12;
      in.holes.back().push_back(offset * eye + 2 * std::cos(a) * s + 2 * std::sin(a) * t);
    }
  }
  const auto count_of = [](const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  const std::string svg = preview_of(in);
  const std::string holes = test::svg_group(svg, "holes");
  CHECK(count_of(holes, "<polygon") == 2);
  CHECK(count_of(holes, "fill=\"#ffffff\"") == 1);
  CHECK(count_of(holes, "stroke-dasharray") == 1);
  CHECK(holes.find("fill=\"#ffffff\"") < holes.find("stroke-dasharray")); // the first, in front
  CHECK(svg.find("hole (left open)") != std::string::npos);

  // Without holes, no group and no key entry.
  in.holes.clear();
  const std::string plain = preview_of(in);
  CHECK(plain.find("id=\"holes\"") == std::string::npos);
  CHECK(plain.find("hole (left open)") == std::string::npos);
}
