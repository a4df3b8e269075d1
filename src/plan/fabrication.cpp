#include "zipit/plan/fabrication.hpp"

#include <array>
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

// An OBJ face line, corners numbered from `base`.
void write_obj_face(std::ostream& out, const std::array<Vertex, 3>& corners, std::size_t base) {
  out << "f " << base + corners[0].idx() << " " << base + corners[1].idx() << " " << base + corners[2].idx() << "\n";
}

} // namespace

void write_ribbon_obj(const std::filesystem::path& path, const Ribbon& ribbon) {
  const Mesh& m = ribbon.mesh();
  std::ostringstream out;
  out << "# zipit ribbon: " << m.number_of_vertices() << " vertices (all on its boundary), " << m.number_of_faces()
      << " triangles, mm\n";
  for (Vertex v : m.vertices()) {
    const Eigen::Vector3d p = ribbon.position(v);
    out << "v " << exact(p.x()) << " " << exact(p.y()) << " " << exact(p.z()) << "\n";
  }
  for (Face f : m.faces()) write_obj_face(out, ribbon.corners(f), 1);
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
    for (Vertex v : p.mesh().vertices()) {
      const Eigen::Vector2d q = p.position(v);
      out << "v " << exact(q.x() + shift) << " " << exact(q.y()) << " 0\n";
    }
    for (Face f : p.mesh().faces()) write_obj_face(out, p.corners(f), base);
    base += p.mesh().number_of_vertices();
  }
  detail::write_file_atomically(path, out.str(), "OBJ file");
}

namespace {

// The piece's outline to cut, or with a seam allowance the grown outline to cut and the
// outline itself engraved as the sewing line.
void add_outline(PlanSheet& sheet, const FlatPiece& piece, const std::vector<Halfedge>& outline,
                 const PlanOptions& o) {
  PlanPath path;
  path.closed = true;
  for (Halfedge h : outline) path.points.push_back(piece.position(piece.mesh().source(h)));
  if (o.seam_allowance > 0) {
    sheet.cut.push_back(offset_outline(path, o.seam_allowance).front());
    sheet.marks.push_back(path);
  } else {
    sheet.cut.push_back(path);
  }
}

// Zipper markers along the outline's zipper edges (each ribbon boundary edge is in one piece);
// returns how many.
int add_zipper_markers(PlanSheet& sheet, const Ribbon& ribbon, const FlatPiece& piece,
                       const std::vector<Halfedge>& outline, const PlanOptions& o) {
  int markers = 0;
  for (Halfedge h : outline) {
    const Vertex la = piece.mesh().source(h), lb = piece.mesh().target(h);
    const Vertex a = piece.ribbon_vertex(la), b = piece.ribbon_vertex(lb);
    const Eigen::Vector2d pa = piece.position(la), pb = piece.position(lb);
    const Eigen::Vector2d inward = left_normal(pb - pa); // the outline runs counter-clockwise
    if (ribbon.side(a) == RibbonSide::open || ribbon.side(a) != ribbon.side(b) ||
        std::abs(ribbon.curve_point(a) - ribbon.curve_point(b)) != 1) {
      continue;
    }
    const double sa = ribbon.arc_length(a), sb = ribbon.arc_length(b);
    const double s0 = std::min(sa, sb), s1 = std::max(sa, sb);
    if (!(s1 > s0)) continue;
    for (long k = long(std::floor(s0 / o.marker_spacing)) + 1; double(k) * o.marker_spacing <= s1; ++k) {
      const double s = double(k) * o.marker_spacing;
      const double t = (s - sa) / (sb - sa);
      const Eigen::Vector2d at = pa + t * (pb - pa);
      tick(sheet, at, inward, o.tick_mm);
      const Eigen::Vector2d d = (pb - pa).normalized();
      sheet.labels.push_back({at + (o.tick_mm + 0.8 * o.text_mm) * inward, o.text_mm, reading_angle(d), std::to_string(k)});
      ++markers;
    }
  }
  return markers;
}

// The start, curve point 0's left copy, if it is on this piece; returns how many markers.
int add_start(PlanSheet& sheet, const Ribbon& ribbon, const FlatPiece& piece, const std::vector<Halfedge>& outline,
              const PlanOptions& o) {
  int markers = 0;
  const std::size_t m = outline.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vertex lv = piece.mesh().source(outline[i]);
    const Vertex v = piece.ribbon_vertex(lv);
    if (ribbon.curve_point(v) != 0 || ribbon.side(v) != RibbonSide::left) continue;
    const Eigen::Vector2d at = piece.position(lv);
    const Eigen::Vector2d next = piece.position(piece.mesh().target(outline[i]));
    const Eigen::Vector2d prev = piece.position(piece.mesh().source(outline[(i + m - 1) % m]));
    const Eigen::Vector2d inward = (left_normal(next - at) + left_normal(at - prev)).normalized();
    tick(sheet, at, inward, 2 * o.tick_mm);
    sheet.labels.push_back({at + (2 * o.tick_mm + o.text_mm) * inward, o.text_mm, 0, "START"});
    ++markers;
  }
  return markers;
}

// The piece's number, in its largest triangle.
void add_piece_number(PlanSheet& sheet, const FlatPiece& piece, std::size_t number, const PlanOptions& o) {
  double best = -1;
  Eigen::Vector2d centre = piece.position(*piece.mesh().vertices().begin());
  for (Face f : piece.mesh().faces()) {
    const auto t = piece.corners(f);
    const Eigen::Vector2d a = piece.position(t[0]), b = piece.position(t[1]), c = piece.position(t[2]);
    const double area = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    if (area > best) best = area, centre = (a + b + c) / 3;
  }
  sheet.labels.push_back({centre, o.text_mm, 0, "P" + std::to_string(number)});
}

// Matching marks "Cn" on both sides of cut n.
void add_cut_marks(CutPlan& plan, const Layout& layout, const PlanOptions& o) {
  for (std::size_t ci = 0; ci < layout.cuts.size(); ++ci) {
    const PieceCut& cut = layout.cuts[ci];
    for (int pid : {cut.piece_a, cut.piece_b}) {
      const FlatPiece& piece = layout.pieces[std::size_t(pid)];
      const Vertex la = piece.vertex_of(cut.a), lb = piece.vertex_of(cut.b);
      if (la == Mesh::null_vertex() || lb == Mesh::null_vertex()) continue;
      PlanSheet& sheet = plan.sheets[std::size_t(piece.sheet)];
      const Eigen::Vector2d pa = piece.position(la), pb = piece.position(lb);
      // Inward: towards the piece's side of the cut edge (the outline runs a->b or b->a).
      Eigen::Vector2d inward = left_normal(pb - pa);
      const Mesh& m = piece.mesh();
      const Halfedge back = m.halfedge(lb, la);
      if (back != Mesh::null_halfedge() && !m.is_border(back) && m.is_border(m.opposite(back))) inward = -inward;
      const Eigen::Vector2d mid = 0.5 * (pa + pb);
      tick(sheet, mid, inward, o.tick_mm);
      const Eigen::Vector2d d = (pb - pa).normalized();
      sheet.labels.push_back({mid + (o.tick_mm + 0.8 * o.text_mm) * inward, o.text_mm, reading_angle(d),
                              "C" + std::to_string(ci + 1)});
    }
  }
}

} // namespace

CutPlan make_cut_plan(const Ribbon& ribbon, const Layout& layout, const PlanOptions& o) {
  o.validate();
  CutPlan plan;
  plan.sheets.resize(std::size_t(layout.sheets));
  for (PlanSheet& s : plan.sheets) {
    s.width_mm = layout.sheet_width;
    s.height_mm = layout.sheet_height;
  }
  plan.zipper_length = zipper_length(ribbon);
  plan.marker_spacing = o.marker_spacing;
  for (std::size_t pi = 0; pi < layout.pieces.size(); ++pi) {
    const FlatPiece& piece = layout.pieces[pi];
    PlanSheet& sheet = plan.sheets[std::size_t(piece.sheet)];
    const std::vector<Halfedge> outline = piece.outline();
    add_outline(sheet, piece, outline, o);
    plan.markers += add_zipper_markers(sheet, ribbon, piece, outline, o);
    plan.markers += add_start(sheet, ribbon, piece, outline, o);
    add_piece_number(sheet, piece, pi + 1, o);
  }
  add_cut_marks(plan, layout, o);
  for (const PlanSheet& s : plan.sheets) validate(s);
  return plan;
}

} // namespace zipit
