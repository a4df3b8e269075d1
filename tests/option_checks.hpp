#pragma once
// Checking that options' validate() names a bad value by the library's field path.
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "zipit/mesh/error.hpp"

namespace zipit::test {

/// The option path validate() throws for `options`, "" if it accepts them. The problem text
/// must not name a command-line flag.
template <class Options> std::string rejected_option(const Options& options) {
  try {
    options.validate();
  } catch (const OptionError& e) {
    CHECK_THAT(e.problem(), !Catch::Contains("--"));
    return e.option();
  }
  return "";
}

/// Each change to default options must be refused under its option path.
template <class Options>
void check_rejected(const std::vector<std::pair<std::function<void(Options&)>, std::string>>& cases) {
  CHECK(rejected_option(Options{}).empty());
  for (const auto& [change, path] : cases) {
    Options o;
    change(o);
    CHECK(rejected_option(o) == path);
  }
}

} // namespace zipit::test
