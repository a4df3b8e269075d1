#include "zipit/plan/zipper_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace zipit {

namespace {

// Per (curve point, side): the flat outline edge to the next curve point of that side.
std::map<std::pair<int, int>, double> flat_side_edges(const Ribbon& r, const Layout& layout) {
  std::map<std::pair<int, int>, double> flat;
  for (const FlatPiece& piece : layout.pieces) {
    for (Halfedge h : piece.outline()) {
      const Vertex a = piece.mesh().source(h), b = piece.mesh().target(h);
      const Vertex va = piece.ribbon_vertex(a), vb = piece.ribbon_vertex(b);
      const RibbonSide side = r.side(va);
      if (side == RibbonSide::open || side != r.side(vb) || std::abs(r.curve_point(va) - r.curve_point(vb)) != 1) {
        continue;
      }
      flat[{std::min(r.curve_point(va), r.curve_point(vb)), int(side)}] = (piece.position(a) - piece.position(b)).norm();
    }
  }
  return flat;
}

// Sums both sides span by span: a span goes on while the curve points follow each other.
void add_spans(const std::map<std::pair<int, int>, double>& flat, ZipperMetrics& m) {
  double left = 0, right = 0;
  int last = -2;
  for (const auto& [key, len] : flat) {
    if (key.second != int(RibbonSide::left)) continue;
    const auto other = flat.find({key.first, int(RibbonSide::right)});
    if (other == flat.end()) continue;
    if (key.first != last + 1) {
      m.side_mismatch = std::max(m.side_mismatch, std::abs(left - right));
      left = right = 0;
    }
    left += len;
    right += other->second;
    m.zipped_length += len;
    last = key.first;
  }
  m.side_mismatch = std::max(m.side_mismatch, std::abs(left - right));
}

double min_turn_radius(const Ribbon& r, const FlatPiece& piece) {
  double best = std::numeric_limits<double>::infinity();
  const std::vector<Halfedge> outline = piece.outline();
  const std::size_t m = outline.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vertex ia = piece.mesh().source(outline[(i + m - 1) % m]), ib = piece.mesh().source(outline[i]),
                 ic = piece.mesh().target(outline[i]);
    const RibbonSide side = r.side(piece.ribbon_vertex(ib));
    if (side == RibbonSide::open || r.side(piece.ribbon_vertex(ia)) != side || r.side(piece.ribbon_vertex(ic)) != side) {
      continue;
    }
    const Eigen::Vector2d a = piece.position(ia), b = piece.position(ib), c = piece.position(ic);
    const double cross = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    if (cross <= 0) continue;
    best = std::min(best, (b - a).norm() * (c - b).norm() * (c - a).norm() / (2 * cross));
  }
  return best;
}

} // namespace

ZipperMetrics measure_zipper(const Ribbon& ribbon, const Layout& layout) {
  ZipperMetrics m;
  add_spans(flat_side_edges(ribbon, layout), m);
  double radius = std::numeric_limits<double>::infinity();
  for (const FlatPiece& piece : layout.pieces) radius = std::min(radius, min_turn_radius(ribbon, piece));
  m.min_turn_radius = std::isfinite(radius) ? radius : 0;
  return m;
}

} // namespace zipit
