#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/pipeline/budget.hpp"
#include "zipit/pipeline/detail/finite_output.hpp"
#include "zipit/pipeline/pipeline.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {

// The T scaled so its largest side is `size_mm`, as run_pipeline() scales it.
Mesh t_at(const TShape& tee, double size_mm) {
  Mesh m = tee.mesh;
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
  scale_mesh(m, size_mm / std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()}));
  return m;
}

// The OptionError `f` throws: its option and the number after `marker` in its problem.
struct Refusal {
  std::string option;
  double suggested = NAN;
};
template <class F> Refusal refusal(F&& f, const std::string& marker) {
  try {
    f();
  } catch (const OptionError& e) {
    INFO(e.what());
    const std::size_t at = e.problem().find(marker);
    REQUIRE(at != std::string::npos);
    return {e.option(), std::stod(e.problem().substr(at + marker.size()))};
  }
  FAIL("no OptionError");
  return {};
}

PipelineOptions t_options(const TShape& tee) {
  PipelineOptions o;
  o.labels = tee.labels;
  o.stop_after = PipelineStage::spiral; // the checks run before the spiral: no need to go further
  return o;
}

} // namespace

TEST_CASE("budget: the estimate follows area / width", "[budget]") {
  const WorkEstimate e = estimate_work(250000, 4000, 5);
  CHECK(e.width_mm == 5);
  CHECK(e.zipper_length_mm == Approx(50000));
  CHECK(e.samples == Approx(4 * 50000 / 5.0));
  CHECK(e.ribbon_triangles == Approx(2 * e.samples));
  CHECK(e.memory_bytes > estimate_work(250000, 4000, 10).memory_bytes); // narrower: more work
  CHECK(e.memory_bytes < estimate_work(250000, 400000, 5).memory_bytes); // more faces: more memory
  CHECK(estimate_work(250000, 4000, 0).width_mm == Approx(25)); // the default: area / 10 m
}

TEST_CASE("budget: a default ribbon too narrow to cut is refused with a size that works", "[budget]") {
  const TShape tee = make_t_shape();
  const WorkLimits limits;
  for (double size : {1.0, 20.0, 100.0}) {
    INFO("size " << size);
    const Refusal r = refusal([&] { check_work_before_decomposition(t_at(tee, size), size, 0, limits); }, "at least ");
    CHECK(r.option == "size_mm");
    CHECK_NOTHROW(check_work_before_decomposition(t_at(tee, r.suggested), r.suggested, 0, limits));
    // An explicit cuttable width works at the small size.
    CHECK_NOTHROW(check_work_before_decomposition(t_at(tee, size), size, 3, limits));
  }
}

TEST_CASE("budget: too many samples are refused with a width that works", "[budget]") {
  const TShape tee = make_t_shape();
  const WorkLimits limits;
  const Mesh big = t_at(tee, 5000);
  const Refusal r = refusal([&] { check_work_before_decomposition(big, 5000, 3, limits); }, "at least ");
  CHECK(r.option == "width_mm");
  CHECK(estimate_work(CGAL::to_double(CGAL::Polygon_mesh_processing::area(big)), big.number_of_faces(), r.suggested).samples <=
        limits.max_samples);
  CHECK_NOTHROW(check_work_before_decomposition(big, 5000, r.suggested, limits));
}

TEST_CASE("budget: a mesh too large for the memory limit is refused", "[budget]") {
  const TShape tee = make_t_shape();
  WorkLimits small;
  small.max_memory_bytes = 60e6; // the T's faces take about 20 MB above the 50 MB base
  REQUIRE_THROWS_WITH(check_work_before_decomposition(t_at(tee, 500), 500, 0, small),
                      Contains("the mesh has " + std::to_string(tee.mesh.number_of_faces()) + " faces") &&
                          Contains("simplify it to at most"));
  CHECK_NOTHROW(check_work_before_decomposition(t_at(tee, 500), 500, 0, WorkLimits{}));
}

TEST_CASE("budget: auto_k is bounded by the mesh", "[budget]") {
  const Mesh tube = make_tube({1.0, 4.0, 16}); // 16 x 64 x 2 faces
  const WorkLimits limits;
  const int bound = max_auto_k(tube, limits);
  CHECK(bound == int(std::min<std::size_t>(tube.number_of_faces() / 100, 64)));
  CHECK_NOTHROW(check_auto_k(tube, bound, limits));
  REQUIRE_THROWS_WITH(check_auto_k(tube, bound + 1, limits),
                      Contains("auto_k: " + std::to_string(bound + 1) + " cylinders") && Contains("at most " + std::to_string(bound)));
  // A huge mesh is still bounded by max_auto_k.
  CHECK(max_auto_k(make_tube({1.0, 4.0, 256}), limits) == limits.max_auto_k);
}

TEST_CASE("budget: windings are checked against the samples, the cuttable width and the loop", "[budget]") {
  const TShape tee = make_t_shape();
  PipelineOptions o = t_options(tee);
  auto run = [&](std::vector<double> windings) {
    o.spiral.windings = std::move(windings);
    run_pipeline(tee.mesh, o);
  };
  SECTION("far too many: refused after the decomposition, before the parameterization") {
    std::vector<std::string> started;
    o.stage_started = [&](const std::string& s) { started.push_back(s); };
    const Refusal r = refusal([&] { run({1e9, 1, 1}); }, "at most ");
    CHECK(r.option == "spiral.windings");
    CHECK(started == std::vector<std::string>{"decompose"});
    o.stage_started = nullptr;
    CHECK_NOTHROW(run({r.suggested, 1, 1}));
  }
  SECTION("too many to cut: the exact bound after the parameterization") {
    const Refusal r = refusal([&] { run({100, 1, 1}); }, "at most ");
    CHECK(r.option == "spiral.windings");
    CHECK_NOTHROW(run({r.suggested, 1, 1}));
    CHECK(refusal([&] { run({r.suggested + 2, 1, 1}); }, "at most ").option == "spiral.windings");
  }
  SECTION("too few to wind") {
    for (double w : {1e-9, 0.3}) {
      const Refusal r = refusal([&] { run({w, 1, 1}); }, "at least ");
      CHECK(r.option == "spiral.windings");
      CHECK_NOTHROW(run({r.suggested, 1, 1}));
    }
  }
}

TEST_CASE("budget: the limits themselves are checked", "[budget][errors]") {
  WorkLimits l;
  l.max_samples = 0;
  REQUIRE_THROWS_WITH(l.validate(), Contains("limits.max_samples"));
  l = WorkLimits{};
  l.max_spacing_fraction = 1.5;
  REQUIRE_THROWS_WITH(l.validate(), Contains("limits.max_spacing_fraction"));
  l = WorkLimits{};
  l.max_param_energy = -1;
  REQUIRE_THROWS_WITH(l.validate(), Contains("limits.max_param_energy"));
  CHECK_NOTHROW(WorkLimits{}.validate());
}

TEST_CASE("pipeline: every option a user types is range-checked by its field path", "[pipeline][budget][errors]") {
  const TShape tee = make_t_shape();
  auto option_of = [&](auto&& change) {
    PipelineOptions o = t_options(tee);
    change(o);
    try {
      o.validate();
    } catch (const OptionError& e) {
      return e.option();
    }
    return std::string("(accepted)");
  };
  CHECK(option_of([](PipelineOptions& o) { o.size_mm = 1e308; }) == "size_mm");
  CHECK(option_of([](PipelineOptions& o) { o.size_mm = 1e-300; }) == "size_mm");
  CHECK(option_of([](PipelineOptions& o) { o.size_mm = 1e5; }) == "(accepted)");
  CHECK(option_of([](PipelineOptions& o) { o.width_mm = 0.5; }) == "width_mm");
  CHECK(option_of([](PipelineOptions& o) { o.width_mm = 1e-6; }) == "width_mm");
  CHECK(option_of([](PipelineOptions& o) { o.width_mm = 3; }) == "(accepted)");
  CHECK(option_of([](PipelineOptions& o) { o.spiral.windings = {1, NAN, 1}; }) == "spiral.windings");
  CHECK(option_of([](PipelineOptions& o) { o.spiral.windings = {1, -1, 1}; }) == "spiral.windings");
  CHECK(option_of([](PipelineOptions& o) { o.unfold.bed_width = 1e300; }) == "unfold.bed_width");
  CHECK(option_of([](PipelineOptions& o) { o.unfold.bed_height = INFINITY; }) == "unfold.bed_height");
  CHECK(option_of([](PipelineOptions& o) { o.limits.min_width_mm = -1; }) == "limits.min_width_mm");
  CHECK(option_of([](PipelineOptions& o) { o.plan.seam_allowance = 10; }) == "(accepted)");
  CHECK(option_of([](PipelineOptions& o) { o.plan.seam_allowance = 10.5; }) == "plan.seam_allowance");
  CHECK(option_of([](PipelineOptions& o) { o.plan.seam_allowance = NAN; }) == "plan.seam_allowance");
  CHECK(option_of([](PipelineOptions& o) { o.simplify = Simplify::to_faces, o.simplify_faces = 3; }) == "simplify_faces");
  CHECK(option_of([](PipelineOptions& o) { o.simplify = Simplify::to_faces, o.simplify_faces = 2000000; }) ==
        "simplify_faces");
  CHECK(option_of([](PipelineOptions& o) { o.simplify = Simplify::to_faces, o.simplify_faces = 5000; }) == "(accepted)");
}

TEST_CASE("pipeline: a non-finite number a stage produced is an internal error naming the stage", "[pipeline][budget]") {
  PipelineResult r;
  r.spiral.points.resize(3);
  CHECK_NOTHROW(detail::check_finite_output(PipelineStage::spiral, r));
  r.spiral.points[2].position.x() = NAN;
  try {
    detail::check_finite_output(PipelineStage::spiral, r);
    FAIL("no throw");
  } catch (const Error&) {
    FAIL("a bug in a stage is not the user's error");
  } catch (const std::logic_error& e) {
    CHECK(std::string(e.what()) == "spiral: curve point 2 is not finite");
  }
  r.layout.pieces.push_back(FlatPiece({{0, 0}, {1, 0}, {0, INFINITY}}, {Vertex(0), Vertex(1), Vertex(2)}, {{0, 1, 2}},
                                      {Face(0)}));
  REQUIRE_THROWS_WITH(detail::check_finite_output(PipelineStage::unfold, r), "unfold: a flat position of piece 0 is not finite");
}

TEST_CASE("budget: more sheets than a plan may have are refused with a bed that holds it", "[budget]") {
  WorkLimits limits;
  const double area = 1e6; // 1 m2
  const Refusal r = refusal([&] { check_sheets_before_decomposition(area, 40, 40, 5, limits); }, "at least ");
  CHECK(r.option == "unfold.bed_width");
  CHECK(r.suggested == Approx(std::ceil(area / (30.0 * 30.0))));
  // The bed it suggests holds the area on max_sheets sheets.
  const Refusal bed = refusal([&] { check_sheets_before_decomposition(area, 40, 40, 5, limits); }, "a bed of at least ");
  CHECK_NOTHROW(check_sheets_before_decomposition(area, bed.suggested, bed.suggested, 5, limits));
  CHECK_NOTHROW(check_sheets_before_decomposition(area, 600, 400, 5, limits));
  // After nesting: the count itself.
  CHECK_NOTHROW(check_sheets(100, 600, 400, limits));
  CHECK(refusal([&] { check_sheets(101, 600, 400, limits); }, "a bed of at least ").option == "unfold.bed_width");
}

TEST_CASE("budget: the working resolution follows the ribbon width", "[budget]") {
  const WorkLimits limits;
  CHECK(working_faces(1e5, 10, limits) == std::size_t(limits.faces_per_width_squared * 1e5 / 100));
  CHECK(working_faces(1e5, 20, limits) < working_faces(1e5, 10, limits)); // wider: fewer faces
  CHECK(working_faces(1e6, 1000, limits) == std::size_t(limits.min_simplified_faces));
  CHECK(working_faces(1e9, 3, limits) == std::size_t(limits.max_faces));
}

TEST_CASE("pipeline: a mesh far above the working resolution is simplified, or refused naming simplify", "[pipeline][budget]") {
  const Mesh capsule = make_capsule({1.0, 2.0, 64});
  PipelineOptions o;
  o.auto_k = 2;
  o.stop_after = PipelineStage::decompose;
  o.limits.min_simplified_faces = 500;
  o.limits.max_faces = double(capsule.number_of_faces()) / 2;
  SECTION("automatic: far above the working resolution, simplified to it with a note") {
    o.limits.max_faces = 1e6;
    o.limits.faces_per_width_squared = 1e-3; // a working resolution of min_simplified_faces
    const PipelineResult r = run_pipeline(capsule, o);
    CHECK(r.simplified.faces_after <= 502);
    CHECK(r.simplified.faces_before == capsule.number_of_faces());
    CHECK(r.simplified.faces_after == r.mesh.number_of_faces());
    CHECK(double(r.mesh.number_of_faces()) <= o.limits.max_faces);
    CHECK_THAT(r.simplified.note, Contains("simplified from"));
    CHECK(r.decomposition.cylinders.size() == 2);
  }
  SECTION("a face count") {
    o.simplify = Simplify::to_faces;
    o.simplify_faces = 1000;
    const PipelineResult r = run_pipeline(capsule, o);
    CHECK(r.mesh.number_of_faces() <= 1002);
  }
  SECTION("automatic: above max_faces, refused with a face count that asks for it") {
    const Refusal r = refusal([&] { run_pipeline(capsule, o); }, "such as ");
    CHECK(r.option == "simplify");
    CHECK(r.suggested <= o.limits.max_faces);
  }
  SECTION("off: refused, naming the option that simplifies") {
    o.simplify = Simplify::off;
    const Refusal r = refusal([&] { run_pipeline(capsule, o); }, "such as ");
    CHECK(r.option == "simplify");
    CHECK(r.suggested <= o.limits.max_faces);
  }
  SECTION("labels name the input's faces: never simplified") {
    o.auto_k = 0;
    o.labels.assign(capsule.number_of_faces(), 0);
    try {
      run_pipeline(capsule, o);
      FAIL("accepted");
    } catch (const OptionError& e) {
      CHECK(e.option() == "simplify");
      CHECK_THAT(e.problem(), Contains("labels file"));
    }
  }
  SECTION("below the limits nothing changes") {
    o.limits = WorkLimits{};
    const PipelineResult r = run_pipeline(capsule, o);
    CHECK(r.mesh.number_of_faces() == capsule.number_of_faces());
    CHECK(r.simplified.note.empty());
  }
}

TEST_CASE("budget: a parameterization that stretches its cylinders is refused, after retries with K from the shape", "[budget][errors]") {
  const TShape tee = make_t_shape();
  PipelineOptions o = t_options(tee);
  CHECK_NOTHROW(run_pipeline(tee.mesh, o)); // the T's energy is close to 4
  std::vector<std::string> started;
  o.stage_started = [&](const std::string& s) { started.push_back(s); };
  o.limits.max_param_energy = 4; // nothing is flatter than an isometry: every start is "stretched"
  SECTION("a labels file is not second-guessed") {
    REQUIRE_THROWS_WITH(run_pipeline(tee.mesh, o), Contains("could not be flattened") && Contains("cylinder "));
    CHECK(started == std::vector<std::string>{"decompose", "param"});
  }
  SECTION("K from the shape: two more cylinders, twice, before the refusal") {
    o.labels.clear();
    o.auto_k = -1;
    REQUIRE_THROWS_WITH(run_pipeline(tee.mesh, o), Contains("could not be flattened"));
    CHECK(started == std::vector<std::string>{"decompose", "param", "decompose", "param", "decompose", "param"});
  }
  SECTION("an explicit K is kept") {
    o.labels.clear();
    o.auto_k = 3;
    REQUIRE_THROWS_WITH(run_pipeline(tee.mesh, o), Contains("could not be flattened"));
    CHECK(started == std::vector<std::string>{"decompose", "param"});
  }
}
