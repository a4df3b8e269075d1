#include "zipit/plan/cut_plan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Straight_skeleton_builder_2.h>
#include <CGAL/compute_outer_frame_margin.h>
#include <CGAL/create_offset_polygons_2.h>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/decompose/detail/svg_text.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {
namespace fs = std::filesystem;
using Eigen::Vector2d;

namespace {

using detail::xml_escape;

// `decimals` fixed decimals with trailing zeros dropped ("600", "12.5", "0.025"), never "-0":
// the bytes depend only on the value, not on the locale or the stream's state.
std::string fixed(double v, int decimals) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, res.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string mm(double v) { return fixed(v, 3); } // SVG: 1 µm is plenty for a laser

// DXF reals keep a decimal point ("600.0"): some importers in laser software insist on it.
std::string dxf_num(double v) {
  std::string s = fixed(v, 6);
  if (s.find('.') == std::string::npos) s += ".0";
  return s;
}

// Capitals and digits of common sans-serif fonts (Helvetica, Arial, DejaVu Sans) are about 0.72
// of the font size; PlanText::height_mm is that visible height, as a DXF TEXT height is.
constexpr double cap_height_ratio = 0.72;

const char* const cut_rgb = "#ff0000";
const char* const mark_rgb = "#0000ff";
constexpr int cut_aci = 1;  // AutoCAD colour index: red
constexpr int mark_aci = 5; // blue

std::string element(const char* kind, std::size_t i) { return std::string(kind) + "[" + std::to_string(i) + "]"; }

void check_points(const PlanPath& path, const std::string& name) {
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    if (!path.points[k].allFinite()) {
      throw Error("sheet: " + name + ", point " + std::to_string(k) + " is not finite");
    }
  }
}

// ---- SVG ------------------------------------------------------------------------------------

// "M x y L x y x y ... [Z]" with plan y flipped to SVG's downward y.
void svg_path(std::ostream& out, const PlanPath& path, double height, const char* id = nullptr) {
  out << "<path ";
  if (id) out << "id=\"" << id << "\" ";
  out << "d=\"";
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    const Vector2d& p = path.points[k];
    out << (k == 0 ? "M" : k == 1 ? " L" : " ") << mm(p.x()) << " " << mm(height - p.y());
  }
  if (path.closed) out << " Z";
  out << "\"/>\n";
}

void svg_text(std::ostream& out, const PlanText& label, double height, const char* id = nullptr) {
  // Centred horizontally by text-anchor; vertically by putting the baseline half a capital
  // height below the position (dominant-baseline is not understood by every laser program).
  // SVG angles turn clockwise on screen, the plan's counter-clockwise: hence the minus.
  out << "<text ";
  if (id) out << "id=\"" << id << "\" ";
  out << "transform=\"translate(" << mm(label.position.x()) << " "
      << mm(height - label.position.y()) << ")";
  if (label.angle_deg != 0) out << " rotate(" << fixed(-label.angle_deg, 3) << ")";
  out << "\" y=\"" << mm(label.height_mm / 2) << "\" font-size=\""
      << mm(label.height_mm / cap_height_ratio) << "\">" << xml_escape(label.text) << "</text>\n";
}

void svg_layer_open(std::ostream& out, const char* id, const char* rgb, double stroke_mm) {
  out << "<g id=\"" << id << "\" inkscape:groupmode=\"layer\" inkscape:label=\"" << id
      << "\" fill=\"none\" stroke=\"" << rgb << "\" stroke-width=\"" << mm(stroke_mm)
      << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
}

// ---- DXF ------------------------------------------------------------------------------------

// One group: the code right-aligned in three columns, as AutoCAD writes it, then the value.
class DxfWriter {
public:
  explicit DxfWriter(std::ostream& out) : out_(out) {}
  void put(int code, const std::string& value) { out_ << std::setw(3) << code << "\n" << value << "\n"; }
  void put(int code, int value) { put(code, std::to_string(value)); }
  void put(int code, double value) { put(code, dxf_num(value)); }
  void point(int code, const Vector2d& p) { // 10/20/30 style: x, y and z = 0
    put(code, p.x());
    put(code + 10, p.y());
    put(code + 20, 0.0);
  }

private:
  std::ostream& out_;
};

// DXF R12 text is one line in the drawing's code page; code points beyond ASCII go as \U+XXXX,
// which AutoCAD and ezdxf decode. A malformed UTF-8 byte becomes '?'.
std::string dxf_text(const std::string& utf8) {
  std::string out;
  std::size_t i = 0;
  while (i < utf8.size()) {
    const unsigned char lead = static_cast<unsigned char>(utf8[i]);
    if (lead < 0x80) {
      out += char(lead);
      ++i;
      continue;
    }
    const std::size_t extra = lead >= 0xf0 ? 3 : lead >= 0xe0 ? 2 : lead >= 0xc0 ? 1 : 0;
    unsigned long cp = lead & (0x3fu >> extra);
    bool ok = extra > 0 && i + extra < utf8.size();
    for (std::size_t k = 1; ok && k <= extra; ++k) {
      const unsigned char next = static_cast<unsigned char>(utf8[i + k]);
      ok = (next & 0xc0u) == 0x80u;
      cp = (cp << 6) | (next & 0x3fu);
    }
    if (!ok) {
      out += '?';
      ++i;
      continue;
    }
    char buf[16];
    std::snprintf(buf, sizeof buf, "\\U+%04lX", cp);
    out += buf;
    i += extra + 1;
  }
  return out;
}

void dxf_polyline(DxfWriter& dxf, const PlanPath& path, const char* layer, int aci, bool closed) {
  // The colour is also set on each entity: some laser programs read entity colours and ignore
  // the layer table.
  dxf.put(0, "POLYLINE");
  dxf.put(8, layer);
  dxf.put(62, aci);
  dxf.put(66, 1); // vertices follow
  dxf.point(10, Vector2d::Zero());
  dxf.put(70, closed ? 1 : 0);
  for (const Vector2d& p : path.points) {
    dxf.put(0, "VERTEX");
    dxf.put(8, layer);
    dxf.put(62, aci);
    dxf.point(10, p);
  }
  dxf.put(0, "SEQEND");
  dxf.put(8, layer);
}

// ---- Offset ---------------------------------------------------------------------------------

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;

double segment_distance(const Point& p, const Point& a, const Point& b) {
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, K::Segment_2(a, b))));
}

// Douglas-Peucker on a closed polygon: keeps a subset of the vertices such that every dropped
// vertex lies within `tol` of the simplified edge that replaces it (so the outline moves by at
// most tol). The anchors, always kept, are the lexicographically smallest vertex and the vertex
// farthest from it, so the result hardly depends on where the vertex list starts.
std::vector<Point> simplify_closed(const std::vector<Point>& p, double tol) {
  const std::size_t n = p.size();
  if (tol <= 0 || n <= 4) return p;
  const std::size_t a = std::size_t(std::min_element(p.begin(), p.end()) - p.begin());
  std::size_t b = a;
  double far = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = CGAL::to_double(CGAL::squared_distance(p[i], p[a]));
    if (d > far) far = d, b = i;
  }
  std::vector<char> keep(n, 0);
  keep[a] = keep[b] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{a, b}, {b, a}}; // chains a..b, b..a
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    std::size_t worst = n;
    double worst_d = tol;
    for (std::size_t k = (i + 1) % n; k != j; k = (k + 1) % n) {
      const double d = segment_distance(p[k], p[i], p[j]);
      if (d > worst_d) worst_d = d, worst = k;
    }
    if (worst == n) continue;
    keep[worst] = 1;
    todo.push_back({i, worst});
    todo.push_back({worst, j});
  }
  std::vector<Point> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) out.push_back(p[i]);
  }
  return out;
}

PlanPath to_path(const Polygon& poly) {
  PlanPath path;
  path.closed = true;
  for (const Point& q : poly.vertices()) path.points.emplace_back(q.x(), q.y());
  return path;
}

} // namespace

void validate(const PlanSheet& sheet) {
  for (double v : {sheet.width_mm, sheet.height_mm}) {
    if (!(std::isfinite(v) && v > 0)) {
      throw Error("sheet: width_mm and height_mm must be positive and finite (got " +
                  fixed(sheet.width_mm, 3) + " x " + fixed(sheet.height_mm, 3) + ")");
    }
  }
  for (std::size_t i = 0; i < sheet.cut.size(); ++i) {
    const PlanPath& path = sheet.cut[i];
    check_points(path, element("cut", i));
    if (!path.closed) throw Error("sheet: " + element("cut", i) + " is open; outlines to cut must be closed");
    if (path.points.size() < 3) {
      throw Error("sheet: " + element("cut", i) + " has " + std::to_string(path.points.size()) +
                  " points; an outline needs at least 3");
    }
  }
  for (std::size_t i = 0; i < sheet.marks.size(); ++i) {
    check_points(sheet.marks[i], element("marks", i));
    if (sheet.marks[i].points.size() < 2) {
      throw Error("sheet: " + element("marks", i) + " has " +
                  std::to_string(sheet.marks[i].points.size()) + " points; a line needs at least 2");
    }
  }
  for (std::size_t i = 0; i < sheet.labels.size(); ++i) {
    const PlanText& t = sheet.labels[i];
    const std::string name = "sheet: " + element("labels", i) + " (\"" + t.text + "\")";
    if (!t.position.allFinite()) throw Error(name + ": position is not finite");
    if (!std::isfinite(t.angle_deg)) throw Error(name + ": angle_deg is not finite");
    if (!(std::isfinite(t.height_mm) && t.height_mm > 0)) throw Error(name + ": height_mm must be positive and finite");
    for (char c : t.text) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        throw Error(name + ": the text holds a line break or control character; use one label per line");
      }
    }
  }
}

void SheetSvgOptions::validate() const {
  if (!(std::isfinite(stroke_mm) && stroke_mm > 0)) throw Error("SheetSvgOptions: stroke_mm must be positive and finite");
}

void write_sheet_svg(std::ostream& out, const PlanSheet& sheet, const SheetSvgOptions& options) {
  validate(sheet);
  options.validate();
  const double h = sheet.height_mm;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\""
      << mm(sheet.width_mm) << "mm\" height=\"" << mm(h) << "mm\" viewBox=\"0 0 " << mm(sheet.width_mm)
      << " " << mm(h) << "\">\n";
  // Engraving first: a cutter that works in file order marks a piece before cutting it loose.
  svg_layer_open(out, "mark", mark_rgb, options.stroke_mm);
  for (std::size_t i = 0; i < sheet.marks.size(); ++i) {
    svg_path(out, sheet.marks[i], h, int(i) == sheet.scale_bar ? "scale-bar" : nullptr);
  }
  bool any_text = false;
  for (const PlanText& t : sheet.labels) any_text = any_text || !t.text.empty();
  if (any_text) {
    out << "<g fill=\"" << mark_rgb << "\" stroke=\"none\" font-family=\"sans-serif\" text-anchor=\"middle\">\n";
    for (std::size_t i = 0; i < sheet.labels.size(); ++i) {
      if (!sheet.labels[i].text.empty()) svg_text(out, sheet.labels[i], h, int(i) == sheet.title ? "title" : nullptr);
    }
    out << "</g>\n";
  }
  out << "</g>\n";
  svg_layer_open(out, "cut", cut_rgb, options.stroke_mm);
  for (const PlanPath& path : sheet.cut) svg_path(out, path, h);
  out << "</g>\n</svg>\n";
}

void write_sheet_svg(const fs::path& path, const PlanSheet& sheet, const SheetSvgOptions& options) {
  std::ostringstream out;
  write_sheet_svg(out, sheet, options);
  detail::write_file_atomically(path, out.str(), "sheet SVG");
}

void write_sheet_dxf(std::ostream& out, const PlanSheet& sheet) {
  validate(sheet);
  DxfWriter dxf(out);

  // Extents: the sheet and everything drawn on it (a CAD program zooms to them on opening).
  Vector2d lo = Vector2d::Zero(), hi(sheet.width_mm, sheet.height_mm);
  auto grow = [&](const Vector2d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  for (const PlanPath& p : sheet.cut) std::for_each(p.points.begin(), p.points.end(), grow);
  for (const PlanPath& p : sheet.marks) std::for_each(p.points.begin(), p.points.end(), grow);
  for (const PlanText& t : sheet.labels) grow(t.position);

  dxf.put(0, "SECTION");
  dxf.put(2, "HEADER");
  dxf.put(9, "$ACADVER");
  dxf.put(1, "AC1009");
  dxf.put(9, "$INSBASE");
  dxf.point(10, Vector2d::Zero());
  dxf.put(9, "$EXTMIN");
  dxf.point(10, lo);
  dxf.put(9, "$EXTMAX");
  dxf.point(10, hi);
  dxf.put(9, "$LIMMIN");
  dxf.put(10, 0.0);
  dxf.put(20, 0.0);
  dxf.put(9, "$LIMMAX");
  dxf.put(10, sheet.width_mm);
  dxf.put(20, sheet.height_mm);
  dxf.put(9, "$INSUNITS"); // millimetres; newer readers use it, R12 readers skip it
  dxf.put(70, 4);
  dxf.put(0, "ENDSEC");

  dxf.put(0, "SECTION");
  dxf.put(2, "TABLES");
  dxf.put(0, "TABLE");
  dxf.put(2, "LTYPE");
  dxf.put(70, 1);
  dxf.put(0, "LTYPE");
  dxf.put(2, "CONTINUOUS");
  dxf.put(70, 0);
  dxf.put(3, "Solid line");
  dxf.put(72, 65);
  dxf.put(73, 0);
  dxf.put(40, 0.0);
  dxf.put(0, "ENDTAB");
  dxf.put(0, "TABLE");
  dxf.put(2, "LAYER");
  dxf.put(70, 3);
  for (const auto& [name, aci] : {std::pair<const char*, int>{"0", 7}, {"CUT", cut_aci}, {"MARK", mark_aci}}) {
    dxf.put(0, "LAYER");
    dxf.put(2, name);
    dxf.put(70, 0);
    dxf.put(62, aci);
    dxf.put(6, "CONTINUOUS");
  }
  dxf.put(0, "ENDTAB");
  dxf.put(0, "TABLE");
  dxf.put(2, "STYLE");
  dxf.put(70, 1);
  dxf.put(0, "STYLE");
  dxf.put(2, "STANDARD");
  dxf.put(70, 0);
  dxf.put(40, 0.0); // no fixed height: each TEXT gives its own
  dxf.put(41, 1.0);
  dxf.put(50, 0.0);
  dxf.put(71, 0);
  dxf.put(42, 2.5);
  dxf.put(3, "txt");
  dxf.put(4, "");
  dxf.put(0, "ENDTAB");
  dxf.put(0, "ENDSEC");

  dxf.put(0, "SECTION");
  dxf.put(2, "ENTITIES");
  // Engraving first, as in the SVG.
  for (const PlanPath& path : sheet.marks) dxf_polyline(dxf, path, "MARK", mark_aci, path.closed);
  for (const PlanText& t : sheet.labels) {
    if (t.text.empty()) continue;
    dxf.put(0, "TEXT");
    dxf.put(8, "MARK");
    dxf.put(62, mark_aci);
    dxf.point(10, t.position); // ignored by readers when aligned, but required
    dxf.put(40, t.height_mm);
    dxf.put(1, dxf_text(t.text));
    if (t.angle_deg != 0) dxf.put(50, t.angle_deg);
    dxf.put(72, 1);             // horizontally centred ...
    dxf.point(11, t.position);  // ... on this alignment point
    dxf.put(73, 2);             // vertically middle
  }
  for (const PlanPath& path : sheet.cut) dxf_polyline(dxf, path, "CUT", cut_aci, true);
  dxf.put(0, "ENDSEC");
  dxf.put(0, "EOF");
}

void write_sheet_dxf(const fs::path& path, const PlanSheet& sheet) {
  std::ostringstream out;
  write_sheet_dxf(out, sheet);
  detail::write_file_atomically(path, out.str(), "sheet DXF");
}

// The straight-skeleton offset mitres every corner: a convex corner of angle a moves out by
// distance / sin(a/2), which at the sharp tips of a ribbon's turns is many times the seam
// allowance and runs into the neighbouring piece. Each offset vertex farther than
// 2 distance from the outline's nearest vertex p (corners sharper than 60 degrees) is cut off:
// replaced by the points where its two edges cross the line at 2 distance beyond p, across the
// spike's direction (an SVG-style mitre limit). The outline near p lies behind p (it is the
// corner the spike grew from), so the result still encloses the outline, and every point of it
// is within 2.31 distance of the outline (sqrt(4 + 4/3): the cut ends lie at most
// distance / cos(30 degrees) to the side).
PlanPath bevel_spikes(PlanPath offset, const std::vector<Point>& outline, double allowance) {
  const double distance = 2 * allowance;
  std::vector<Vector2d> original;
  for (const Point& q : outline) original.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()));
  const std::vector<Vector2d>& in = offset.points;
  const std::size_t n = in.size();
  std::vector<Vector2d> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& q = in[i];
    const Vector2d* nearest = &original.front();
    for (const Vector2d& p : original) {
      if ((p - q).squaredNorm() < (*nearest - q).squaredNorm()) nearest = &p;
    }
    const Vector2d p = *nearest, u = (q - p).normalized();
    const double reach = (q - p).norm();
    const Vector2d& prev = in[(i + n - 1) % n];
    const Vector2d& next = in[(i + 1) % n];
    const double a = (prev - p).dot(u), b = (next - p).dot(u);
    // Only a spike whose neighbours both lie inside the cut line is cut (always so at a mitre).
    if (!(reach > distance * (1 + 1e-9)) || !(a < distance) || !(b < distance)) {
      out.push_back(q);
      continue;
    }
    out.push_back(prev + (q - prev) * ((distance - a) / (reach - a)));
    out.push_back(next + (q - next) * ((distance - b) / (reach - b)));
  }
  offset.points = std::move(out);
  return offset;
}

std::vector<PlanPath> offset_outline(const PlanPath& outline, double distance_mm, double tolerance_mm) {
  if (!(std::isfinite(distance_mm) && distance_mm > 0)) {
    throw Error("offset_outline: the distance must be positive and finite (got " + fixed(distance_mm, 6) + " mm)");
  }
  if (!(std::isfinite(tolerance_mm) && tolerance_mm >= 0)) {
    throw Error("offset_outline: the tolerance must be >= 0 and finite (got " + fixed(tolerance_mm, 6) + " mm)");
  }
  if (!outline.closed) throw Error("offset_outline: the outline is open; pass a closed polygon (closed = true)");
  std::vector<Point> pts;
  for (std::size_t k = 0; k < outline.points.size(); ++k) {
    const Vector2d& p = outline.points[k];
    if (!p.allFinite()) throw Error("offset_outline: point " + std::to_string(k) + " is not finite");
    const Point q(p.x(), p.y());
    if (pts.empty() || q != pts.back()) pts.push_back(q);
  }
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  if (pts.size() < 3) {
    throw Error("offset_outline: the outline has " + std::to_string(pts.size()) +
                " distinct points; a polygon needs at least 3");
  }
  // Plain point lists with CGAL's free polygon functions (a Polygon_2 here trips a spurious
  // maybe-uninitialized warning in GCC 12 about its empty traits member).
  const K kernel;
  if (!CGAL::is_simple_2(pts.begin(), pts.end(), kernel)) {
    throw Error("offset_outline: the outline crosses or touches itself (not a simple polygon)");
  }
  const CGAL::Orientation orientation = CGAL::orientation_2(pts.begin(), pts.end(), kernel);
  if (orientation == CGAL::COLLINEAR) throw Error("offset_outline: the outline has no area");
  if (orientation == CGAL::CLOCKWISE) std::reverse(pts.begin(), pts.end());

  // The straight skeleton takes about quadratic time in the vertex count (a 5000-vertex wiggly
  // outline: 8-20 s), and densely sampled curves carry many vertices that hardly change the
  // shape. Dropping those within tolerance_mm (default 0.01 mm, far below the kerf) halves the
  // count or better on such outlines, and the time with it. A simplification that would make the
  // outline cross itself (only possible where it comes within 2 tolerance_mm of itself) is not
  // used.
  {
    // Capped at half the distance, so that the offset still encloses every original vertex.
    std::vector<Point> fewer = simplify_closed(pts, std::min(tolerance_mm, distance_mm / 2));
    if (fewer.size() >= 3 && fewer.size() < pts.size() && CGAL::is_simple_2(fewer.begin(), fewer.end(), kernel) &&
        CGAL::orientation_2(fewer.begin(), fewer.end(), kernel) == CGAL::COUNTERCLOCKWISE) {
      pts = std::move(fewer);
    }
  }

  // This is what CGAL::create_exterior_skeleton_and_offset_polygons_2 does, spelled out so that a
  // failed construction is reported: that function dereferences the skeleton without checking,
  // which in a release build (no CGAL preconditions) would crash instead of throwing.
  // The skeleton is built inside a rectangular frame around the polygon, the polygon entered as
  // a clockwise hole, and only up to time distance_mm (a partial skeleton is all the offset needs).
  const boost::optional<double> margin =
      CGAL::compute_outer_frame_margin(pts.begin(), pts.end(), distance_mm);
  if (!margin) throw Error("offset_outline: CGAL cannot place a frame for this offset (distance too large?)");
  const CGAL::Bbox_2 box = CGAL::bbox_2(pts.begin(), pts.end());
  const Point frame[4] = {{box.xmin() - *margin, box.ymin() - *margin},
                          {box.xmax() + *margin, box.ymin() - *margin},
                          {box.xmax() + *margin, box.ymax() + *margin},
                          {box.xmin() - *margin, box.ymax() + *margin}};
  using Skeleton = CGAL::Straight_skeleton_2<K>;
  using Builder = CGAL::Straight_skeleton_builder_2<CGAL::Straight_skeleton_builder_traits_2<K>, Skeleton>;
  Builder builder{boost::optional<double>(distance_mm)};
  builder.enter_contour(frame, frame + 4);
  builder.enter_contour(pts.rbegin(), pts.rend()); // clockwise: a hole
  const boost::shared_ptr<Skeleton> skeleton = builder.construct_skeleton();
  if (!skeleton) {
    throw Error("offset_outline: CGAL could not build the straight skeleton of this outline "
                "(nearly touching or degenerate edges?)");
  }
  const std::vector<boost::shared_ptr<Polygon>> rings =
      CGAL::create_offset_polygons_2<Polygon>(distance_mm, *skeleton, K());

  // The rings bound what is left of the frame's inside after sweeping every edge distance_mm
  // inwards (the polygon's edges outwards): the shrunken frame (counter-clockwise, the largest),
  // the offset outline around the polygon (clockwise, as a hole of that region) and, where a bay
  // of the outside got closed off, the bay's leftover (counter-clockwise).
  std::size_t frame_ring = rings.size(), outer_ring = rings.size();
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const double area = CGAL::to_double(rings[r]->area());
    if (area > 0 && (frame_ring == rings.size() || area > CGAL::to_double(rings[frame_ring]->area()))) frame_ring = r;
    if (area < 0 && (outer_ring == rings.size() || area < CGAL::to_double(rings[outer_ring]->area()))) outer_ring = r;
  }
  if (outer_ring == rings.size()) {
    throw Error("offset_outline: CGAL returned no offset outline (degenerate input?)");
  }
  std::vector<PlanPath> result;
  Polygon outer = *rings[outer_ring];
  outer.reverse_orientation();
  result.push_back(bevel_spikes(to_path(outer), pts, distance_mm));
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (r == frame_ring || r == outer_ring || rings[r]->area() <= 0) continue;
    Polygon cavity = *rings[r];
    cavity.reverse_orientation();
    result.push_back(to_path(cavity));
  }
  return result;
}

} // namespace zipit
