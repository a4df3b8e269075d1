#include "zipit/param/cylinder_atlas_from_param.hpp"

#include <map>

#include "zipit/decompose/interface_copies.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

namespace {

AtlasChart chart_of(const Cylinder& c, const CylinderParam& p) {
  AtlasChart chart;
  chart.mesh = c.cut.mesh;
  chart.surface_vertex = c.cut.surface_vertex;
  chart.surface_face = c.cut.surface_face;
  chart.uv = p.uv;
  chart.period = p.width;
  chart.height = p.height;
  chart.seam_a = c.cut.seam_a;
  chart.seam_b = c.cut.seam_b;
  chart.open_loop = c.cut.open_loop;
  chart.far_loop = c.cut.far_loop;
  chart.far_loop_open = c.far_loop.kind == LoopKind::open;
  return chart;
}

std::vector<AtlasInterface> interfaces_of(const Mesh& mesh, const Decomposition& d) {
  const std::vector<std::vector<InterfaceEdgeCopies>> copies = interface_edge_copies(mesh, d);
  std::vector<AtlasInterface> interfaces;
  for (std::size_t i = 0; i < d.interfaces.size(); ++i) {
    AtlasInterface arc;
    arc.chart_a = d.interfaces[i].cylinder_a;
    arc.chart_b = d.interfaces[i].cylinder_b;
    arc.closed = d.interfaces[i].closed;
    for (const InterfaceEdgeCopies& e : copies[i]) arc.edges.push_back({e.a, e.b});
    interfaces.push_back(std::move(arc));
  }
  return interfaces;
}

// Every cut vertex that is a copy of a junction, per junction, charts and vertices in order.
std::vector<AtlasJunction> junctions_of(const Decomposition& d) {
  std::map<std::size_t, std::size_t> slot; // surface vertex -> junction
  for (std::size_t j = 0; j < d.junctions.size(); ++j) slot[d.junctions[j].idx()] = j;
  std::vector<AtlasJunction> junctions(d.junctions.size());
  for (std::size_t c = 0; c < d.cylinders.size(); ++c) {
    const CutCylinder& cut = d.cylinders[c].cut;
    for (Vertex v : cut.mesh.vertices()) {
      const Vertex s = cut.surface_vertex[v.idx()];
      const auto it = s == Vertex() ? slot.end() : slot.find(s.idx());
      if (it != slot.end()) junctions[it->second].copies.push_back({int(c), v});
    }
  }
  return junctions;
}

} // namespace

CylinderAtlas cylinder_atlas_from_param(const Mesh& mesh, const Decomposition& d, const Parameterization& param,
                                        const AtlasOptions& options) {
  if (param.cylinders.size() != d.cylinders.size()) {
    throw Error("the parameterization has " + std::to_string(param.cylinders.size()) +
                " cylinders but the decomposition " + std::to_string(d.cylinders.size()) +
                "; pass the decomposition it was computed from");
  }
  AtlasParts parts;
  for (std::size_t c = 0; c < d.cylinders.size(); ++c) {
    if (d.cylinders[c].cut.mesh.number_of_faces() == 0) {
      throw Error("cylinder " + std::to_string(c) + " has no cut mesh: decompose with build_cut_meshes = true");
    }
    parts.charts.push_back(chart_of(d.cylinders[c], param.cylinders[c]));
  }
  parts.interfaces = interfaces_of(mesh, d);
  parts.junctions = junctions_of(d);
  parts.source = param.solver.empty() ? "" : "solver " + param.solver;
  return make_cylinder_atlas(std::move(parts), options);
}

} // namespace zipit
