#include "zipit/mesh/error.hpp"

#include <utility>

namespace zipit {

Error::Error(const std::string& message) : std::runtime_error(message) {}

OptionError::OptionError(std::string option, std::string problem)
    : Error(option + ": " + problem), option_(std::move(option)), problem_(std::move(problem)) {}

} // namespace zipit
