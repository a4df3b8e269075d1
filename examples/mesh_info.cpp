// Reads a mesh (or builds the T shape when none is given) and prints what kind of surface it is.
#include <iostream>

#include "zipit/zipit.hpp"

int main(int argc, char** argv) {
  try {
    zipit::Mesh mesh = argc > 1 ? zipit::read_mesh(argv[1]).mesh : zipit::make_t_shape().mesh;
    const zipit::TopologySummary t = zipit::topology_summary(mesh);
    std::cout << "vertices " << t.vertices << "\nfaces " << t.faces << "\nboundary_loops "
              << t.boundary_loops << "\ngenus " << t.genus << "\n";
    return 0;
  } catch (const zipit::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
