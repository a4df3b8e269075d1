#pragma once
// Where each far-loop halfedge of a cylinder sits in its cut mesh's far loop.
#include <algorithm>
#include <cstddef>
#include <unordered_map>

#include "zipit/decompose/decomposition.hpp"

namespace zipit::detail {

/// Input-mesh halfedge index -> k such that the halfedge runs from cut.far_loop[k] to
/// cut.far_loop[k + 1] (the cut far loop starts where the seam ends).
inline std::unordered_map<std::size_t, std::size_t> far_loop_positions(const Cylinder& c) {
  const auto& loop = c.far_loop;
  const std::size_t m = loop.halfedges.size();
  const std::size_t start =
      std::size_t(std::find(loop.vertices.begin(), loop.vertices.end(), c.seam.back()) - loop.vertices.begin());
  std::unordered_map<std::size_t, std::size_t> position;
  for (std::size_t k = 0; k < m; ++k) position[loop.halfedges[(start + k) % m].idx()] = k;
  return position;
}

} // namespace zipit::detail
