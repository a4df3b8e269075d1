#include "zipit/mesh/remesh.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_build.hpp"

namespace zipit {
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

double surface_area(const Mesh& mesh) { return CGAL::to_double(PMP::area(mesh)); }

} // namespace

void RemeshOptions::validate() const {
  if (mode == RemeshMode::edge_length && !(edge_length > 0 && std::isfinite(edge_length))) {
    throw OptionError("remesh.edge_length", "must be a positive length (got " + number(edge_length) + ")");
  }
  if (!(sharp_angle_degrees > 0 && sharp_angle_degrees < 180)) {
    throw OptionError("remesh.sharp_angle_degrees", "must be between 0 and 180 (got " + number(sharp_angle_degrees) + ")");
  }
  if (iterations < 1 || iterations > 100) {
    throw OptionError("remesh.iterations", "must be between 1 and 100 (got " + std::to_string(iterations) + ")");
  }
  if (!(max_faces >= 4)) throw OptionError("remesh.max_faces", "must be at least 4 (got " + number(max_faces) + ")");
}

double edge_length_for_faces(double area, double faces) {
  // An equilateral triangle with edge L has area sqrt(3)/4 L^2.
  return std::sqrt(4 * area / (std::sqrt(3.0) * std::max(faces, 1.0)));
}

RemeshDecision remesh_need(const Mesh& mesh, const RemeshNeeds& needs) {
  RemeshDecision d;
  const std::size_t faces = mesh.number_of_faces();
  double longest = 0;
  for (Edge e : mesh.edges()) longest = std::max(longest, CGAL::to_double(PMP::edge_length(e, mesh)));
  if (faces < needs.min_faces) {
    d.reason = "too coarse: " + std::to_string(faces) + " faces, fewer than the " + std::to_string(needs.min_faces) +
               " the cylinders need";
  } else if (needs.max_edge > 0 && longest > needs.max_edge) {
    d.reason = "uneven: its longest edge is " + number(longest) + " long, more than " + number(needs.max_edge) +
               " (half the ribbon width)";
  }
  if (!d.reason.empty()) d.edge_length = needs.edge_length;
  return d;
}

RemeshResult remesh_isotropic(const Mesh& input, double edge_length, const RemeshOptions& options) {
  options.validate();
  if (!(edge_length > 0 && std::isfinite(edge_length))) {
    throw OptionError("remesh.edge_length", "must be a positive length (got " + number(edge_length) + ")");
  }
  const double expected_faces = surface_area(input) / (std::sqrt(3.0) / 4 * edge_length * edge_length);
  if (expected_faces > options.max_faces) {
    throw OptionError("remesh.edge_length",
                      "an edge length of " + number(edge_length) + " gives about " + std::to_string(std::llround(expected_faces)) +
                          " faces, more than " + std::to_string(std::llround(options.max_faces)) + " (remesh.max_faces); give at least " +
                          number(edge_length_for_faces(surface_area(input), options.max_faces)));
  }

  RemeshResult result;
  Mesh mesh = input;
  auto constrained = mesh.add_property_map<Edge, bool>("e:zipit_constrained", false).first;
  PMP::detect_sharp_edges(mesh, options.sharp_angle_degrees, constrained);
  for (Edge e : mesh.edges()) {
    if (constrained[e]) ++result.sharp_edges;
    if (mesh.is_border(e)) constrained[e] = true;
  }
  // A vertex where the constrained polylines branch or end is a corner: it stays where it is,
  // so the cube's eight corners survive the collapses.
  auto fixed = mesh.add_property_map<Vertex, bool>("v:zipit_fixed", false).first;
  for (Vertex v : mesh.vertices()) {
    int degree = 0;
    for (Halfedge h : CGAL::halfedges_around_target(v, mesh)) degree += constrained[mesh.edge(h)];
    fixed[v] = degree != 0 && degree != 2;
    result.corners += fixed[v];
  }
  PMP::isotropic_remeshing(mesh.faces(), edge_length, mesh,
                           CGAL::parameters::number_of_iterations(unsigned(options.iterations))
                               .edge_is_constrained_map(constrained)
                               .vertex_is_constrained_map(fixed)
                               .protect_constraints(false)
                               .relax_constraints(false));
  mesh.remove_property_map(constrained);
  mesh.remove_property_map(fixed);
  mesh.collect_garbage();

  // Back through the validation gate, so the result carries build_mesh()'s guarantees.
  PolygonSoup soup;
  for (Vertex v : mesh.vertices()) soup.points.push_back(mesh.point(v));
  for (Face f : mesh.faces()) {
    std::vector<std::size_t> p;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p.push_back(v.idx());
    soup.polygons.push_back(std::move(p));
  }
  try {
    result.mesh = build_mesh(std::move(soup)).mesh;
  } catch (const Error& e) {
    throw Error(std::string("remeshing to edges of ") + number(edge_length) + " made an invalid mesh (" + e.what() +
                "); remesh with another edge length or not at all");
  }
  return result;
}

} // namespace zipit
