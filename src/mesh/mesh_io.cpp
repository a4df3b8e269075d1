#include "zipit/mesh/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {
namespace fs = std::filesystem;

namespace {

using detail::quoted;

const char* format_name(MeshFormat format) {
  switch (format) {
  case MeshFormat::off: return "OFF";
  case MeshFormat::obj: return "OBJ";
  case MeshFormat::ply: return "PLY";
  case MeshFormat::stl: return "STL";
  }
  return "?";
}

// A header that announces far more elements than the file can hold is refused before CGAL's
// reader reserves memory for them.
void check_off_header_fits(std::istream& in, std::uintmax_t file_size, const fs::path& path) {
  std::string token;
  std::vector<std::string> words;
  std::string line;
  while (words.size() < 4 && std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream tokens(line);
    while (words.size() < 4 && tokens >> token) words.push_back(token);
  }
  in.clear();
  in.seekg(0);
  if (words.empty() || words[0].find("OFF") == std::string::npos) return; // CGAL will complain
  if (words.size() > 1 && words[1] == "BINARY") return;
  if (words.size() < 4) return;
  try {
    const double vertices = std::stod(words[1]), faces = std::stod(words[2]);
    // Shortest possible ASCII records: "0 0 0\n" and "3 0 1 2\n".
    if (vertices < 0 || faces < 0 || 6.0 * vertices + 8.0 * faces > double(file_size) + 64.0) {
      throw Error("OFF file " + quoted(path) + " announces " + words[1] + " vertices and " +
                  words[2] + " faces, but holds only " + std::to_string(file_size) +
                  " bytes (truncated or corrupt header)");
    }
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
  }
}

// zipit's own reader for ASCII OFF ("OFF", "COFF", "NOFF", "CNOFF", "NCOFF"): strict, line by
// line, with messages naming the line. CGAL's scanner turns a negative corner count into a huge
// size_t (undefined behaviour, found by fuzzing) and reports every problem as one "cannot parse".
// CGAL's OFF scanner is not used at all: binary and 4D OFF are refused with a message.
void read_ascii_off(std::istream& in, const fs::path& path, PolygonSoup& soup) {
  std::string line;
  std::size_t line_number = 0;
  // The next line with content, comments removed, as tokens.
  auto next_tokens = [&](std::vector<std::string>& tokens) {
    tokens.clear();
    while (tokens.empty() && std::getline(in, line)) {
      ++line_number;
      std::istringstream words(line.substr(0, line.find('#')));
      std::string w;
      while (words >> w) tokens.push_back(w);
    }
    return !tokens.empty();
  };
  auto where = [&] { return "OFF file " + quoted(path) + ", line " + std::to_string(line_number) + ": "; };
  auto whole = [&](const std::string& w, const char* what) {
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(w, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != w.size()) throw Error(where() + "'" + w + "' is not a whole number (" + what + ")");
    return v;
  };
  std::vector<std::string> t;
  if (!next_tokens(t)) throw Error("OFF file " + quoted(path) + " holds only comments or blank lines");
  static const char* const headers[] = {"OFF", "COFF", "NOFF", "CNOFF", "NCOFF"};
  if (t.size() > 1 && t[1] == "BINARY") {
    throw Error("OFF file " + quoted(path) + " is binary OFF, which zipit does not read; save it as ASCII OFF, OBJ, PLY or STL");
  }
  if (std::find(std::begin(headers), std::end(headers), t[0]) == std::end(headers)) {
    std::string shown;
    for (char ch : t[0].substr(0, 16)) shown += std::isprint(static_cast<unsigned char>(ch)) ? ch : '?';
    throw Error("OFF file " + quoted(path) + " starts with '" + shown +
                "', not with an OFF header (OFF, COFF, NOFF, CNOFF); is it an OFF file?");
  }
  std::vector<std::string> counts(t.begin() + 1, t.end());
  if (counts.empty() && !next_tokens(counts)) throw Error(where() + "the header has no vertex and face counts");
  if (counts.size() < 2) throw Error(where() + "the header needs vertex and face counts");
  const long long nv = whole(counts[0], "vertex count"), nf = whole(counts[1], "face count");
  if (nv < 0 || nf < 0) throw Error(where() + "negative vertex or face count");
  for (long long i = 0; i < nv; ++i) {
    if (!next_tokens(t)) {
      throw Error("OFF file " + quoted(path) + " is truncated: it announces " + std::to_string(nv) +
                  " vertices but ends after " + std::to_string(i));
    }
    if (t.size() < 3) throw Error(where() + "vertex " + std::to_string(i) + " needs three coordinates");
    double c[3];
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      c[k] = std::strtod(t[std::size_t(k)].c_str(), &end);
      if (end == t[std::size_t(k)].c_str() || *end != '\0') {
        throw Error(where() + "'" + t[std::size_t(k)] + "' is not a number (vertex " + std::to_string(i) + ")");
      }
    }
    soup.points.emplace_back(c[0], c[1], c[2]);
  }
  for (long long f = 0; f < nf; ++f) {
    if (!next_tokens(t)) {
      throw Error("OFF file " + quoted(path) + " is truncated: it announces " + std::to_string(nf) +
                  " faces but ends after " + std::to_string(f));
    }
    const long long n = whole(t[0], "corner count");
    if (n < 0 || n > 1000000 || std::size_t(n) + 1 > t.size()) {
      throw Error(where() + "face " + std::to_string(f) + " announces " + t[0] + " corners but lists " +
                  std::to_string(t.size() - 1) + " numbers");
    }
    std::vector<std::size_t> face;
    for (long long k = 1; k <= n; ++k) {
      const long long v = whole(t[std::size_t(k)], "vertex index");
      if (v < 0 || v >= nv) {
        throw Error("face " + std::to_string(f) + " refers to vertex " + t[std::size_t(k)] + ", but the mesh has only " +
                    std::to_string(nv) + " vertices (OFF file " + quoted(path) + ", line " +
                    std::to_string(line_number) + ")");
      }
      face.push_back(std::size_t(v));
    }
    soup.polygons.push_back(std::move(face));
  }
}

} // namespace

MeshFormat mesh_format_from_path(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".off") return MeshFormat::off;
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".ply") return MeshFormat::ply;
  if (ext == ".stl") return MeshFormat::stl;
  throw Error("unknown mesh format " + (ext.empty() ? std::string("(no extension)") : "'" + ext + "'") +
              " of " + quoted(path) + "; zipit reads .off, .obj, .ply and .stl");
}

// A binary STL (one that does not start with "solid") holds exactly 84 + 50 n bytes for the n
// triangles its header announces. Checked here so a cut-off download is named as such instead
// of as a parse failure, and a corrupt count cannot make the reader reserve gigabytes.
void check_binary_stl_size(std::istream& in, std::uintmax_t size, const fs::path& path) {
  char head[84] = {};
  in.read(head, sizeof head);
  const std::streamsize got = in.gcount();
  in.clear();
  in.seekg(0);
  if (got >= 5 && std::string(head, 5) == "solid") return; // ASCII (or a binary one that says "solid")
  if (got < 84) {
    throw Error("STL file " + quoted(path) + " is truncated: " + std::to_string(size) +
                " bytes, less than the 84-byte header of a binary STL");
  }
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, head + 80, 4); // little-endian, as on every platform zipit builds for
  const std::uintmax_t expected = 84 + 50 * std::uintmax_t(triangles);
  if (size != expected) {
    throw Error("binary STL file " + quoted(path) + " announces " + std::to_string(triangles) + " triangles, so it should be " +
                std::to_string(expected) + " bytes, but it is " + std::to_string(size) +
                (size < expected ? " (truncated)" : " (corrupt header)"));
  }
}

PolygonSoup read_polygon_soup(const fs::path& path) {
  const MeshFormat format = mesh_format_from_path(path);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw Error("mesh file " + quoted(path) + " does not exist");
  if (fs::is_directory(status)) throw Error("mesh file " + quoted(path) + " is a directory");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error("cannot read mesh file " + quoted(path) + ": " + ec.message());
  if (size == 0) throw Error("mesh file " + quoted(path) + " is empty");

  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open mesh file " + quoted(path) + " for reading");

  PolygonSoup soup;
  bool ok = false;
  try {
    switch (format) {
    case MeshFormat::off:
      check_off_header_fits(in, size, path);
      read_ascii_off(in, path, soup);
      ok = true;
      break;
    case MeshFormat::obj: ok = CGAL::IO::read_OBJ(in, soup.points, soup.polygons); break;
    case MeshFormat::ply: ok = CGAL::IO::read_PLY(in, soup.points, soup.polygons); break;
    case MeshFormat::stl:
      check_binary_stl_size(in, size, path);
      ok = CGAL::IO::read_STL(in, soup.points, soup.polygons);
      break;
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("cannot parse " + std::string(format_name(format)) + " file " + quoted(path) +
                ": " + e.what());
  }
  if (!ok) {
    throw Error("cannot parse " + std::string(format_name(format)) + " file " + quoted(path) +
                " (malformed or truncated)");
  }
  if (soup.polygons.empty()) {
    throw Error(std::string(format_name(format)) + " file " + quoted(path) + " holds no faces");
  }
  return soup;
}

BuiltMesh read_mesh(const fs::path& path, const MeshCheckOptions& options) {
  PolygonSoup soup = read_polygon_soup(path);
  try {
    return build_mesh(std::move(soup), options);
  } catch (const Error& e) {
    throw Error(path.filename().string() + ": " + e.what());
  }
}

void write_mesh(const fs::path& path, const Mesh& mesh) {
  const MeshFormat format = mesh_format_from_path(path);
  std::ofstream out(path);
  if (!out) throw Error("cannot write mesh file " + quoted(path));
  const auto np = CGAL::parameters::stream_precision(17);
  bool ok = false;
  switch (format) {
  case MeshFormat::off: ok = CGAL::IO::write_OFF(out, mesh, np); break;
  case MeshFormat::obj: ok = CGAL::IO::write_OBJ(out, mesh, np); break;
  default:
    throw Error("cannot write " + std::string(format_name(format)) + " file " + quoted(path) +
                "; zipit writes .off and .obj");
  }
  out.flush();
  if (!ok || !out) throw Error("failed while writing mesh file " + quoted(path));
}

} // namespace zipit
