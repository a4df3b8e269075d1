// Pieces and nesting at the default 600x400 mm bed: one JSON line per model and method with the
// pieces, pieces per metre of zipper, sheets, utilization and seconds. Methods: zipit's nester
// with --pieces fewest and packed, and (when built with libnest2d) libnest2d's no-fit-polygon
// nester on the same fewest pieces, for comparison.
// With --bands it also prints the trade-off behind --pieces packed: per band of the bed (its
// height scaled, see grow_in_band) the greedy pieces and the sheets they nest on.
// Usage: bench_nesting [--bands] [MESH_DIR] [MODEL] (default: the cached CGAL meshes, all four).
#include <array>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_models.hpp"
#include "bench_util.hpp"
#include "zipit/unfold/detail/nesting.hpp"
#include "zipit/zipit.hpp"

#ifdef ZIPIT_BENCH_LIBNEST2D
#include <CGAL/convex_hull_2.h>
#include <libnest2d/libnest2d.hpp>
#endif

namespace fs = std::filesystem;

namespace {

// A cut piece's area straight from its flat triangles (unfold() fills PieceDraft::area only for
// the cutting it keeps; turning a piece to nest it does not change its area).
double draft_area(const zipit::detail::PieceDraft& d) {
  double area = 0;
  for (const std::array<int, 3>& t : d.triangles) {
    const Eigen::Vector2d a = d.positions[std::size_t(t[0])], b = d.positions[std::size_t(t[1])],
                          c = d.positions[std::size_t(t[2])];
    area += 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  return area;
}

double area_of(const zipit::Layout& l) {
  double a = 0;
  for (const zipit::FlatPiece& p : l.pieces) a += p.area;
  return a;
}

#ifdef ZIPIT_BENCH_LIBNEST2D
// The same pieces nested by libnest2d (µm coordinates, turns every 10 degrees, the margin as
// the distance between pieces and to the bed's edge): the number of sheets. libnest2d's Clipper
// backend computes no-fit polygons of convex shapes only (nfp::MaxNfpLevel is CONVEX_ONLY; the
// pieces' own outlines make its merging fail), so it gets each piece's convex hull.
// `unplaced` counts the pieces libnest2d left out (it drops a piece no bin takes, silently) and
// the pieces on bins whose hulls cover more than the bin: such a result overlaps, so is invalid.
void check(const std::vector<libnest2d::Item>& items, int sheets, const libnest2d::Box& bed, int& unplaced) {
  std::vector<double> covered(std::size_t(std::max(sheets, 0)), 0);
  for (const libnest2d::Item& item : items) {
    if (item.binId() < 0 || item.binId() >= sheets) ++unplaced;
    else covered[std::size_t(item.binId())] += std::abs(item.area());
  }
  for (const libnest2d::Item& item : items) {
    if (item.binId() >= 0 && item.binId() < sheets && covered[std::size_t(item.binId())] > double(bed.width()) * double(bed.height())) ++unplaced;
  }
}

int libnest2d_sheets(const zipit::Layout& layout, const zipit::UnfoldOptions& uo, bool bottom_left, int& unplaced) {
  unplaced = 0;
  constexpr double um = 1000;
  std::vector<libnest2d::Item> items;
  for (const zipit::FlatPiece& p : layout.pieces) {
    std::vector<zipit::Point_2> points, hull;
    for (zipit::Vertex v : p.mesh().vertices()) points.emplace_back(p.position(v).x(), p.position(v).y());
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
    ClipperLib::Path path;
    // libnest2d wants clockwise contours, closed.
    for (auto it = hull.rbegin(); it != hull.rend(); ++it) {
      path.push_back({ClipperLib::cInt(it->x() * um), ClipperLib::cInt(it->y() * um)});
    }
    path.push_back(path.front());
    items.emplace_back(path);
  }
  // The bed less the margin at its edges (0.1 mm of slack for round-off); the margin between
  // pieces as libnest2d's distance (it grows every item by half of it).
  const libnest2d::Box bed(libnest2d::Coord((uo.bed_width - uo.margin + 0.1) * um), libnest2d::Coord((uo.bed_height - uo.margin + 0.1) * um));
  const libnest2d::Coord gap(uo.margin * um);
  if (!bottom_left) {
    libnest2d::NestConfig<libnest2d::NfpPlacer, libnest2d::FirstFitSelection> cfg;
    cfg.placer_config.rotations.clear();
    for (int k = 0; k < 36; ++k) cfg.placer_config.rotations.push_back(k * 3.14159265358979323846 / 18);
    cfg.placer_config.alignment = libnest2d::NfpPlacer::Config::Alignment::DONT_ALIGN;
    const int sheets = int(libnest2d::nest(items, bed, gap, cfg));
    check(items, sheets, bed, unplaced);
    return sheets;
  }
  libnest2d::NestConfig<libnest2d::BottomLeftPlacer, libnest2d::FirstFitSelection> cfg;
  cfg.placer_config.allow_rotations = true; // quarter turns
  const int sheets = int(libnest2d::nest<libnest2d::BottomLeftPlacer, libnest2d::FirstFitSelection>(items, bed, gap, cfg));
  check(items, sheets, bed, unplaced);
  return sheets;
}
#endif

} // namespace

int main(int argc, char** argv) {
  zipit::keep_freed_memory(); // as the command line does
  const bool bands = argc > 1 && std::string(argv[1]) == "--bands";
  if (bands) --argc, ++argv;
  fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path(std::getenv("HOME") ? std::getenv("HOME") : "") / ".cache/zipit/cgal-meshes";
  const std::string only = argc > 2 ? argv[2] : "";
  for (const zipit::bench::BenchModel& c :
       {zipit::bench::BenchModel{"t_shape", 0}, {"cow", 6}, {"homer", 6}, {"bunny00", 6}}) {
    if (!only.empty() && c.name != only) continue;
    zipit::PipelineOptions o;
    zipit::Mesh mesh;
    try {
      if (!zipit::bench::load_bench_model(c, dir, "bench_nesting", mesh, o)) continue;
      const zipit::PipelineResult r = zipit::run_pipeline(mesh, o);
      const double bed_area = o.unfold.bed_width * o.unfold.bed_height;
      auto line = [&](const std::string& method, std::size_t pieces, int sheets, double area, double seconds) {
        std::cout << nlohmann::json{{"mesh", c.name},
                                    {"method", method},
                                    {"zipper_m", r.spiral.length / 1000},
                                    {"pieces", pieces},
                                    {"pieces_per_m", 1000.0 * double(pieces) / r.spiral.length},
                                    {"pieces_unbounded_bed", r.layout.pieces_unbounded_bed},
                                    {"sheets", sheets},
                                    {"utilization", area / (sheets * bed_area)},
                                    {"seconds", seconds}}
                         .dump()
                  << std::endl;
      };
      for (zipit::PieceGoal goal : {zipit::PieceGoal::fewest, zipit::PieceGoal::packed}) {
        zipit::UnfoldOptions uo = o.unfold;
        uo.pieces = goal;
        zipit::bench::Stopwatch clock;
        const zipit::Layout l = zipit::unfold(r.ribbon, uo);
        const double s = clock.seconds();
        line(goal == zipit::PieceGoal::fewest ? "zipit fewest" : "zipit packed", l.pieces.size(), l.sheets, area_of(l), s);
      }
      if (bands) {
        const std::vector<zipit::Face> spine = zipit::detail::ribbon_spine(r.ribbon);
        for (double band : {1.0, 0.7, 0.5, 0.4, 0.3, 0.25, 0.2, 0.14, 0.1}) {
          zipit::bench::Stopwatch clock;
          zipit::detail::Growth g;
          try {
            g = zipit::detail::grow_in_band(r.ribbon, spine, o.unfold, band);
          } catch (const zipit::OptionError&) { // a triangle wider than the band
            continue;
          }
          double roll = 0;
          const int sheets = zipit::detail::nest_pieces(g.pieces, o.unfold, roll);
          const double seconds = clock.seconds(); // cutting and nesting, not the measuring below
          double area = 0;
          for (const zipit::detail::PieceDraft& d : g.pieces) area += draft_area(d);
          line("band " + std::to_string(band).substr(0, 4), g.pieces.size(), sheets, area, seconds);
        }
      }
#ifdef ZIPIT_BENCH_LIBNEST2D
      for (bool bottom_left : {false, true}) {
        const std::string method = bottom_left ? "libnest2d bottom-left fewest" : "libnest2d nfp fewest";
        try {
          zipit::bench::Stopwatch clock;
          int unplaced = 0;
          const int sheets = libnest2d_sheets(r.layout, o.unfold, bottom_left, unplaced);
          line(method + (unplaced ? " (" + std::to_string(unplaced) + " pieces left out or overlapping)" : ""), r.layout.pieces.size(), sheets,
               area_of(r.layout), clock.seconds());
        } catch (const std::exception& e) {
          std::cout << nlohmann::json{{"mesh", c.name}, {"method", method}, {"error", e.what()}}.dump() << std::endl;
        }
      }
#endif
    } catch (const std::exception& e) {
      std::cout << nlohmann::json{{"mesh", c.name}, {"error", e.what()}}.dump() << std::endl;
    }
  }
}
