// bench_simplify MESH TARGET_FACES [POLICY]: CGAL's edge collapse on MESH down to TARGET_FACES
// with one of the policies measured for zipit's simplification (README "Limits"); prints one
// JSON line: read and simplify seconds, faces, peak memory.
//   length    Edge_length_cost + Midpoint_placement (what simplify_mesh() uses)
//   relaxed   the same with CGAL's relaxed priority queue order
//   normal    the same behind Bounded_normal_change_filter
//   lt        Lindstrom-Turk cost and placement (CGAL's default)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include "bench_util.hpp"
#include "zipit/zipit.hpp"

namespace SMS = CGAL::Surface_mesh_simplification;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_simplify MESH TARGET_FACES [length|relaxed|normal|lt]\n");
    return 2;
  }
  const std::string policy = argc > 3 ? argv[3] : "length";
  zipit::bench::Stopwatch read;
  zipit::Mesh mesh = zipit::read_mesh(argv[1]).mesh;
  const double read_s = read.seconds();
  const std::size_t before = mesh.number_of_faces(), target = std::size_t(std::atol(argv[2]));
  const SMS::Count_stop_predicate<zipit::Mesh> stop(std::size_t(std::ceil(1.5 * double(target))));
  zipit::bench::Stopwatch work;
  if (policy == "length") {
    zipit::simplify_mesh(mesh, target);
  } else if (policy == "relaxed") {
    SMS::edge_collapse(mesh, stop,
                       CGAL::parameters::get_cost(SMS::Edge_length_cost<zipit::Mesh>())
                           .get_placement(SMS::Midpoint_placement<zipit::Mesh>())
                           .use_relaxed_order(CGAL::Tag_true()));
  } else if (policy == "normal") {
    SMS::edge_collapse(mesh, stop,
                       CGAL::parameters::get_cost(SMS::Edge_length_cost<zipit::Mesh>())
                           .get_placement(SMS::Midpoint_placement<zipit::Mesh>())
                           .filter(SMS::Bounded_normal_change_filter<>()));
  } else if (policy == "lt") {
    SMS::edge_collapse(mesh, stop);
  } else {
    std::fprintf(stderr, "unknown policy '%s'\n", policy.c_str());
    return 2;
  }
  mesh.collect_garbage();
  std::printf("{\"mesh\": \"%s\", \"policy\": \"%s\", \"faces\": %zu, \"target\": %zu, \"after\": %zu, "
              "\"read_s\": %.2f, \"simplify_s\": %.2f, \"peak_mib\": %.0f}\n",
              argv[1], policy.c_str(), before, target, std::size_t(mesh.number_of_faces()), read_s, work.seconds(),
              zipit::bench::peak_memory_mib());
  return 0;
}
