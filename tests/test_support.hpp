#pragma once
// Helpers for the tests: scratch folders, small files, and the cached CGAL meshes.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>
#include <iterator>

namespace zipit::test {

namespace fs = std::filesystem;

/// A fresh folder under the system temp dir, removed when the object dies.
class ScratchDir {
public:
  ScratchDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("zipit-test-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  fs::path operator/(const std::string& name) const { return path_ / name; }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

inline fs::path write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

/// Where scripts/fetch-test-data.sh cached the libcgal-demo meshes ("" if unknown).
inline fs::path cgal_mesh_dir() {
  if (const char* dir = std::getenv("ZIPIT_DATA_DIR")) return dir;
  if (const char* home = std::getenv("HOME")) return fs::path(home) / ".cache/zipit/cgal-meshes";
  return {};
}

/// Path of a cached CGAL mesh, or empty when it is not there (the test should then skip).
inline fs::path cgal_mesh(const std::string& name) {
  fs::path p = cgal_mesh_dir() / (name + ".off");
  return fs::exists(p) ? p : fs::path();
}

/// The whole file as a string.
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// How often `what` occurs in `text`.
inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every opened tag is closed, in order (a simple check: no attributes hold '<' or '>').
inline bool tags_balanced(const std::string& svg) {
  std::vector<std::string> open;
  for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = svg.substr(at + 1, end - at - 1);
    if (tag[0] == '?' || tag[0] == '!') continue;
    const std::string name = tag.substr(tag[0] == '/', tag.find_first_of(" />", 1) - (tag[0] == '/'));
    if (tag[0] == '/') {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(name);
    }
  }
  return open.empty();
}

} // namespace zipit::test
