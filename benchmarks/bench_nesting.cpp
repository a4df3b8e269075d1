// Pieces and nesting at the default 600x400 mm bed: one JSON line per model and method with the
// pieces, pieces per metre of zipper, sheets, utilization and seconds. Methods: zipit's nester
// with --pieces fewest and packed, and (when built with libnest2d) libnest2d's no-fit-polygon
// nester on the same fewest pieces, for comparison.
// Usage: bench_nesting [MESH_DIR] (default: the cached CGAL meshes).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_util.hpp"
#include "zipit/zipit.hpp"

#ifdef ZIPIT_BENCH_LIBNEST2D
#include <libnest2d/libnest2d.hpp>
#endif

namespace fs = std::filesystem;

namespace {

double area_of(const zipit::Layout& l) {
  double a = 0;
  for (const zipit::FlatPiece& p : l.pieces) a += p.area;
  return a;
}

#ifdef ZIPIT_BENCH_LIBNEST2D
// The same pieces nested by libnest2d (µm coordinates, turns every 10 degrees, the margin as
// the distance between pieces and to the bed's edge): the number of sheets.
int libnest2d_sheets(const zipit::Layout& layout, const zipit::UnfoldOptions& uo) {
  constexpr double um = 1000;
  std::vector<libnest2d::Item> items;
  for (const zipit::FlatPiece& p : layout.pieces) {
    ClipperLib::Path path;
    const std::vector<zipit::Halfedge> outline = p.outline();
    // libnest2d wants clockwise contours, closed.
    for (auto it = outline.rbegin(); it != outline.rend(); ++it) {
      const Eigen::Vector2d q = p.position(p.mesh().source(*it));
      path.push_back({ClipperLib::cInt(q.x() * um), ClipperLib::cInt(q.y() * um)});
    }
    path.push_back(path.front());
    ClipperLib::CleanPolygon(path, 0.2 * um); // drop vertices closer than 0.2 mm
    items.emplace_back(path);
  }
  libnest2d::NestConfig<libnest2d::NfpPlacer, libnest2d::FirstFitSelection> cfg;
  cfg.placer_config.rotations.clear();
  for (int k = 0; k < 36; ++k) cfg.placer_config.rotations.push_back(k * 3.14159265358979323846 / 18);
  cfg.placer_config.alignment = libnest2d::NfpPlacer::Config::Alignment::DONT_ALIGN;
  // The bed less the margin at its edges; the margin between pieces as libnest2d's distance.
  const libnest2d::Box bed(libnest2d::Coord((uo.bed_width - uo.margin) * um), libnest2d::Coord((uo.bed_height - uo.margin) * um));
  return int(libnest2d::nest(items, bed, libnest2d::Coord(uo.margin * um), cfg));
}
#endif

} // namespace

int main(int argc, char** argv) {
  zipit::keep_freed_memory(); // as the command line does
  fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path(std::getenv("HOME") ? std::getenv("HOME") : "") / ".cache/zipit/cgal-meshes";
  struct Case {
    std::string name;
    int k; // 0: the T with its labels
  };
  for (const Case& c : {Case{"t_shape", 0}, Case{"cow", 6}, Case{"homer", 6}, Case{"bunny00", 6}}) {
    zipit::PipelineOptions o;
    zipit::Mesh mesh;
    try {
      if (c.k == 0) {
        zipit::TShape tee = zipit::make_t_shape();
        mesh = tee.mesh;
        o.labels = tee.labels;
      } else {
        const fs::path file = dir / (c.name + ".off");
        if (!fs::exists(file)) {
          std::cerr << "bench_nesting: " << file << " missing, skipped (scripts/fetch-test-data.sh)\n";
          continue;
        }
        mesh = zipit::read_mesh(file).mesh;
        o.auto_k = c.k;
      }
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
#ifdef ZIPIT_BENCH_LIBNEST2D
      zipit::bench::Stopwatch clock;
      const int sheets = libnest2d_sheets(r.layout, o.unfold);
      line("libnest2d fewest", r.layout.pieces.size(), sheets, area_of(r.layout), clock.seconds());
#endif
    } catch (const std::exception& e) {
      std::cout << nlohmann::json{{"mesh", c.name}, {"error", e.what()}}.dump() << std::endl;
    }
  }
}
