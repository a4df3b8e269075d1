// zipit's own reader for ASCII OFF: strict, line by line, with messages naming the line. CGAL's
// scanner turns a negative corner count into a huge size_t (undefined behaviour, found by
// fuzzing), reports every problem as one "cannot parse", and stops silently after the faces the
// header announces (a face listed beyond them was lost: a hole). Binary and 4D OFF are refused.
#include <algorithm>
#include <iterator>
#include <sstream>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/detail/mesh_readers.hpp"
#include "zipit/mesh/detail/text_lines.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::detail {
namespace fs = std::filesystem;

namespace {

struct OffCounts {
  long long vertices = 0, faces = 0;
  std::size_t line = 0; // where the counts are
};

// A header that announces far more elements than the file can hold is refused before any
// memory is reserved for them. Shortest possible ASCII records: "0 0 0\n" and "3 0 1 2\n".
void check_counts_fit(const OffCounts& c, std::uintmax_t file_size, const fs::path& path) {
  if (6.0 * double(c.vertices) + 8.0 * double(c.faces) > double(file_size) + 64.0) {
    throw Error("OFF file " + quoted(path) + " announces " + std::to_string(c.vertices) + " vertices and " +
                std::to_string(c.faces) + " faces, but holds only " + std::to_string(file_size) +
                " bytes (truncated or corrupt header)");
  }
}

OffCounts read_header(TokenLines& lines, const fs::path& path) {
  if (!lines.next()) throw Error("OFF file " + quoted(path) + " holds only comments or blank lines");
  std::vector<std::string> t = lines.tokens();
  static const char* const headers[] = {"OFF", "COFF", "NOFF", "CNOFF", "NCOFF"};
  if (t.size() > 1 && t[1] == "BINARY") {
    throw Error("OFF file " + quoted(path) +
                " is binary OFF, which zipit does not read; save it as ASCII OFF, OBJ, PLY or STL");
  }
  if (std::find(std::begin(headers), std::end(headers), t[0]) == std::end(headers)) {
    throw Error("OFF file " + quoted(path) + " starts with '" + shown_token(t[0], 16) +
                "', not with an OFF header (OFF, COFF, NOFF, CNOFF); is it an OFF file?");
  }
  t.erase(t.begin());
  if (t.empty()) {
    if (!lines.next()) throw Error(lines.where() + "the header has no vertex and face counts");
    t = lines.tokens();
  }
  if (t.size() < 2) throw Error(lines.where() + "the header needs vertex and face counts");
  OffCounts c;
  c.vertices = whole_number(t[0], lines.where(), "vertex count");
  c.faces = whole_number(t[1], lines.where(), "face count");
  c.line = lines.line();
  if (c.vertices < 0 || c.faces < 0) throw Error(lines.where() + "negative vertex or face count");
  return c;
}

void read_vertices(TokenLines& lines, const OffCounts& c, const fs::path& path, PolygonSoup& soup) {
  for (long long i = 0; i < c.vertices; ++i) {
    if (!lines.next()) {
      throw Error("OFF file " + quoted(path) + " is truncated: it announces " + std::to_string(c.vertices) +
                  " vertices but ends after " + std::to_string(i));
    }
    const std::vector<std::string>& t = lines.tokens();
    if (t.size() < 3) throw Error(lines.where() + "vertex " + std::to_string(i) + " needs three coordinates");
    const std::string what = "vertex " + std::to_string(i);
    soup.points.emplace_back(real_number(t[0], lines.where(), what), real_number(t[1], lines.where(), what),
                             real_number(t[2], lines.where(), what));
  }
}

void read_faces(TokenLines& lines, const OffCounts& c, const fs::path& path, PolygonSoup& soup) {
  for (long long f = 0; f < c.faces; ++f) {
    if (!lines.next()) {
      throw Error("OFF file " + quoted(path) + " is truncated: it announces " + std::to_string(c.faces) +
                  " faces but ends after " + std::to_string(f));
    }
    const std::vector<std::string>& t = lines.tokens();
    const long long n = whole_number(t[0], lines.where(), "corner count");
    if (n < 0 || n > 1000000 || std::size_t(n) + 1 > t.size()) {
      throw Error(lines.where() + "face " + std::to_string(f) + " announces " + t[0] + " corners but lists " +
                  std::to_string(t.size() - 1) + " numbers");
    }
    std::vector<std::size_t> face;
    for (std::size_t k = 1; k <= std::size_t(n); ++k) {
      const long long v = whole_number(t[k], lines.where(), "vertex index");
      if (v < 0 || v >= c.vertices) {
        throw Error("face " + std::to_string(f) + " refers to vertex " + t[k] + ", but the mesh has only " +
                    std::to_string(c.vertices) + " vertices (OFF file " + quoted(path) + ", line " +
                    std::to_string(lines.line()) + ")");
      }
      face.push_back(std::size_t(v));
    }
    soup.polygons.push_back(std::move(face));
  }
}

// Anything after the last announced face: another face (the header's count is wrong; reading
// on would guess) or garbage (a damaged or concatenated file). Both are refused by line.
void check_nothing_follows(TokenLines& lines, const OffCounts& c) {
  if (!lines.next()) return;
  const std::vector<std::string>& t = lines.tokens();
  bool looks_like_face = t.size() >= 4;
  for (const std::string& w : t) looks_like_face = looks_like_face && w.find_first_not_of("0123456789") == std::string::npos;
  if (looks_like_face) {
    throw Error(lines.where() + "a face beyond the " + std::to_string(c.faces) +
                " faces the header announces (line " + std::to_string(c.line) +
                "); correct the face count in the header");
  }
  throw Error(lines.where() + "unexpected '" + shown_token(t[0]) + "' after the last of the " +
              std::to_string(c.faces) + " faces the header announces (line " + std::to_string(c.line) +
              "); remove it or correct the counts");
}

} // namespace

PolygonSoup read_off(std::istream& in, std::uintmax_t file_size, const fs::path& path) {
  const std::string source = "OFF file " + quoted(path);
  skip_byte_order_mark(in, source);
  TokenLines lines(in, source);
  const OffCounts counts = read_header(lines, path);
  check_counts_fit(counts, file_size, path);
  PolygonSoup soup;
  read_vertices(lines, counts, path, soup);
  read_faces(lines, counts, path, soup);
  check_nothing_follows(lines, counts);
  return soup;
}

} // namespace zipit::detail
