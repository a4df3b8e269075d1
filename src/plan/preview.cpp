#include "zipit/plan/preview.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numeric>
#include <ostream>
#include <sstream>

#include <Eigen/Geometry>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/decompose/detail/svg_text.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/decompose/segmentation_view.hpp"

namespace zipit {
namespace fs = std::filesystem;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

using detail::hex;
using detail::num;
using detail::scaled;
using detail::xml_escape;

constexpr double pi = 3.14159265358979323846;
constexpr double title_px = 20, title_row_px = 40, key_row_px = 34, margin_px = 16;
constexpr double font_px = 13, sheet_gap_px = 20, sheet_caption_px = 20;

const Rgb plain_color{160, 175, 200};
const Rgb curve_color{25, 25, 25};
const Rgb seam_color{215, 25, 28};
const Rgb sheet_fill{242, 242, 242};
const Rgb sheet_edge{150, 150, 150};
const Rgb cut_color{220, 0, 0};
const Rgb mark_color{30, 70, 240};

// A size for a caption: one decimal, none when whole ("600", "297.5").
std::string short_mm(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 1);
  std::string s(buf, res.ptr);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.erase(s.size() - 2);
  return s;
}

// Start (0) to end (1) of the zipper: blue, sky, green, yellow, red, linear in between. The
// stops are far apart in hue so neighbouring windings stand out from each other.
Rgb ramp(double t) {
  static const std::array<Rgb, 5> stops{{{49, 54, 149}, {44, 160, 220}, {80, 190, 90}, {250, 200, 40}, {215, 48, 39}}};
  const double x = std::clamp(t, 0.0, 1.0) * double(stops.size() - 1);
  const std::size_t i = std::min<std::size_t>(std::size_t(x), stops.size() - 2);
  const double f = x - double(i);
  auto mix = [&](unsigned char a, unsigned char b) {
    return static_cast<unsigned char>(std::lround(a * (1 - f) + b * f));
  };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g), mix(stops[i].b, stops[i + 1].b)};
}

// Orthographic camera: picture x along `right`, picture y along `up` (flipped to SVG's downward
// y when drawing), depth along `forward` (from the eye into the scene).
struct Camera {
  Vector3d right, up, forward;
  double scale = 1, x0 = 0, y0 = 0;
  double sx(const Vector3d& p) const { return x0 + scale * p.dot(right); }
  double sy(const Vector3d& p) const { return y0 - scale * p.dot(up); }
};

Camera orient_camera(const PreviewOptions& o) {
  const Vector3d u = o.up.normalized();
  // Picture right at azimuth 0: +x, or +y for a model whose up is (nearly) x.
  const Vector3d x = std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d right0 = (x - x.dot(u) * u).normalized();
  const Vector3d eye0 = right0.cross(u); // towards the eye at azimuth 0, elevation 0
  const double az = o.azimuth_deg * pi / 180, el = o.elevation_deg * pi / 180;
  const Vector3d level_eye = std::cos(az) * eye0 + std::sin(az) * right0;
  Camera cam;
  cam.right = std::cos(az) * right0 - std::sin(az) * eye0;
  const Vector3d eye = std::cos(el) * level_eye + std::sin(el) * u;
  cam.up = std::cos(el) * u - std::sin(el) * level_eye;
  cam.forward = -eye;
  return cam;
}

// Scales and centres the camera so that `points` fill the box (x, y, w, h) less the margin.
void fit(Camera& cam, const std::vector<Vector3d>& points, double x, double y, double w, double h) {
  double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
  for (const Vector3d& p : points) {
    lo_x = std::min(lo_x, p.dot(cam.right));
    hi_x = std::max(hi_x, p.dot(cam.right));
    lo_y = std::min(lo_y, p.dot(cam.up));
    hi_y = std::max(hi_y, p.dot(cam.up));
  }
  if (lo_x > hi_x) return;
  double scale = HUGE_VAL; // a flat ribbon seen edge-on has no extent one way: fit the other
  if (hi_x > lo_x) scale = std::min(scale, (w - 2 * margin_px) / (hi_x - lo_x));
  if (hi_y > lo_y) scale = std::min(scale, (h - 2 * margin_px) / (hi_y - lo_y));
  cam.scale = std::isfinite(scale) ? scale : 1.0;
  cam.x0 = x + w / 2 - cam.scale * (lo_x + hi_x) / 2;
  cam.y0 = y + h / 2 + cam.scale * (lo_y + hi_y) / 2;
}

Eigen::Index face_count(const PreviewInput& in) { return in.F.size() > 0 ? in.F.rows() : 0; }

void check_input(const PreviewInput& in) {
  if (in.V.size() > 0 && in.V.cols() != 3) {
    throw Error("preview: V has " + std::to_string(in.V.cols()) + " columns; give one row x y z per vertex");
  }
  if (in.F.size() > 0 && in.F.cols() != 3) {
    throw Error("preview: F has " + std::to_string(in.F.cols()) + " columns; give one row of 3 vertex indices per triangle");
  }
  if (!in.V.allFinite()) throw Error("preview: V holds a coordinate that is not finite");
  const Eigen::Index n = in.V.size() > 0 ? in.V.rows() : 0;
  const Eigen::Index m = face_count(in);
  for (Eigen::Index f = 0; f < m; ++f) {
    for (Eigen::Index k = 0; k < 3; ++k) {
      if (in.F(f, k) < 0 || in.F(f, k) >= n) {
        throw Error("preview: triangle " + std::to_string(f) + " refers to vertex " + std::to_string(in.F(f, k)) +
                    ", but V has " + std::to_string(n) + " vertices");
      }
    }
  }
  if (in.face_param.size() != 0 && in.face_param.size() != m) {
    throw Error("preview: face_param has " + std::to_string(in.face_param.size()) + " values for " +
                std::to_string(m) + " triangles; give one per triangle or none");
  }
  for (Eigen::Index f = 0; f < in.face_param.size(); ++f) {
    const double t = in.face_param[f];
    if (!(t >= 0 && t <= 1)) {
      throw Error("preview: face_param of triangle " + std::to_string(f) + " is " + std::to_string(t) +
                  "; it must be in [0, 1] (0 at the zipper's start, 1 at its end)");
    }
  }
  for (std::size_t s = 0; s < in.seams.size(); ++s) {
    for (const auto& p : in.seams[s]) {
      if (!p.allFinite()) throw Error("preview: seam " + std::to_string(s + 1) + " has a point that is not finite");
    }
  }
  for (std::size_t s = 0; s < in.holes.size(); ++s) {
    for (const auto& p : in.holes[s]) {
      if (!p.allFinite()) throw Error("preview: hole " + std::to_string(s + 1) + " has a point that is not finite");
    }
  }
  for (std::size_t i = 0; i < in.curve.size(); ++i) {
    if (!in.curve[i].allFinite()) throw Error("preview: curve point " + std::to_string(i) + " is not finite");
  }
  for (std::size_t s = 0; s < in.sheets.size(); ++s) {
    try {
      validate(in.sheets[s]);
    } catch (const Error& e) {
      throw Error("preview: sheet " + std::to_string(s + 1) + ": " + e.what());
    }
  }
}

// Whether a ribbon triangle covers `p` from the eye: some triangle around p's picture lies nearer
// than p by more than `slack` (the ribbon at the rim itself is level with it).
bool hidden_by_ribbon(const PreviewInput& in, const Camera& cam, const Vector3d& p, double slack) {
  const double px = p.dot(cam.right), py = p.dot(cam.up), depth = p.dot(cam.forward);
  for (Eigen::Index f = 0; f < face_count(in); ++f) {
    Vector3d c[3];
    for (int k = 0; k < 3; ++k) c[k] = in.V.row(in.F(f, k)).transpose();
    const double ax = c[0].dot(cam.right) - px, ay = c[0].dot(cam.up) - py;
    const double bx = c[1].dot(cam.right) - px, by = c[1].dot(cam.up) - py;
    const double cx = c[2].dot(cam.right) - px, cy = c[2].dot(cam.up) - py;
    const double wa = bx * cy - by * cx, wb = cx * ay - cy * ax, wc = ax * by - ay * bx, sum = wa + wb + wc;
    if (sum == 0 || (wa < 0 || wb < 0 || wc < 0) != (sum < 0) || (wa > 0 || wb > 0 || wc > 0) != (sum > 0)) continue;
    const double d = (wa * c[0] + wb * c[1] + wc * c[2]).dot(cam.forward) / sum;
    if (d < depth - slack) return true;
  }
  return false;
}

// The holes' rims: a hole the eye sees is a white disk with a dark outline, one behind the ribbon
// only a dashed outline, so an opening on the far side does not read as one on the near side.
void draw_holes(std::ostream& out, const PreviewInput& in, const Camera& cam, const PreviewOptions& o) {
  if (in.holes.empty()) return;
  double extent = 0;
  for (Eigen::Index r = 0; r < in.V.rows(); ++r) extent = std::max(extent, (in.V.row(r) - in.V.row(0)).norm());
  out << "<g id=\"holes\" stroke=\"" << hex(curve_color) << "\" stroke-width=\"" << num(o.curve_px)
      << "\" stroke-linejoin=\"round\">\n";
  for (const auto& hole : in.holes) {
    if (hole.empty()) continue;
    Vector3d centre = Vector3d::Zero();
    for (const Vector3d& p : hole) centre += p;
    centre /= double(hole.size());
    const bool hidden = hidden_by_ribbon(in, cam, centre, 0.02 * extent);
    out << "<polygon " << (hidden ? "fill=\"none\" stroke-dasharray=\"3 2\"" : "fill=\"#ffffff\"") << " points=\"";
    for (std::size_t i = 0; i < hole.size(); ++i) out << (i ? " " : "") << num(cam.sx(hole[i])) << "," << num(cam.sy(hole[i]));
    out << "\"/>\n";
  }
  out << "</g>\n";
}

// The ribbon, back to front, and the curve on top, inside the box (x, y, w, h).
void draw_ribbon(std::ostream& out, const PreviewInput& in, const PreviewOptions& o, double x, double y,
                 double w, double h) {
  Camera cam = orient_camera(o);
  std::vector<Vector3d> points;
  const Eigen::Index m = face_count(in);
  for (Eigen::Index f = 0; f < m; ++f) {
    for (Eigen::Index k = 0; k < 3; ++k) points.push_back(in.V.row(in.F(f, k)).transpose());
  }
  points.insert(points.end(), in.curve.begin(), in.curve.end());
  for (const auto& seam : in.seams) points.insert(points.end(), seam.begin(), seam.end());
  for (const auto& hole : in.holes) points.insert(points.end(), hole.begin(), hole.end());
  fit(cam, points, x, y, w, h);

  // Light from the upper left, behind the eye; |n . light| lights both sides of the ribbon.
  const Vector3d light = (-0.45 * cam.right + 0.6 * cam.up - 1.0 * cam.forward).normalized();

  struct Drawn {
    double depth;
    Eigen::Index face;
  };
  std::vector<Drawn> order;
  order.reserve(std::size_t(m));
  for (Eigen::Index f = 0; f < m; ++f) {
    const Vector3d c = (in.V.row(in.F(f, 0)) + in.V.row(in.F(f, 1)) + in.V.row(in.F(f, 2))).transpose() / 3;
    order.push_back({c.dot(cam.forward), f});
  }
  // Painter's algorithm: farthest first; ties by face index so the output is deterministic.
  std::sort(order.begin(), order.end(), [](const Drawn& a, const Drawn& b) {
    return a.depth != b.depth ? a.depth > b.depth : a.face < b.face;
  });

  out << "<g id=\"ribbon\" stroke-width=\"" << num(o.edge_px) << "\" stroke-linejoin=\"round\">\n";
  for (const Drawn& d : order) {
    const Vector3d a = in.V.row(in.F(d.face, 0)).transpose(), b = in.V.row(in.F(d.face, 1)).transpose(),
                   c = in.V.row(in.F(d.face, 2)).transpose();
    const Vector3d n = (b - a).cross(c - a);
    const double cosine = n.norm() > 0 ? std::abs(n.normalized().dot(light)) : 0;
    const Rgb base = in.face_param.size() ? ramp(in.face_param[d.face]) : plain_color;
    const Rgb fill = scaled(base, o.ambient + (1 - o.ambient) * cosine);
    out << "<polygon points=\"" << num(cam.sx(a)) << "," << num(cam.sy(a)) << " " << num(cam.sx(b)) << ","
        << num(cam.sy(b)) << " " << num(cam.sx(c)) << "," << num(cam.sy(c)) << "\" fill=\"" << hex(fill) << "\"";
    if (o.edge_px > 0) out << " stroke=\"" << hex(fill) << "\"";
    out << "/>\n";
  }
  out << "</g>\n";

  if (!in.curve.empty()) {
    out << "<g id=\"curve\">\n<polyline fill=\"none\" stroke=\"" << hex(curve_color) << "\" stroke-width=\""
        << num(o.curve_px) << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"";
    for (std::size_t i = 0; i < in.curve.size(); ++i) {
      out << (i ? " " : "") << num(cam.sx(in.curve[i])) << "," << num(cam.sy(in.curve[i]));
    }
    out << "\"/>\n<circle cx=\"" << num(cam.sx(in.curve.front())) << "\" cy=\"" << num(cam.sy(in.curve.front()))
        << "\" r=\"" << num(2.5 * o.curve_px + 1) << "\" fill=\"" << hex(ramp(0)) << "\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n"
        << "</g>\n";
  }
  if (!in.seams.empty()) {
    out << "<g id=\"seams\" fill=\"none\" stroke=\"" << hex(seam_color) << "\" stroke-width=\""
        << num(1.5 * o.curve_px + 0.5) << "\" stroke-dasharray=\"6 3\" stroke-linejoin=\"round\">\n";
    for (const auto& seam : in.seams) {
      out << "<polygon points=\"";
      for (std::size_t i = 0; i < seam.size(); ++i) out << (i ? " " : "") << num(cam.sx(seam[i])) << "," << num(cam.sy(seam[i]));
      out << "\"/>\n";
    }
    out << "</g>\n";
  }
  draw_holes(out, in, cam, o);
}

// The colour key under the 3D view: "zipper start [ramp] end", and "o hole" when there are holes.
void draw_key(std::ostream& out, double cx, double y, bool holes) {
  constexpr int steps = 24;
  constexpr double bar_w = 240, bar_h = 12;
  const double x0 = cx - bar_w / 2;
  out << "<g id=\"key\" font-size=\"" << num(font_px) << "\">\n";
  for (int i = 0; i < steps; ++i) {
    out << "<rect x=\"" << num(x0 + bar_w * i / steps) << "\" y=\"" << num(y) << "\" width=\""
        << num(bar_w / steps + 0.5) << "\" height=\"" << num(bar_h) << "\" fill=\""
        << hex(ramp((i + 0.5) / steps)) << "\"/>\n";
  }
  out << "<text x=\"" << num(x0 - 8) << "\" y=\"" << num(y + bar_h - 1) << "\" text-anchor=\"end\">zipper start</text>\n"
      << "<text x=\"" << num(x0 + bar_w + 8) << "\" y=\"" << num(y + bar_h - 1) << "\">end</text>\n";
  if (holes) {
    const double hx = x0 + bar_w + 60;
    out << "<circle cx=\"" << num(hx) << "\" cy=\"" << num(y + bar_h / 2) << "\" r=\"5\" fill=\"#ffffff\" stroke=\""
        << hex(curve_color) << "\" stroke-width=\"1.5\"/>\n<text x=\"" << num(hx + 9) << "\" y=\"" << num(y + bar_h - 1)
        << "\">hole (left open)</text>\n";
  }
  out << "</g>\n";
}

// The sheets in a grid of equal cells (the largest sheet's size), with the column count that
// draws them largest, inside the box (x, y, w, h).
void draw_sheets(std::ostream& out, const std::vector<PlanSheet>& sheets, double x, double y, double w, double h) {
  double cell_w = 0, cell_h = 0;
  for (const PlanSheet& s : sheets) cell_w = std::max(cell_w, s.width_mm), cell_h = std::max(cell_h, s.height_mm);
  const std::size_t n = sheets.size();
  std::size_t cols = 1;
  double scale = 0;
  for (std::size_t c = 1; c <= n; ++c) {
    const std::size_t rows = (n + c - 1) / c;
    const double sc = std::min((w - 2 * margin_px - double(c - 1) * sheet_gap_px) / (double(c) * cell_w),
                               (h - 2 * margin_px - double(rows) * sheet_caption_px - double(rows - 1) * sheet_gap_px) /
                                   (double(rows) * cell_h));
    if (sc > scale) scale = sc, cols = c; // strict: ties keep fewer columns
  }
  scale = std::max(scale, 1e-6); // a tiny box still gives a valid (tiny) picture
  const std::size_t rows = (n + cols - 1) / cols;
  const double grid_w = double(cols) * cell_w * scale + double(cols - 1) * sheet_gap_px;
  const double grid_h = double(rows) * (cell_h * scale + sheet_caption_px) + double(rows - 1) * sheet_gap_px;
  const double gx = x + (w - grid_w) / 2, gy = y + (h - grid_h) / 2;

  out << "<g id=\"sheets\" font-size=\"" << num(font_px) << "\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    const PlanSheet& s = sheets[i];
    const double cx = gx + double(i % cols) * (cell_w * scale + sheet_gap_px);
    const double cy = gy + double(i / cols) * (cell_h * scale + sheet_caption_px + sheet_gap_px);
    // Sheet mm (u, v), v up, to picture px with the sheet's top-left corner at (cx, cy).
    auto px = [&](const Vector2d& p) { return num(cx + scale * p.x()) + "," + num(cy + scale * (s.height_mm - p.y())); };
    out << "<rect x=\"" << num(cx) << "\" y=\"" << num(cy) << "\" width=\"" << num(scale * s.width_mm)
        << "\" height=\"" << num(scale * s.height_mm) << "\" fill=\"" << hex(sheet_fill) << "\" stroke=\""
        << hex(sheet_edge) << "\" stroke-width=\"1\"/>\n";
    auto paths = [&](const std::vector<PlanPath>& list, const Rgb& color, double width) {
      if (list.empty()) return;
      out << "<g fill=\"none\" stroke=\"" << hex(color) << "\" stroke-width=\"" << num(width)
          << "\" stroke-linejoin=\"round\">\n";
      for (const PlanPath& path : list) {
        out << "<" << (path.closed ? "polygon" : "polyline") << " points=\"";
        for (std::size_t k = 0; k < path.points.size(); ++k) out << (k ? " " : "") << px(path.points[k]);
        out << "\"/>\n";
      }
      out << "</g>\n";
    };
    paths(s.marks, mark_color, 0.7);
    paths(s.cut, cut_color, 1.0);
    bool any_label = false;
    for (const PlanText& t : s.labels) any_label = any_label || (!t.text.empty() && t.height_mm * scale >= 4);
    if (any_label) {
      out << "<g fill=\"" << hex(mark_color) << "\" text-anchor=\"middle\">\n";
      for (const PlanText& t : s.labels) {
        const double text_px = t.height_mm * scale; // capital height, as on the sheet
        if (t.text.empty() || text_px < 4) continue; // smaller is an unreadable smudge
        out << "<text transform=\"translate(" << px(t.position) << ")";
        if (t.angle_deg != 0) out << " rotate(" << num(-t.angle_deg) << ")";
        out << "\" y=\"" << num(text_px / 2) << "\" font-size=\"" << num(text_px / 0.72) << "\">"
            << xml_escape(t.text) << "</text>\n";
      }
      out << "</g>\n";
    }
    out << "<text x=\"" << num(cx + scale * s.width_mm / 2) << "\" y=\"" << num(cy + scale * s.height_mm + 15)
        << "\" text-anchor=\"middle\" fill=\"#333333\">sheet " << (i + 1) << " (" << short_mm(s.width_mm) << " x "
        << short_mm(s.height_mm) << " mm)</text>\n";
  }
  out << "</g>\n";
}

} // namespace

void PreviewOptions::validate() const {
  if (!(std::isfinite(width_px) && width_px >= 200)) throw Error("PreviewOptions: width_px must be at least 200");
  if (!(std::isfinite(height_px) && height_px >= 100)) throw Error("PreviewOptions: height_px must be at least 100");
  if (!std::isfinite(azimuth_deg)) throw Error("PreviewOptions: azimuth_deg must be finite");
  if (!(elevation_deg >= -90 && elevation_deg <= 90)) throw Error("PreviewOptions: elevation_deg must be in [-90, 90]");
  if (!up.allFinite() || up.norm() == 0) throw Error("PreviewOptions: up must be a non-zero vector");
  if (!(ambient >= 0 && ambient <= 1)) throw Error("PreviewOptions: ambient must be in [0, 1]");
  if (!(std::isfinite(edge_px) && edge_px >= 0) || !(std::isfinite(curve_px) && curve_px >= 0)) {
    throw Error("PreviewOptions: edge_px and curve_px must be >= 0");
  }
}

void write_preview_svg(std::ostream& out, const PreviewInput& in, const PreviewOptions& o) {
  o.validate();
  check_input(in);
  const bool has_3d = face_count(in) > 0 || !in.curve.empty();
  const bool has_plan = !in.sheets.empty();
  const bool has_key = face_count(in) > 0 && in.face_param.size() > 0;
  const double panels_y = title_row_px, width = o.width_px;
  const double height = title_row_px + o.height_px + (has_key ? key_row_px : 0);
  const double split = has_3d && has_plan ? width / 2 : has_3d ? width : 0;

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
      << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      << "<text x=\"" << num(width / 2) << "\" y=\"" << num(title_row_px - 12) << "\" text-anchor=\"middle\" font-size=\""
      << num(title_px) << "\">" << xml_escape(in.title.empty() ? "zipit preview" : in.title) << "</text>\n";
  if (has_3d) draw_ribbon(out, in, o, 0, panels_y, split, o.height_px);
  if (has_key) draw_key(out, split / 2, panels_y + o.height_px + 8, !in.holes.empty());
  if (has_plan) draw_sheets(out, in.sheets, split, panels_y, width - split, o.height_px);
  if (has_3d && has_plan) {
    out << "<line x1=\"" << num(split) << "\" y1=\"" << num(panels_y + margin_px) << "\" x2=\"" << num(split)
        << "\" y2=\"" << num(panels_y + o.height_px - margin_px) << "\" stroke=\"#dddddd\" stroke-width=\"1\"/>\n";
  }
  out << "</svg>\n";
}

void write_preview_svg(const fs::path& path, const PreviewInput& in, const PreviewOptions& o) {
  std::ostringstream out;
  write_preview_svg(out, in, o);
  detail::write_file_atomically(path, out.str(), "preview SVG");
}

PreviewInput preview_input(const Ribbon& ribbon, const std::vector<Eigen::Vector3d>& curve, const CutPlan& plan) {
  PreviewInput in;
  in.V = ribbon.V();
  in.F = ribbon.F();
  in.face_param.resize(in.F.rows());
  const double total = std::max(1e-12, zipper_length(ribbon));
  for (Face f : ribbon.mesh().faces()) {
    double s = 0;
    for (Vertex v : ribbon.corners(f)) s += ribbon.arc_length(v);
    in.face_param[Eigen::Index(f.idx())] = std::clamp(s / 3 / total, 0.0, 1.0);
  }
  in.curve = curve;
  in.sheets = plan.sheets;
  return in;
}

} // namespace zipit
