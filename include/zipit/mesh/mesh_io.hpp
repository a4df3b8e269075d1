#pragma once
// Reading meshes from OFF, OBJ, PLY and STL files and writing OFF and OBJ.
#include <filesystem>

#include "zipit/mesh/mesh.hpp"
#include "zipit/mesh/mesh_build.hpp"

namespace zipit {

enum class MeshFormat { off, obj, ply, stl };

/// The format named by the file's extension (case-insensitive). Throws zipit::Error for others.
MeshFormat mesh_format_from_path(const std::filesystem::path& path);

/// Reads the raw polygons of a mesh file, without validating them. OFF, OBJ and STL use zipit's
/// own strict readers, PLY CGAL's with checks around it (see detail/mesh_readers.hpp). Text may
/// start with a UTF-8 byte-order mark. Throws zipit::Error for a missing, unreadable, empty,
/// truncated or malformed file, naming the line in text formats and indices as the file writes
/// them (OBJ: from 1, negative ones relative). What a reader skips is listed in the soup's notes.
PolygonSoup read_polygon_soup(const std::filesystem::path& path);

/// Reads and validates a mesh: read_polygon_soup() followed by build_mesh().
BuiltMesh read_mesh(const std::filesystem::path& path, const MeshCheckOptions& options = {});

/// Writes `mesh` as OFF or OBJ (by extension) with round-trip precision.
/// Throws zipit::Error when the format is not writable or the file cannot be written.
void write_mesh(const std::filesystem::path& path, const Mesh& mesh);

} // namespace zipit
