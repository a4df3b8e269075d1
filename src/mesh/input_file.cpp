#include "zipit/mesh/detail/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::detail {
namespace fs = std::filesystem;

std::uintmax_t check_input_file(const fs::path& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    std::error_code link_ec;
    if (fs::is_symlink(fs::symlink_status(path, link_ec))) {
      throw Error(what + " " + quoted(path) + " is a symbolic link to " + quoted(fs::read_symlink(path, link_ec)) +
                  ", which does not exist");
    }
    throw Error(what + " " + quoted(path) + " does not exist");
  }
  // Anything else stat() refuses (a symbolic link loop, a name too long, a folder on the way
  // that may not be entered) is named by the system's own words, not as "does not exist".
  if (ec) throw Error("cannot read " + what + " " + quoted(path) + ": " + ec.message());
  if (fs::is_directory(status)) throw Error(what + " " + quoted(path) + " is a directory, not a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error("cannot read " + what + " " + quoted(path) + ": " + ec.message());
  return size;
}

std::ifstream open_input_file(const fs::path& path, const std::string& what) {
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw Error("cannot open " + what + " " + quoted(path) + " for reading" +
                (error ? ": " + std::string(std::strerror(error)) : std::string()));
  }
  return in;
}

} // namespace zipit::detail
