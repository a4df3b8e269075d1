// Real meshes nobody here made: CGAL's demo data (scripts/fetch-test-data.sh).
#include <catch2/catch.hpp>

#include <fstream>

#include "test_support.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;

namespace {

struct Expected {
  const char* name;
  std::size_t boundary_loops;
  int genus;
};

// Vertex and face counts as the OFF header states them.
std::pair<std::size_t, std::size_t> off_header_counts(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string magic;
  std::size_t v = 0, f = 0;
  in >> magic >> v >> f;
  return {v, f};
}

} // namespace

TEST_CASE("cgal meshes: counts, boundary loops and genus of the demo meshes", "[cgal][mesh_io]") {
  const Expected cases[] = {{"bunny00", 0, 0}, {"cow", 0, 0},     {"homer", 0, 0},
                            {"mushroom", 1, 0}, {"knot", 0, 1}, {"elephant", 0, 3}};
  for (const Expected& e : cases) {
    INFO(e.name);
    const auto file = test::cgal_mesh(e.name);
    if (file.empty()) {
      WARN("skipped: " << e.name << ".off not found in " << test::cgal_mesh_dir()
                       << " (run scripts/fetch-test-data.sh)");
      continue;
    }
    const BuiltMesh m = read_mesh(file);
    const auto [vertices, faces] = off_header_counts(file);
    CHECK(m.mesh.number_of_vertices() == vertices);
    CHECK(m.mesh.number_of_faces() == faces);
    CHECK(m.report.notes.empty());
    const TopologySummary t = topology_summary(m.mesh);
    CHECK(t.components == 1);
    CHECK(t.boundary_loops == e.boundary_loops);
    CHECK(t.genus == e.genus);
  }
}
