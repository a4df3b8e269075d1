#pragma once
// Repair at intake: what a triangle soup, an STL export or a CAD mesh gets wrong and zipit can fix
// without asking - duplicated vertices, degenerate faces and slivers, duplicated faces,
// inconsistent orientation, non-manifold vertices and edges, extra components - fixed with
// CGAL's Polygon_mesh_processing before build_mesh() validates the result. Every change is one
// line in RepairReport::repairs; what repair cannot fix is refused by build_mesh() as before.
#include <filesystem>
#include <string>
#include <vector>

#include "zipit/mesh/mesh_build.hpp"

namespace zipit {

struct RepairOptions {
  /// Keep only the largest connected part (by faces) instead of refusing several components.
  bool largest_component = false;
  /// A triangle whose area is below this fraction of (bounding-box diagonal)^2 is a sliver and is
  /// collapsed or flipped away (build_mesh() refuses the same ones).
  double sliver_area = MeshCheckOptions{}.degenerate_area_tolerance;

  /// Throws zipit::OptionError("repair.sliver_area") unless it is in [0, 1e-3].
  void validate() const;
};

struct RepairedMesh {
  BuiltMesh built;                  ///< the validated mesh; built.report.notes include the repairs
  std::vector<std::string> repairs; ///< one line per repair made, empty when the input was fine
};

/// Repairs `soup` and validates it with build_mesh(). Throws zipit::Error for what cannot be
/// repaired (non-finite coordinates, indices out of range, a surface that is not orientable, ...),
/// and zipit::OptionError("repair.largest_component") when several components remain and
/// `largest_component` is off (the message says how large each part is).
RepairedMesh repair_mesh(PolygonSoup soup, const RepairOptions& options = {});

/// read_polygon_soup() followed by repair_mesh().
RepairedMesh read_repaired_mesh(const std::filesystem::path& path, const RepairOptions& options = {});

} // namespace zipit
