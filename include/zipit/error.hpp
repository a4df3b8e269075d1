#pragma once
// The one exception type zipit throws for input a user can fix.
#include <stdexcept>
#include <string>

namespace zipit {

/// Bad input or impossible options: the message names the problem and, where it can, the fix.
/// The CLI maps it to exit code 2. Any other exception escaping zipit is an internal failure.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message);
};

} // namespace zipit
