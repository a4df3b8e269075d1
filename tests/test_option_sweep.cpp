// The option space swept at random (seeded, so a failure repeats): every option set, valid or
// not, either runs to the end or is refused as bad input (zipit::Error, OptionError naming a
// field); never an internal error such as a stage's non-finite output, and a finished run has
// no flipped flat triangle and at most limits.max_sheets sheets.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/pipeline/pipeline.hpp"

using namespace zipit;

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();

// A value from `valid` most of the time, otherwise one of the edge cases.
class Draw {
public:
  explicit Draw(unsigned seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }
  double pick(const std::vector<double>& values) {
    return values[std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng_)];
  }
  double valid_or(double lo, double hi, const std::vector<double>& edges) { return chance(0.6) ? uniform(lo, hi) : pick(edges); }

private:
  std::mt19937 rng_;
};

PipelineOptions random_options(Draw& d, const TShape& tee) {
  PipelineOptions o;
  o.labels = tee.labels;
  // Keeps accepted runs small (about 2 s at most), as the sweep must be quick; the checks the
  // limit feeds are the same at any value.
  o.limits.max_samples = 20000;
  if (d.chance(0.7)) o.size_mm = d.valid_or(200, 1500, {0, -1, 1e-9, 1, 100, 1e5, 1e6, 1e308, nan, inf});
  if (d.chance(0.4)) o.width_mm = d.valid_or(10, 80, {1e-6, 0.5, 2.9, 3, 1e5, 1e6, -5, nan});
  if (d.chance(0.3)) {
    for (int c = 0; c < 3; ++c) o.spiral.windings.push_back(d.valid_or(1, 12, {0, 1e-9, 0.15, 0.5, 1e9, -1, nan}));
  }
  if (d.chance(0.4)) {
    o.unfold.bed_width = d.valid_or(150, 1200, {0, 10, 30, 1e300, nan});
    o.unfold.bed_height = d.valid_or(150, 1200, {0, 10, 30, inf, -1});
  }
  if (d.chance(0.3)) o.plan.seam_allowance = d.valid_or(0, 10, {-1, 10.5, 1e9, nan});
  if (d.chance(0.2)) o.spiral.heights = SpiralHeights::surface;
  if (d.chance(0.15)) {
    o.simplify = Simplify::to_faces;
    o.simplify_faces = std::size_t(d.pick({0, 3, 1000, 1e9}));
  }
  return o;
}

std::string describe(const PipelineOptions& o) {
  std::ostringstream s;
  s << "size " << o.size_mm << " width " << o.width_mm << " windings";
  for (double w : o.spiral.windings) s << " " << w;
  s << " bed " << o.unfold.bed_width << "x" << o.unfold.bed_height << " seam " << o.plan.seam_allowance
    << " heights " << int(o.spiral.heights) << " simplify " << int(o.simplify) << "/" << o.simplify_faces;
  return s.str();
}

} // namespace

TEST_CASE("option sweep: random options on a small T run or are refused as bad input", "[pipeline][budget][sweep]") {
  TShapeOptions small;
  small.resolution = 8;
  const TShape tee = make_t_shape(small);
  Draw draw(20261218);
  int ran = 0, refused = 0;
  for (int k = 0; k < 40; ++k) {
    const PipelineOptions o = random_options(draw, tee);
    INFO("option set " << k << ": " << describe(o));
    try {
      const PipelineResult r = run_pipeline(tee.mesh, o);
      ++ran;
      CHECK(r.layout.flipped == 0);
      CHECK(r.layout.sheets >= 1);
      CHECK(r.layout.sheets <= o.limits.max_sheets);
    } catch (const OptionError& e) {
      ++refused;
      CHECK_FALSE(e.option().empty());
    } catch (const Error&) {
      ++refused;
    } catch (const std::exception& e) {
      FAIL("internal error: " << e.what());
    }
  }
  // The sweep covers both outcomes.
  CHECK(ran >= 5);
  CHECK(refused >= 5);
}

#ifdef ZIPIT_CLI_PATH
// The same through the program: exit 0 or 2 (one line naming the problem), never 1.
TEST_CASE("option sweep: random make arguments exit 0 or 2, never an internal error", "[cli][sweep]") {
  test::ScratchDir dir;
  Draw draw(7);
  const std::vector<std::string> flags[] = {
      {"", "--size 300", "--size 2000", "--size 1e-300", "--size nan", "--size 50"},
      {"", "--width 25", "--width 1e-6", "--width 3", "--width inf"},
      {"", "--windings 3,4,5", "--windings 1,1,0.15", "--windings 1e9,1,1", "--windings 2,nan,2"},
      {"", "--bed 300x300", "--bed 40x40", "--bed 1e300x1", "--bed 0x0"},
      {"", "--seam-allowance 3", "--seam-allowance 11", "--seam-allowance -0"},
      {"", "--simplify off", "--simplify 2", "--simplify 1000", "--simplify x"},
  };
  for (int k = 0; k < 8; ++k) {
    std::string args = test::t_shape_args();
    for (const auto& choices : flags) args += " " + choices[std::size_t(draw.pick({0, 1, 2, 3, 4, 5})) % choices.size()];
    INFO("zipit make " << args);
    const test::Run run = test::zipit_cli("make " + args + " --quiet --out " + test::quoted(dir / "out"), dir);
    INFO("stderr: " << run.err);
    CHECK((run.exit_code == 0 || run.exit_code == 2));
    if (run.exit_code == 2) test::check_one_line_error(run, "zipit: ");
  }
}
#endif

// The issue's `--windings 1,1,0.15` (now refused as hardly winding by limits.max_spacing_fraction)
// once gave "sheet: cut[15], point 2 is not finite". With that limit lifted the run must still
// end in finite pieces: the fault was downstream, not in the options.
TEST_CASE("pipeline: windings 1,1,0.15 on the T end in finite flat pieces", "[pipeline][budget]") {
  TShapeOptions t;
  t.resolution = 10; // the bundled data/t_shape.off
  const TShape tee = make_t_shape(t);
  PipelineOptions o;
  o.labels = tee.labels;
  o.spiral.windings = {1, 1, 0.15};
  o.limits.max_spacing_fraction = 1;
  const PipelineResult r = run_pipeline(tee.mesh, o);
  CHECK(r.layout.flipped == 0);
  for (const FlatPiece& piece : r.layout.pieces) {
    for (Vertex v : piece.mesh().vertices()) REQUIRE(piece.position(v).allFinite());
  }
  // The ribbon still has a zero-length edge here (two vertices on one point where the short
  // winding meets its loop); the unfolding now lays such an edge out as a degenerate triangle
  // instead of dividing by its length. Every flat edge keeps its 3D length.
  for (const FlatPiece& piece : r.layout.pieces) {
    for (Edge e : piece.mesh().edges()) {
      const Halfedge h = piece.mesh().halfedge(e);
      const Vertex a = piece.mesh().source(h), b = piece.mesh().target(h);
      const double flat = (piece.position(a) - piece.position(b)).norm();
      const double rest = (r.ribbon.position(piece.ribbon_vertex(a)) - r.ribbon.position(piece.ribbon_vertex(b))).norm();
      CHECK(flat == Approx(rest).margin(1e-6));
    }
  }
}
