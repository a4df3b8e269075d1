// The atlas's SVG and OBJ writers, fed the open T's atlas after one solver iteration (a
// feasible, flip-free parameterization), so these tests do not depend on the solver converging.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "test_support.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/plan/param_view.hpp"

using namespace zipit;
using test::count;
using test::read_text;
using test::tags_balanced;
using Catch::Matchers::Contains;

namespace {

struct OpenT {
  TShape tee;
  Decomposition d;
  CylinderAtlas atlas;
};

OpenT open_t() {
  TShapeOptions o;
  o.resolution = 6;
  OpenT t{make_t_shape(o), {}, {}};
  t.d = decompose(t.tee.mesh, t.tee.labels);
  ParamOptions po;
  po.max_iterations = 1;
  t.atlas = cylinder_atlas_from_param(t.tee.mesh, t.d, parameterize(t.tee.mesh, t.d, po));
  return t;
}

std::size_t total_faces(const CylinderAtlas& atlas) {
  std::size_t n = 0;
  for (const AtlasChart& c : atlas.charts()) n += c.mesh.number_of_faces();
  return n;
}

} // namespace

TEST_CASE("param view: SVG of the open T is well-formed, one polygon per triangle, deterministic",
          "[param_view]") {
  test::ScratchDir dir;
  const OpenT t = open_t();
  REQUIRE(t.atlas.size() == 3);

  write_param_svg(dir / "a.svg", t.atlas);
  write_param_svg(dir / "b.svg", t.atlas);
  const std::string svg = read_text(dir / "a.svg");
  CHECK(svg == read_text(dir / "b.svg")); // same input, same bytes
  CHECK_FALSE(std::filesystem::exists(dir / "a.svg.tmp"));
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(count(svg, "<svg ") == 1);
  CHECK(tags_balanced(svg));
  CHECK(count(svg, "<polygon ") == total_faces(t.atlas));
  for (int c = 0; c < 3; ++c) {
    CHECK_THAT(svg, Contains("<g id=\"cylinder_" + std::to_string(c) + "\">"));
    CHECK_THAT(svg, Contains("cylinder " + std::to_string(c) + ": l = "));
  }
  CHECK_THAT(svg, Contains("parameterization: 3 cylinders, " + std::to_string(total_faces(t.atlas)) +
                            " faces, solver newton"));
  CHECK(count(svg, ", h = ") == 3);
  CHECK_THAT(svg, !Contains("#ff7878")); // the atlas has no flipped triangle to paint
  // Per cylinder at least: two seam copies, the open loop and one interface run.
  CHECK(count(svg, "<polyline ") >= 4 * 3);
  // The T's two junctions, each with a copy in every cylinder, plus the legend's dot.
  REQUIRE(t.atlas.junctions().size() == 2);
  std::size_t copies = 0;
  for (const AtlasJunction& j : t.atlas.junctions()) copies += j.copies.size();
  CHECK(copies >= 2 * 3);
  CHECK(count(svg, "<circle ") == copies + 1);
  for (const AtlasInterface& i : t.atlas.interfaces()) {
    CHECK_THAT(svg, Contains("cylinders " + std::to_string(i.chart_a) + "-" + std::to_string(i.chart_b)));
  }
  // Stream and file writers agree.
  std::ostringstream direct;
  write_param_svg(direct, t.atlas);
  CHECK(direct.str() == svg);
}

TEST_CASE("param view: a common scale keeps the domains' proportions", "[param_view]") {
  const OpenT t = open_t();
  ParamSvgOptions o;
  o.scale_px = 10;
  std::ostringstream small, large;
  write_param_svg(small, t.atlas, o);
  o.scale_px = 20;
  write_param_svg(large, t.atlas, o);
  CHECK(large.str().size() >= small.str().size());
  CHECK(count(large.str(), "<polygon ") == count(small.str(), "<polygon "));
  o.scale_px = -1;
  CHECK_THROWS_WITH(write_param_svg(small, t.atlas, o), Contains("scale_px"));
}

TEST_CASE("param view: OBJ parses back with valid indices and the exact uv", "[param_view]") {
  test::ScratchDir dir;
  const OpenT t = open_t();
  write_param_obj(dir / "p.obj", t.atlas);
  const std::string text = read_text(dir / "p.obj");
  write_param_obj(dir / "q.obj", t.atlas);
  CHECK(text == read_text(dir / "q.obj"));

  std::size_t expected_v = 0;
  std::vector<Eigen::Vector2d> all_uv;
  for (const AtlasChart& c : t.atlas.charts()) {
    expected_v += c.mesh.number_of_vertices();
    all_uv.insert(all_uv.end(), c.uv.begin(), c.uv.end());
  }

  std::istringstream in(text);
  std::size_t v = 0, vt = 0, f = 0, groups = 0;
  std::vector<std::string> bad;
  for (std::string line; std::getline(in, line);) {
    std::istringstream tok(line);
    std::string kind;
    tok >> kind;
    if (kind == "v") {
      double x, y, z;
      REQUIRE(static_cast<bool>(tok >> x >> y >> z));
      ++v;
    } else if (kind == "vt") {
      double a, b;
      REQUIRE(static_cast<bool>(tok >> a >> b));
      REQUIRE(vt < all_uv.size());
      CHECK(a == all_uv[vt].x()); // shortest round-trip form: exact
      CHECK(b == all_uv[vt].y());
      ++vt;
    } else if (kind == "f") {
      int corners = 0;
      for (std::string corner; tok >> corner; ++corners) {
        const std::size_t slash = corner.find('/');
        REQUIRE(slash != std::string::npos);
        const long iv = std::stol(corner.substr(0, slash)), it = std::stol(corner.substr(slash + 1));
        if (iv < 1 || std::size_t(iv) > v || it < 1 || std::size_t(it) > vt) bad.push_back(line);
      }
      CHECK(corners == 3);
      ++f;
    } else if (kind == "o") {
      std::string name;
      tok >> name;
      CHECK(name == "cylinder_" + std::to_string(groups));
      ++groups;
    } else {
      CHECK((kind.empty() || kind[0] == '#'));
    }
  }
  CHECK(bad.empty());
  CHECK(groups == 3);
  CHECK(v == expected_v);
  CHECK(vt == expected_v);
  CHECK(f == total_faces(t.atlas));
}

TEST_CASE("param view: unwritable paths are errors", "[param_view][errors]") {
  test::ScratchDir dir;
  const OpenT t = open_t();
  CHECK_THROWS_WITH(write_param_svg(dir / "missing" / "p.svg", t.atlas), Contains("does not exist"));
  CHECK_THROWS_WITH(write_param_obj(dir / "missing" / "p.obj", t.atlas), Contains("does not exist"));
  std::filesystem::create_directories(dir / "p.obj"); // a folder where the file should go
  CHECK_THROWS_AS(write_param_obj(dir / "p.obj", t.atlas), Error);
}

TEST_CASE("param view: the spiral's lines are drawn folded into each domain", "[param_view]") {
  const OpenT t = open_t();
  SpiralOptions so;
  so.width = 0.4;
  const Spiral s = make_spiral(t.atlas, so);
  const auto curves = spiral_polylines(t.atlas, s);
  REQUIRE(curves.size() == t.atlas.size());
  std::size_t pieces = 0;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const double l = t.atlas.chart(int(c)).period;
    double lo = HUGE_VAL; // the curve's own x range in the chart
    for (const SpiralPoint& q : s.points) if (q.cylinder == int(c)) lo = std::min(lo, q.uv.x());
    for (const auto& piece : curves[c]) {
      REQUIRE(piece.size() >= 2);
      ++pieces;
      // Split where the line wraps around the seam: no step jumps across the domain ...
      for (std::size_t i = 1; i < piece.size(); ++i) CHECK(std::abs(piece[i].x() - piece[i - 1].x()) < 0.5 * l);
      // ... and folded by whole periods so the piece's middle lies where the curve is.
      const double mid = 0.5 * (piece.front().x() + piece.back().x());
      CHECK(mid >= lo - 1e-9 * l);
      CHECK(mid <= lo + l * (1 + 1e-9));
    }
  }
  CHECK(pieces >= s.lines.size());
  ParamSvgOptions o;
  o.curves = curves;
  std::ostringstream svg;
  write_param_svg(svg, t.atlas, o);
  CHECK(count(svg.str(), "stroke=\"#111111\"") == pieces);
}
