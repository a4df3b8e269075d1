#pragma once
// Geodesic distances from sets of source vertices, for picking holes and tips: CGAL's heat
// method on an intrinsic Delaunay triangulation (robust on poor triangles), its factorization
// computed once per mesh and reused for every set of sources.
#include <vector>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <boost/property_map/property_map.hpp>

#include "zipit/mesh/mesh.hpp"

namespace zipit::detail {

class Geodesics {
public:
  explicit Geodesics(const Mesh& mesh) : mesh_(mesh), heat_(mesh) {}

  /// Per vertex its distance from the nearest of `sources`.
  std::vector<double> from(const std::vector<Vertex>& sources) {
    heat_.clear_sources();
    heat_.add_sources(sources);
    std::vector<double> d(mesh_.number_of_vertices(), 0.0);
    auto map = boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, mesh_));
    heat_.estimate_geodesic_distances(map);
    return d;
  }

private:
  const Mesh& mesh_;
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay> heat_;
};

} // namespace zipit::detail
