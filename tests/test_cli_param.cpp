// `zipit param` as a user runs it: the three output files, the report's keys, exit codes, and
// nothing left behind on bad input.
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

#include <nlohmann/json.hpp>

using namespace zipit;
using test::Run;
using test::zipit_cli;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {


// The paper's T (small) and its three-cylinder labels, written into `dir`; returns the mesh path.
std::string write_t(const test::ScratchDir& dir) {
  TShapeOptions o;
  o.resolution = 6;
  const TShape tee = make_t_shape(o);
  write_mesh(dir / "t.off", tee.mesh);
  write_labels(dir / "t.labels", tee.labels);
  return (dir / "t.off").string();
}

// Entries of `dir` whose name starts with `prefix` (to find left-over staging folders).
std::size_t entries_starting_with(const fs::path& dir, const std::string& prefix) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

} // namespace

TEST_CASE("cli param: writes param.obj, param.svg and a report with every section", "[cli][param]") {
  test::ScratchDir dir;
  const std::string mesh = write_t(dir);
  const std::string solver = GENERATE(as<std::string>{}, "newton", "slim");
  INFO("solver " << solver);
  const Run run = zipit_cli("param " + mesh + " --labels " + (dir / "t.labels").string() + " --solver " +
                                solver + " --out " + (dir / "out").string(),
                            dir);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  for (const char* name : {"param.obj", "param.svg", "report.json"}) {
    CHECK(fs::is_regular_file(dir / "out" / name));
  }
  CHECK(entries_starting_with(dir.path(), ".out.tmp") == 0);

  const nlohmann::json report = read_json(dir / "out" / "report.json");
  for (const char* key : {"vertices", "faces", "components", "genus"}) CHECK(report["input"].contains(key));
  CHECK(report["input"]["genus"] == 0);
  CHECK(report["decomposition"]["cylinders"] == 3);
  CHECK(report["decomposition"]["interfaces"].get<int>() >= 2);
  CHECK(report["decomposition"]["junctions"] == 2);
  CHECK(report["decomposition"]["order"] == nlohmann::json::array({0, 1, 2}));
  const nlohmann::json& p = report["param"];
  for (const char* key : {"solver", "linear_solver", "iterations", "seconds", "seconds_elimination",
                          "seconds_init", "seconds_solve", "energy", "initial_energy", "energy_history",
                          "flipped", "constraint_residual", "constraint_rows", "redundant_rows",
                          "free_variables", "converged", "cylinders"}) {
    CHECK(p.contains(key));
  }
  CHECK(p["solver"] == solver);
  CHECK(p["flipped"] == 0);
  CHECK(p["constraint_residual"].get<double>() < 1e-6);
  CHECK(p["energy"].get<double>() <= p["initial_energy"].get<double>());
  CHECK(p["energy"].get<double>() >= 4.0 - 1e-9); // 4 is an isometry
  CHECK(p["energy_history"].size() >= 1);
  REQUIRE(p["cylinders"].size() == 3);
  for (const auto& c : p["cylinders"]) {
    CHECK(c["width"].get<double>() > 0);
    CHECK(c["height"].get<double>() > 0);
  }
}

TEST_CASE("cli param: with --force an existing folder keeps the files zipit did not write", "[cli][param]") {
  test::ScratchDir dir;
  const std::string mesh = write_t(dir);
  fs::create_directories(dir / "out");
  test::write_text(dir / "out" / "keep.txt", "mine\n");
  test::write_text(dir / "out" / "report.json", "old\n");
  const std::string args = "param " + mesh + " --labels " + (dir / "t.labels").string() + " --quiet --out " +
                           (dir / "out").string();
  const Run refused = zipit_cli(args, dir);
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Catch::Matchers::Contains("keep.txt"));
  CHECK(test::read_text(dir / "out" / "report.json") == "old\n");
  const Run run = zipit_cli(args + " --force", dir);
  REQUIRE(run.exit_code == 0);
  CHECK(fs::exists(dir / "out" / "keep.txt"));
  CHECK_NOTHROW(read_json(dir / "out" / "report.json")); // replaced
  CHECK(fs::exists(dir / "out" / "param.svg"));
  CHECK(entries_starting_with(dir.path(), ".out.tmp") == 0);
}

TEST_CASE("cli param: bad input exits with 2, one line on stderr, and leaves no folder",
          "[cli][param][errors]") {
  test::ScratchDir dir;
  const std::string mesh = write_t(dir);
  const std::string out = " --out " + (dir / "nested" / "out").string();
  Run run{};
  SECTION("bad labels file") {
    test::write_text(dir / "bad.labels", "0 1 x\n");
    run = zipit_cli("param " + mesh + " --labels " + (dir / "bad.labels").string() + out, dir);
    CHECK_THAT(run.err, Contains("line 1"));
  }
  SECTION("genus > 0 under --auto: cut open, no refusal") {
    write_mesh(dir / "torus.off", make_torus());
    const Run ok = zipit_cli("param " + (dir / "torus.off").string() + " --auto 3 --quiet --out " + (dir / "torus-out").string(), dir);
    CHECK(ok.exit_code == 0);
    run = zipit_cli("param " + mesh + " --auto 0" + out, dir); // 0 is neither K nor "from the shape"
  }
  SECTION("unknown solver") {
    run = zipit_cli("param " + mesh + " --labels " + (dir / "t.labels").string() + " --solver lbfgs" + out, dir);
    CHECK_THAT(run.err, Contains("lbfgs"));
  }
  SECTION("neither --labels nor --auto") {
    run = zipit_cli("param " + mesh + out, dir);
    CHECK_THAT(run.err, Contains("--auto") && Contains("--labels"));
  }
  SECTION("both --labels and --auto") {
    run = zipit_cli("param " + mesh + " --auto 3 --labels " + (dir / "t.labels").string() + out, dir);
  }
  SECTION("missing mesh") {
    run = zipit_cli("param " + (dir / "nope.off").string() + " --auto 3" + out, dir);
    CHECK_THAT(run.err, Contains("does not exist"));
  }
  CHECK(run.exit_code == 2);
  CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(dir / "nested"));
}

#endif // ZIPIT_CLI_PATH
