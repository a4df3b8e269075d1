#pragma once
// The exception types zipit throws for input a user can fix.
#include <stdexcept>
#include <string>

namespace zipit {

/// Bad input or impossible options: the message names the problem and, where it can, the fix.
/// The CLI maps it to exit code 2. Any other exception escaping zipit is an internal failure.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message);
};

/// A bad value of one option, named as the library spells it: the options struct's field path
/// ("spiral.windings", "unfold.bed_width", "width_mm"). what() is "<option>: <problem>". A
/// program with its own names for the options (the CLI's flags) reports
/// `its_name + ": " + problem()` instead.
class OptionError : public Error {
public:
  OptionError(std::string option, std::string problem);
  const std::string& option() const noexcept { return option_; }
  const std::string& problem() const noexcept { return problem_; }

private:
  std::string option_, problem_;
};

} // namespace zipit
