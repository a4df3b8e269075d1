#include "zipit/mesh/detail/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include "zipit/mesh/error.hpp"

namespace zipit::detail {
namespace fs = std::filesystem;

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

void write_file_atomically(const fs::path& path, const std::string& content, const std::string& what) {
  const fs::path parent = path.parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw Error("cannot write " + what + " " + quoted(path) + ": folder " + quoted(parent) +
                " does not exist");
  }
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write " + what + " " + quoted(path) + " (cannot create " + quoted(tmp) + ")");
    out.write(content.data(), std::streamsize(content.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw Error("failed while writing " + what + " " + quoted(path) + " (disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error("cannot write " + what + " " + quoted(path) + ": " + ec.message());
  }
}

} // namespace zipit::detail
