#include "zipit/error.hpp"

namespace zipit {

Error::Error(const std::string& message) : std::runtime_error(message) {}

} // namespace zipit
