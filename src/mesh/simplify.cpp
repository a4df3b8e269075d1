#include "zipit/mesh/simplify.hpp"

#include <chrono>
#include <cmath>

#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_build.hpp"

namespace zipit {

namespace {

namespace SMS = CGAL::Surface_mesh_simplification;

// The collapsed mesh through the same gate as a read one: a degenerate or non-manifold result
// is named, never passed on.
Mesh validated(const Mesh& mesh) {
  PolygonSoup soup;
  soup.points.reserve(mesh.number_of_vertices());
  for (Vertex v : mesh.vertices()) soup.points.push_back(mesh.point(v));
  soup.polygons.reserve(mesh.number_of_faces());
  for (Face f : mesh.faces()) {
    std::vector<std::size_t> corners;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(v.idx());
    soup.polygons.push_back(std::move(corners));
  }
  try {
    return build_mesh(std::move(soup)).mesh;
  } catch (const Error& e) {
    throw Error(std::string("the simplified mesh is no longer valid (") + e.what() + "); simplify it with another tool first");
  }
}

} // namespace

SimplifyResult simplify_mesh(Mesh& mesh, std::size_t target_faces) {
  if (target_faces < 4) {
    throw OptionError("simplify_faces", "must be at least 4 faces (got " + std::to_string(target_faces) + ")");
  }
  const auto start = std::chrono::steady_clock::now();
  SimplifyResult r;
  r.faces_before = r.faces_after = mesh.number_of_faces();
  if (r.faces_before <= target_faces) return r;
  // A closed triangle mesh has 3/2 edges per face; the stop predicate counts edges.
  const auto edges = std::size_t(std::ceil(1.5 * double(target_faces)));
  SMS::edge_collapse(mesh, SMS::Count_stop_predicate<Mesh>(edges),
                     CGAL::parameters::get_cost(SMS::Edge_length_cost<Mesh>())
                         .get_placement(SMS::Midpoint_placement<Mesh>()));
  mesh.collect_garbage();
  mesh = validated(mesh);
  r.faces_after = mesh.number_of_faces();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.note = "simplified from " + std::to_string(r.faces_before) + " to " + std::to_string(r.faces_after) +
           " faces (edge collapse, shortest edges first)";
  return r;
}

} // namespace zipit
