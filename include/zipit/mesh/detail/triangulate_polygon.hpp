#pragma once
// Splitting one polygon of a soup into triangles (shared by build_mesh() and repair_mesh()).
#include <array>
#include <cstddef>
#include <vector>

#include "zipit/mesh/mesh.hpp"

namespace zipit::detail {

using Triangle = std::array<std::size_t, 3>;

/// The triangles of `polygon` (indices into `points`, more than 3 corners), oriented like the
/// polygon. Throws zipit::Error naming face `f` when CGAL's hole filler finds no triangulation.
std::vector<Triangle> triangulate_polygon(const std::vector<std::size_t>& polygon,
                                          const std::vector<Point_3>& points, std::size_t f);

} // namespace zipit::detail
