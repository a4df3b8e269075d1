// zipit's own STL reader. CGAL's was the base before; it was replaced because it (a) decides
// ASCII or binary by a case-sensitive "solid" at the start, so an upper-case ASCII file
// (`SOLID`/`FACET`, as some CAD programs write) was read as binary garbage and a binary file
// whose 80-byte header starts with "solid" as broken ASCII; (b) reports every problem as a bare
// "cannot parse". Here a binary file is recognised by the size it must have (84 + 50 n bytes for
// the n triangles it announces), ASCII keywords are read in any case, and messages name the line.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <map>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/detail/mesh_readers.hpp"
#include "zipit/mesh/detail/text_lines.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::detail {
namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t binary_header = 84, binary_triangle = 50;

// STL stores every triangle's corners again; equal positions become one vertex, numbered in
// the order they first appear.
class MergedPoints {
public:
  explicit MergedPoints(PolygonSoup& soup) : soup_(soup) {}
  std::size_t index(double x, double y, double z) {
    const auto [at, added] = index_.emplace(std::array<double, 3>{x, y, z}, soup_.points.size());
    if (added) soup_.points.emplace_back(x, y, z);
    return at->second;
  }

private:
  PolygonSoup& soup_;
  std::map<std::array<double, 3>, std::size_t> index_;
};

std::string lower(std::string word) {
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return word;
}

// Whether the file starts (after blanks and a UTF-8 byte-order mark) with "solid" in any case.
bool starts_with_solid(const char* head, std::size_t got) {
  std::string text(head, got);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  const std::size_t start = text.find_first_not_of(" \t\r\n");
  return start != std::string::npos && lower(text.substr(start, 5)) == "solid";
}

PolygonSoup read_binary(std::istream& in, std::uint32_t triangles) {
  PolygonSoup soup;
  MergedPoints points(soup);
  in.seekg(std::streamoff(binary_header));
  char record[binary_triangle];
  for (std::uint32_t t = 0; t < triangles && in.read(record, binary_triangle); ++t) {
    float xyz[12]; // normal, then three corners; little-endian as on every platform zipit builds for
    std::memcpy(xyz, record, sizeof xyz);
    std::vector<std::size_t> triangle;
    for (int c = 1; c <= 3; ++c) triangle.push_back(points.index(xyz[3 * c], xyz[3 * c + 1], xyz[3 * c + 2]));
    soup.polygons.push_back(std::move(triangle));
  }
  return soup;
}

PolygonSoup read_ascii(std::istream& in, const fs::path& path) {
  const std::string source = "STL file " + quoted(path);
  skip_byte_order_mark(in, source);
  TokenLines lines(in, source, 0);
  PolygonSoup soup;
  MergedPoints points(soup);
  bool in_solid = false, in_facet = false;
  std::vector<std::size_t> corners;
  while (lines.next()) {
    const std::vector<std::string>& t = lines.tokens();
    const std::string keyword = lower(t[0]);
    const std::string facet = "facet " + std::to_string(soup.polygons.size());
    if (keyword == "solid") {
      if (in_solid) throw Error(lines.where() + "'solid' inside a solid (missing 'endsolid')");
      in_solid = true;
    } else if (keyword == "endsolid") {
      if (in_facet) throw Error(lines.where() + "'endsolid' inside " + facet + " (missing 'endfacet')");
      in_solid = false;
    } else if (keyword == "facet") {
      if (!in_solid || in_facet) throw Error(lines.where() + "'facet' outside a solid or inside another facet");
      in_facet = true;
      corners.clear();
    } else if (keyword == "vertex") {
      if (!in_facet) throw Error(lines.where() + "'vertex' outside a facet");
      if (t.size() < 4) throw Error(lines.where() + "a vertex of " + facet + " needs three coordinates");
      const std::string what = "a vertex of " + facet;
      corners.push_back(points.index(real_number(t[1], lines.where(), what), real_number(t[2], lines.where(), what),
                                     real_number(t[3], lines.where(), what)));
    } else if (keyword == "endfacet") {
      if (corners.size() < 3) {
        throw Error(lines.where() + facet + " has " + std::to_string(corners.size()) + " vertices; a facet needs 3");
      }
      soup.polygons.push_back(corners);
      in_facet = false;
    } else if (keyword != "outer" && keyword != "endloop") {
      throw Error(lines.where() + "'" + shown_token(t[0]) + "' is not an STL keyword (solid, facet, vertex, ...)");
    }
  }
  if (in_solid) {
    throw Error(source + " is truncated: it ends inside " +
                (in_facet ? "facet " + std::to_string(soup.polygons.size()) : std::string("the solid")) +
                " (no 'endsolid')");
  }
  return soup;
}

} // namespace

PolygonSoup read_stl(std::istream& in, std::uintmax_t size, const fs::path& path) {
  char head[binary_header] = {};
  in.read(head, sizeof head);
  const std::size_t got = std::size_t(in.gcount());
  in.clear();
  in.seekg(0);
  std::uint32_t triangles = 0;
  if (got == binary_header) std::memcpy(&triangles, head + 80, 4);
  const std::uintmax_t expected = binary_header + binary_triangle * std::uintmax_t(triangles);
  if (got == binary_header && size == expected) return read_binary(in, triangles);
  if (starts_with_solid(head, got)) return read_ascii(in, path);
  if (got < binary_header) {
    throw Error("STL file " + quoted(path) + " is truncated: " + std::to_string(size) +
                " bytes, less than the 84-byte header of a binary STL");
  }
  // A binary file of the wrong size: a cut-off download is named as such, and a corrupt count
  // cannot make the reader reserve gigabytes.
  throw Error("binary STL file " + quoted(path) + " announces " + std::to_string(triangles) +
              " triangles, so it should be " + std::to_string(expected) + " bytes, but it is " +
              std::to_string(size) + (size < expected ? " (truncated)" : " (corrupt header)"));
}

} // namespace zipit::detail
