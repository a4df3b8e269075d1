// run_pipeline keeps no state between calls: runs on several threads at once give exactly what
// the same runs give one after the other (the library promises plain functions on plain structs,
// "no hidden global state").
#include <catch2/catch.hpp>

#include <exception>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "zipit/pipeline/pipeline.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;

namespace {

struct Job {
  std::string name;
  Mesh mesh;
  PipelineOptions options;
};

// The paper's T, small, in other units than mm (the pipeline scales it to 500 mm).
Job t_job() {
  TShapeOptions o;
  o.resolution = 8;
  TShape tee = make_t_shape(o);
  scale_mesh(tee.mesh, 3.0);
  Job j;
  j.name = "T";
  j.mesh = std::move(tee.mesh);
  j.options.labels = tee.labels;
  return j;
}

// An open tube: one cylinder with two open ends, all faces labelled 0.
Job tube_job() {
  TubeOptions o;
  o.segments = 24;
  Job j;
  j.name = "tube";
  j.mesh = make_tube(o);
  j.options.labels.assign(j.mesh.number_of_faces(), 0);
  j.options.auto_k = 0;
  return j;
}

struct Outcome {
  std::size_t triangles = 0, ribbon_vertices = 0, pieces = 0;
  int sheets = 0, markers = 0;
  double zipper_length = 0, spiral_length = 0;
  std::vector<Eigen::Vector3d> ribbon_positions;
  std::exception_ptr error;
};

Outcome run_job(const Job& job) {
  Outcome o;
  try {
    const PipelineResult r = run_pipeline(job.mesh, job.options);
    o.triangles = r.ribbon.mesh().number_of_faces();
    o.ribbon_vertices = r.ribbon.mesh().number_of_vertices();
    o.pieces = r.layout.pieces.size();
    o.sheets = r.layout.sheets;
    o.markers = r.plan.markers;
    o.zipper_length = r.plan.zipper_length;
    o.spiral_length = r.spiral.length;
    for (Vertex v : r.ribbon.mesh().vertices()) o.ribbon_positions.push_back(r.ribbon.position(v));
  } catch (...) {
    o.error = std::current_exception();
  }
  return o;
}

// Runs the jobs on one thread each, all released at the same moment.
std::vector<Outcome> run_at_once(const std::vector<const Job*>& jobs) {
  std::vector<Outcome> out(jobs.size());
  std::promise<void> go;
  std::shared_future<void> start = go.get_future().share();
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    threads.emplace_back([&, i] {
      start.wait();
      out[i] = run_job(*jobs[i]);
    });
  }
  go.set_value();
  for (std::thread& t : threads) t.join();
  return out;
}

void require_ok(const Outcome& o) {
  if (o.error) std::rethrow_exception(o.error);
  REQUIRE(o.triangles > 0);
  REQUIRE(o.ribbon_vertices == o.triangles + 2);
  REQUIRE(o.pieces >= 1);
  REQUIRE(o.zipper_length > 0);
}

// Bit-for-bit the same figures and ribbon.
void check_same(const Outcome& a, const Outcome& b) {
  require_ok(a);
  require_ok(b);
  CHECK(a.triangles == b.triangles);
  CHECK(a.zipper_length == b.zipper_length);
  CHECK(a.spiral_length == b.spiral_length);
  CHECK(a.pieces == b.pieces);
  CHECK(a.markers == b.markers);
  REQUIRE(a.ribbon_positions.size() == b.ribbon_positions.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.ribbon_positions.size(); ++i) {
    differing += !(a.ribbon_positions[i].array() == b.ribbon_positions[i].array()).all();
  }
  CHECK(differing == 0);
}

} // namespace

// With Debian's libopenblas0-serial (0.3.21, built without USE_LOCKING) behind CHOLMOD, two
// factorizations on two threads at once corrupted each other (about one run in three: "CHOLMOD
// warning: matrix not positive definite", every ribbon vertex elsewhere). zipit now serializes
// its CHOLMOD calls process-wide; these tests hold it to that.
TEST_CASE("threads: the T and a tube at once give what they give one after the other", "[threads]") {
  const Job tee = t_job(), tube = tube_job();
  const Outcome tee_alone = run_job(tee);
  const Outcome tube_alone = run_job(tube);
  require_ok(tee_alone);
  require_ok(tube_alone);
  CHECK(tee_alone.triangles != tube_alone.triangles); // two different problems

  const std::vector<Outcome> both = run_at_once({&tee, &tube});
  {
    INFO("T");
    check_same(both[0], tee_alone);
  }
  {
    INFO("tube");
    check_same(both[1], tube_alone);
  }
}

TEST_CASE("threads: the same T on two threads gives the same ribbon", "[threads]") {
  const Job tee = t_job();
  const std::vector<Outcome> twice = run_at_once({&tee, &tee}); // one shared, read-only input
  check_same(twice[0], twice[1]);
  const Outcome alone = run_job(tee);
  check_same(twice[0], alone);
}

// The reference the two cases above rely on: without threads, one call after another gives the
// same figures and ribbon vertices bit for bit.
TEST_CASE("threads: sequential runs repeat themselves exactly", "[threads]") {
  const Job tube = tube_job();
  const Outcome first = run_job(tube);
  const Outcome second = run_job(tube);
  check_same(first, second);
}
