#include <catch2/catch.hpp>

#include <cmath>

#include "zipit/decompose/decomposition.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/param/cylinder_atlas_from_param.hpp"
#include "zipit/param/parameterization.hpp"
#include "zipit/mesh/shapes.hpp"
#include "zipit/spiral/spiral.hpp"

using namespace zipit;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Prepared {
  Mesh mesh;
  Decomposition decomposition;
  Parameterization param;
  CylinderAtlas atlas;
};

Prepared tee(int resolution = 10) {
  TShapeOptions o;
  o.resolution = resolution;
  TShape t = make_t_shape(o);
  Prepared p{t.mesh, decompose(t.mesh, t.labels), {}, {}};
  p.param = parameterize(p.mesh, p.decomposition);
  p.atlas = cylinder_atlas_from_param(p.mesh, p.decomposition, p.param);
  return p;
}

// A tube as one cylinder with two open ends.
CylinderAtlas tube_atlas(const Mesh& tube, const ParamOptions& po = {}) {
  const Decomposition d = decompose(tube, std::vector<int>(tube.number_of_faces(), 0));
  return cylinder_atlas_from_param(tube, d, parameterize(tube, d, po));
}

// The closest approach of the curve to itself between samples more than `exclude` apart along it.
double closest_approach(const Spiral& s, double exclude, std::string* where = nullptr) {
  double closest = 1e300;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    for (std::size_t j = i + 1; j < s.points.size(); ++j) {
      if (std::abs(s.points[i].arc_length - s.points[j].arc_length) < exclude) continue;
      const double dist = (s.points[i].position - s.points[j].position).norm();
      if (dist < closest) {
        closest = dist;
        if (where) {
          *where = "points " + std::to_string(i) + " (cyl " + std::to_string(s.points[i].cylinder) + ", line " +
                   std::to_string(s.points[i].line) + ", v " + std::to_string(s.points[i].uv.y()) + ") and " +
                   std::to_string(j) + " (cyl " + std::to_string(s.points[j].cylinder) + ", line " +
                   std::to_string(s.points[j].line) + ", v " + std::to_string(s.points[j].uv.y()) + ")";
        }
      }
    }
  }
  return closest;
}

// Gaps between consecutive samples; turns (along an open loop) excluded.
double largest_step(const Spiral& s) {
  double step = 0;
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
    if (!s.is_turn(i)) step = std::max(step, (s.points[i + 1].position - s.points[i].position).norm());
  }
  return step;
}

bool on_loop(const Prepared& p, const SpiralPoint& q, bool open) {
  const AtlasChart& c = p.atlas.chart(q.cylinder);
  const double y = c.uv[(open ? c.open_loop : c.far_loop)[0].idx()].y();
  return std::abs(q.uv.y() - y) < 1e-9 * c.period;
}

} // namespace

TEST_CASE("spiral: on an open tube the curve is a helix of the asked windings", "[spiral]") {
  TubeOptions o{1.3, 3.7, 64, 24, false};
  const Mesh tube = make_tube(o);
  ParamOptions po;
  po.relative_tolerance = 1e-12;
  const CylinderAtlas atlas = tube_atlas(tube, po);
  const double w = 5;
  SpiralOptions so;
  so.windings = {w};
  so.sample_spacing = 0.05;
  const Spiral s = make_spiral(atlas, so);
  REQUIRE(s.lines.size() == 1);
  REQUIRE(s.points.size() > 100);
  // Radius within 1% (the polygon's chords sit at most R (1 - cos(pi / 64)) inside).
  double angle = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Eigen::Vector3d& q = s.points[i].position;
    REQUIRE(std::hypot(q.x(), q.y()) == Approx(o.radius).epsilon(0.01));
    if (i) {
      const Eigen::Vector3d& a = s.points[i - 1].position;
      angle += std::remainder(std::atan2(q.y(), q.x()) - std::atan2(a.y(), a.x()), 2 * pi);
    }
  }
  // From one open end to the other, w turns, with z linear in the angle: pitch = length / w.
  CHECK(std::abs(angle) / (2 * pi) == Approx(w).epsilon(0.01));
  CHECK(std::abs(s.points.back().position.z() - s.points.front().position.z()) == Approx(o.length).epsilon(1e-9));
  const double pitch = o.length / w;
  double a = 0;
  for (std::size_t i = 1; i < s.points.size(); ++i) {
    const Eigen::Vector3d &p = s.points[i].position, &q = s.points[i - 1].position;
    a += std::remainder(std::atan2(p.y(), p.x()) - std::atan2(q.y(), q.x()), 2 * pi);
    const double dz = p.z() - s.points.front().position.z();
    REQUIRE(std::abs(dz - std::abs(a) / (2 * pi) * pitch) < 0.01 * pitch);
  }
  // Adjacent windings are one pitch apart along the axis.
  REQUIRE(!s.rulings.empty());
  for (const SpiralRuling& r : s.rulings) {
    const double dz = s.points[r.upper].position.z() - s.points[r.lower].position.z();
    REQUIRE(std::abs(dz) == Approx(pitch).epsilon(0.01));
  }
  CHECK(s.spacing_cv < 0.01);
}

TEST_CASE("spiral: windings follow the asked width on a tube", "[spiral]") {
  TubeOptions o{1.0, 4.0, 48, 0, false};
  const Mesh tube = make_tube(o);
  const CylinderAtlas atlas = tube_atlas(tube);
  SpiralOptions so;
  so.width = 0.5;
  const Spiral s = make_spiral(atlas, so);
  CHECK(s.spacing_mean == Approx(0.5 / std::sqrt(1 - std::pow(0.5 / atlas.chart(0).period, 2))).epsilon(0.02));
  // The ruling joins points at the same x, so it is the winding distance along the axis; the
  // width asked for is the perpendicular distance between windings.
  const double l = atlas.chart(0).period, h = atlas.chart(0).height, wn = s.windings[0];
  CHECK(l * h / std::hypot(wn * l, h) == Approx(0.5).epsilon(1e-9));
}

TEST_CASE("spiral: the T gets one connected curve from open end to open end", "[spiral]") {
  const Prepared p = tee(10);
  SpiralOptions so;
  so.width = 0.4;
  so.heights = SpiralHeights::surface;
  const Spiral s = make_spiral(p.atlas, so);
  const std::size_t n = p.decomposition.cylinders.size();
  REQUIRE(n == 3);
  REQUIRE(s.order.size() == n);
  // One line in the first and last cylinder, a Fermat pair in the middle one.
  REQUIRE(s.lines.size() == 4);
  CHECK(s.lines[0].cylinder == s.order[0]);
  CHECK(s.lines[1].cylinder == s.order[1]);
  CHECK(s.lines[2].cylinder == s.order[1]);
  CHECK(s.lines[3].cylinder == s.order[2]);
  // Starts and ends on open loops; the Fermat pair meets the middle open loop twice.
  CHECK(on_loop(p, s.points.front(), true));
  CHECK(on_loop(p, s.points.back(), true));
  CHECK(on_loop(p, s.points[s.lines[1].last], true));
  CHECK(on_loop(p, s.points[s.lines[2].first], true));
  CHECK(s.is_turn(s.lines[1].last));
  // The two Fermat lines are parallel.
  const Eigen::Vector2d da = s.lines[1].end - s.lines[1].start, db = s.lines[2].end - s.lines[2].start;
  CHECK(std::abs(da.x() * db.y() - da.y() * db.x()) < 1e-9 * da.squaredNorm());
  // Crosses both transitions: the shared sample lies on the far loop of both cylinders.
  REQUIRE(s.crossing_interface.size() == 2);
  for (std::size_t k : {std::size_t(1), std::size_t(3)}) {
    const std::size_t at = s.lines[k].first;
    REQUIRE(at == s.lines[k - 1].last);
    CHECK(on_loop(p, s.points[at], false));
    SpiralPoint other = s.points[at];
    other.cylinder = s.lines[k].cylinder;
    other.uv = s.lines[k].start;
    CHECK(on_loop(p, other, false));
  }
  // Connected: no gap larger than a few sample steps (turns run along the open loop).
  CHECK(largest_step(s) < 4 * so.width);
  // Never closer to itself than half the spacing, away from its own neighbourhood: with the
  // surface heights (with the paper's parameter heights it comes to 0.46 of it: next test).
  CHECK(s.heights == SpiralHeights::surface);
  std::string where;
  const double closest = closest_approach(s, 2 * so.width, &where);
  INFO("closest " << closest << " at " << where << ", spacing " << s.spacing_mean);
  CHECK(closest > 0.5 * s.spacing_mean);
  CHECK(s.length > 0);
  CHECK(s.spacing_cv < 0.5);
  REQUIRE(s.kink_degrees.size() == 2);
  // Within the surface the curve crosses both interfaces almost straight (the lines' directions
  // agree across each interface up to the parameterization's angle distortion there).
  REQUIRE(s.crossing_turn_degrees.size() == 2);
  for (double turn : s.crossing_turn_degrees) CHECK(turn < 10);
}

TEST_CASE("spiral: surface heights keep the windings apart where the parameter heights squeeze them", "[spiral]") {
  // The T's arms are 3 radii long below the junction and 4 above it, yet their far loops are
  // straight in the domain: the parameter height squeezes the short side's windings together.
  const Prepared p = tee(16);
  for (double width : {0.4, 0.25}) {
    SpiralOptions surface, parameter;
    surface.width = parameter.width = width;
    surface.heights = SpiralHeights::surface;
    parameter.heights = SpiralHeights::parameter;
    const Spiral a = make_spiral(p.atlas, surface);
    const Spiral b = make_spiral(p.atlas, parameter);
    const double ca = closest_approach(a, 2 * width), cb = closest_approach(b, 2 * width);
    INFO("width " << width << ": closest " << ca / a.spacing_mean << " of the spacing with surface heights, "
                  << cb / b.spacing_mean << " with parameter heights");
    CHECK(ca > 0.5 * a.spacing_mean);
    CHECK(ca / a.spacing_mean > cb / b.spacing_mean + 0.1);
    // Same lines, ends and crossings: only the heights in between differ.
    REQUIRE(a.lines.size() == b.lines.size());
    for (std::size_t k = 0; k < a.lines.size(); ++k) {
      CHECK((a.lines[k].start - b.lines[k].start).norm() < 1e-12);
      CHECK((a.lines[k].end - b.lines[k].end).norm() < 1e-12);
      CHECK((a.points[a.lines[k].first].position - b.points[b.lines[k].first].position).norm() < 1e-9);
      CHECK((a.points[a.lines[k].last].position - b.points[b.lines[k].last].position).norm() < 1e-9);
    }
    CHECK(std::abs(a.length - b.length) < 0.05 * b.length);
  }
}

TEST_CASE("spiral: on an isometric tube surface heights are the parameter heights", "[spiral]") {
  TubeOptions o{1.0, 4.0, 48, 0, false};
  const Mesh tube = make_tube(o);
  const CylinderAtlas atlas = tube_atlas(tube);
  SpiralOptions surface, parameter;
  surface.width = parameter.width = 0.5;
  surface.heights = SpiralHeights::surface;
  parameter.heights = SpiralHeights::parameter;
  const Spiral a = make_spiral(atlas, surface);
  const Spiral b = make_spiral(atlas, parameter);
  REQUIRE(a.points.size() == b.points.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i) worst = std::max(worst, (a.points[i].position - b.points[i].position).norm());
  INFO("largest move " << worst);
  CHECK(worst < 1e-3 * a.spacing_mean);
  CHECK(a.heights == SpiralHeights::surface);
  CHECK(b.heights == SpiralHeights::parameter);
}

TEST_CASE("spiral: order, windings and passing points change the curve as documented", "[spiral]") {
  const Prepared p = tee(8);
  SpiralOptions base;
  base.width = 0.4;
  const Spiral s0 = make_spiral(p.atlas, base);

  SECTION("windings") {
    SpiralOptions o = base;
    o.windings = {2.5, 3.0, 1.5};
    const Spiral s = make_spiral(p.atlas, o);
    for (const SpiralLine& ln : s.lines) {
      const double l = p.atlas.chart(ln.cylinder).period;
      CHECK(std::abs(ln.end.x() - ln.start.x()) == Approx(o.windings[std::size_t(ln.cylinder)] * l).epsilon(1e-12));
      CHECK(ln.windings == o.windings[std::size_t(ln.cylinder)]);
    }
  }
  SECTION("order") {
    SpiralOptions o = base;
    o.order = {s0.order[2], s0.order[1], s0.order[0]};
    const Spiral s = make_spiral(p.atlas, o);
    CHECK(s.order == o.order);
    CHECK(s.lines.front().cylinder == o.order[0]);
    CHECK(s.lines.back().cylinder == o.order[2]);
    CHECK(s.lines[1].cylinder == o.order[1]);
  }
  SECTION("passing points") {
    for (double t : {0.2, 0.7}) {
      SpiralOptions o = base;
      o.passing = {t, 0.5};
      const Spiral s = make_spiral(p.atlas, o);
      CHECK(s.passing == o.passing);
      // The crossing sits at fraction t of the interface's 3D length (uv and 3D lengths agree to
      // the parameterization's distortion).
      const Interface& arc = p.decomposition.interfaces[std::size_t(s.crossing_interface[0])];
      const Eigen::Vector3d x = s.points[s.lines[0].last].position;
      double total = 0, at = -1, best = 1e300;
      for (std::size_t j = 0; j < arc.halfedges.size(); ++j) {
        const Point_3 a = p.mesh.point(p.mesh.source(arc.halfedges[j]));
        const Point_3 b = p.mesh.point(p.mesh.target(arc.halfedges[j]));
        const Eigen::Vector3d ea(a.x(), a.y(), a.z()), eb(b.x(), b.y(), b.z());
        const double len = (eb - ea).norm();
        const double u = std::clamp((x - ea).dot(eb - ea) / (len * len), 0.0, 1.0);
        const double dist = (ea + u * (eb - ea) - x).norm();
        if (dist < best) best = dist, at = total + u * len;
        total += len;
      }
      CHECK(best < 1e-9);
      CHECK(at / total == Approx(t).margin(0.05));
    }
  }
  SECTION("a Fermat pair stays evenly spaced when the passing points do not balance it") {
    // Exits 0.2 and 0.8 of a period from the entry would alternate thin and wide strips down the
    // whole middle cylinder; its second line runs half a period from the first and bends in its
    // last winding to reach the exit.
    int bent = 0;
    for (double t : {0.2, 0.8}) {
      SpiralOptions o = base;
      o.passing = {0.5, t};
      const Spiral s = make_spiral(p.atlas, o);
      REQUIRE(s.lines.size() == 4);
      const SpiralLine &first = s.lines[1], &second = s.lines[2];
      const double l = p.atlas.chart(first.cylinder).period;
      const double offset = (second.start.x() - first.end.x()) / l;
      CHECK(std::abs(offset - std::floor(offset) - 0.5) < 1e-9);
      if (!std::isnan(second.bend.x())) {
        ++bent;
        // The bend lies between the ends, at most one winding (or half the line) from the exit.
        CHECK((second.bend.x() - second.start.x()) * (second.end.x() - second.bend.x()) > 0);
        CHECK(std::abs(second.end.x() - second.bend.x()) <= 1.5 * l);
        CHECK(second.windings == Approx(std::abs(second.end.x() - second.start.x()) / l));
      }
      CHECK(s.points[second.last].uv.isApprox(s.points[s.lines[3].first].uv)); // still one curve
      INFO("passing " << t << ": spacing CV " << s.spacing_cv << ", balanced " << s0.spacing_cv);
      CHECK(s.spacing_cv < s0.spacing_cv + 0.05);
    }
    CHECK(bent == 2);
  }
}

TEST_CASE("spiral: impossible options are refused with the option's name and a clear message", "[spiral]") {
  const Prepared p = tee(6);
  using Catch::Contains;
  SpiralOptions o;
  o.width = 100;
  CHECK_THROWS_WITH(make_spiral(p.atlas, o), Contains("spiral.width: ") && Contains("too wide for cylinder"));
  o.width = 0;
  CHECK_THROWS_WITH(make_spiral(p.atlas, o), Contains("spiral.width: ") && Contains("width must be positive"));
  o.width = 0.3;
  o.order = {0, 1, 7};
  CHECK_THROWS_WITH(make_spiral(p.atlas, o), Contains("spiral.order: ") && Contains("cylinder 7, which does not exist"));
  o.order = {0, 0, 1};
  CHECK_THROWS_WITH(make_spiral(p.atlas, o), Contains("spiral.order: ") && Contains("twice"));
  o.order.clear();
  o.windings = {1, -2, 1};
  CHECK_THROWS_WITH(make_spiral(p.atlas, o), Contains("spiral.windings: ") && Contains("must be positive"));
  o.windings = {1, 2};
  CHECK_THROWS_WITH(make_spiral(p.atlas, o), Contains("spiral.windings: ") && Contains("3 cylinders"));
  o.windings.clear();
  o.passing = {0.5};
  CHECK_THROWS_WITH(make_spiral(p.atlas, o), Contains("spiral.passing: ") && Contains("one per crossing"));
  o.passing.clear();
  o.sample_spacing = -1;
  try {
    make_spiral(p.atlas, o);
    FAIL("a negative sample spacing was accepted");
  } catch (const OptionError& e) {
    CHECK(e.option() == "spiral.sample_spacing");
    CHECK_THAT(e.problem(), Contains("positive"));
    CHECK_THAT(e.problem(), !Contains("--"));
  }
  // The graph alone is enough to check an order before the parameterization exists.
  o.sample_spacing = 0;
  o.order = {2, 1, 0};
  std::vector<std::vector<int>> path{{1}, {0, 2}, {1}}; // 0 - 1 - 2
  CHECK_NOTHROW(o.validate(path));
  o.order = {0, 2, 1};
  CHECK_THROWS_WITH(o.validate(path), Contains("spiral.order: ") && Contains("do not touch"));
}

TEST_CASE("spiral: a Hamiltonian order is found or the graph is named", "[spiral]") {
  const std::vector<std::vector<int>> star{{1, 2, 3}, {0}, {0}, {0}}; // no path visits all four
  CHECK_THROWS_WITH(default_order(star), Catch::Contains("0: 1 2 3; 1: 0; 2: 0; 3: 0"));
  const std::vector<std::vector<int>> path{{1}, {0, 2}, {1, 3}, {2}};
  CHECK((default_order(path) == std::vector<int>{0, 1, 2, 3} || default_order(path) == std::vector<int>{3, 2, 1, 0}));
  CHECK_THROWS_AS(default_order(CylinderAtlas()), Error); // no charts
}
