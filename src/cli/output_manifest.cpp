#include "output_manifest.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace zipit::cli {
namespace fs = std::filesystem;

namespace {

bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

} // namespace

std::set<std::string> read_manifest(const fs::path& dir) {
  std::set<std::string> names;
  std::ifstream in(dir / manifest_name, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (plain_name(line) && line != manifest_name) names.insert(line);
  }
  return names;
}

std::string manifest_text(const std::set<std::string>& names) {
  std::ostringstream out;
  out << "# zipit: the files its last run wrote into this folder (the next run replaces them)\n";
  for (const std::string& name : names) out << name << "\n";
  return out.str();
}

std::string first_foreign_entry(const fs::path& dir) {
  const std::set<std::string> owned = read_manifest(dir);
  std::set<std::string> foreign;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    // Only regular files can be zipit's: a folder or a link under a listed name is foreign too.
    const bool own = name == manifest_name ||
                     (owned.count(name) && it->symlink_status().type() == fs::file_type::regular);
    if (!own) foreign.insert(name);
  }
  return foreign.empty() ? std::string() : *foreign.begin();
}

} // namespace zipit::cli
