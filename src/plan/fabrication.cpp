#include "zipit/plan/fabrication.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/plan/label_layout.hpp"
#include "zipit/plan/sheet_furniture.hpp"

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

// An outline edge along the zipper: both ends copies of consecutive curve points on one side.
bool is_zipper_edge(const Ribbon& ribbon, Vertex a, Vertex b) {
  return ribbon.side(a) != RibbonSide::open && ribbon.side(a) == ribbon.side(b) &&
         std::abs(ribbon.curve_point(a) - ribbon.curve_point(b)) == 1;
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

// Where a label along an outline edge may go: at `at` pushed `base` into the piece, then
// further in and shifted along the edge either way, then at three quarters the size.
std::vector<PlanText> along_edge(const Eigen::Vector2d& at, const Eigen::Vector2d& inward, const Eigen::Vector2d& d,
                                 double base, double h, double angle, const std::string& text) {
  std::vector<PlanText> out;
  for (double scale : {1.0, 0.75}) {
    const double th = scale * h;
    for (double extra : {0.0, 0.9, 1.8, 3.0}) {
      for (double shift : {0.0, 1.2, -1.2, 2.5, -2.5, 4.0, -4.0}) {
        out.push_back({at + (base + extra * th) * inward + shift * th * d, th, angle, text});
      }
    }
  }
  return out;
}

// Last-resort places around `at` (rings of 12 directions), for a label that must be somewhere
// near its point even where its piece has no room for it.
void add_ring(std::vector<PlanText>& out, const Eigen::Vector2d& at, double h, const std::string& text) {
  for (double r : {2.0, 3.5, 5.0, 7.0, 9.0}) {
    for (int k = 0; k < 12; ++k) {
      const double a = k * M_PI / 6;
      out.push_back({at + r * h * Eigen::Vector2d(std::cos(a), std::sin(a)), h, 0, text});
    }
  }
}

// Zipper markers along the outline's zipper edges (each ribbon boundary edge is in one piece);
// returns how many.
int add_zipper_markers(PlanSheet& sheet, std::vector<LabelRequest>& labels, const Ribbon& ribbon,
                       const FlatPiece& piece, const std::vector<Halfedge>& outline, const PlanOptions& o) {
  int markers = 0;
  for (Halfedge h : outline) {
    const Vertex la = piece.mesh().source(h), lb = piece.mesh().target(h);
    const Vertex a = piece.ribbon_vertex(la), b = piece.ribbon_vertex(lb);
    const Eigen::Vector2d pa = piece.position(la), pb = piece.position(lb);
    const Eigen::Vector2d inward = left_normal(pb - pa); // the outline runs counter-clockwise
    if (!is_zipper_edge(ribbon, a, b)) continue;
    const double sa = ribbon.arc_length(a), sb = ribbon.arc_length(b);
    const double s0 = std::min(sa, sb), s1 = std::max(sa, sb);
    if (!(s1 > s0)) continue;
    for (long k = long(std::floor(s0 / o.marker_spacing)) + 1; double(k) * o.marker_spacing <= s1; ++k) {
      const double s = double(k) * o.marker_spacing;
      const double t = (s - sa) / (sb - sa);
      const Eigen::Vector2d at = pa + t * (pb - pa);
      tick(sheet, at, inward, o.tick_mm);
      const Eigen::Vector2d d = (pb - pa).normalized();
      LabelRequest r{along_edge(at, inward, d, o.tick_mm + 0.8 * o.text_mm, o.text_mm, reading_angle(d),
                                std::to_string(k))};
      r.within_count = r.candidates.size(); // crowded: beside the tick rather than not at all
      add_ring(r.candidates, at, 0.75 * o.text_mm, std::to_string(k));
      labels.push_back(r);
      ++markers;
    }
  }
  return markers;
}

// "tape A" / "tape B" once on every run of zipper edges of one side longer than two markers'
// spacing... or the whole run when shorter: which tape that edge is sewn to (A: the curve's
// left side, B: its right).
void add_tape_names(std::vector<LabelRequest>& labels, const Ribbon& ribbon, const FlatPiece& piece,
                    const std::vector<Halfedge>& outline, const PlanOptions& o) {
  const std::size_t m = outline.size();
  auto side_of = [&](std::size_t i) {
    const Vertex a = piece.ribbon_vertex(piece.mesh().source(outline[i % m]));
    const Vertex b = piece.ribbon_vertex(piece.mesh().target(outline[i % m]));
    return is_zipper_edge(ribbon, a, b) ? int(ribbon.side(a)) : 0;
  };
  std::size_t start = 0;
  while (start < m && side_of(start) == side_of(start + m - 1)) ++start;
  if (start == m) start = 0;
  for (std::size_t k = 0; k < m;) {
    const int side = side_of(start + k);
    std::size_t len = 1;
    while (k + len < m && side_of(start + k + len) == side) ++len;
    if (side != 0) {
      // Candidates from the run's middle outwards.
      LabelRequest r;
      for (std::size_t step = 0; 2 * step < len; step += std::max<std::size_t>(1, len / 16)) {
        for (long sign : {1L, -1L}) {
          const std::size_t e = start + k + len / 2 + std::size_t(sign * long(step) + long(len)) - len;
          const Halfedge h = outline[e % m];
          const Eigen::Vector2d pa = piece.position(piece.mesh().source(h)), pb = piece.position(piece.mesh().target(h));
          if ((pb - pa).norm() <= 0) continue;
          const Eigen::Vector2d d = (pb - pa).normalized();
          const std::vector<PlanText> c =
              along_edge(0.5 * (pa + pb), left_normal(d), d, 0.9 * o.text_mm, 0.8 * o.text_mm, reading_angle(d),
                         side == int(RibbonSide::left) ? "tape A" : "tape B");
          r.candidates.insert(r.candidates.end(), c.begin(), c.end());
        }
      }
      labels.push_back(r);
    }
    k += len;
  }
}

// START and END on both copies of the curve's first and last point, where they are on this
// piece: "START A" on tape A's edge, "START B" on tape B's; returns how many markers.
int add_ends(PlanSheet& sheet, std::vector<LabelRequest>& labels, const Ribbon& ribbon, const FlatPiece& piece,
             const std::vector<Halfedge>& outline, int last_point, const PlanOptions& o) {
  int markers = 0;
  const std::size_t m = outline.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vertex lv = piece.mesh().source(outline[i]);
    const Vertex v = piece.ribbon_vertex(lv);
    const int cp = ribbon.curve_point(v);
    if ((cp != 0 && cp != last_point) || ribbon.side(v) == RibbonSide::open) continue;
    const Eigen::Vector2d at = piece.position(lv);
    const Eigen::Vector2d next = piece.position(piece.mesh().target(outline[i]));
    const Eigen::Vector2d prev = piece.position(piece.mesh().source(outline[(i + m - 1) % m]));
    // Into the piece: along the corner's bisector where it is a corner (the zipper's ends are
    // sharp tips), along the normals where the outline runs straight on.
    const Eigen::Vector2d bisector = (next - at).normalized() + (prev - at).normalized();
    const Eigen::Vector2d normals = (left_normal(next - at) + left_normal(at - prev)).normalized();
    Eigen::Vector2d inward = bisector.norm() > 0.5 ? Eigen::Vector2d(bisector.normalized()) : normals;
    if (inward.dot(normals) < 0) inward = -inward; // a concave corner
    tick(sheet, at, inward, 2 * o.tick_mm);
    const std::string text = std::string(cp == 0 ? "START " : "END ") + (ribbon.side(v) == RibbonSide::left ? "A" : "B");
    const Eigen::Vector2d d(inward.y(), -inward.x());
    // Upright near the point, then along the bisector further into a tapering tip; outside the
    // piece next to the point only if it has no room.
    LabelRequest r{along_edge(at, inward, d, 2 * o.tick_mm + o.text_mm, o.text_mm, 0, text)};
    for (double scale : {1.0, 0.75}) {
      for (double dist = 2 * o.tick_mm + 2 * o.text_mm; dist < 40 * o.text_mm; dist += o.text_mm) {
        r.candidates.push_back({at + dist * inward, scale * o.text_mm, reading_angle(inward), text});
      }
    }
    r.within_count = r.candidates.size();
    const std::vector<PlanText> out = along_edge(at, -inward, d, o.text_mm, o.text_mm, 0, text);
    r.candidates.insert(r.candidates.end(), out.begin(), out.end());
    add_ring(r.candidates, at, o.text_mm, text);
    labels.push_back(r);
    ++markers;
  }
  return markers;
}

// The piece's number, in one of its largest triangles.
LabelRequest piece_number(const FlatPiece& piece, std::size_t number, const PlanOptions& o) {
  std::vector<std::pair<double, Eigen::Vector2d>> spots;
  for (Face f : piece.mesh().faces()) {
    const auto t = piece.corners(f);
    const Eigen::Vector2d a = piece.position(t[0]), b = piece.position(t[1]), c = piece.position(t[2]);
    const double area = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    spots.push_back({-area, (a + b + c) / 3});
  }
  std::stable_sort(spots.begin(), spots.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  LabelRequest r;
  for (double scale : {1.25, 1.0, 0.75}) {
    for (std::size_t i = 0; i < spots.size() && i < 60; ++i) {
      r.candidates.push_back({spots[i].second, scale * o.text_mm, 0, "P" + std::to_string(number)});
    }
  }
  // A piece too narrow for its number has it written beside it.
  r.within_count = r.candidates.size();
  if (!spots.empty()) add_ring(r.candidates, spots.front().second, o.text_mm, "P" + std::to_string(number));
  return r;
}

// Matching marks "Cn" on both sides of cut n.
void add_cut_marks(CutPlan& plan, std::vector<std::vector<LabelRequest>>& labels, const Layout& layout,
                   const std::vector<int>& outline_of, const PlanOptions& o) {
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
      LabelRequest r{along_edge(mid, inward, d, o.tick_mm + 0.8 * o.text_mm, o.text_mm, reading_angle(d),
                                "C" + std::to_string(ci + 1)),
                     false, outline_of[std::size_t(pid)]};
      r.within_count = r.candidates.size();
      add_ring(r.candidates, mid, 0.75 * o.text_mm, "C" + std::to_string(ci + 1));
      labels[std::size_t(piece.sheet)].push_back(r);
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
  int last_point = 0;
  for (Vertex v : ribbon.mesh().vertices()) last_point = std::max(last_point, ribbon.curve_point(v));
  // Lines first, then the words, by priority: a label is placed where it meets no line and no
  // label placed before it.
  std::vector<int> outline_of(layout.pieces.size(), -1); // each piece's index in its sheet's cut
  std::vector<std::vector<LabelRequest>> ends(plan.sheets.size()), numbers(plan.sheets.size()),
      cuts(plan.sheets.size()), markers(plan.sheets.size()), tapes(plan.sheets.size());
  for (std::size_t pi = 0; pi < layout.pieces.size(); ++pi) {
    const FlatPiece& piece = layout.pieces[pi];
    const std::size_t si = std::size_t(piece.sheet);
    PlanSheet& sheet = plan.sheets[si];
    const std::vector<Halfedge> outline = piece.outline();
    add_outline(sheet, piece, outline, o);
    const int within = int(sheet.cut.size()) - 1;
    outline_of[pi] = within;
    const std::size_t first_marker = markers[si].size(), first_end = ends[si].size(), first_tape = tapes[si].size();
    plan.markers += add_zipper_markers(sheet, markers[si], ribbon, piece, outline, o);
    plan.markers += add_ends(sheet, ends[si], ribbon, piece, outline, last_point, o);
    add_tape_names(tapes[si], ribbon, piece, outline, o);
    numbers[si].push_back(piece_number(piece, pi + 1, o));
    numbers[si].back().within = within;
    for (auto [group, first] : {std::pair{&markers[si], first_marker}, {&ends[si], first_end}, {&tapes[si], first_tape}}) {
      for (std::size_t k = first; k < group->size(); ++k) (*group)[k].within = within;
    }
  }
  add_cut_marks(plan, cuts, layout, outline_of, o);
  for (std::size_t si = 0; si < plan.sheets.size(); ++si) {
    PlanSheet& sheet = plan.sheets[si];
    SheetFurniture f;
    f.model = o.model;
    f.sheet = int(si) + 1;
    f.sheets = int(plan.sheets.size());
    f.marker_spacing = o.marker_spacing;
    f.text_mm = o.text_mm;
    plan.furniture_missing += add_sheet_furniture(sheet, f);
    for (auto* group : {&ends[si], &numbers[si], &cuts[si], &markers[si], &tapes[si]}) {
      plan.labels_dropped += place_labels(sheet, *group);
    }
  }
  for (const PlanSheet& s : plan.sheets) validate(s);
  return plan;
}

} // namespace zipit
