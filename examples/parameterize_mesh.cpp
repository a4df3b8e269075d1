// One stage used alone: the seamless cylindrical parameterization of a user's mesh.
//   example_parameterize_mesh [MESH LABELS]   (default: the paper's T with its labels)
// Prints each cylinder's strip size and the optimizer's figures; exits 1 if a triangle flipped.
#include <iostream>

#include "zipit/zipit.hpp"

int main(int argc, char** argv) {
  try {
    zipit::Mesh mesh;
    std::vector<int> labels;
    if (argc == 3) {
      mesh = zipit::read_mesh(argv[1]).mesh;
      labels = zipit::read_labels(argv[2], mesh.number_of_faces());
    } else {
      zipit::TShape tee = zipit::make_t_shape();
      mesh = std::move(tee.mesh);
      labels = std::move(tee.labels);
    }
    const zipit::Decomposition d = zipit::decompose(mesh, labels);
    const zipit::Parameterization p = zipit::parameterize(mesh, d);
    for (std::size_t i = 0; i < p.cylinders.size(); ++i) {
      std::cout << "cylinder " << i << ": strip " << p.cylinders[i].width << " x " << p.cylinders[i].height << "\n";
    }
    std::cout << p.solver << " (" << p.linear_solver << "): " << p.iterations << " iterations, energy "
              << p.initial_energy << " -> " << p.energy << ", flipped " << p.flipped << ", residual "
              << p.constraint_residual << "\n";
    return p.flipped == 0 && p.converged ? 0 : 1;
  } catch (const zipit::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
