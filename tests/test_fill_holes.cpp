#include <catch2/catch.hpp>

#include <regex>

#include <CGAL/boost/graph/Euler_operations.h>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/fill_holes.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/topology.hpp"
#include "zipit/pipeline/pipeline.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

// A capsule with the faces around its first vertex removed: one small hole.
Mesh holed_capsule(std::size_t& removed) {
  Mesh m = make_capsule({1.0, 3.0, 24});
  const Vertex v = *m.vertices().begin();
  std::vector<Face> around;
  for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) around.push_back(f);
  for (Face f : around) CGAL::Euler::remove_face(m.halfedge(f), m);
  m.collect_garbage();
  removed = around.size();
  return m;
}

} // namespace

TEST_CASE("fill_holes: a small hole is closed, the surface closed and of genus 0 again", "[fill_holes]") {
  std::size_t removed = 0;
  Mesh m = holed_capsule(removed);
  const std::size_t faces = m.number_of_faces();
  REQUIRE(topology_summary(m).boundary_loops == 1);
  const HoleFilling h = fill_holes(m, 10);
  CHECK(h.filled == 1);
  CHECK(h.kept == 0);
  CHECK(h.failed == 0);
  CHECK(h.faces_added >= removed - 2); // a fan of n triangles has n corners: at least n - 2 to close it
  CHECK(m.number_of_faces() == faces + h.faces_added);
  const TopologySummary t = topology_summary(m);
  CHECK(t.boundary_loops == 0);
  CHECK(t.genus == 0);
  CHECK(t.components == 1);
  CHECK(h.longest_filled > 0);
  CHECK(h.longest_filled < 2); // the ring around one vertex of a radius-1 capsule
}

TEST_CASE("fill_holes: loops longer than the bound stay open", "[fill_holes]") {
  Mesh tube = make_tube({1.0, 4.0, 32}); // two ends, 2 pi * 1 = 6.28 around (6.27 for the 32-gon)
  const std::size_t faces = tube.number_of_faces();
  HoleFilling h = fill_holes(tube, 6);
  CHECK(h.filled == 0);
  CHECK(h.kept == 2);
  CHECK(tube.number_of_faces() == faces);
  h = fill_holes(tube, 6.5);
  CHECK(h.filled == 2);
  CHECK(topology_summary(tube).boundary_loops == 0);
  CHECK(topology_summary(tube).genus == 0);
  REQUIRE_THROWS_WITH(fill_holes(tube, -1), Contains("finite number >= 0"));
}

TEST_CASE("pipeline: fill_holes_mm closes holes at intake and is refused beside labels", "[fill_holes][pipeline]") {
  const Mesh tube = make_tube({1.0, 4.0, 32});
  PipelineOptions o;
  o.size_mm = 400; // the tube's length: its ends are 200 mm across, 627 mm around (a 32-gon)
  o.auto_k = 2;
  o.fill_holes_mm = 700;
  o.stop_after = PipelineStage::decompose;
  const PipelineResult r = run_pipeline(tube, o);
  CHECK(r.filled_holes.filled == 2);
  CHECK(r.filled_holes.longest_filled == Approx(627.3).epsilon(0.001));
  // Both open loops of the decomposition are now holes punched at its two ends.
  for (const Cylinder& c : r.decomposition.cylinders) CHECK(c.open_loop.length < 300);

  o.fill_holes_mm = -3;
  REQUIRE_THROWS_WITH(o.validate(), Contains("fill_holes_mm"));
  o.fill_holes_mm = 10;
  o.labels.assign(tube.number_of_faces(), 0);
  REQUIRE_THROWS_WITH(o.validate(), Contains("labels file"));
}

#ifdef ZIPIT_CLI_PATH
TEST_CASE("cli make: --fill-holes refuses a negative bound and a labels file, with exit 2", "[fill_holes][cli]") {
  test::ScratchDir dir;
  const test::Run negative = test::zipit_cli("make " + test::t_shape_args() + " --fill-holes -5 --out " +
                                                 test::quoted(dir / "a"), dir);
  test::check_one_line_error(negative, "--fill-holes");
  const test::Run with_labels = test::zipit_cli("make " + test::t_shape_args() + " --fill-holes 50 --out " +
                                                    test::quoted(dir / "b"), dir);
  test::check_one_line_error(with_labels, "labels file");
  CHECK_FALSE(std::filesystem::exists(dir / "a"));
  CHECK_FALSE(std::filesystem::exists(dir / "b"));
}
#endif

#ifdef ZIPIT_CLI_PATH
TEST_CASE("cli make: a refusal on a mesh with holes names a --fill-holes bound, and that bound zips it",
          "[fill_holes][cli]") {
  // double-torus-3-holes: its handle cuts leave a cell partly on a hole's rim for every K; closed,
  // the surface decomposes. The fix the refusal names must be one that works.
  const std::filesystem::path mesh = test::cgal_mesh("double-torus-3-holes");
  if (mesh.empty()) {
    WARN("skipped: double-torus-3-holes.off not found in " << test::cgal_mesh_dir());
    return;
  }
  test::ScratchDir dir;
  const test::Run refused = test::zipit_cli("make " + test::quoted(mesh) + " --auto --quiet --out " + test::quoted(dir / "a"), dir);
  REQUIRE(refused.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(dir / "a"));
  std::smatch bound;
  REQUIRE(std::regex_search(refused.err, bound, std::regex("the mesh has 3 holes \\(.*\\): --fill-holes ([0-9]+) closes them all")));
  const test::Run filled = test::zipit_cli("make " + test::quoted(mesh) + " --auto --quiet --no-viewer --fill-holes " +
                                               bound[1].str() + " --out " + test::quoted(dir / "b"),
                                           dir);
  INFO(filled.err);
  CHECK(filled.exit_code == 0);
  CHECK(std::filesystem::exists(dir / "b" / "report.json"));
}
#endif
