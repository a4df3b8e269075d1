#pragma once
// Writing a file so that it appears complete or not at all (no half-written outputs).
#include <filesystem>
#include <string>

namespace zipit::detail {

/// 'path', quoted for messages.
std::string quoted(const std::filesystem::path& path);

/// Writes `content` to `path` + ".tmp", then renames it to `path`. Throws zipit::Error naming
/// `what` (e.g. "SVG file") and the path when the folder is missing or the write fails.
void write_file_atomically(const std::filesystem::path& path, const std::string& content, const std::string& what);

} // namespace zipit::detail
