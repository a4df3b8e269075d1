#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ribbon_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/plan/fabrication.hpp"
#include "zipit/plan/viewer_page.hpp"

using namespace zipit;
using nlohmann::json;

namespace {

struct StripRun {
  Ribbon ribbon;
  Layout layout;
  CutPlan plan;
};

// The straight test strip cut into several pieces by a small bed.
StripRun strip_run() {
  StripRun r;
  r.ribbon = test::straight_strip();
  UnfoldOptions bed;
  bed.bed_width = 90;
  bed.bed_height = 60;
  r.layout = unfold(r.ribbon, bed);
  PlanOptions po;
  po.marker_spacing = 40;
  r.plan = make_cut_plan(r.ribbon, r.layout, po);
  return r;
}

std::string page_of(const ViewerInput& in) {
  std::ostringstream out;
  write_viewer_html(out, in);
  return out.str();
}

// The JSON embedded in the page (the template's <script id="zipit-data"> element).
json data_of(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"zipit-data\">";
  const std::size_t a = page.find(open);
  REQUIRE(a != std::string::npos);
  const std::size_t b = page.find("</script>", a);
  REQUIRE(b != std::string::npos);
  return json::parse(page.substr(a + open.size(), b - a - open.size()));
}

std::vector<unsigned char> unbase64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<unsigned char> out;
  unsigned bits = 0;
  int n = 0;
  for (char c : s) {
    const int v = value(c);
    if (v < 0) continue; // '=' padding
    bits = (bits << 6) | unsigned(v), n += 6;
    if (n >= 8) n -= 8, out.push_back(static_cast<unsigned char>((bits >> n) & 0xff));
  }
  return out;
}

std::vector<float> floats(const json& field) {
  const std::vector<unsigned char> b = unbase64(field.get<std::string>());
  std::vector<float> out(b.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::uint32_t bits = std::uint32_t(b[4 * i]) | std::uint32_t(b[4 * i + 1]) << 8 |
                               std::uint32_t(b[4 * i + 2]) << 16 | std::uint32_t(b[4 * i + 3]) << 24;
    std::memcpy(&out[i], &bits, 4);
  }
  return out;
}

std::vector<std::uint32_t> uints(const json& field) {
  const std::vector<unsigned char> b = unbase64(field.get<std::string>());
  std::vector<std::uint32_t> out(b.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = std::uint32_t(b[4 * i]) | std::uint32_t(b[4 * i + 1]) << 8 | std::uint32_t(b[4 * i + 2]) << 16 |
             std::uint32_t(b[4 * i + 3]) << 24;
  }
  return out;
}

} // namespace

TEST_CASE("viewer page: the template is ASCII, has one data slot and the page's API", "[plan][viewer]") {
  const std::string& t = viewer_template();
  CHECK(std::all_of(t.begin(), t.end(), [](char c) { return static_cast<unsigned char>(c) < 128; }));
  const std::string slot = "/*ZIPIT_DATA*/null";
  REQUIRE(t.find(slot) != std::string::npos);
  CHECK(t.find(slot, t.find(slot) + 1) == std::string::npos);
  for (const char* api : {"window.zipit", "select:", "setZip:", "zipit-state", "location.hash"}) {
    INFO(api);
    CHECK(t.find(api) != std::string::npos);
  }
  // Offline: nothing is fetched from anywhere.
  for (const char* net : {"http://", "https://", "<link", "src=\"", "fetch("}) {
    INFO(net);
    CHECK(t.find(net) == std::string::npos);
  }
}

TEST_CASE("viewer page: every ribbon face is in the piece that holds it, and appears once the zipper reaches it",
          "[plan][viewer]") {
  const StripRun r = strip_run();
  REQUIRE(r.layout.pieces.size() >= 3);
  const ViewerInput in = viewer_input(r.ribbon, r.layout, r.plan);
  REQUIRE(in.F.rows() == Eigen::Index(r.ribbon.mesh().number_of_faces()));
  REQUIRE(in.pieces.size() == r.layout.pieces.size());
  for (std::size_t i = 0; i < r.layout.pieces.size(); ++i) {
    const FlatPiece& p = r.layout.pieces[i];
    CHECK(in.pieces[i].sheet == p.sheet);
    CHECK(in.pieces[i].outline.size() == p.mesh().number_of_vertices());
    for (Face f : p.mesh().faces()) CHECK(in.face_piece[Eigen::Index(p.ribbon_face(f).idx())] == int(i));
  }
  // zip_at is a zipper arc length of one of the face's corners, the smallest on the zipper.
  for (Face f : r.ribbon.mesh().faces()) {
    double lo = 1e300;
    for (Vertex v : r.ribbon.corners(f)) {
      if (r.ribbon.side(v) != RibbonSide::open) lo = std::min(lo, r.ribbon.arc_length(v));
    }
    CHECK(in.zip_at[Eigen::Index(f.idx())] == (lo < 1e300 ? lo : 0));
  }
  CHECK(std::is_sorted(in.curve_arc.begin(), in.curve_arc.end()));
  REQUIRE(!in.curve.empty());
  CHECK(in.curve_arc.front() == 0);
  CHECK(in.curve_arc.back() == Approx(in.zipper_length));
  CHECK(in.zipper_length == Approx(300));
  CHECK(in.marker_spacing == 40);
  // The marker ranges are the sewing guide's: 40 mm markers 1..7 on each side over all pieces.
  std::set<int> left_markers;
  for (const ViewerPiece& p : in.pieces) {
    for (const ZipperSpan& s : p.left) {
      for (int k = s.first_marker; k <= s.last_marker; ++k) CHECK(left_markers.insert(k).second);
    }
  }
  CHECK(left_markers == std::set<int>{1, 2, 3, 4, 5, 6, 7});
}

TEST_CASE("viewer page: the embedded data reads back to the input's arrays and sheets", "[plan][viewer]") {
  const StripRun r = strip_run();
  ViewerInput in = viewer_input(r.ribbon, r.layout, r.plan);
  set_viewer_ghost(in, make_tube({1.0, 4.0, 12}));
  in.title = "strip </script><b>";
  const std::string page = page_of(in);
  CHECK(page.find("/*ZIPIT_DATA*/") == std::string::npos);
  CHECK(page.find("</script><b>") == std::string::npos); // the title cannot close the data element
  CHECK(page_of(in) == page);                               // deterministic
  const json d = data_of(page);
  CHECK(d["title"] == "strip </script><b>");
  const std::vector<float> V = floats(d["ribbon"]["V"]);
  const std::vector<std::uint32_t> F = uints(d["ribbon"]["F"]), piece = uints(d["ribbon"]["piece"]);
  REQUIRE(V.size() == std::size_t(in.V.size()));
  REQUIRE(F.size() == std::size_t(in.F.size()));
  REQUIRE(piece.size() == std::size_t(in.F.rows()));
  for (Eigen::Index i = 0; i < in.V.rows(); ++i) {
    for (int j = 0; j < 3; ++j) CHECK(V[std::size_t(3 * i + j)] == Approx(in.V(i, j)).margin(1e-4));
  }
  for (Eigen::Index f = 0; f < in.F.rows(); ++f) {
    for (int j = 0; j < 3; ++j) CHECK(F[std::size_t(3 * f + j)] == std::uint32_t(in.F(f, j)));
    CHECK(piece[std::size_t(f)] == std::uint32_t(in.face_piece[f]));
  }
  CHECK(uints(d["ghost"]["F"]).size() == std::size_t(3 * in.ghost_F.rows()));
  CHECK(in.ghost_F.rows() == Eigen::Index(make_tube({1.0, 4.0, 12}).number_of_faces()));
  REQUIRE(d["sheets"].size() == r.plan.sheets.size());
  for (std::size_t k = 0; k < r.plan.sheets.size(); ++k) {
    CHECK(d["sheets"][k]["cut"].size() == r.plan.sheets[k].cut.size());
    CHECK(d["sheets"][k]["labels"].size() == r.plan.sheets[k].labels.size());
    CHECK(d["sheets"][k]["w"].get<double>() == Approx(r.plan.sheets[k].width_mm));
  }
  REQUIRE(d["pieces"].size() == in.pieces.size());
  CHECK(d["pieces"][0]["outline"].size() == 2 * in.pieces[0].outline.size());
}

TEST_CASE("viewer page: a big surface's ghost is collapsed to about the face budget", "[plan][viewer]") {
  ViewerInput in;
  const Mesh tube = make_tube({1.0, 4.0, 64}); // 64 x 4*64/pi rows: thousands of faces
  REQUIRE(tube.number_of_faces() > 2000);
  set_viewer_ghost(in, tube, 1000);
  CHECK(in.ghost_F.rows() <= 1100);
  CHECK(in.ghost_F.rows() > 200);
  CHECK(in.ghost_F.maxCoeff() < in.ghost_V.rows());
}

TEST_CASE("viewer page: inconsistent input is refused naming the problem, nothing written", "[plan][viewer]") {
  const StripRun r = strip_run();
  const ViewerInput good = viewer_input(r.ribbon, r.layout, r.plan);
  ViewerInput in = good;
  in.face_piece[0] = int(in.pieces.size());
  std::ostringstream out;
  CHECK_THROWS_WITH(write_viewer_html(out, in), Catch::Contains("face 0 is in piece") && Catch::Contains("pieces"));
  CHECK(out.str().empty());
  in = good;
  in.F(1, 2) = int(in.V.rows());
  CHECK_THROWS_WITH(write_viewer_html(out, in), Catch::Contains("F row 1") && Catch::Contains("outside"));
  in = good;
  in.zip_at.resize(2);
  CHECK_THROWS_WITH(write_viewer_html(out, in), Catch::Contains("zip_at needs one value per face"));
  in = good;
  in.V(0, 0) = std::nan("");
  CHECK_THROWS_WITH(write_viewer_html(out, in), Catch::Contains("V has a non-finite coordinate"));
  in = good;
  in.V(0, 1) = 1e300; // finite, but no float holds it
  CHECK_THROWS_WITH(write_viewer_html(out, in), Catch::Contains("too large for the page"));
  in = good;
  in.pieces[0].sheet = 99;
  CHECK_THROWS_WITH(write_viewer_html(out, in), Catch::Contains("piece 1 is on sheet 100"));
  CHECK(out.str().empty());
}

TEST_CASE("viewer page: the holes are the surface's border loops, removed faces included", "[plan][viewer]") {
  const Mesh tube = make_tube({1.0, 4.0, 16});
  ViewerInput in;
  set_viewer_holes(in, tube, {});
  REQUIRE(in.holes.size() == 2); // the tube's two ends
  for (const auto& loop : in.holes) {
    CHECK(loop.size() == 17); // 16 edges around, closed
    CHECK((loop.front() - loop.back()).norm() < 1e-12);
    for (const Eigen::Vector3d& p : loop) CHECK(std::hypot(p.x(), p.y()) == Approx(1.0).margin(1e-9));
  }
  // Removing one face opens a third hole, of three edges.
  std::vector<int> keep(tube.number_of_faces(), 0);
  keep[keep.size() / 2] = -1;
  set_viewer_holes(in, tube, keep);
  REQUIRE(in.holes.size() == 3);
  std::vector<std::size_t> sizes;
  for (const auto& loop : in.holes) sizes.push_back(loop.size());
  std::sort(sizes.begin(), sizes.end());
  CHECK(sizes == std::vector<std::size_t>{4, 17, 17});
  // Edges on a handle cut are not holes: cutting along one end leaves only the other.
  std::vector<Eigen::Vector3d> end;
  for (const Eigen::Vector3d& p : in.holes[0].size() == 17 ? in.holes[0] : in.holes[1]) end.push_back(p);
  set_viewer_holes(in, tube, {}, {end});
  CHECK(in.holes.size() == 1);
}
