#pragma once
// Helpers for the tests: scratch folders, small files, the cached CGAL meshes, SVG groups and
// the Python used to check XML.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <optional>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>
#include <iterator>

#include "zipit/mesh/mesh_io.hpp"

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

/// The cached CGAL mesh `name`, or nothing, with a warning that the test skips it.
inline std::optional<Mesh> cgal_test_mesh(const std::string& name) {
  const fs::path file = cgal_mesh(name);
  if (file.empty()) {
    WARN("skipped: " << name << ".off not found in " << cgal_mesh_dir() << " (run scripts/fetch-test-data.sh)");
    return std::nullopt;
  }
  return read_mesh(file).mesh;
}

/// The text of the element <g id="ID" ...> ... </g>, nested groups included.
inline std::string svg_group(const std::string& svg, const std::string& id) {
  const std::size_t start = svg.find("<g id=\"" + id + "\"");
  REQUIRE(start != std::string::npos);
  int depth = 0;
  for (std::size_t at = start; at < svg.size(); ++at) {
    if (svg.compare(at, 2, "<g") == 0) ++depth;
    if (svg.compare(at, 4, "</g>") == 0 && --depth == 0) return svg.substr(start, at + 4 - start);
  }
  FAIL("group " << id << " is not closed");
  return {};
}

/// The first Python 3 that can import `module` ("" if none): the pyenv one on PATH or Debian's,
/// where apt-installed modules such as ezdxf live.
inline std::string python_with(const std::string& module) {
  for (const std::string py : {"python3", "/usr/bin/python3"}) {
    if (std::system((py + " -c 'import " + module + "' >/dev/null 2>&1").c_str()) == 0) return py;
  }
  return "";
}

/// Whether Python's XML parser accepts the file; true with a warning when there is no Python.
inline bool parses_as_xml(const fs::path& file) {
  const std::string py = python_with("xml.dom.minidom");
  if (py.empty()) {
    WARN("python3 not found: XML well-formedness not checked");
    return true;
  }
  const std::string cmd = py + " -c 'import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])' '" +
                          file.string() + "'";
  return std::system(cmd.c_str()) == 0;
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
