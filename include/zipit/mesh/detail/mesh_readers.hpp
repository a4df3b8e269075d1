#pragma once
// The per-format readers behind read_polygon_soup(): each reads one whole file into a soup and
// throws zipit::Error naming the file, the line (text formats) and the problem.
//
// OFF, OBJ and STL are zipit's own strict readers; PLY is CGAL's reader with zipit's checks
// before and after it (see read_ply.cpp for why each).
#include <cstdint>
#include <filesystem>
#include <istream>

#include "zipit/mesh/mesh_build.hpp"

namespace zipit::detail {

/// ASCII OFF (OFF, COFF, NOFF, CNOFF, NCOFF headers); binary OFF is refused by name.
PolygonSoup read_off(std::istream& in, std::uintmax_t file_size, const std::filesystem::path& path);

/// Wavefront OBJ: `v` and `f` statements; other elements (`l`, `p`, curves) are skipped with a
/// note, grouping and material statements ignored, unknown statements refused.
PolygonSoup read_obj(std::istream& in, const std::filesystem::path& path);

/// STL, ASCII (keywords in any case) or binary (told apart by the size a binary file must have).
/// Corners at the same position are merged into one vertex.
PolygonSoup read_stl(std::istream& in, std::uintmax_t file_size, const std::filesystem::path& path);

/// PLY (ASCII or binary) with x, y and z vertex properties.
PolygonSoup read_ply(std::istream& in, const std::filesystem::path& path);

} // namespace zipit::detail
