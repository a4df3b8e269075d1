#include "zipit/mesh/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/detail/input_file.hpp"
#include "zipit/mesh/detail/mesh_readers.hpp"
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

PolygonSoup read_polygon_soup(const fs::path& path) {
  const MeshFormat format = mesh_format_from_path(path);
  const std::uintmax_t size = detail::check_input_file(path, "mesh file");
  if (size == 0) throw Error("mesh file " + quoted(path) + " is empty");
  std::ifstream in = detail::open_input_file(path, "mesh file");
  PolygonSoup soup;
  switch (format) {
  case MeshFormat::off: soup = detail::read_off(in, size, path); break;
  case MeshFormat::obj: soup = detail::read_obj(in, path); break;
  case MeshFormat::ply: soup = detail::read_ply(in, path); break;
  case MeshFormat::stl: soup = detail::read_stl(in, size, path); break;
  }
  if (in.bad()) throw Error("failed while reading mesh file " + quoted(path));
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
