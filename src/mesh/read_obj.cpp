// zipit's own reader for Wavefront OBJ, strict like the OFF one. CGAL's reader was the base
// before; it was replaced because it (a) skips to the next *space* after each face corner, so a
// face written with tabs reads as one corner; (b) refuses a whole file over one `l` line;
// (c) turns index 0 and out-of-range indices into a bare "cannot parse", and after it zipit could
// only name 0-based indices the user never wrote. Here every message names the line and the
// index as written (1-based; negative ones are OBJ's relative references and are resolved).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/detail/mesh_readers.hpp"
#include "zipit/mesh/detail/text_lines.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::detail {
namespace fs = std::filesystem;

namespace {

// Elements other than faces: what they describe is not a surface, so they are skipped (noted).
const std::set<std::string> non_face_elements{"l",   "p",    "curv", "curv2", "surf", "cstype", "deg", "bmat",
                                              "step", "parm", "trim", "hole",  "scrv", "sp",     "end", "con"};
// Statements that change nothing zipit reads: texture and normal data, grouping, materials,
// display attributes.
const std::set<std::string> ignored_statements{
    "vt", "vn", "vp", "g", "o", "s", "mg", "usemtl", "mtllib", "maps", "usemap", "bevel", "c_interp",
    "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh"};

struct ObjReader {
  TokenLines& lines;
  PolygonSoup soup;
  std::vector<std::size_t> face_lines;            // the line of each face, for later messages
  std::map<std::string, std::size_t> skipped;     // non-face element -> how many
  std::size_t first_skipped_line = 0;

  void vertex() {
    const std::vector<std::string>& t = lines.tokens();
    const std::string what = "vertex " + std::to_string(soup.points.size() + 1);
    if (t.size() < 4) throw Error(lines.where() + what + " needs three coordinates");
    soup.points.emplace_back(real_number(t[1], lines.where(), what), real_number(t[2], lines.where(), what),
                             real_number(t[3], lines.where(), what));
  }

  // One corner "v", "v/vt", "v//vn" or "v/vt/vn": the vertex, 0-based. Positive indices may
  // point ahead (checked once all vertices are read); negative ones count back from here.
  std::size_t corner(const std::string& token, std::size_t face) {
    const std::string written = token.substr(0, token.find('/'));
    const std::string what = "a corner of face " + std::to_string(face);
    const long long i = whole_number(written, lines.where(), what);
    if (i == 0) throw Error(lines.where() + "face " + std::to_string(face) + " refers to vertex 0; OBJ counts vertices from 1");
    if (i > 0) return std::size_t(i - 1);
    const long long back = static_cast<long long>(soup.points.size()) + i;
    if (back < 0) {
      throw Error(lines.where() + "face " + std::to_string(face) + " refers to vertex " + written + " (" +
                  std::to_string(-i) + " back), but only " + std::to_string(soup.points.size()) +
                  " vertices come before it");
    }
    return std::size_t(back);
  }

  void face() {
    const std::vector<std::string>& t = lines.tokens();
    const std::size_t f = soup.polygons.size();
    if (t.size() < 4) {
      throw Error(lines.where() + "face " + std::to_string(f) + " has " + std::to_string(t.size() - 1) +
                  " corners; a face needs at least 3");
    }
    std::vector<std::size_t> polygon;
    for (std::size_t k = 1; k < t.size(); ++k) polygon.push_back(corner(t[k], f));
    soup.polygons.push_back(std::move(polygon));
    face_lines.push_back(lines.line());
  }

  void statement() {
    const std::string& keyword = lines.tokens()[0];
    if (keyword == "v") vertex();
    else if (keyword == "f" || keyword == "fo") face();
    else if (non_face_elements.count(keyword)) {
      if (!first_skipped_line) first_skipped_line = lines.line();
      ++skipped[keyword];
    } else if (!ignored_statements.count(keyword)) {
      throw Error(lines.where() + "'" + shown_token(keyword) + "' is not an OBJ statement (v, f, vt, vn, g, o, ...)");
    }
  }

  // Forward references are legal OBJ, so positive indices are checked at the end.
  void check_forward_indices() const {
    for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
      for (std::size_t v : soup.polygons[f]) {
        if (v >= soup.points.size()) {
          throw Error(lines.source() + ", line " + std::to_string(face_lines[f]) + ": face " + std::to_string(f) +
                      " refers to vertex " + std::to_string(v + 1) + ", but the file has only " +
                      std::to_string(soup.points.size()) + " vertices (OBJ counts them from 1)");
        }
      }
    }
  }

  std::string skipped_list() const {
    std::string list;
    for (const auto& [keyword, count] : skipped) {
      list += (list.empty() ? "" : ", ") + std::to_string(count) + " '" + keyword + "'";
    }
    return list;
  }
};

} // namespace

PolygonSoup read_obj(std::istream& in, const fs::path& path) {
  const std::string source = "OBJ file " + quoted(path);
  skip_byte_order_mark(in, source);
  TokenLines lines(in, source, '#', true);
  ObjReader reader{lines, {}, {}, {}, 0};
  while (lines.next()) reader.statement();
  reader.check_forward_indices();
  if (!reader.skipped.empty()) {
    if (reader.soup.polygons.empty()) {
      throw Error(source + " holds no faces, only " + reader.skipped_list() +
                  " elements (lines, points or curves); zipit needs a surface made of faces");
    }
    reader.soup.notes.push_back("skipped " + reader.skipped_list() + " elements of the OBJ file (from line " +
                                std::to_string(reader.first_skipped_line) + "): zipit reads only its faces");
  }
  return std::move(reader.soup);
}

} // namespace zipit::detail
