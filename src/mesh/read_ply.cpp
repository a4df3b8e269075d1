// PLY through CGAL's reader, which stays the base: PLY has ASCII and two binary encodings and
// any property types and list sizes, which CGAL reads correctly. What it gets wrong for zipit is
// checked around it: before, a vertex element without x, y or z (CGAL reads the missing one as
// 0: a flat mesh); after, negative indices (stored into size_t, they read 18446744073709551613).
#include <algorithm>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <CGAL/IO/PLY.h>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/detail/mesh_readers.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::detail {
namespace fs = std::filesystem;

namespace {

// The header (ASCII in every encoding): the vertex element must have x, y and z.
void check_header(std::istream& in, const std::string& source) {
  std::string line, word, element;
  std::vector<std::string> vertex_properties;
  bool has_vertices = false, ended = false;
  for (int n = 0; !ended && n < 10000 && std::getline(in, line); ++n) {
    std::istringstream words(line);
    if (!(words >> word)) continue;
    if (n == 0 && word != "ply") throw Error(source + " does not start with 'ply'; is it a PLY file?");
    if (word == "element") {
      words >> element;
      has_vertices = has_vertices || element == "vertex";
    } else if (word == "property" && element == "vertex") {
      std::string type, name;
      words >> type >> name;
      vertex_properties.push_back(type == "list" ? "" : name);
    } else if (word == "end_header") {
      ended = true;
    }
  }
  in.clear();
  in.seekg(0);
  if (!ended) throw Error(source + " has no 'end_header' line (truncated or not a PLY file)");
  if (!has_vertices) throw Error(source + " has no 'element vertex'");
  for (const char* axis : {"x", "y", "z"}) {
    if (std::find(vertex_properties.begin(), vertex_properties.end(), axis) == vertex_properties.end()) {
      throw Error(source + ": its vertices have no '" + axis +
                  "' property; zipit needs 3D points (properties x, y and z)");
    }
  }
}

void check_no_negative_index(const PolygonSoup& soup, const std::string& source) {
  constexpr std::size_t largest_signed = std::size_t(std::numeric_limits<long long>::max());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    for (std::size_t v : soup.polygons[f]) {
      if (v > largest_signed) {
        throw Error(source + ": face " + std::to_string(f) + " refers to vertex " +
                    std::to_string(static_cast<long long>(v)) + "; PLY vertex indices count from 0");
      }
    }
  }
}

} // namespace

PolygonSoup read_ply(std::istream& in, const fs::path& path) {
  const std::string source = "PLY file " + quoted(path);
  check_header(in, source);
  PolygonSoup soup;
  bool ok = false;
  try {
    ok = CGAL::IO::read_PLY(in, soup.points, soup.polygons);
  } catch (const std::exception& e) {
    throw Error("cannot parse " + source + ": " + e.what());
  }
  if (!ok) throw Error("cannot parse " + source + " (malformed or truncated)");
  check_no_negative_index(soup, source);
  return soup;
}

} // namespace zipit::detail
