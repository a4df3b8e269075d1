// report.json's "pieces" list: where each flat piece lies and which part of the zipper it holds.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "report.hpp"

namespace zipit::cli {
using nlohmann::json;

namespace {

// The arc-length range of one side of the curve on a piece, and the zipper markers in it.
json side_range(const Ribbon& ribbon, const FlatPiece& piece, RibbonSide side, double spacing) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Vertex v : piece.mesh().vertices()) {
    const Vertex r = piece.ribbon_vertex(v);
    if (ribbon.side(r) != side) continue;
    lo = std::min(lo, ribbon.arc_length(r)), hi = std::max(hi, ribbon.arc_length(r));
  }
  if (!(lo <= hi)) return nullptr;
  json out{{"arc_mm", {lo, hi}}};
  if (spacing > 0) {
    const double first = std::ceil(lo / spacing - 1e-9), last = std::floor(hi / spacing + 1e-9);
    out["markers"] = first <= last ? json{std::int64_t(first), std::int64_t(last)} : json(nullptr);
  }
  return out;
}

} // namespace

json pieces_report(const PipelineResult& run) {
  const Layout& l = run.layout;
  // Neighbours share a cut; the previous one is the neighbour holding the zipper just before.
  std::vector<std::set<int>> shared(l.pieces.size());
  for (const PieceCut& c : l.cuts) {
    shared[std::size_t(c.piece_a)].insert(c.piece_b);
    shared[std::size_t(c.piece_b)].insert(c.piece_a);
  }
  std::vector<double> start(l.pieces.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < l.pieces.size(); ++i) {
    for (Vertex v : l.pieces[i].mesh().vertices()) {
      const Vertex r = l.pieces[i].ribbon_vertex(v);
      if (run.ribbon.side(r) != RibbonSide::open) start[i] = std::min(start[i], run.ribbon.arc_length(r));
    }
  }
  json list = json::array();
  for (std::size_t i = 0; i < l.pieces.size(); ++i) {
    const FlatPiece& p = l.pieces[i];
    Eigen::Vector2d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()), hi = -lo;
    for (Vertex v : p.mesh().vertices()) lo = lo.cwiseMin(p.position(v)), hi = hi.cwiseMax(p.position(v));
    int previous = -1, next = -1;
    for (int n : shared[i]) {
      const double s = start[std::size_t(n)];
      if (s < start[i] && (previous < 0 || s > start[std::size_t(previous)])) previous = n;
      if (s > start[i] && (next < 0 || s < start[std::size_t(next)])) next = n;
    }
    json neighbours = json::array();
    for (int n : shared[i]) neighbours.push_back(n + 1);
    list.push_back(json{{"piece", i + 1},
                        {"sheet", p.sheet + 1},
                        {"position", {lo.x(), lo.y()}},
                        {"size_mm", {hi.x() - lo.x(), hi.y() - lo.y()}},
                        {"rotation", p.rotation},
                        {"area_mm2", p.area},
                        {"markers",
                         {{"left", side_range(run.ribbon, p, RibbonSide::left, run.plan.marker_spacing)},
                          {"right", side_range(run.ribbon, p, RibbonSide::right, run.plan.marker_spacing)}}},
                        {"neighbours",
                         {{"previous", previous < 0 ? json(nullptr) : json(previous + 1)},
                          {"next", next < 0 ? json(nullptr) : json(next + 1)},
                          {"all", neighbours}}}});
  }
  return list;
}

} // namespace zipit::cli
