// Builds a tube with the installed zipit and checks its topology; exit 0 only if it is right.
#include <iostream>

#include <zipit/zipit.hpp>

int main() {
  const zipit::Mesh tube = zipit::make_tube({1.0, 4.0, 24});
  const zipit::TopologySummary t = zipit::topology_summary(tube);
  std::cout << "consumer: tube with " << t.faces << " faces, " << t.boundary_loops
            << " boundary loops, genus " << t.genus << "\n";
  return (t.boundary_loops == 2 && t.genus == 0 && t.components == 1) ? 0 : 1;
}
