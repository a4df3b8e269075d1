#pragma once
// Running the built zipit program from a test: exit code and what it printed on stderr.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include "test_support.hpp"

namespace zipit::test {

struct Run {
  int exit_code;
  std::string err;
};

/// Runs `zipit ARGS` with stdout and stderr captured in `dir`.
inline Run zipit_cli(const std::string& args, const test::ScratchDir& dir) {
  const auto err_file = dir / "stderr.txt";
  const std::string command = std::string(ZIPIT_CLI_PATH) + " " + args + " > " + (dir / "stdout.txt").string() +
                              " 2> " + err_file.string();
  const int status = std::system(command.c_str());
  std::ifstream in(err_file);
  std::stringstream err;
  err << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err.str()};
}

/// A file of the source tree's data/ folder (ZIPIT_SOURCE_DIR is set by tests/CMakeLists.txt).
inline std::filesystem::path project_data(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(ZIPIT_SOURCE_DIR) / "data" / name;
  INFO("project data file " << p);
  REQUIRE(std::filesystem::is_regular_file(p));
  return p;
}

/// A path quoted for the shell (test paths have no single quotes).
inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// "MESH --labels LABELS" for the bundled T shape.
inline std::string t_shape_args() {
  return quoted(project_data("t_shape.off")) + " --labels " + quoted(project_data("t_shape.labels"));
}

/// The names in a folder.
inline std::set<std::string> entries(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// A refusal as the contract wants it: exit code 2 and one line on stderr that names the problem.
inline void check_one_line_error(const Run& run, const std::string& phrase) {
  INFO("stderr: " << run.err);
  CHECK(run.exit_code == 2);
  CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  CHECK((!run.err.empty() && run.err.back() == '\n'));
  CHECK_THAT(run.err, Catch::Matchers::Contains(phrase));
}

} // namespace zipit::test
