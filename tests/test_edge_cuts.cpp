// Edge cuts: a surface opened along closed edge cycles (handle cuts, labels-file `cut` lines),
// and the automatic decomposition of what comes out (K from the shape, raised for boundaries).
#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "decomposition_checks.hpp"
#include "test_support.hpp"
#include "zipit/decompose/edge_cuts.hpp"
#include "zipit/decompose/surface_decomposition.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/repair.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/mesh/topology.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

// Every loop edge is an edge of the input between the vertices the loop's ends stand for.
void require_loop_on_input_edges(const Mesh& input, const CutSurface& s, const BoundaryLoop& loop) {
  for (Halfedge h : loop.halfedges) {
    const Vertex a = s.input_vertex[s.mesh.source(h).idx()], b = s.input_vertex[s.mesh.target(h).idx()];
    REQUIRE(input.halfedge(a, b) != Mesh::null_halfedge());
  }
}

// The vertices of the 1-ring around `v`, in order: a contractible cycle.
std::vector<Vertex> ring_around(const Mesh& mesh, Vertex v) {
  std::vector<Vertex> ring;
  for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) ring.push_back(w);
  return ring;
}

} // namespace

TEST_CASE("edge_cuts: cutting a torus gives genus 0 and two boundary loops of equal length on mesh edges", "[edge_cuts]") {
  const TorusOptions o{2.0, 0.7, 24};
  const Mesh torus = make_torus(o);
  REQUIRE(genus(torus) == 1);
  const std::vector<EdgeCut> cuts = find_handle_cuts(torus);
  REQUIRE(cuts.size() == 1);
  const CutSurface s = cut_along(torus, cuts);
  const TopologySummary t = topology_summary(s.mesh);
  CHECK(t.genus == 0);
  CHECK(t.components == 1);
  REQUIRE(t.boundary_loops == 2);
  CHECK(s.mesh.number_of_faces() == torus.number_of_faces());
  CHECK(s.mesh.number_of_vertices() == torus.number_of_vertices() + cuts[0].vertices.size());
  const std::vector<BoundaryLoop> loops = boundary_loops(s.mesh);
  CHECK(loops[0].length == Approx(loops[1].length).epsilon(1e-12));
  CHECK(loops[0].length == Approx(cuts[0].length).epsilon(1e-12));
  for (const BoundaryLoop& loop : loops) require_loop_on_input_edges(torus, s, loop);
  // Short: around the tube (2 pi r, longer on the staggered edges), not around the hole
  // (2 pi (R - r) or more).
  CHECK(cuts[0].length < 2 * M_PI * (o.major_radius - o.minor_radius));
}

TEST_CASE("edge_cuts: every handle cut lowers the genus (non-contractible, non-separating)", "[edge_cuts][cgal][slow]") {
  // boeing (genus 10) and femur (genus 2): the shortest cycles CGAL finds there run out along a
  // stem and back, and are cut down to their simple non-contractible loop.
  for (const char* name : {"knot1", "double-torus-example", "boeing", "femur"}) {
    const std::filesystem::path file = test::cgal_mesh(name);
    if (file.empty()) {
      WARN("skipped: " << name << ".off not found (run scripts/fetch-test-data.sh)");
      continue;
    }
    const std::optional<Mesh> found = read_repaired_mesh(file).built.mesh; // boeing's parts need welding, as zipit does
    INFO(name);
    const int g = genus(*found);
    REQUIRE(g > 0);
    const CutSurface s = cut_handles(*found);
    CHECK(s.cuts.size() == std::size_t(g));
    const TopologySummary t = topology_summary(s.mesh);
    CHECK(t.genus == 0);
    CHECK(t.components == 1);
    CHECK(t.boundary_loops == topology_summary(*found).boundary_loops + 2 * std::size_t(g));
  }
}

TEST_CASE("edge_cuts: cycles through base points are simple loops around the tube", "[edge_cuts]") {
  const TorusOptions o{2.0, 0.7, 24};
  const Mesh torus = make_torus(o);
  HandleCutOptions search;
  search.exhaustive_vertices = 0; // through base points, which need not lie on the shortest loop
  search.base_points = 3;
  const std::vector<EdgeCut> cuts = find_handle_cuts(torus, search); // throws on a repeated vertex
  REQUIRE(cuts.size() == 1);
  const std::set<std::size_t> distinct = [&] {
    std::set<std::size_t> s;
    for (Vertex v : cuts[0].vertices) s.insert(v.idx());
    return s;
  }();
  CHECK(distinct.size() == cuts[0].vertices.size());
  CHECK(topology_summary(cut_along(torus, cuts).mesh).genus == 0);
  CHECK(cuts[0].length < 2 * M_PI * (o.major_radius - o.minor_radius));
}

TEST_CASE("edge_cuts: a contractible cycle cuts a disc off instead of opening the handle", "[edge_cuts]") {
  const Mesh torus = make_torus({2.0, 0.7, 16});
  std::vector<long long> ring;
  for (Vertex w : ring_around(torus, Vertex(0))) ring.push_back(w.idx());
  const CutSurface s = cut_along(torus, {make_edge_cut(torus, ring, "ring")});
  CHECK(connected_components(s.mesh) == 2); // the star of vertex 0 and the rest, still a handle
  CHECK(topology_summary(s.mesh).genus == 1);
}

TEST_CASE("edge_cuts: cuts off mesh edges, repeated, on the border or meeting are refused by name", "[edge_cuts][errors]") {
  const Mesh torus = make_torus({2.0, 0.7, 16});
  const std::vector<Vertex> ring = ring_around(torus, Vertex(0));
  std::vector<long long> ids;
  for (Vertex w : ring) ids.push_back(w.idx());
  // Skipping a ring vertex leaves two vertices that share no edge.
  std::vector<long long> skipped(ids.begin() + 1, ids.end());
  skipped.erase(skipped.begin() + 2);
  REQUIRE_THROWS_WITH(make_edge_cut(torus, skipped, "cut A"), Contains("cut A") && Contains("not joined by a mesh edge"));
  REQUIRE_THROWS_WITH(make_edge_cut(torus, {ids[0], ids[1]}, "cut B"), Contains("cut B") && Contains("at least 3"));
  REQUIRE_THROWS_WITH(make_edge_cut(torus, {ids[0], ids[1], ids[2], ids[1]}, "cut C"), Contains("comes twice"));
  REQUIRE_THROWS_WITH(make_edge_cut(torus, {0, 1, static_cast<long long>(torus.number_of_vertices())}, "cut D"),
                      Contains("cut D") && Contains("does not exist"));
  const EdgeCut a = make_edge_cut(torus, ids, "cut E");
  REQUIRE_THROWS_WITH(cut_along(torus, {a, a}), Contains("also lies on cut E") && Contains("must not meet"));
  const Mesh tube = make_tube({1.0, 4.0, 12});
  const std::vector<BoundaryLoop> loops = boundary_loops(tube);
  std::vector<long long> border;
  for (Vertex w : loops[0].vertices) border.push_back(w.idx());
  REQUIRE_THROWS_WITH(make_edge_cut(tube, border, "cut F"), Contains("cut F") && Contains("border"));
}

TEST_CASE("labels: cut lines are parsed strictly", "[labels][edge_cuts]") {
  std::istringstream good("0 0\n# a cut:\ncut 4 5 6 4  # first repeated\n1 1\ncut 7 8 9\n");
  const LabelsFile file = parse_labels_file(good, 4, "t.labels");
  CHECK(file.labels == FaceLabels{0, 0, 1, 1});
  REQUIRE(file.cuts.size() == 2);
  CHECK(file.cuts[0].vertices == std::vector<long long>{4, 5, 6});
  CHECK(file.cuts[0].line == 3);
  CHECK(file.cuts[1].vertices == std::vector<long long>{7, 8, 9});
  CHECK(file.cuts[1].origin == "t.labels, line 5");
  auto parse = [](const std::string& text) {
    std::istringstream in(text);
    return parse_labels_file(in, 2, "t.labels");
  };
  REQUIRE_THROWS_WITH(parse("0 0\ncut 1 x 3\n"), Contains("t.labels, line 2") && Contains("'x' is not a vertex index"));
  REQUIRE_THROWS_WITH(parse("0 0\ncut 1 -2 3\n"), Contains("'-2' is not a vertex index"));
  REQUIRE_THROWS_WITH(parse("0 0\ncut 1 2\n"), Contains("line 2") && Contains("at least 3 vertices"));
  REQUIRE_THROWS_WITH(parse("0 cut 1 2 3\n0\n"), Contains("'cut' is not an integer"));
  std::istringstream old("0 0\ncut 1 2 3\n");
  REQUIRE_THROWS_WITH(parse_labels(old, 2, "t.labels"), Contains("line 2") && Contains("read_labels_file"));
}

TEST_CASE("surface decomposition: a labels file's cut opens the torus into a lone tube", "[edge_cuts][decompose]") {
  const Mesh torus = make_torus({2.0, 0.7, 16});
  const std::vector<EdgeCut> cuts = find_handle_cuts(torus);
  const FaceLabels all_zero(torus.number_of_faces(), 0);
  const SurfaceDecomposition s = decompose_surface(torus, all_zero, cuts);
  REQUIRE(s.decomposition.cylinders.size() == 1);
  CHECK(s.decomposition.cylinders[0].open_loop.kind == LoopKind::open);
  CHECK(s.decomposition.cylinders[0].far_loop.kind == LoopKind::open);
  test::require_valid_decomposition(s.surface.mesh, s.decomposition);
  // Without the cut the region keeps its handle; with a contractible cut it falls apart.
  REQUIRE_THROWS_WITH(decompose_surface(torus, all_zero, {}), Contains("region 0 has a handle"));
  std::vector<long long> ring;
  for (Vertex w : ring_around(torus, Vertex(0))) ring.push_back(w.idx());
  REQUIRE_THROWS_WITH(decompose_surface(torus, all_zero, {make_edge_cut(torus, ring, "ring")}),
                      Contains("region 0 is split into separate parts"));
}

TEST_CASE("auto K: at least as many cylinders as the boundaries need, raised with a note", "[edge_cuts][auto_decompose]") {
  TShapeOptions o;
  o.resolution = 8;
  const TShape tee = make_t_shape(o); // three open arm ends
  REQUIRE(boundary_loops(tee.mesh).size() == 3);
  const SurfaceDecomposition picked = auto_decompose_surface(tee.mesh);
  CHECK(picked.k >= 3);
  CHECK(picked.decomposition.cylinders.size() == std::size_t(picked.k));
  AutoSurfaceOptions two;
  two.k = 2;
  const SurfaceDecomposition raised = auto_decompose_surface(tee.mesh, two);
  CHECK(raised.k == 3);
  REQUIRE(raised.notes.size() == 1);
  CHECK_THAT(raised.notes[0], Contains("raised from 2 to 3"));
  test::require_valid_decomposition(tee.mesh, raised.decomposition);
}

TEST_CASE("auto K: the tips of a closed shape count, the handles' loops too", "[edge_cuts][auto_decompose]") {
  TShapeOptions o;
  o.resolution = 8;
  o.closed = true;
  Mesh closed_t = make_t_shape(o).mesh;
  // The closed T still has its little end holes in the labels only; the mesh is closed.
  REQUIRE(boundary_loops(closed_t).empty());
  CHECK(shape_extremities(closed_t).tips == 3);
  const Mesh torus = make_torus({2.0, 0.7, 16});
  const SurfaceDecomposition s = auto_decompose_surface(torus);
  CHECK(s.surface.cuts.size() == 1);
  CHECK(s.k >= 2); // the cut's two loops each an open loop
  test::require_valid_decomposition(s.surface.mesh, s.decomposition);
}

