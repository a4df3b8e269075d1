#pragma once
// Opening an input file (mesh or labels) with the real reason when it cannot be read.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace zipit::detail {

/// The size of the regular file `path`. Throws zipit::Error naming `what` ("mesh file") and the
/// path when it does not exist, is a broken symbolic link, a directory, or cannot be inspected
/// (symbolic link loop, name too long, no permission: the system's own reason).
std::uintmax_t check_input_file(const std::filesystem::path& path, const std::string& what);

/// `path` opened for binary reading; throws zipit::Error with the system's reason on failure.
std::ifstream open_input_file(const std::filesystem::path& path, const std::string& what);

} // namespace zipit::detail
