#pragma once
// Running the built zipit program from a test: exit code and what it printed on stderr.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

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

} // namespace zipit::test
