// The parameterization's SVG and OBJ writers, fed a parameterization made by hand (the cut
// meshes' 3D x, y as uv), so these tests do not depend on the solver.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "test_support.hpp"
#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/plan/param_view.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;
using test::count;
using test::read_text;
using test::tags_balanced;
using Catch::Matchers::Contains;

namespace {


struct OpenT {
  TShape tee;
  Decomposition d;
};

OpenT open_t() {
  TShapeOptions o;
  o.resolution = 6;
  OpenT t{make_t_shape(o), {}};
  t.d = decompose(t.tee.mesh, t.tee.labels);
  return t;
}

// uv = the cut-mesh vertices' 3D x, y; widths and heights made up.
Parameterization hand_param(const Decomposition& d) {
  Parameterization p;
  p.solver = "hand";
  for (std::size_t c = 0; c < d.cylinders.size(); ++c) {
    CylinderParam cp;
    const Mesh& cut = d.cylinders[c].cut.mesh;
    for (Vertex v : cut.vertices()) cp.uv.emplace_back(cut.point(v).x(), cut.point(v).y());
    cp.width = 6.2832 + double(c);
    cp.height = 3.5;
    p.cylinders.push_back(cp);
  }
  return p;
}

std::size_t total_faces(const Decomposition& d) {
  std::size_t n = 0;
  for (const Cylinder& c : d.cylinders) n += c.cut.mesh.number_of_faces();
  return n;
}

} // namespace

TEST_CASE("param view: SVG of the open T is well-formed, one polygon per triangle, deterministic",
          "[param_view]") {
  test::ScratchDir dir;
  const OpenT t = open_t();
  REQUIRE(t.d.cylinders.size() == 3);
  const Parameterization p = hand_param(t.d);

  write_param_svg(dir / "a.svg", t.d, p);
  write_param_svg(dir / "b.svg", t.d, p);
  const std::string svg = read_text(dir / "a.svg");
  CHECK(svg == read_text(dir / "b.svg")); // same input, same bytes
  CHECK_FALSE(std::filesystem::exists(dir / "a.svg.tmp"));
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(count(svg, "<svg ") == 1);
  CHECK(tags_balanced(svg));
  CHECK(count(svg, "<polygon ") == total_faces(t.d));
  for (int c = 0; c < 3; ++c) {
    CHECK_THAT(svg, Contains("<g id=\"cylinder_" + std::to_string(c) + "\">"));
    CHECK_THAT(svg, Contains("cylinder " + std::to_string(c) + ": l = "));
  }
  CHECK_THAT(svg, Contains("cylinder 0: l = 6.283, h = 3.5"));
  // Per cylinder at least: two seam copies, the open loop and one interface run.
  CHECK(count(svg, "<polyline ") >= 4 * 3);
  // The T's two junctions, each with a copy in every cylinder, plus the legend's dot.
  REQUIRE(t.d.junctions.size() == 2);
  CHECK(count(svg, "<circle ") >= 2 * 3 + 1);
  for (const Interface& i : t.d.interfaces) {
    CHECK_THAT(svg, Contains("cylinders " + std::to_string(i.cylinder_a) + "-" + std::to_string(i.cylinder_b)));
  }
  // Stream and file writers agree.
  std::ostringstream direct;
  write_param_svg(direct, t.d, p);
  CHECK(direct.str() == svg);
}

TEST_CASE("param view: a common scale keeps the domains' proportions", "[param_view]") {
  const OpenT t = open_t();
  Parameterization p = hand_param(t.d);
  ParamSvgOptions o;
  o.scale_px = 10;
  std::ostringstream small, large;
  write_param_svg(small, t.d, p, o);
  o.scale_px = 20;
  write_param_svg(large, t.d, p, o);
  CHECK(large.str().size() >= small.str().size());
  CHECK(count(large.str(), "<polygon ") == count(small.str(), "<polygon "));
  o.scale_px = -1;
  CHECK_THROWS_WITH(write_param_svg(small, t.d, p, o), Contains("scale_px"));
}

TEST_CASE("param view: OBJ parses back with valid indices and the exact uv", "[param_view]") {
  test::ScratchDir dir;
  const OpenT t = open_t();
  const Parameterization p = hand_param(t.d);
  write_param_obj(dir / "p.obj", t.d, p);
  const std::string text = read_text(dir / "p.obj");
  write_param_obj(dir / "q.obj", t.d, p);
  CHECK(text == read_text(dir / "q.obj"));

  std::size_t expected_v = 0;
  for (const Cylinder& c : t.d.cylinders) expected_v += c.cut.mesh.number_of_vertices();
  std::vector<Eigen::Vector2d> all_uv;
  for (const CylinderParam& c : p.cylinders) all_uv.insert(all_uv.end(), c.uv.begin(), c.uv.end());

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
  CHECK(f == total_faces(t.d));
}

TEST_CASE("param view: mismatched input and unwritable paths are errors", "[param_view][errors]") {
  test::ScratchDir dir;
  const OpenT t = open_t();
  const Parameterization good = hand_param(t.d);
  std::ostringstream sink;

  Parameterization fewer = good;
  fewer.cylinders.pop_back();
  CHECK_THROWS_WITH(write_param_svg(sink, t.d, fewer), Contains("2 cylinders") && Contains("3"));
  CHECK_THROWS_AS(write_param_obj(dir / "x.obj", t.d, fewer), Error);

  Parameterization short_uv = good;
  short_uv.cylinders[1].uv.pop_back();
  CHECK_THROWS_WITH(write_param_svg(sink, t.d, short_uv), Contains("cylinder 1") && Contains("uv"));
  CHECK_THROWS_WITH(write_param_obj(dir / "x.obj", t.d, short_uv), Contains("cylinder 1"));

  Parameterization nan_uv = good;
  nan_uv.cylinders[2].uv[0].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(write_param_svg(sink, t.d, nan_uv), Contains("not finite"));
  CHECK_FALSE(std::filesystem::exists(dir / "x.obj"));

  CHECK_THROWS_WITH(write_param_svg(dir / "missing" / "p.svg", t.d, good), Contains("does not exist"));
  CHECK_THROWS_WITH(write_param_obj(dir / "missing" / "p.obj", t.d, good), Contains("does not exist"));
  std::filesystem::create_directories(dir / "p.obj"); // a folder where the file should go
  CHECK_THROWS_AS(write_param_obj(dir / "p.obj", t.d, good), Error);
}
