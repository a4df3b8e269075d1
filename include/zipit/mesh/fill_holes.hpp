#pragma once
// Closing small holes at intake: a scan or a damaged export can have dozens of little holes, and
// every boundary loop of the mesh would need a cylinder of its own. CGAL's
// triangulate_refine_and_fair_hole closes each loop up to a given length with a patch of the
// surrounding density that continues the surface smoothly; larger loops (a vase's mouth, the
// T's open ends) stay open.
#include <cstddef>

#include "zipit/mesh/mesh.hpp"

namespace zipit {

struct HoleFilling {
  int filled = 0;            ///< boundary loops closed
  int kept = 0;              ///< boundary loops left open (longer than the bound, or not fillable)
  int failed = 0;            ///< loops at most the bound long that no triangulation could close
  std::size_t faces_added = 0;
  double longest_filled = 0; ///< perimeter of the longest loop closed
};

/// Closes every boundary loop of `mesh` whose length is at most `max_perimeter` (mesh units) and
/// returns what it did. Faces and vertices are only added, so existing indices stay valid.
/// Throws zipit::Error for a negative or non-finite bound.
HoleFilling fill_holes(Mesh& mesh, double max_perimeter);

} // namespace zipit
