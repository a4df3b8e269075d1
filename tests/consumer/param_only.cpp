// Links zipit::param alone: decomposes and parameterizes a tube, checks the result is isometric
// and flip-free, and that the installed library left the OpenMP runtime alone.
#include <cmath>
#include <iostream>

#include <zipit/decompose/decomposition.hpp>
#include <zipit/mesh/shapes.hpp>
#include <zipit/param/detail/openmp_inline.hpp>
#include <zipit/param/parameterization.hpp>

int main() {
  const zipit::Mesh tube = zipit::make_tube({1.0, 4.0, 24});
  const zipit::Decomposition d = zipit::decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
  const zipit::Parameterization p = zipit::parameterize(tube, d);
  const bool hook = zipit::detail::openmp_inlining_built();
  std::cout << "consumer_param: energy " << p.energy << ", " << p.flipped << " flipped, residual "
            << p.constraint_residual << ", OpenMP hook " << (hook ? "linked" : "absent") << "\n";
  // An installed zipit must not redefine GOMP_parallel in its host (only zipit's own programs do).
  return (p.flipped == 0 && std::abs(p.energy - 4) < 1e-3 && p.constraint_residual < 1e-9 && !hook) ? 0 : 1;
}
