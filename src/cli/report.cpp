#include "report.hpp"

#include <algorithm>

#include "zipit/topology.hpp"

namespace zipit::cli {
using nlohmann::json;

json input_report(const Mesh& mesh) {
  const TopologySummary t = topology_summary(mesh);
  return json{{"vertices", t.vertices},   {"faces", t.faces},
              {"edges", t.edges},         {"components", t.components},
              {"boundary_loops", t.boundary_loops}, {"genus", t.genus}};
}

json decomposition_report(const Decomposition& d, const std::vector<int>& order) {
  json faces = json::array();
  for (const Cylinder& c : d.cylinders) faces.push_back(c.faces.size());
  const auto removed = std::count(d.face_cylinder.begin(), d.face_cylinder.end(), -1);
  return json{{"cylinders", d.cylinders.size()},
              {"interfaces", d.interfaces.size()},
              {"junctions", d.junctions.size()},
              {"order", order},
              {"faces_per_cylinder", faces},
              {"removed_faces", removed}};
}

json param_report(const Parameterization& p) {
  json cylinders = json::array();
  for (const CylinderParam& c : p.cylinders) cylinders.push_back({{"width", c.width}, {"height", c.height}});
  return json{{"solver", p.solver},
              {"linear_solver", p.linear_solver},
              {"iterations", p.iterations},
              {"converged", p.converged},
              {"seconds", p.seconds_elimination + p.seconds_init + p.seconds_solve},
              {"seconds_elimination", p.seconds_elimination},
              {"seconds_init", p.seconds_init},
              {"seconds_solve", p.seconds_solve},
              {"energy", p.energy},
              {"initial_energy", p.initial_energy},
              {"energy_history", p.energy_history},
              {"flipped", p.flipped},
              {"constraint_residual", p.constraint_residual},
              {"constraint_rows", p.constraint_rows},
              {"redundant_rows", p.redundant_rows},
              {"free_variables", p.free_variables},
              {"cylinders", cylinders}};
}

} // namespace zipit::cli
