#pragma once
// Helpers for the tests: scratch folders, small files, and the cached CGAL meshes.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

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

} // namespace zipit::test
