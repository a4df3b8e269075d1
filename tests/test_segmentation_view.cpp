#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <CGAL/IO/PLY.h>

#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/decompose/segmentation_view.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;
using test::count;
using test::read_text;
using test::tags_balanced;
using Catch::Matchers::Contains;

namespace {


std::string hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

TShape small_t(bool closed) {
  TShapeOptions o;
  o.resolution = 6;
  o.closed = closed;
  return make_t_shape(o);
}

} // namespace

TEST_CASE("view: segmentation SVG is well-formed, one polygon per drawn face and view", "[view]") {
  test::ScratchDir dir;
  for (bool closed : {false, true}) {
    INFO("closed T: " << closed);
    const TShape tee = small_t(closed);
    const std::size_t removed = std::size_t(std::count(tee.labels.begin(), tee.labels.end(), -1));
    CHECK((removed > 0) == closed);

    write_segmentation_svg(dir / "t.svg", tee.mesh, tee.labels);
    const std::string svg = read_text(dir / "t.svg");
    CHECK(svg.rfind("<?xml", 0) == 0);
    CHECK(count(svg, "<svg ") == 1);
    CHECK(count(svg, "<polygon") == 2 * (tee.mesh.number_of_faces() - removed)); // holes not drawn
    CHECK(tags_balanced(svg));
    CHECK_THAT(svg, Contains("front, looking along -z") && Contains("back, looking along +z"));
    CHECK_THAT(svg, Contains("segmentation: 3 regions, " + std::to_string(tee.labels.size()) + " faces"));
    for (int region : {0, 1, 2}) {
      const auto n = std::count(tee.labels.begin(), tee.labels.end(), region);
      CHECK_THAT(svg, Contains("region " + std::to_string(region) + ": " + std::to_string(n) + " faces"));
      CHECK_THAT(svg, Contains("fill=\"" + hex(region_color(region)) + "\" stroke=\"#404040\"")); // swatch
    }
    if (closed) CHECK_THAT(svg, Contains("removed (-1): " + std::to_string(removed) + " faces, not drawn"));

    SegmentationViewOptions all;
    all.draw_removed = true;
    write_segmentation_svg(dir / "all.svg", tee.mesh, tee.labels, all);
    CHECK(count(read_text(dir / "all.svg"), "<polygon") == 2 * tee.mesh.number_of_faces());
  }
  CHECK_FALSE(std::filesystem::exists(dir / "t.svg.tmp"));
}

TEST_CASE("view: the same input gives byte-identical files", "[view]") {
  test::ScratchDir dir;
  const TShape tee = small_t(true);
  write_segmentation_svg(dir / "a.svg", tee.mesh, tee.labels);
  write_segmentation_svg(dir / "b.svg", tee.mesh, tee.labels);
  CHECK(read_text(dir / "a.svg") == read_text(dir / "b.svg"));
  write_segmentation_ply(dir / "a.ply", tee.mesh, tee.labels);
  write_segmentation_ply(dir / "b.ply", tee.mesh, tee.labels);
  CHECK(read_text(dir / "a.ply") == read_text(dir / "b.ply"));
}

TEST_CASE("view: region colours are distinct and removed faces are grey", "[view]") {
  std::set<std::string> seen;
  for (int label = 0; label < 40; ++label) seen.insert(hex(region_color(label)));
  CHECK(seen.size() == 40);
  CHECK(region_color(0) != region_color(1));
  CHECK(region_color(-1) == Rgb{200, 200, 200});
  CHECK(seen.count(hex(region_color(-1))) == 0);
}

TEST_CASE("view: segmentation PLY reads back with every face and one colour per region", "[view]") {
  test::ScratchDir dir;
  for (bool closed : {false, true}) {
    INFO("closed T: " << closed);
    const TShape tee = small_t(closed);
    write_segmentation_ply(dir / "t.ply", tee.mesh, tee.labels);

    std::ifstream in(dir / "t.ply");
    std::vector<Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    std::vector<CGAL::IO::Color> face_colors, vertex_colors;
    REQUIRE(CGAL::IO::read_PLY(in, points, polygons, face_colors, vertex_colors));
    CHECK(points.size() == tee.mesh.number_of_vertices());
    REQUIRE(polygons.size() == tee.mesh.number_of_faces());
    REQUIRE(face_colors.size() == polygons.size());

    std::map<int, std::set<std::array<int, 3>>> colors_of_label;
    for (std::size_t f = 0; f < polygons.size(); ++f) {
      const CGAL::IO::Color& c = face_colors[f];
      colors_of_label[tee.labels[f]].insert({int(c.red()), int(c.green()), int(c.blue())});
    }
    std::set<std::array<int, 3>> distinct;
    for (const auto& [label, colors] : colors_of_label) {
      INFO("label " << label);
      REQUIRE(colors.size() == 1); // one colour per region
      const Rgb expected = region_color(label);
      CHECK(*colors.begin() == std::array<int, 3>{expected.r, expected.g, expected.b});
      distinct.insert(*colors.begin());
    }
    CHECK(distinct.size() == colors_of_label.size()); // different regions, different colours
    CHECK(read_polygon_soup(dir / "t.ply").polygons.size() == tee.mesh.number_of_faces());
  }
}

TEST_CASE("view: tube views and the reusable renderer", "[view]") {
  const Mesh tube = make_tube({1.0, 4.0, 16, 0});
  FaceLabels labels;
  for (Face f : tube.faces()) {
    labels.push_back(tube.point(tube.target(tube.halfedge(f))).z() < 2.0 ? 0 : 1);
  }
  test::ScratchDir dir;
  write_segmentation_svg(dir / "tube.svg", tube, labels);
  const std::string svg = read_text(dir / "tube.svg");
  CHECK(count(svg, "<polygon") == 2 * tube.number_of_faces()); // open tube: back faces drawn too
  CHECK_THAT(svg, Contains("looking along -x")); // shortest box axis, first of the tie x/y

  // One view into a caller's document: all faces, or none.
  FaceColors colors(tube.number_of_faces(), Rgb{10, 200, 30});
  SvgView view;
  view.direction = {1, 1, 0};
  view.up = {0, 0, 1};
  std::ostringstream out;
  write_svg_view(out, tube, colors, view, 5, 7);
  CHECK(count(out.str(), "<polygon") == tube.number_of_faces());
  CHECK(out.str().rfind("<g transform=\"translate(5.00,7.00)\"", 0) == 0);
  CHECK(tags_balanced(out.str()));
  std::ostringstream none;
  write_svg_view(none, tube, FaceColors(tube.number_of_faces()), view, 0, 0);
  CHECK(count(none.str(), "<polygon") == 0);
}

TEST_CASE("view: far faces are drawn first, and faces turned away are darker", "[view]") {
  // A closed capsule seen from outside: the farthest faces turn away from the eye, the nearest
  // face it.
  const Mesh capsule = make_capsule({1.0, 2.0, 24});
  SvgView view;
  view.direction = {0.2, -1, 0.3};
  view.stroke_px = 0;
  std::ostringstream out;
  write_svg_view(out, capsule, FaceColors(capsule.number_of_faces(), Rgb{200, 200, 200}), view, 0, 0);
  const std::string svg = out.str();
  auto grey_at = [&](std::size_t at) { return std::stoi(svg.substr(svg.find("fill=\"#", at) + 7, 2), nullptr, 16); };
  const int first = grey_at(svg.find("<polygon")), last = grey_at(svg.rfind("<polygon"));
  CHECK(first <= 200 * view.back_face + 1); // a back face: seen from behind
  CHECK(last > 200 * 0.9);                                // front face, facing the eye
}

TEST_CASE("view: bad input is refused with a message", "[view][errors]") {
  test::ScratchDir dir;
  const TShape tee = small_t(false);
  FaceLabels short_labels(tee.labels.begin(), tee.labels.end() - 1);
  const std::string faces = std::to_string(tee.mesh.number_of_faces());
  REQUIRE_THROWS_WITH(write_segmentation_svg(dir / "t.svg", tee.mesh, short_labels),
                      Contains(std::to_string(short_labels.size()) + " labels for a mesh of " + faces + " faces"));
  REQUIRE_THROWS_WITH(write_segmentation_ply(dir / "t.ply", tee.mesh, short_labels),
                      Contains("labels for a mesh of " + faces + " faces"));
  FaceLabels bad = tee.labels;
  bad[3] = -4;
  REQUIRE_THROWS_WITH(write_segmentation_ply(dir / "t.ply", tee.mesh, bad), Contains("face 3: label -4"));
  CHECK(std::filesystem::is_empty(dir.path())); // nothing half-written

  REQUIRE_THROWS_WITH(write_segmentation_svg(dir / "missing/t.svg", tee.mesh, tee.labels),
                      Contains("cannot write SVG file") && Contains("does not exist"));
  std::filesystem::create_directories(dir / "taken.ply");
  REQUIRE_THROWS_WITH(write_segmentation_ply(dir / "taken.ply", tee.mesh, tee.labels),
                      Contains("cannot write PLY file"));
  CHECK_FALSE(std::filesystem::exists(dir / "taken.ply.tmp"));

  SvgView view;
  view.up = {0, 0, 2}; // parallel to the default direction
  std::ostringstream out;
  REQUIRE_THROWS_WITH(write_svg_view(out, tee.mesh, FaceColors(tee.mesh.number_of_faces()), view, 0, 0),
                      Contains("up is parallel to the viewing direction"));
  REQUIRE_THROWS_WITH(write_svg_view(out, tee.mesh, FaceColors(3), SvgView{}, 0, 0),
                      Contains("3 face colours for a mesh of " + faces + " faces"));
  SegmentationViewOptions tiny;
  tiny.view_size_px = 0;
  REQUIRE_THROWS_WITH(write_segmentation_svg(dir / "t.svg", tee.mesh, tee.labels, tiny),
                      Contains("view_size_px"));
}
