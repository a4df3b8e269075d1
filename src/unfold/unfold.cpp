#include "zipit/unfold/unfold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "zipit/mesh/error.hpp"
#include "zipit/unfold/detail/nesting.hpp"

namespace zipit {

namespace {

Point_2 p2(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

// Per piece its area, and over all of them the flipped triangles and the largest difference
// between a flat edge and its 3D length (in the pieces' own frames, before nesting turns them).
void measure(const Ribbon& ribbon, std::vector<detail::PieceDraft>& pieces, Layout& layout) {
  for (detail::PieceDraft& piece : pieces) {
    for (const auto& t : piece.triangles) {
      const Eigen::Vector2d a = piece.positions[std::size_t(t[0])], b = piece.positions[std::size_t(t[1])],
                            c = piece.positions[std::size_t(t[2])];
      const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      piece.area += std::abs(area);
      // Every triangle is laid out on the left of its entry edge, so its area is >= 0 but for
      // round-off; a ribbon triangle with collinear corners has none, and its sign is noise.
      const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      if (std::abs(area) <= 1e-12 * longest) ++layout.degenerate;
      else layout.flipped += area < 0;
      for (int e = 0; e < 3; ++e) {
        const auto x = std::size_t(t[std::size_t(e)]), y = std::size_t(t[std::size_t((e + 1) % 3)]);
        const double flat = (piece.positions[x] - piece.positions[y]).norm();
        const double edge = (ribbon.position(piece.vertices[x]) - ribbon.position(piece.vertices[y])).norm();
        layout.max_edge_error = std::max(layout.max_edge_error, std::abs(flat - edge));
      }
    }
  }
}

} // namespace

void UnfoldOptions::validate() const {
  if (!(bed_width > 0) || !std::isfinite(bed_width)) throw OptionError("unfold.bed_width", "must be a positive number of mm");
  if (!(bed_height > 0) || !std::isfinite(bed_height)) {
    throw OptionError("unfold.bed_height", "must be a positive number of mm");
  }
  if (!(margin >= 0) || !std::isfinite(margin)) throw OptionError("unfold.margin", "must be a number of mm >= 0");
  if (!(clearance >= 0) || !std::isfinite(clearance)) throw OptionError("unfold.clearance", "must be a number of mm >= 0");
  if (roll_width == 0 && 2 * margin >= std::min(bed_width, bed_height)) {
    std::ostringstream s;
    s << "the bed " << bed_width << "x" << bed_height << " mm leaves no room inside the " << margin
      << " mm kept free at its edges; give a larger bed";
    throw OptionError(bed_width <= bed_height ? "unfold.bed_width" : "unfold.bed_height", s.str());
  }
  if (!(roll_width >= 0) || !std::isfinite(roll_width)) throw OptionError("unfold.roll_width", "must be a number of mm >= 0");
  if (roll_width > 0 && 2 * margin >= roll_width) {
    std::ostringstream s;
    s << "the roll " << roll_width << " mm wide leaves no room inside the " << margin
      << " mm kept free at its edges; give a wider roll";
    throw OptionError("unfold.roll_width", s.str());
  }
}

bool triangles_overlap(const std::array<Eigen::Vector2d, 3>& a, const std::array<Eigen::Vector2d, 3>& b) {
  // Separating axis with exact orientation tests: the interiors are disjoint iff some edge of
  // either triangle has the whole other triangle on its outer side (or on its line).
  auto separated_by = [](const std::array<Eigen::Vector2d, 3>& s, const std::array<Eigen::Vector2d, 3>& t) {
    const bool ccw = CGAL::orientation(p2(s[0]), p2(s[1]), p2(s[2])) != CGAL::CLOCKWISE;
    for (int i = 0; i < 3; ++i) {
      const Point_2 p = p2(s[std::size_t(i)]), q = p2(s[std::size_t((i + 1) % 3)]);
      bool all_out = true;
      for (const auto& r : t) {
        const CGAL::Orientation o = CGAL::orientation(p, q, p2(r));
        if (o == (ccw ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN)) {
          all_out = false;
          break;
        }
      }
      if (all_out) return true;
    }
    return false;
  };
  return !separated_by(a, b) && !separated_by(b, a);
}

Layout unfold(const Ribbon& ribbon, const UnfoldOptions& options) {
  options.validate();
  if (ribbon.mesh().number_of_faces() == 0) throw Error("the ribbon has no triangles");
  const std::vector<Face> spine = detail::ribbon_spine(ribbon); // shared by the bed's cutting and the unbounded one
  // The cuttings to nest: the fewest pieces, in the narrowest band of the bed that keeps them
  // so few and on the whole bed (either can nest on fewer sheets: narrow pieces lie in rows,
  // but the whole bed's pieces may curl into each other); for the fewest sheets also greedy
  // cuttings in narrower bands (more, shorter pieces).
  std::vector<detail::Growth> cuttings;
  cuttings.push_back(detail::grow_pieces(ribbon, spine, options));
  if (options.roll_width == 0) cuttings.push_back(detail::grow_in_band(ribbon, spine, options, 1.0));
  if (options.pieces == PieceGoal::packed && options.roll_width == 0) {
    for (double band : {0.5, 0.3, 0.2, 0.14, 0.1}) {
      try {
        cuttings.push_back(detail::grow_in_band(ribbon, spine, options, band));
      } catch (const OptionError&) { // a triangle wider than the band
      }
    }
  }
  Layout layout;
  layout.goal = options.pieces;
  layout.clearance = options.clearance;
  detail::GrowthPlan unbounded;
  unbounded.spine = spine;
  unbounded.width = unbounded.height = std::numeric_limits<double>::infinity();
  unbounded.clearance = options.clearance;
  layout.pieces_unbounded_bed = int(detail::grow_greedy(ribbon, unbounded).pieces.size());
  const std::size_t fewest = cuttings.front().pieces.size();
  detail::Growth growth;
  for (detail::Growth& g : cuttings) {
    Layout measured;
    measure(ribbon, g.pieces, measured);
    // A flipped flat triangle would be cut mirrored: a bug, never passed on silently.
    if (measured.flipped > 0) {
      throw std::logic_error("unfold: " + std::to_string(measured.flipped) + " flat triangles came out flipped");
    }
    if (options.pieces == PieceGoal::fewest && g.pieces.size() > fewest) continue;
    double roll_length = 0;
    const int sheets = detail::nest_pieces(g.pieces, options, roll_length);
    const bool better = growth.pieces.empty() || sheets < layout.sheets ||
                        (sheets == layout.sheets && g.pieces.size() < growth.pieces.size());
    if (!better) continue;
    growth = std::move(g);
    layout.sheets = sheets, layout.roll_length = roll_length;
    layout.max_edge_error = measured.max_edge_error, layout.degenerate = measured.degenerate;
  }
  layout.cuts = std::move(growth.cuts);
  layout.overlap_cuts = growth.overlap_cuts;
  layout.bed_cuts = growth.bed_cuts;
  const bool roll = options.roll_width > 0;
  layout.sheet_width = roll ? options.roll_width : options.bed_width;
  layout.sheet_height = roll ? layout.roll_length : options.bed_height;
  double area = 0;
  for (const detail::PieceDraft& d : growth.pieces) {
    FlatPiece piece(d.positions, d.vertices, d.triangles, d.faces);
    piece.sheet = d.sheet;
    piece.area = d.area;
    piece.rotation = d.rotation * 180 / 3.14159265358979323846;
    if (piece.rotation < 0) piece.rotation += 360;
    area += piece.area;
    layout.pieces.push_back(std::move(piece));
  }
  const double sheet_area = layout.sheets * layout.sheet_width * layout.sheet_height;
  layout.utilization = sheet_area > 0 ? area / sheet_area : 0;
  return layout;
}

} // namespace zipit
