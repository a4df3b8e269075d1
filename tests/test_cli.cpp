// The zipit program as a user runs it: exit codes, messages, files written or not written.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <sys/wait.h>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "zipit/decompose/labels.hpp"
#include "zipit/decompose/segmentation_view.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/shapes.hpp"

#ifdef ZIPIT_CLI_PATH // the program is built (ZIPIT_BUILD_CLI)

using namespace zipit;
using test::Run;
using test::zipit_cli;
using Catch::Matchers::Contains;


TEST_CASE("cli: decompose --auto writes labels, SVG and PLY that decompose again", "[cli]") {
  test::ScratchDir dir;
  write_mesh(dir / "capsule.off", make_capsule({1.0, 4.0, 24}));
  const Run run = zipit_cli("decompose " + (dir / "capsule.off").string() + " --auto 3 -o " +
                                (dir / "seg.labels").string(), dir);
  REQUIRE(run.exit_code == 0);
  REQUIRE(std::filesystem::exists(dir / "seg.labels.svg"));
  REQUIRE(std::filesystem::exists(dir / "seg.labels.ply"));
  CHECK_FALSE(std::filesystem::exists(dir / "seg.svg"));
  CHECK_FALSE(std::filesystem::exists(dir / "seg.ply"));
  const FaceLabels labels = read_labels(dir / "seg.labels", make_capsule({1.0, 4.0, 24}).number_of_faces());
  CHECK(*std::max_element(labels.begin(), labels.end()) == 2);
  const Run again = zipit_cli("decompose " + (dir / "capsule.off").string() + " --labels " +
                                  (dir / "seg.labels").string(), dir);
  CHECK(again.exit_code == 0);
}

TEST_CASE("cli: decompose -o NAME cannot collide with the mesh and never replaces an input", "[cli][errors]") {
  test::ScratchDir dir;
  namespace fs = std::filesystem;
  const Mesh capsule = make_capsule({1.0, 4.0, 24});
  write_mesh(dir / "mushroom.off", capsule);
  const std::string mesh = (dir / "mushroom.off").string();
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  SECTION("-o mushroom.labels and -o mushroom write the same three files, none named like a mesh") {
    for (const std::string name : {"mushroom.labels", "mushroom"}) {
      const Run run = zipit_cli("decompose " + mesh + " --auto 3 -o " + (dir / name).string(), dir);
      REQUIRE(run.exit_code == 0);
      CHECK(test::entries(dir.path()) == std::set<std::string>{"mushroom.off", "mushroom.labels", "mushroom.labels.svg",
                                                               "mushroom.labels.ply", "stdout.txt", "stderr.txt"});
    }
  }
  SECTION("a mesh named like an output (cap.labels.ply) is not written over") {
    write_segmentation_ply(dir / "cap.labels.ply", capsule, std::vector<int>(capsule.number_of_faces(), 0));
    const std::string before = bytes(dir / "cap.labels.ply");
    const Run run = zipit_cli("decompose " + (dir / "cap.labels.ply").string() + " --auto 3 -o " + (dir / "cap").string(), dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Contains("would replace the input") && Contains("cap.labels.ply"));
    CHECK(bytes(dir / "cap.labels.ply") == before);
    CHECK_FALSE(fs::exists(dir / "cap.labels"));
  }
  SECTION("an output that is an input is refused, the input unchanged and nothing written") {
    write_labels(dir / "seg.labels", std::vector<int>(capsule.number_of_faces(), 0));
    fs::create_symlink(dir / "mushroom.off", dir / "link.labels.svg");
    const std::string labels_before = bytes(dir / "seg.labels"), mesh_before = bytes(dir / "mushroom.off");
    for (const auto& [args, input] : std::vector<std::pair<std::string, std::string>>{
             {" --labels " + (dir / "seg.labels").string() + " -o " + (dir / "seg").string(), "seg.labels"},
             {" --auto 3 -o " + (dir / "link").string(), "mushroom.off"}}) {
      INFO(args);
      const Run run = zipit_cli("decompose " + mesh + args, dir);
      CHECK(run.exit_code == 2);
      CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
      CHECK_THAT(run.err, Contains("would replace the input") && Contains(input));
    }
    CHECK(bytes(dir / "seg.labels") == labels_before);
    CHECK(bytes(dir / "mushroom.off") == mesh_before);
    CHECK_FALSE(fs::exists(dir / "seg.labels.svg"));
    CHECK_FALSE(fs::exists(dir / "link.labels"));
  }
  SECTION("without -o the files go beside the mesh, the mesh untouched") {
    const std::string mesh_before = bytes(dir / "mushroom.off");
    const Run run = zipit_cli("decompose " + mesh + " --auto 3", dir);
    CHECK(run.exit_code == 0);
    CHECK(test::entries(dir.path()) == std::set<std::string>{"mushroom.off", "mushroom.labels", "mushroom.labels.svg",
                                                             "mushroom.labels.ply", "stdout.txt", "stderr.txt"});
    CHECK(bytes(dir / "mushroom.off") == mesh_before);
  }
}

TEST_CASE("cli: bad input exits with 2, one clear line, and writes nothing", "[cli][errors]") {
  test::ScratchDir dir;
  write_mesh(dir / "torus.off", make_torus());
  SECTION("genus under --auto: the handle is cut, and the labels file keeps the cut") {
    const Run run = zipit_cli("decompose " + (dir / "torus.off").string() + " --auto 3 -o " + (dir / "t").string(), dir);
    REQUIRE(run.exit_code == 0);
    std::ifstream in(dir / "t.labels");
    std::stringstream text;
    text << in.rdbuf();
    CHECK_THAT(text.str(), Contains("\ncut "));
    const Run again = zipit_cli("decompose " + (dir / "torus.off").string() + " --labels " + (dir / "t.labels").string(), dir);
    CHECK(again.exit_code == 0);
  }
  SECTION("missing mesh") {
    const Run run = zipit_cli("info " + (dir / "nope.off").string(), dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Contains("does not exist"));
  }
  SECTION("unknown option") {
    const Run run = zipit_cli("info --frobnicate", dir);
    CHECK(run.exit_code == 2);
  }
  SECTION("wrong labels file") {
    test::write_text(dir / "bad.labels", "0 1 x\n");
    const Run run = zipit_cli("decompose " + (dir / "torus.off").string() + " --labels " +
                                  (dir / "bad.labels").string(), dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Contains("line 1"));
  }
}

#endif // ZIPIT_CLI_PATH
