#include <catch2/catch.hpp>

#include <cctype>
#include <cstdint>

#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

const char* tetra_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
const char* tetra_obj = "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
const char* tetra_ply =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

std::string stl_facet(const char* a, const char* b, const char* c) {
  return std::string("facet normal 0 0 0\nouter loop\nvertex ") + a + "\nvertex " + b + "\nvertex " + c +
         "\nendloop\nendfacet\n";
}

std::string tetra_stl() {
  const char *p0 = "0 0 0", *p1 = "1 0 0", *p2 = "0 1 0", *p3 = "0 0 1";
  return "solid tetra\n" + stl_facet(p0, p2, p1) + stl_facet(p0, p1, p3) + stl_facet(p1, p2, p3) +
         stl_facet(p0, p3, p2) + "endsolid tetra\n";
}

} // namespace

TEST_CASE("mesh_io: OFF, OBJ, PLY and STL read to the same tetrahedron", "[mesh_io]") {
  test::ScratchDir dir;
  for (auto [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"t.off", tetra_off}, {"t.obj", tetra_obj}, {"t.ply", tetra_ply}, {"t.STL", tetra_stl()}}) {
    INFO(name);
    const BuiltMesh m = read_mesh(test::write_text(dir / name, text));
    CHECK(m.mesh.number_of_vertices() == 4); // STL's repeated corners are merged
    CHECK(m.mesh.number_of_faces() == 4);
    CHECK(topology_summary(m.mesh).closed);
  }
}

TEST_CASE("mesh_io: OFF and OBJ round trips keep every coordinate exactly", "[mesh_io]") {
  test::ScratchDir dir;
  const Mesh tube = make_tube({0.7, 3.1, 17});
  for (const char* name : {"tube.off", "tube.obj"}) {
    INFO(name);
    write_mesh(dir / name, tube);
    const Mesh back = read_mesh(dir / name).mesh;
    REQUIRE(back.number_of_vertices() == tube.number_of_vertices());
    REQUIRE(back.number_of_faces() == tube.number_of_faces());
    for (Vertex v : tube.vertices()) REQUIRE(back.point(v) == tube.point(v));
  }
}

TEST_CASE("mesh_io: bad files are refused with a message naming the problem", "[mesh_io][errors]") {
  test::ScratchDir dir;
  SECTION("missing file") {
    REQUIRE_THROWS_WITH(read_mesh(dir / "nope.off"), Contains("does not exist"));
  }
  SECTION("directory") {
    std::filesystem::create_directories(dir / "folder.off");
    REQUIRE_THROWS_WITH(read_mesh(dir / "folder.off"), Contains("is a directory"));
  }
  SECTION("unknown format") {
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "m.xyz", "1 2 3")),
                        Contains("unknown mesh format '.xyz'"));
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "m", "1 2 3")), Contains("(no extension)"));
  }
  SECTION("empty file") {
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "e.off", "")), Contains("is empty"));
  }
  SECTION("truncated OFF") {
    std::string text = tetra_off;
    text.resize(text.size() - 20);
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "t.off", text)), Contains("but lists 1 numbers"));
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "t2.off", std::string(tetra_off).substr(0, std::string(tetra_off).find("3 1 2 3")))),
                        Contains("is truncated: it announces 4 faces but ends after 2"));
  }
  SECTION("NaN and infinite coordinates in an OFF file") {
    std::string text = tetra_off;
    text.replace(text.find("1 0 0"), 5, "nan 0 0");
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "nan.off", text)), Contains("vertex 1 has a non-finite coordinate"));
    text = tetra_off;
    text.replace(text.find("1 0 0"), 5, "1 inf 0");
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "inf.off", text)), Contains("non-finite coordinate"));
  }
  SECTION("an index out of range in an OFF file") {
    std::string text = tetra_off;
    text.replace(text.find("3 0 3 2"), 7, "3 0 3 9");
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "idx.off", text)),
                        Contains("refers to vertex 9, but the mesh has only 4 vertices"));
    text = tetra_off;
    text.replace(text.find("3 0 3 2"), 7, "3 0 -3 2");
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "neg.off", text)), Contains("refers to vertex -3"));
  }
  SECTION("a negative corner count (found by fuzz_mesh: CGAL's scanner casts it to size_t)") {
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "c.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n -1 2 0\n")),
                        Contains("face 0 announces -1 corners"));
  }
  SECTION("a word where a number belongs") {
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "w.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n")),
                        Contains("line 4: 'x' is not a number"));
  }
  SECTION("huge face count with no data") {
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "h.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n")),
                        Contains("announces 3 vertices and 2000000000 faces"));
  }
  SECTION("garbage") {
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "g.off", "hello world\n")), Contains("starts with 'hello', not with an OFF header"));
    // Found by fuzz_mesh: "OFF" glued to a stray byte went to CGAL's scanner, which cast a
    // negative corner count to size_t. zipit no longer hands OFF to CGAL at all.
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "f.off", "OFF\x8b 3 8 0\n0 0 0\n2 0 0\n-1 0 0\n")),
                        Contains("starts with 'OFF?'"));
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "b.off", "OFF BINARY\n")), Contains("binary OFF"));
  }
  SECTION("the file name is part of validation errors") {
    std::string text = tetra_off;
    text.replace(text.find("3 0 3 2"), 7, "3 0 3 3");
    REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "repeated.off", text)),
                        Contains("repeated.off") && Contains("face 3 is degenerate"));
  }
  SECTION("unwritable format") {
    REQUIRE_THROWS_WITH(write_mesh(dir / "m.stl", make_tube()), Contains("writes .off and .obj"));
  }
}

namespace {

// The four faces of tetra_obj, in the order they are listed.
const std::vector<std::vector<std::size_t>> tetra_polygons{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

PolygonSoup soup_of(const test::ScratchDir& dir, const std::string& name, const std::string& text) {
  return read_polygon_soup(test::write_text(dir / name, text));
}

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  return text.replace(text.find(what), what.size(), with);
}

} // namespace

TEST_CASE("mesh_io: OBJ as other tools write it", "[mesh_io]") {
  test::ScratchDir dir;
  SECTION("tabs, CRLF line ends and trailing comments") {
    const PolygonSoup s = soup_of(dir, "tabs.obj",
                                  "v\t0 0 0\r\nv 1\t0\t0\r\nv 0 1 0\r\nv 0 0 1 # apex\r\n"
                                  "f\t1\t3\t2\r\nf 1 2 4\r\nf 2 3 4\r\nf 1 4 3\r\n");
    CHECK(s.polygons == tetra_polygons);
  }
  SECTION("texture and normal references, groups and materials") {
    const PolygonSoup s = soup_of(dir, "full.obj",
                                  "mtllib m.mtl\no tetra\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\n"
                                  "g side\nusemtl red\ns 1\nf 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf 2/1 3/1 4/1\nf 1 4 3\n");
    CHECK(s.polygons == tetra_polygons);
    CHECK(s.notes.empty());
  }
  SECTION("negative indices count back from the last vertex read") {
    const PolygonSoup s = soup_of(dir, "relative.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf -4 -2 -3\nf -4 -3 -1\nf -3 -2 -1\nf -4 -1 -2\n");
    CHECK(s.polygons == tetra_polygons);
  }
  SECTION("a face may name vertices listed after it") {
    const PolygonSoup s = soup_of(dir, "ahead.obj", "f 1 3 2\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    CHECK(s.polygons == std::vector<std::vector<std::size_t>>{{0, 2, 1}});
  }
  SECTION("a statement continued with a backslash") {
    CHECK(soup_of(dir, "cont.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n 3 2\n").polygons.at(0).size() == 3);
  }
  SECTION("line (l) and point (p) elements are skipped, with a note") {
    const BuiltMesh m = read_mesh(test::write_text(dir / "lines.obj", std::string(tetra_obj) + "l 1 2\nl 2 3 4\np 1\n"));
    CHECK(m.mesh.number_of_faces() == 4);
    REQUIRE(m.report.notes.size() == 1);
    CHECK_THAT(m.report.notes[0], Contains("skipped 2 'l', 1 'p' elements") && Contains("from line 10"));
  }
}

TEST_CASE("mesh_io: a UTF-8 byte-order mark is skipped in OFF, OBJ and ASCII STL", "[mesh_io]") {
  test::ScratchDir dir;
  const std::string bom = "\xEF\xBB\xBF";
  for (auto [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"b.off", tetra_off}, {"b.obj", tetra_obj}, {"b.stl", tetra_stl()}}) {
    INFO(name);
    CHECK(read_mesh(test::write_text(dir / name, bom + text)).mesh.number_of_faces() == 4);
  }
  REQUIRE_THROWS_WITH(read_mesh(test::write_text(dir / "w.off", "\xFF\xFEO\0F\0F\0")), Contains("is UTF-16"));
}

TEST_CASE("mesh_io: STL keywords in any case; binary told apart by its size", "[mesh_io]") {
  test::ScratchDir dir;
  std::string upper = tetra_stl();
  for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
  CHECK(read_mesh(test::write_text(dir / "upper.stl", upper)).mesh.number_of_faces() == 4);
  CHECK(read_mesh(test::write_text(dir / "lead.stl", "\n  " + tetra_stl())).mesh.number_of_faces() == 4);

  // A binary file whose header starts with "solid" (some CAD exporters write that).
  std::string binary = "solid made by a CAD program";
  binary.resize(80, ' ');
  const std::uint32_t count = 4;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  const float corners[4][3][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                  {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}};
  for (const auto& triangle : corners) {
    const float normal[3] = {0, 0, 0};
    const std::uint16_t attribute = 0;
    binary.append(reinterpret_cast<const char*>(normal), sizeof normal);
    binary.append(reinterpret_cast<const char*>(triangle), sizeof triangle);
    binary.append(reinterpret_cast<const char*>(&attribute), 2);
  }
  const BuiltMesh m = read_mesh(test::write_text(dir / "solid_binary.stl", binary));
  CHECK(m.mesh.number_of_faces() == 4);
  CHECK(m.mesh.number_of_vertices() == 4);
}

TEST_CASE("mesh_io: refusals name the line and the index as the file writes it", "[mesh_io][errors]") {
  test::ScratchDir dir;
  auto refused = [&](const std::string& name, const std::string& text) {
    return [&dir, name, text] { read_mesh(test::write_text(dir / name, text)); };
  };
  SECTION("OFF: a face beyond the header's count, and trailing garbage") {
    REQUIRE_THROWS_WITH(refused("extra.off", std::string(tetra_off) + "3 0 1 2\n")(),
                        Contains("line 11: a face beyond the 4 faces the header announces (line 2)"));
    REQUIRE_THROWS_WITH(refused("junk.off", std::string(tetra_off) + "\n# fine\nhello\n")(),
                        Contains("line 13: unexpected 'hello' after the last of the 4 faces"));
    CHECK(read_mesh(test::write_text(dir / "ok.off", std::string(tetra_off) + "\n# comments may follow\n\n"))
              .mesh.number_of_faces() == 4);
  }
  SECTION("OBJ: indices as written, 1-based") {
    REQUIRE_THROWS_WITH(refused("big.obj", replaced(tetra_obj, "f 1 4 3", "f 1 9 3"))(),
                        Contains("line 9: face 3 refers to vertex 9, but the file has only 4 vertices"));
    REQUIRE_THROWS_WITH(refused("zero.obj", replaced(tetra_obj, "f 1 4 3", "f 0 1 2"))(),
                        Contains("line 9: face 3 refers to vertex 0; OBJ counts vertices from 1"));
    REQUIRE_THROWS_WITH(refused("back.obj", replaced(tetra_obj, "f 1 4 3", "f -5 1 2"))(),
                        Contains("line 9: face 3 refers to vertex -5 (5 back), but only 4 vertices come before it"));
    REQUIRE_THROWS_WITH(refused("word.obj", replaced(tetra_obj, "f 1 4 3", "f 1 x 3"))(),
                        Contains("line 9: 'x' is not a whole number (a corner of face 3)"));
    REQUIRE_THROWS_WITH(refused("two.obj", replaced(tetra_obj, "f 1 4 3", "f 1 4"))(),
                        Contains("line 9: face 3 has 2 corners"));
  }
  SECTION("OBJ: unknown statements and files with no faces") {
    REQUIRE_THROWS_WITH(refused("what.obj", std::string(tetra_obj) + "vx 1 2 3\n")(),
                        Contains("line 10: 'vx' is not an OBJ statement"));
    REQUIRE_THROWS_WITH(refused("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n")(),
                        Contains("holds no faces, only 1 'l' elements"));
  }
  SECTION("PLY without z, and a negative PLY index") {
    REQUIRE_THROWS_WITH(refused("flat.ply", replaced(replaced(tetra_ply, "property float z\n", ""), "0 0 1\n3", "0 0\n3"))(),
                        Contains("its vertices have no 'z' property"));
    REQUIRE_THROWS_WITH(refused("neg.ply", replaced(tetra_ply, "3 0 3 2", "3 0 -3 2"))(),
                        Contains("face 3 refers to vertex -3") && !Contains("18446744073709551613"));
    REQUIRE_THROWS_WITH(refused("head.ply", std::string(tetra_ply).substr(0, 60))(), Contains("no 'end_header'"));
  }
  SECTION("ASCII STL: truncated, and a word that is no keyword") {
    const std::string stl = tetra_stl();
    REQUIRE_THROWS_WITH(refused("cut.stl", stl.substr(0, stl.rfind("endloop")))(),
                        Contains("is truncated: it ends inside facet 3"));
    REQUIRE_THROWS_WITH(refused("word.stl", replaced(stl, "outer loop", "outer loop\nbanana"))(),
                        Contains("line 4: 'banana' is not an STL keyword"));
  }
  SECTION("coordinates near 1e300 or 1e-100 are named, not called degenerate") {
    REQUIRE_THROWS_WITH(refused("huge.off", replaced(tetra_off, "0 0 1\n", "0 0 1e300\n"))(),
                        Contains("huge.off: vertex 3 has the coordinate 1e+300") && !Contains("degenerate"));
    std::string tiny = "OFF\n4 4 0\n0 0 0\n1e-100 0 0\n0 1e-100 0\n0 0 1e-100\n";
    tiny += std::string(tetra_off).substr(std::string(tetra_off).find("3 0 2 1"));
    REQUIRE_THROWS_WITH(refused("tiny.off", tiny)(), Contains("only 1e-100 across") && !Contains("degenerate"));
  }
}

TEST_CASE("mesh_io: unreadable paths give the system's reason", "[mesh_io][errors]") {
  test::ScratchDir dir;
  namespace fs = std::filesystem;
  fs::create_symlink(dir / "b.off", dir / "a.off");
  fs::create_symlink(dir / "a.off", dir / "b.off");
  REQUIRE_THROWS_WITH(read_mesh(dir / "a.off"), Contains("symbolic links") && !Contains("does not exist"));
  const std::string long_name(300, 'n');
  REQUIRE_THROWS_WITH(read_mesh(dir / (long_name + ".off")), Contains("name too long") && !Contains("does not exist"));
  fs::create_symlink(dir / "gone.off", dir / "dangling.off");
  REQUIRE_THROWS_WITH(read_mesh(dir / "dangling.off"), Contains("is a symbolic link to") && Contains("gone.off', which does not exist"));
}
