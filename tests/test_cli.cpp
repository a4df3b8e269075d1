// The zipit program as a user runs it: exit codes, messages, files written or not written.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "zipit/decompose/labels.hpp"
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
  REQUIRE(std::filesystem::exists(dir / "seg.svg"));
  REQUIRE(std::filesystem::exists(dir / "seg.ply"));
  const FaceLabels labels = read_labels(dir / "seg.labels", make_capsule({1.0, 4.0, 24}).number_of_faces());
  CHECK(*std::max_element(labels.begin(), labels.end()) == 2);
  const Run again = zipit_cli("decompose " + (dir / "capsule.off").string() + " --labels " +
                                  (dir / "seg.labels").string(), dir);
  CHECK(again.exit_code == 0);
}

TEST_CASE("cli: bad input exits with 2, one clear line, and writes nothing", "[cli][errors]") {
  test::ScratchDir dir;
  write_mesh(dir / "torus.off", make_torus());
  SECTION("genus under --auto") {
    const Run run = zipit_cli("decompose " + (dir / "torus.off").string() + " --auto 3 -o " +
                                  (dir / "t.labels").string(), dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Contains("genus 1") && Contains("--labels"));
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(dir / "t.labels"));
    CHECK_FALSE(std::filesystem::exists(dir / "t.svg"));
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
