#include <catch2/catch.hpp>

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
