#include "zipit/plan/fabrication.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "zipit/mesh/detail/atomic_file.hpp"

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {


void PlanOptions::validate() const {
  auto positive = [](double mm) { return mm > 0 && std::isfinite(mm); };
  if (!positive(marker_spacing)) throw OptionError("plan.marker_spacing", "must be a positive number of mm");
  if (!(seam_allowance >= 0) || !std::isfinite(seam_allowance)) {
    throw OptionError("plan.seam_allowance",
                      "must be a number of mm >= 0 (got " + detail::short_number(seam_allowance) + ")");
  }
  if (!positive(tick_mm)) throw OptionError("plan.tick_mm", "must be a positive number of mm");
  if (!positive(text_mm)) throw OptionError("plan.text_mm", "must be a positive number of mm");
}

namespace {

Eigen::Vector2d left_normal(const Eigen::Vector2d& d) { return Eigen::Vector2d(-d.y(), d.x()).normalized(); }

// Text along a direction, turned so it never reads upside down.
double reading_angle(const Eigen::Vector2d& d) {
  double a = std::atan2(d.y(), d.x()) * 180 / M_PI;
  if (a > 90) a -= 180;
  if (a <= -90) a += 180;
  return a;
}

void tick(PlanSheet& sheet, const Eigen::Vector2d& at, const Eigen::Vector2d& inward, double length) {
  sheet.marks.push_back({{at, at + length * inward}, false});
}

// Shortest text that reads back as the same double.
std::string exact(double v) {
  if (v == 0) v = 0; // no "-0"
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

} // namespace

void write_ribbon_obj(const std::filesystem::path& path, const Ribbon& ribbon) {
  std::ostringstream out;
  out << "# zipit ribbon: " << ribbon.vertices.size() << " vertices (all on its boundary), "
      << ribbon.triangles.size() << " triangles, mm\n";
  for (const RibbonVertex& v : ribbon.vertices) {
    out << "v " << exact(v.position.x()) << " " << exact(v.position.y()) << " " << exact(v.position.z()) << "\n";
  }
  for (const auto& t : ribbon.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  detail::write_file_atomically(path, out.str(), "OBJ file");
}

void write_flat_obj(const std::filesystem::path& path, const Layout& layout) {
  std::ostringstream out;
  out << "# zipit flat ribbon: " << layout.pieces.size() << " pieces on " << layout.sheets << " sheets, mm, z = 0\n";
  std::size_t base = 1;
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    const FlatPiece& p = layout.pieces[i];
    const double shift = p.sheet * (layout.sheet_width + 50);
    out << "o piece_" << i + 1 << "\n";
    for (const auto& q : p.positions) out << "v " << exact(q.x() + shift) << " " << exact(q.y()) << " 0\n";
    for (const auto& t : p.local_triangles) {
      out << "f " << base + std::size_t(t[0]) << " " << base + std::size_t(t[1]) << " " << base + std::size_t(t[2]) << "\n";
    }
    base += p.positions.size();
  }
  detail::write_file_atomically(path, out.str(), "OBJ file");
}

CutPlan make_cut_plan(const Ribbon& ribbon, const Layout& layout, const PlanOptions& o) {
  o.validate();
  CutPlan plan;
  plan.sheets.resize(std::size_t(layout.sheets));
  for (PlanSheet& s : plan.sheets) {
    s.width_mm = layout.sheet_width;
    s.height_mm = layout.sheet_height;
  }
  for (const RibbonVertex& v : ribbon.vertices) plan.zipper_length = std::max(plan.zipper_length, v.arc_length);

  for (std::size_t pi = 0; pi < layout.pieces.size(); ++pi) {
    const FlatPiece& piece = layout.pieces[pi];
    PlanSheet& sheet = plan.sheets[std::size_t(piece.sheet)];
    PlanPath outline;
    outline.closed = true;
    for (int v : piece.outline) outline.points.push_back(piece.positions[std::size_t(v)]);
    if (o.seam_allowance > 0) {
      sheet.cut.push_back(offset_outline(outline, o.seam_allowance).front());
      sheet.marks.push_back(outline); // the sewing line
    } else {
      sheet.cut.push_back(outline);
    }
    // Zipper markers along the outline's zipper edges (each ribbon boundary edge is in one piece).
    const std::size_t m = piece.outline.size();
    for (std::size_t i = 0; i < m; ++i) {
      const int la = piece.outline[i], lb = piece.outline[(i + 1) % m];
      const RibbonVertex& a = ribbon.vertices[std::size_t(piece.vertices[std::size_t(la)])];
      const RibbonVertex& b = ribbon.vertices[std::size_t(piece.vertices[std::size_t(lb)])];
      const Eigen::Vector2d pa = piece.positions[std::size_t(la)], pb = piece.positions[std::size_t(lb)];
      const Eigen::Vector2d inward = left_normal(pb - pa); // the outline runs counter-clockwise
      if (a.side == RibbonSide::open || a.side != b.side || std::abs(a.curve_point - b.curve_point) != 1) continue;
      const double s0 = std::min(a.arc_length, b.arc_length), s1 = std::max(a.arc_length, b.arc_length);
      if (!(s1 > s0)) continue;
      for (long k = long(std::floor(s0 / o.marker_spacing)) + 1; double(k) * o.marker_spacing <= s1; ++k) {
        const double s = double(k) * o.marker_spacing;
        const double t = (s - a.arc_length) / (b.arc_length - a.arc_length);
        const Eigen::Vector2d at = pa + t * (pb - pa);
        tick(sheet, at, inward, o.tick_mm);
        const Eigen::Vector2d d = (pb - pa).normalized();
        sheet.labels.push_back({at + (o.tick_mm + 0.8 * o.text_mm) * inward, o.text_mm,
                                reading_angle(d), std::to_string(k)});
        ++plan.markers;
      }
    }
    // The start: curve point 0's left copy.
    for (std::size_t i = 0; i < m; ++i) {
      const int lv = piece.outline[i];
      const RibbonVertex& v = ribbon.vertices[std::size_t(piece.vertices[std::size_t(lv)])];
      if (v.curve_point != 0 || v.side != RibbonSide::left) continue;
      const Eigen::Vector2d at = piece.positions[std::size_t(lv)];
      const Eigen::Vector2d next = piece.positions[std::size_t(piece.outline[(i + 1) % m])];
      const Eigen::Vector2d prev = piece.positions[std::size_t(piece.outline[(i + m - 1) % m])];
      const Eigen::Vector2d inward = (left_normal(next - at) + left_normal(at - prev)).normalized();
      tick(sheet, at, inward, 2 * o.tick_mm);
      sheet.labels.push_back({at + (2 * o.tick_mm + o.text_mm) * inward, o.text_mm, 0, "START"});
      ++plan.markers;
    }
    // Piece number in its largest triangle.
    double best = -1;
    Eigen::Vector2d centre = piece.positions[0];
    for (const auto& t : piece.local_triangles) {
      const Eigen::Vector2d a = piece.positions[std::size_t(t[0])], b = piece.positions[std::size_t(t[1])],
                            c = piece.positions[std::size_t(t[2])];
      const double area = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      if (area > best) best = area, centre = (a + b + c) / 3;
    }
    sheet.labels.push_back({centre, o.text_mm, 0, "P" + std::to_string(pi + 1)});
  }
  // Matching marks on both sides of every cut.
  for (std::size_t ci = 0; ci < layout.cuts.size(); ++ci) {
    const PieceCut& cut = layout.cuts[ci];
    for (int pid : {cut.piece_a, cut.piece_b}) {
      const FlatPiece& piece = layout.pieces[std::size_t(pid)];
      int la = -1, lb = -1;
      for (std::size_t i = 0; i < piece.vertices.size(); ++i) {
        if (piece.vertices[i] == cut.a) la = int(i);
        if (piece.vertices[i] == cut.b) lb = int(i);
      }
      if (la < 0 || lb < 0) continue;
      PlanSheet& sheet = plan.sheets[std::size_t(piece.sheet)];
      const Eigen::Vector2d pa = piece.positions[std::size_t(la)], pb = piece.positions[std::size_t(lb)];
      // Inward: towards the piece's side of the cut edge (the outline runs a->b or b->a).
      Eigen::Vector2d inward = left_normal(pb - pa);
      for (std::size_t i = 0; i < piece.outline.size(); ++i) {
        if (piece.outline[i] == lb && piece.outline[(i + 1) % piece.outline.size()] == la) inward = -inward;
      }
      const Eigen::Vector2d mid = 0.5 * (pa + pb);
      tick(sheet, mid, inward, o.tick_mm);
      const Eigen::Vector2d d = (pb - pa).normalized();
      sheet.labels.push_back({mid + (o.tick_mm + 0.8 * o.text_mm) * inward, o.text_mm,
                              reading_angle(d), "C" + std::to_string(ci + 1)});
    }
  }
  for (const PlanSheet& s : plan.sheets) validate(s);
  return plan;
}

} // namespace zipit
