// The bad-input catalogue: every input a user can get wrong, fed to `zipit make`, with the
// behaviour the contract promises: exit code 2, one line on stderr naming the problem, and no
// output folder (not even its parent). The library-level tests (test_mesh_io, test_mesh_build,
// test_labels, test_decomposition, test_spiral) check the same refusals as zipit::Error.
//
// With ZIPIT_CATALOGUE_TABLE=FILE in the environment the test also writes the catalogue as a
// Markdown table (input, what zipit said, exit code) to FILE, for the README and issue notes.
#include <catch2/catch.hpp>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/shapes.hpp"

// Budget refusals must come within 2 s (Release); a sanitized build reads and repairs the mesh
// several times slower, so there the bound only catches work that was not refused early.
#if defined(__SANITIZE_ADDRESS__)
constexpr double refusal_seconds = 10;
#else
constexpr double refusal_seconds = 2;
#endif

#ifdef ZIPIT_CLI_PATH

namespace fs = std::filesystem;
namespace test = zipit::test;
using test::quoted;

namespace {

// A closed tetrahedron in each format, and the pieces to break it with.
const std::string tetra_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
const std::string tetra_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
const std::string tetra_ply =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
const double tetra_points[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int tetra_faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

std::string tetra_stl_ascii() {
  std::string text = "solid tetra\n";
  for (const auto& f : tetra_faces) {
    text += "facet normal 0 0 0\nouter loop\n";
    for (int v : f) {
      text += "vertex " + std::to_string(tetra_points[v][0]) + " " + std::to_string(tetra_points[v][1]) + " " +
              std::to_string(tetra_points[v][2]) + "\n";
    }
    text += "endloop\nendfacet\n";
  }
  return text + "endsolid tetra\n";
}

// Binary STL: 80-byte header, triangle count, 50 bytes per triangle (normal, corners, attribute).
std::string tetra_stl_binary(std::uint32_t announced) {
  std::string bytes(80, '\0');
  auto put = [&](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };
  put(&announced, 4);
  for (const auto& f : tetra_faces) {
    const float normal[3] = {0, 0, 0};
    put(normal, sizeof normal);
    for (int v : f) {
      const float p[3] = {float(tetra_points[v][0]), float(tetra_points[v][1]), float(tetra_points[v][2])};
      put(p, sizeof p);
    }
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return bytes;
}

std::string before(const std::string& text, const std::string& marker) { return text.substr(0, text.find(marker)); }

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  return text.replace(text.find(what), what.size(), with);
}

// A flat strip of n unit squares, two triangles each, as OFF, with extra faces appended.
std::string strip_off(int n, const std::vector<std::string>& extra_points, const std::vector<std::string>& extra_faces) {
  std::string points, faces;
  for (int i = 0; i <= n; ++i) points += std::to_string(i) + " 0 0\n" + std::to_string(i) + " 1 0\n";
  for (const std::string& p : extra_points) points += p + "\n";
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    faces += "3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";
    faces += "3 " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    count += 2;
  }
  for (const std::string& f : extra_faces) faces += f + "\n", ++count;
  return "OFF\n" + std::to_string(2 * (n + 1) + int(extra_points.size())) + " " + std::to_string(count) + " 0\n" +
         points + faces;
}

// Labels text: one label per face of `mesh`, from a function of the face's centroid height.
std::string labels_by_height(const zipit::Mesh& mesh, const std::function<int(double)>& label) {
  std::string text;
  for (zipit::Face f : mesh.faces()) {
    double z = 0;
    for (zipit::Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) z += mesh.point(v).z() / 3;
    text += std::to_string(label(z)) + "\n";
  }
  return text;
}

// "0\n" for every face of `mesh` but the first `skip`.
std::string zeros(const zipit::Mesh& mesh, std::size_t skip) {
  std::string text;
  for (std::size_t f = skip; f < mesh.number_of_faces(); ++f) text += "0\n";
  return text;
}

struct Case {
  std::string input;  // what is wrong, as a user would say it
  std::string args;   // `zipit make` arguments before --out
  std::string phrase; // what stderr must contain
  bool budget = false; // a refusal of bounded work: it must come within 2 s
};

} // namespace

TEST_CASE("cli make: every entry of the bad-input catalogue exits with 2, one line, and no folder",
          "[cli][make][errors][catalogue]") {
  test::ScratchDir dir;
  const fs::path d = dir.path();
  auto file = [&](const std::string& name, const std::string& text) { return quoted(test::write_text(d / name, text)); };
  auto binary = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(d / name, std::ios::binary) << bytes;
    return quoted(d / name);
  };
  const std::string mesh = quoted(test::project_data("t_shape.off"));
  const std::string t = test::t_shape_args();
  const std::string auto2 = " --auto 2";

  // Meshes for the region rows, written by the library.
  zipit::write_mesh(d / "capsule.off", zipit::make_capsule());
  const zipit::Mesh capsule = zipit::read_mesh(d / "capsule.off").mesh;
  const zipit::Mesh tee = zipit::read_mesh(test::project_data("t_shape.off")).mesh;
  // A torus with every face in region 0, and `cut` lines round vertex 0's ring: all of it (a
  // contractible cycle, which cuts a disc off the region) or every other vertex (no mesh edges).
  const zipit::Mesh torus = zipit::make_torus({2.0, 0.7, 16});
  zipit::write_mesh(d / "torus.off", torus);
  std::string ring, ring_skipping;
  int corner = 0;
  for (zipit::Vertex w : CGAL::vertices_around_target(torus.halfedge(zipit::Vertex(0)), torus)) {
    ring += " " + std::to_string(w.idx());
    if (corner++ % 2 == 0) ring_skipping += " " + std::to_string(w.idx());
  }
  const std::string torus_zeros = zeros(torus, 0);
  fs::create_directories(d / "folder.off");
  fs::create_symlink(d / "loop_b.off", d / "loop_a.off");
  fs::create_symlink(d / "loop_a.off", d / "loop_b.off");
  fs::create_symlink(d / "gone.off", d / "dangling.off");

  const std::vector<Case> cases{
      // -- the mesh file
      {"missing mesh file", quoted(d / "nope.off") + auto2, "does not exist"},
      {"a directory instead of a file", quoted(d / "folder.off") + auto2, "is a directory"},
      {"empty file", file("empty.off", "") + auto2, "is empty"},
      {"unknown extension", file("mesh.xyz", "1 2 3\n") + auto2, "unknown mesh format '.xyz'"},
      {"truncated OFF (faces missing)", file("trunc.off", before(tetra_off, "3 1 2 3")) + auto2,
       "announces 4 faces but ends after 2"},
      {"truncated OFF (inside a face)", file("trunc2.off", tetra_off.substr(0, tetra_off.size() - 4)) + auto2,
       "but lists 1 numbers"},
      {"truncated OBJ (inside a face line)", file("trunc.obj", tetra_obj.substr(0, tetra_obj.size() - 3)) + auto2,
       "face 3 has 2 corners"},
      {"truncated OBJ (inside a vertex line)", file("trunc2.obj", before(tetra_obj, "v 0 0 1") + "v 0 0\n") + auto2,
       "line 4: vertex 4 needs three coordinates"},
      {"truncated PLY (faces missing)", file("trunc.ply", before(tetra_ply, "3 1 2 3")) + auto2,
       "cannot parse PLY file"},
      {"truncated PLY (header cut)", file("trunc2.ply", before(tetra_ply, "element face")) + auto2,
       "has no 'end_header' line"},
      {"truncated ASCII STL", file("trunc.stl", before(tetra_stl_ascii(), "endloop\nendfacet\nendsolid")) + auto2,
       "is truncated: it ends inside facet 3"},
      {"truncated binary STL", binary("trunc_binary.stl", tetra_stl_binary(4).substr(0, 84 + 2 * 50 + 20)) + auto2,
       "announces 4 triangles, so it should be 284 bytes, but it is 204 (truncated)"},
      {"binary STL announcing 2,000,000,000 triangles", binary("huge.stl", tetra_stl_binary(2000000000u)) + auto2,
       "announces 2000000000 triangles"},
      {"binary STL cut inside its header", binary("header.stl", std::string(40, 'x')) + auto2,
       "less than the 84-byte header"},
      {"huge face count in the header, no data", file("huge.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n") + auto2,
       "announces 3 vertices and 2000000000 faces"},
      {"not a number", file("word.off", replaced(tetra_off, "1 0 0", "1 x 0")) + auto2, "'x' is not a number"},
      {"NaN coordinate", file("nan.off", replaced(tetra_off, "1 0 0", "nan 0 0")) + auto2,
       "vertex 1 has a non-finite coordinate"},
      {"infinite coordinate", file("inf.off", replaced(tetra_off, "1 0 0", "1 inf 0")) + auto2,
       "vertex 1 has a non-finite coordinate"},
      {"vertex index out of range", file("index.off", replaced(tetra_off, "3 0 3 2", "3 0 3 9")) + auto2,
       "refers to vertex 9, but the mesh has only 4 vertices"},
      {"negative vertex index", file("negative.off", replaced(tetra_off, "3 0 3 2", "3 0 -3 2")) + auto2,
       "refers to vertex -3"},
      {"OFF listing more faces than its header says", file("extra.off", tetra_off + "3 0 1 2\n") + auto2,
       "line 11: a face beyond the 4 faces the header announces"},
      {"OFF with trailing garbage", file("junk.off", tetra_off + "garbage\n") + auto2,
       "line 11: unexpected 'garbage' after the last of the 4 faces"},
      {"OBJ index beyond the vertices (printed 1-based, as written)",
       file("index.obj", replaced(tetra_obj, "f 1 4 3", "f 1 9 3")) + auto2,
       "line 8: face 3 refers to vertex 9, but the file has only 4 vertices"},
      {"OBJ index 0", file("zero.obj", replaced(tetra_obj, "f 1 4 3", "f 0 1 2")) + auto2, "OBJ counts vertices from 1"},
      {"OBJ relative index reaching before the first vertex", file("back.obj", replaced(tetra_obj, "f 1 4 3", "f -5 1 2")) + auto2,
       "refers to vertex -5 (5 back), but only 4 vertices come before it"},
      {"OBJ statement that is not OBJ", file("what.obj", tetra_obj + "vx 1 2 3\n") + auto2, "'vx' is not an OBJ statement"},
      {"OBJ with only line (l) elements", file("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n") + auto2,
       "holds no faces, only 1 'l' elements"},
      {"PLY without z", file("flat.ply", replaced(tetra_ply, "property float z\n", "")) + auto2,
       "its vertices have no 'z' property"},
      {"PLY with a negative index", file("negative.ply", replaced(tetra_ply, "3 0 3 2", "3 0 -3 2")) + auto2,
       "face 3 refers to vertex -3;"},
      {"UTF-16 text", binary("utf16.off", std::string("\xFF\xFEO\0F\0F\0", 8)) + auto2, "is UTF-16"},
      {"coordinates near 1e300", file("far.off", replaced(tetra_off, "0 0 1\n", "0 0 1e300\n")) + auto2,
       "vertex 3 has the coordinate 1e+300"},
      {"coordinates near 1e-100",
       file("tiny.off", "OFF\n4 4 0\n0 0 0\n1e-100 0 0\n0 1e-100 0\n0 0 1e-100\n" + tetra_off.substr(tetra_off.find("3 0 2 1"))) +
           auto2,
       "only 1e-100 across"},
      {"a symbolic link loop", quoted(d / "loop_a.off") + auto2, "Too many levels of symbolic links"},
      {"a file name too long for the system", quoted(d / (std::string(300, 'n') + ".off")) + auto2, "File name too long"},
      {"a symbolic link to a missing file", quoted(d / "dangling.off") + auto2, "which does not exist"},
      {"non-manifold edge (three faces on one edge)", file("fin.off", strip_off(1, {"0.5 0.5 1"}, {"3 1 2 4"})) + auto2,
       "connected components"}, // repair splits the edge: the parts it leaves are named
      {"non-manifold vertex (two cones touching at a vertex)",
       file("bowtie.off", strip_off(2, {"-1 -1 0", "-1 0 0"}, {"3 0 6 7"})) + auto2, "connected components"},
      // Zero-area and duplicate faces are repaired at intake now (tests/test_repair.cpp).
      {"several components",
       file("two.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n") + auto2,
       "2 connected components"},
      // -- the labels file
      {"labels of the wrong length", mesh + " --labels " + file("short.labels", "0 1 2\n"), "4200 faces"},
      {"a label that is not an integer", mesh + " --labels " + file("word.labels", "0 1 x\n" + zeros(tee, 3)),
       "line 1: 'x' is not an integer"},
      {"a negative label other than -1", mesh + " --labels " + file("minus.labels", "0 -2 1\n" + zeros(tee, 3)),
       "line 1: label -2"},
      {"missing labels file", mesh + " --labels " + quoted(d / "nope.labels"), "does not exist"},
      {"a region that is a disk", quoted(d / "capsule.off") + " --labels " +
                                      file("disk.labels", labels_by_height(capsule, [](double z) { return z > 1.0; })),
       "is a disk with no hole"},
      {"a region with three loops", mesh + " --labels " + file("one.labels", labels_by_height(tee, [](double) { return 0; })),
       "has too many boundaries"},
      // -- the options
      {"a cut line off the mesh's edges", quoted(d / "torus.off") + " --labels " + file("skip.labels", torus_zeros + "cut" + ring_skipping + "\n"),
       "are not joined by a mesh edge; a cut must run along mesh edges"},
      {"a cut line that leaves a region that is not a cylinder", quoted(d / "torus.off") + " --labels " + file("ring.labels", torus_zeros + "cut" + ring + "\n"),
       "region 0 is split into separate parts"},
      {"--auto and --labels together", t + " --auto 3", "--auto"},
      {"neither --auto nor --labels", mesh, "--labels"},
      {"--order naming a missing cylinder", t + " --order 0,1,7", "cylinder 7"},
      {"--order naming a cylinder twice", t + " --order 0,0,1", "twice"},
      {"--windings with a negative entry", t + " --windings 1,-2,1", "positive"},
      {"--windings 0", t + " --windings 1,0,1", "positive"},
      {"--windings of the wrong count", t + " --windings 1,2", "3 cylinders"},
      {"--width -5", t + " --width -5", "--width"},
      {"--width 0", t + " --width 0", "--width"},
      {"--width wider than a cylinder", t + " --width 10000", "too wide"},
      {"--bed with no room inside the margin", t + " --bed 10x10", "bed"},
      {"--bed far too small for the ribbon", t + " --bed 20x20", "limits.max_sheets"},
      {"--bed that is not WxH", t + " --bed banana", "banana"},
      {"--seam-allowance -1", t + " --seam-allowance -1", "--seam-allowance"},
      {"--solver foo", t + " --solver foo", "foo"},
      {"--stop-after ribbon (not a stage one can stop after)", t + " --stop-after ribbon", "ribbon"},
      {"--size 0", t + " --size 0", "--size"},
      {"--up that is not an axis", t + " --up w", "--up 'w' is not an axis"},
      // -- ranges and the work budget (limits in include/zipit/pipeline/budget.hpp)
      {"--size 1e308", t + " --size 1e308", "--size: must be a size in mm between 1 and 100000 (got 1e+308)", true},
      {"--size 1e-300", t + " --size 1e-300", "--size: must be a size in mm between 1 and 100000", true},
      {"--size 1e-9", t + " --size 1e-9", "--size: must be a size in mm between 1 and 100000", true},
      {"--size 1 (the default ribbon 0.0001 mm wide)", t + " --size 1",
       "the default ribbon is 0.000105072 mm wide, narrower than the 3 mm that can be cut (limits.min_width_mm); give a size of at least 170 mm",
       true},
      {"--size 100 (the default ribbon 1 mm wide)", t + " --size 100", "give a size of at least 170 mm", true},
      {"--width 1e-6", t + " --width 1e-6", "--width: must be 0 (pick one) or between 3 mm", true},
      {"--width 0.5", t + " --width 0.5", "--width: must be 0 (pick one) or between 3 mm", true},
      {"--size 5000 --width 3 (12 million samples)", t + " --size 5000 --width 3",
       "more than the 1000000 zipit works through in reasonable time (limits.max_samples); give a width of at least 11 mm", true},
      {"--windings 1e9,1,1", t + " --windings 1e9,1,1", "--windings: cylinder 0: 1e+09 windings make about", true},
      {"--windings 100,1,1 (a ribbon 2.3 mm wide)", t + " --windings 100,1,1",
       "narrower than the 3 mm that can be cut (limits.min_width_mm); give it at most 77 windings", true},
      {"--windings 1e-9,1,1", t + " --windings 1e-9,1,1", "hardly wind", true},
      {"--bed 1e300x1e300", t + " --bed 1e300x1e300", "--bed: must be a bed width in mm between 0 and 100000", true},
      {"--auto 100 on the T's 4200 faces", mesh + " --auto 100", "--auto: 100 cylinders are more than this mesh of 4200 faces can be split into: at most 42", true},
      {"--size 20 (the default ribbon 0.042 mm wide)", t + " --size 20", "give a size of at least 170 mm", true},
      {"--windings 1,1,0.15 (hardly winds)", t + " --windings 1,1,0.15", "--windings: cylinder 2: 0.15 windings hardly wind", true},
      {"--bed 40x40 (more sheets than a plan may have)", t + " --bed 40x40",
       "--bed: the ribbon takes at least 292 sheets of this bed, more than the 100 a cut plan may have (limits.max_sheets); give a bed of at least",
       true},
      {"--seam-allowance 11", t + " --seam-allowance 11", "--seam-allowance: must be a seam allowance in mm between 0 and 10 (got 11)", true},
      {"--seam-allowance 10 on a 100x100 bed (no room left)", t + " --bed 100x100 --seam-allowance 10", "--bed: the bed 100x100 mm leaves no room", true},
      {"--simplify that is not auto, off or a count", t + " --simplify lots", "--simplify 'lots' is not auto, off or a face count", true},
      {"--simplify 3", mesh + " --auto 2 --simplify 3", "--simplify: must be a face count between 4 and 1e+06 (got 3)", true},
      {"--simplify 2000000 (above limits.max_faces)", mesh + " --auto 2 --simplify 2000000", "--simplify: must be a face count between 4 and 1e+06", true},
      {"--simplify 1000 with a labels file", t + " --simplify 1000", "--simplify: a labels file names the faces of the mesh as it is", true},
  };

  std::string table = "| input | zipit says (stderr) | exit |\n|---|---|---|\n";
  for (const Case& c : cases) {
    INFO(c.input << ": zipit make " << c.args);
    const fs::path out = d / "nested" / "out";
    const auto start = std::chrono::steady_clock::now();
    const test::Run run = test::zipit_cli("make " + c.args + " --quiet --out " + quoted(out), dir);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    test::check_one_line_error(run, c.phrase);
    if (c.budget) CHECK(seconds < refusal_seconds);
    CHECK_FALSE(fs::exists(d / "nested")); // not even the parent folder it would have made
    fs::remove_all(d / "nested");           // so one failure does not spill into the next case
    std::string said = run.err.substr(0, run.err.find('\n'));
    for (const fs::path& p : {d}) { // the scratch folder's name is noise in a table
      for (std::size_t at; (at = said.find(p.string())) != std::string::npos;) said.replace(at, p.string().size(), "…");
    }
    for (std::size_t at = 0; (at = said.find('|', at)) != std::string::npos; at += 2) said.replace(at, 1, "\\|");
    table += "| " + c.input + " | " + said + " | " + std::to_string(run.exit_code) + " |\n";
  }
  if (const char* path = std::getenv("ZIPIT_CATALOGUE_TABLE")) std::ofstream(path) << table;
}

// The large case: `--auto 1000` on a 52,000-face mesh (CGAL's armadillo) is refused by
// the bound the mesh sets, within 2 s, by make, param and decompose alike.
TEST_CASE("cli: --auto above the mesh's bound is refused within 2 s", "[cli][catalogue]") {
  const fs::path armadillo = test::cgal_mesh("armadillo");
  if (armadillo.empty()) {
    WARN("skipped: armadillo.off not cached (scripts/fetch-test-data.sh)");
    return;
  }
  test::ScratchDir dir;
  for (const std::string command : {"make", "param", "decompose"}) {
    INFO(command);
    const auto start = std::chrono::steady_clock::now();
    const std::string out = command == "decompose" ? "" : " --quiet --out " + quoted(dir / "nested" / "out");
    const test::Run run = test::zipit_cli(command + " " + quoted(armadillo) + " --auto 1000" + out, dir);
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < refusal_seconds);
    test::check_one_line_error(run, "--auto: 1000 cylinders are more than this mesh of 52000 faces can be split into: at most 64");
    CHECK_FALSE(fs::exists(dir / "nested"));
  }
}

// The other half of the reader rows: what other tools write and zipit once refused or misread
// is read now, to the same tetrahedron (`zipit info`, exit 0, 4 faces).
TEST_CASE("cli info: inputs other tools write are read", "[cli][catalogue]") {
  test::ScratchDir dir;
  const fs::path d = dir.path();
  std::string upper_stl = tetra_stl_ascii();
  for (char& c : upper_stl) c = char(std::toupper(static_cast<unsigned char>(c)));
  std::string tabs_obj = tetra_obj;
  for (char& c : tabs_obj) c = c == ' ' ? '\t' : c;
  const std::string bom = "\xEF\xBB\xBF";
  const std::vector<std::pair<std::string, std::string>> files{
      {"tabs.obj", tabs_obj},
      {"lines.obj", tetra_obj + "l 1 2\nl 3 4\n"},
      {"relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf -4 -2 -3\nf -4 -3 -1\nf -3 -2 -1\nf -4 -1 -2\n"},
      {"bom.off", bom + tetra_off},
      {"bom.obj", bom + tetra_obj},
      {"bom.stl", bom + tetra_stl_ascii()},
      {"upper.stl", upper_stl},
  };
  for (const auto& [name, text] : files) {
    INFO(name);
    const test::Run run = test::zipit_cli("info --json " + quoted(test::write_text(d / name, text)), dir);
    CHECK(run.exit_code == 0);
    CHECK(run.err.empty());
    std::ifstream out(d / "stdout.txt");
    const std::string json((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
    CHECK_THAT(json, Catch::Matchers::Contains("\"faces\": 4"));
  }
  // A labels file saved with a byte-order mark.
  std::ifstream labels_in(test::project_data("t_shape.labels"));
  const std::string labels((std::istreambuf_iterator<char>(labels_in)), std::istreambuf_iterator<char>());
  const test::Run run = test::zipit_cli("decompose " + quoted(test::project_data("t_shape.off")) + " --labels " +
                                            quoted(test::write_text(d / "bom.labels", bom + labels)),
                                        dir);
  CHECK(run.exit_code == 0);
}

#endif // ZIPIT_CLI_PATH
