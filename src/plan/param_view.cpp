#include "zipit/plan/param_view.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include <CGAL/boost/graph/iterator.h>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/decompose/detail/svg_text.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/decompose/segmentation_view.hpp"

namespace zipit {
namespace fs = std::filesystem;
using Eigen::Vector2d;

namespace {

using detail::hex;
using detail::num;
using detail::quoted;
using detail::scaled;
using detail::text_width;
using detail::xml_escape;
using detail::write_file_atomically;


// Four significant digits for captions ("3.142", "12.57", "1.5e+04").
std::string short_num(double v) {
  if (v == 0) v = 0;
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
  return std::string(buf, res.ptr);
}

// Shortest text that reads back as the same double (OBJ coordinates).
std::string exact_num(double v) {
  if (v == 0) v = 0;
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}


// c * (1 - t) + white * t
Rgb towards_white(const Rgb& c, double t) {
  auto m = [&](unsigned char v) { return static_cast<unsigned char>(std::lround(v * (1 - t) + 255 * t)); };
  return {m(c.r), m(c.g), m(c.b)};
}




constexpr double font_px = 13, title_px = 16, pad_px = 12, caption_px = 22, row_px = 20;

// The fixed colours of the figure, as in the paper's: open boundaries blue, junctions red.
constexpr Rgb open_color{20, 70, 230};
constexpr Rgb junction_color{225, 20, 20};
constexpr Rgb seam_color{90, 90, 90};
constexpr Rgb flipped_color{255, 120, 120};

// Colour of interface i: distinct from the fixed colours above (no blue, red or grey).
Rgb interface_color(std::size_t i) {
  static const std::array<Rgb, 8> palette{{{255, 127, 14}, {44, 160, 44}, {148, 103, 189},
                                           {140, 86, 75}, {227, 119, 194}, {188, 189, 34},
                                           {23, 190, 207}, {255, 187, 0}}};
  if (i < palette.size()) return palette[i];
  return region_color(int(10 + i - palette.size()));
}


void check_param(const Decomposition& d, const Parameterization& param) {
  if (param.cylinders.size() != d.cylinders.size()) {
    throw Error("the parameterization has " + std::to_string(param.cylinders.size()) +
                " cylinders but the decomposition " + std::to_string(d.cylinders.size()) +
                "; pass the decomposition it was computed from");
  }
  for (std::size_t c = 0; c < d.cylinders.size(); ++c) {
    const Mesh& cut = d.cylinders[c].cut.mesh;
    if (cut.has_garbage()) {
      throw Error("cylinder " + std::to_string(c) + ": the cut mesh has removed elements");
    }
    const std::vector<Vector2d>& uv = param.cylinders[c].uv;
    if (uv.size() != cut.number_of_vertices()) {
      throw Error("cylinder " + std::to_string(c) + ": " + std::to_string(uv.size()) +
                  " uv coordinates for a cut mesh of " + std::to_string(cut.number_of_vertices()) +
                  " vertices; give one per cut-mesh vertex (was the decomposition built with cut meshes?)");
    }
    for (std::size_t v = 0; v < uv.size(); ++v) {
      if (!uv[v].allFinite()) {
        throw Error("cylinder " + std::to_string(c) + ", cut vertex " + std::to_string(v) +
                    ": uv is not finite");
      }
    }
  }
}

// Twice the signed area of a uv triangle: > 0 when it keeps the mesh's orientation.
double signed_area2(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  const Vector2d e1 = b - a, e2 = c - a;
  return e1.x() * e2.y() - e1.y() * e2.x();
}

// One cylinder's place in the figure: uv (u, v) goes to (x0 + s (u - lo.x), y0 + s (hi.y - v)).
struct Placement {
  Vector2d lo, hi;
  double x0 = 0, y0 = 0;
  double caption_y = 0; ///< baseline of the caption under it
};

struct Figure {
  double scale = 1;
  std::vector<Placement> place;
  std::vector<std::string> captions;
  double width = 0, height = 0, legend_y = 0;
};

struct LegendEntry {
  Rgb color;
  std::string text;
  bool dot = false;
};

} // namespace

void ParamSvgOptions::validate() const {
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!finite_nonneg(scale_px)) throw Error("ParamSvgOptions: scale_px must be >= 0 (0 picks one)");
  if (scale_px == 0 && !(std::isfinite(domain_height_px) && domain_height_px >= 16)) {
    throw Error("ParamSvgOptions: domain_height_px must be at least 16");
  }
  if (!(std::isfinite(max_width_px) && max_width_px >= 64)) {
    throw Error("ParamSvgOptions: max_width_px must be at least 64");
  }
  for (double v : {gap_px, triangle_px, boundary_px, junction_px}) {
    if (!finite_nonneg(v)) {
      throw Error("ParamSvgOptions: gap_px, triangle_px, boundary_px and junction_px must be >= 0");
    }
  }
}

void write_param_svg(std::ostream& out, const Decomposition& d, const Parameterization& param,
                     const ParamSvgOptions& options) {
  options.validate();
  check_param(d, param);
  const std::size_t k = d.cylinders.size();

  // Which interface each edge of the input surface lies on.
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> interface_of; // (min, max) surface vertex
  auto edge_key = [](Vertex a, Vertex b) {
    return std::make_pair(std::min(a.idx(), b.idx()), std::max(a.idx(), b.idx()));
  };
  for (std::size_t i = 0; i < d.interfaces.size(); ++i) {
    const Interface& in = d.interfaces[i];
    const std::size_t n = in.vertices.size();
    const std::size_t edges = in.closed ? n : (n == 0 ? 0 : n - 1);
    for (std::size_t e = 0; e < edges; ++e) interface_of[edge_key(in.vertices[e], in.vertices[(e + 1) % n])] = i;
  }
  const std::set<Vertex> junctions(d.junctions.begin(), d.junctions.end());

  // ---- layout: one common scale, domains left to right, captions under them ----
  Figure fig;
  fig.place.resize(k);
  double max_h = 0;
  std::size_t faces = 0;
  for (std::size_t c = 0; c < k; ++c) {
    Placement& p = fig.place[c];
    p.lo = Vector2d::Constant(HUGE_VAL);
    p.hi = Vector2d::Constant(-HUGE_VAL);
    for (const Vector2d& uv : param.cylinders[c].uv) {
      p.lo = p.lo.cwiseMin(uv);
      p.hi = p.hi.cwiseMax(uv);
    }
    if (param.cylinders[c].uv.empty()) p.lo = p.hi = Vector2d::Zero();
    max_h = std::max(max_h, p.hi.y() - p.lo.y());
    faces += d.cylinders[c].cut.mesh.number_of_faces();
    fig.captions.push_back("cylinder " + std::to_string(c) + ": l = " + short_num(param.cylinders[c].width) +
                           ", h = " + short_num(param.cylinders[c].height));
  }
  const double margin = pad_px + options.junction_px; // junction dots may stick out of a domain
  double max_w = 0;
  for (const Placement& p : fig.place) max_w = std::max(max_w, p.hi.x() - p.lo.x());
  if (options.scale_px > 0) {
    fig.scale = options.scale_px;
  } else {
    double s = max_h > 0 ? options.domain_height_px / max_h : HUGE_VAL;
    if (max_w > 0) s = std::min(s, (options.max_width_px - 2 * margin) / max_w); // the widest fits a row
    // One row, as in the paper's figure, when shrinking by at most half gets all domains into it.
    double sum_w = 0;
    for (const Placement& p : fig.place) sum_w += p.hi.x() - p.lo.x();
    const double one_row = (options.max_width_px - 2 * margin - options.gap_px * double(k - 1)) / sum_w;
    if (sum_w > 0 && one_row < s && one_row >= 0.5 * s) s = one_row;
    fig.scale = std::isfinite(s) && s > 0 ? s : 1.0;
  }
  const std::string title =
      !options.title.empty()
          ? options.title
          : "parameterization: " + std::to_string(k) + (k == 1 ? " cylinder, " : " cylinders, ") +
                std::to_string(faces) + " faces" + (param.solver.empty() ? "" : ", solver " + param.solver);

  // Left to right in cylinder order, starting a new row where the next domain would pass
  // max_width_px; within a row domains stand on one line, captions on one line under it.
  std::vector<double> column(k);
  for (std::size_t c = 0; c < k; ++c) {
    column[c] = std::max(fig.scale * (fig.place[c].hi.x() - fig.place[c].lo.x()),
                         text_width(fig.captions[c], font_px));
  }
  double row_top = pad_px + title_px + 14 + options.junction_px, widest_row = 0, last_caption = row_top;
  for (std::size_t first = 0; first < k;) {
    std::size_t end = first + 1;
    double row_w = column[first];
    while (end < k && margin + row_w + options.gap_px + column[end] + margin <= options.max_width_px) {
      row_w += options.gap_px + column[end];
      ++end;
    }
    double row_h = 0;
    for (std::size_t c = first; c < end; ++c) row_h = std::max(row_h, fig.place[c].hi.y() - fig.place[c].lo.y());
    row_h *= fig.scale;
    double x = margin;
    for (std::size_t c = first; c < end; ++c) {
      Placement& p = fig.place[c];
      const double w = fig.scale * (p.hi.x() - p.lo.x()), h = fig.scale * (p.hi.y() - p.lo.y());
      p.x0 = x + (column[c] - w) / 2;
      p.y0 = row_top + (row_h - h); // bottoms (usually the open loops) on one line
      p.caption_y = row_top + row_h + options.junction_px + 16;
      x += column[c] + options.gap_px;
    }
    widest_row = std::max(widest_row, margin + row_w + margin);
    last_caption = row_top + row_h + options.junction_px + 16;
    row_top = last_caption + caption_px + options.junction_px;
    first = end;
  }
  fig.width = std::max(widest_row, 2 * pad_px + text_width(title, title_px));
  fig.legend_y = last_caption + caption_px - 8;

  std::vector<LegendEntry> legend{{open_color, "open boundary", false},
                                  {seam_color, "seam (both copies)", false}};
  for (std::size_t i = 0; i < d.interfaces.size(); ++i) {
    legend.push_back({interface_color(i),
                      "interface " + std::to_string(i) + ": cylinders " + std::to_string(d.interfaces[i].cylinder_a) +
                          "-" + std::to_string(d.interfaces[i].cylinder_b),
                      false});
  }
  if (!d.junctions.empty()) legend.push_back({junction_color, "junction (every copy)", true});
  // Legend entries flow left to right, wrapping at the figure's width.
  std::vector<Vector2d> legend_at;
  {
    double lx = pad_px, ly = fig.legend_y;
    for (const LegendEntry& e : legend) {
      const double w = 30 + text_width(e.text, font_px) + pad_px;
      if (lx > pad_px && lx + w > fig.width - pad_px) {
        lx = pad_px;
        ly += row_px;
      }
      legend_at.emplace_back(lx, ly);
      lx += w;
    }
    fig.height = ly + row_px + pad_px;
  }

  // ---- drawing ----
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(fig.width) << "\" height=\""
      << num(fig.height) << "\" viewBox=\"0 0 " << num(fig.width) << " " << num(fig.height)
      << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"" << num(fig.width) << "\" height=\"" << num(fig.height) << "\" fill=\"#ffffff\"/>\n"
      << "<text x=\"" << num(pad_px) << "\" y=\"" << num(pad_px + title_px) << "\" font-size=\""
      << num(title_px) << "\" font-weight=\"bold\">" << xml_escape(title) << "</text>\n";

  for (std::size_t c = 0; c < k; ++c) {
    const CutCylinder& cut = d.cylinders[c].cut;
    const Mesh& mesh = cut.mesh;
    const std::vector<Vector2d>& uv = param.cylinders[c].uv;
    const Placement& p = fig.place[c];
    auto sx = [&](Vertex v) { return num(p.x0 + fig.scale * (uv[v.idx()].x() - p.lo.x())); };
    auto sy = [&](Vertex v) { return num(p.y0 + fig.scale * (p.hi.y() - uv[v.idx()].y())); };
    auto polyline = [&](const std::vector<Vertex>& path, const Rgb& color, const char* extra) {
      if (path.size() < 2) return;
      out << "<polyline points=\"";
      for (std::size_t i = 0; i < path.size(); ++i) out << (i ? " " : "") << sx(path[i]) << "," << sy(path[i]);
      out << "\" fill=\"none\" stroke=\"" << hex(color) << "\"" << extra << "/>\n";
    };

    out << "<g id=\"cylinder_" << c << "\">\n";
    // Triangles, in face order.
    const Rgb fill = towards_white(region_color(int(c)), 0.85);
    out << "<g stroke-width=\"" << num(options.triangle_px) << "\" stroke-linejoin=\"round\">\n";
    std::array<Vertex, 3> tri;
    for (Face f : mesh.faces()) {
      std::size_t n = 0;
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        if (n < 3) tri[n] = v;
        ++n;
      }
      const bool flipped = n == 3 && signed_area2(uv[tri[0].idx()], uv[tri[1].idx()], uv[tri[2].idx()]) <= 0;
      const Rgb face_fill = flipped ? flipped_color : fill;
      out << "<polygon points=\"";
      std::size_t i = 0;
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        out << (i++ ? " " : "") << sx(v) << "," << sy(v);
      }
      out << "\" fill=\"" << hex(face_fill) << "\"";
      if (options.triangle_px > 0) out << " stroke=\"" << hex(scaled(face_fill, 0.72)) << "\"";
      out << "/>\n";
    }
    out << "</g>\n";

    out << "<g stroke-width=\"" << num(options.boundary_px)
        << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
    // Seams: both copies, dashed, under the loops so the loops' colours win at the corners.
    const std::string dash = " stroke-dasharray=\"" + num(3 * options.boundary_px) + "," +
                             num(2 * options.boundary_px) + "\"";
    polyline(cut.seam_a, seam_color, dash.c_str());
    polyline(cut.seam_b, seam_color, dash.c_str());
    // The far loop: runs of edges on one interface in its colour, edges on no interface (a lone
    // tube's second open end) blue; then the open loop blue.
    for (const std::vector<Vertex>* loop : {&cut.far_loop, &cut.open_loop}) {
      const std::vector<Vertex>& L = *loop;
      std::size_t start = 0;
      auto color_of = [&](std::size_t e) -> long { // interface index, or -1 for an open edge
        if (loop == &cut.open_loop) return -1;
        const auto it = interface_of.find(edge_key(cut.surface_vertex[L[e].idx()], cut.surface_vertex[L[e + 1].idx()]));
        return it == interface_of.end() ? -1 : long(it->second);
      };
      for (std::size_t e = 0; e + 1 < L.size(); ++e) {
        const bool last = e + 2 == L.size();
        if (last || color_of(e + 1) != color_of(e)) {
          const long id = color_of(e);
          polyline(std::vector<Vertex>(L.begin() + long(start), L.begin() + long(e) + 2),
                   id < 0 ? open_color : interface_color(std::size_t(id)), "");
          start = e + 1;
        }
      }
    }
    out << "</g>\n";
    // Curves on top (the spiral's lines).
    if (c < options.curves.size()) {
      for (const auto& line : options.curves[c]) {
        if (line.size() < 2) continue;
        out << "<polyline points=\"";
        for (std::size_t i = 0; i < line.size(); ++i) {
          out << (i ? " " : "") << num(p.x0 + fig.scale * (line[i].x() - p.lo.x())) << ","
              << num(p.y0 + fig.scale * (p.hi.y() - line[i].y()));
        }
        out << "\" fill=\"none\" stroke=\"#111111\" stroke-width=\"" << num(options.curve_px) << "\"/>\n";
      }
    }
    // Junction vertices (every copy).
    if (options.junction_px > 0) {
      for (Vertex v : mesh.vertices()) {
        if (!junctions.count(cut.surface_vertex[v.idx()])) continue;
        out << "<circle cx=\"" << sx(v) << "\" cy=\"" << sy(v) << "\" r=\"" << num(options.junction_px)
            << "\" fill=\"" << hex(junction_color) << "\" stroke=\"#ffffff\" stroke-width=\"0.8\"/>\n";
      }
    }
    const double centre = p.x0 + fig.scale * (p.hi.x() - p.lo.x()) / 2;
    out << "<text x=\"" << num(centre) << "\" y=\"" << num(p.caption_y)
        << "\" text-anchor=\"middle\" font-size=\"" << num(font_px) << "\">" << xml_escape(fig.captions[c])
        << "</text>\n";
    out << "</g>\n";
  }

  for (std::size_t i = 0; i < legend.size(); ++i) {
    const LegendEntry& e = legend[i];
    const double lx = legend_at[i].x(), ly = legend_at[i].y();
    if (e.dot) {
      out << "<circle cx=\"" << num(lx + 12) << "\" cy=\"" << num(ly + 10) << "\" r=\"4\" fill=\""
          << hex(e.color) << "\"/>\n";
    } else {
      out << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly + 10) << "\" x2=\"" << num(lx + 24) << "\" y2=\""
          << num(ly + 10) << "\" stroke=\"" << hex(e.color) << "\" stroke-width=\"3\"/>\n";
    }
    out << "<text x=\"" << num(lx + 30) << "\" y=\"" << num(ly + 14) << "\" font-size=\"" << num(font_px)
        << "\">" << xml_escape(e.text) << "</text>\n";
  }
  out << "</svg>\n";
}

void write_param_svg(const fs::path& path, const Decomposition& d, const Parameterization& param,
                     const ParamSvgOptions& options) {
  std::ostringstream out;
  write_param_svg(out, d, param, options);
  write_file_atomically(path, out.str(), "SVG file");
}

void write_param_obj(const fs::path& path, const Decomposition& d, const Parameterization& param) {
  check_param(d, param);
  std::ostringstream out;
  std::size_t faces = 0;
  for (const Cylinder& c : d.cylinders) faces += c.cut.mesh.number_of_faces();
  out << "# zipit parameterization: " << d.cylinders.size() << " cut cylinders, " << faces << " faces\n"
      << "# v = 3D position of a cut-mesh vertex, vt = its uv (flattened domain, mesh units)\n";
  std::size_t base = 1; // OBJ indices are 1-based and count over the whole file
  for (std::size_t c = 0; c < d.cylinders.size(); ++c) {
    const Mesh& mesh = d.cylinders[c].cut.mesh;
    const std::vector<Vector2d>& uv = param.cylinders[c].uv;
    out << "o cylinder_" << c << "\n";
    for (Vertex v : mesh.vertices()) {
      const Point_3& p = mesh.point(v);
      out << "v " << exact_num(p.x()) << " " << exact_num(p.y()) << " " << exact_num(p.z()) << "\n";
    }
    for (Vertex v : mesh.vertices()) {
      out << "vt " << exact_num(uv[v.idx()].x()) << " " << exact_num(uv[v.idx()].y()) << "\n";
    }
    for (Face f : mesh.faces()) {
      out << "f";
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        const std::size_t i = base + v.idx();
        out << " " << i << "/" << i;
      }
      out << "\n";
    }
    base += mesh.number_of_vertices();
  }
  write_file_atomically(path, out.str(), "OBJ file");
}

} // namespace zipit

namespace zipit {

std::vector<std::vector<std::vector<Eigen::Vector2d>>> spiral_polylines(const Spiral& s, std::size_t cylinders) {
  std::vector<std::vector<std::vector<Eigen::Vector2d>>> out(cylinders);
  for (std::size_t li = 0; li < s.lines.size(); ++li) {
    const SpiralLine& ln = s.lines[li];
    if (std::size_t(ln.cylinder) >= cylinders) continue;
    const double l = s.period[std::size_t(ln.cylinder)];
    auto& lines = out[std::size_t(ln.cylinder)];
    lines.emplace_back();
    for (std::size_t i = ln.first; i <= ln.last; ++i) {
      // The crossing sample is stored in the previous cylinder's domain: use the line's own end.
      const Eigen::Vector2d q = i == ln.first ? ln.start : i == ln.last ? ln.end : s.points[i].uv;
      if (!lines.back().empty()) {
        const Eigen::Vector2d prev = lines.back().back();
        const double dx = std::remainder(q.x() - prev.x(), l);
        if (std::abs(q.x() - prev.x() - dx) > 1e-9 * l) {
          // Wraps around the seam: finish this piece past the edge, start the next before it.
          lines.back().push_back(prev + Eigen::Vector2d(dx, q.y() - prev.y()));
          lines.emplace_back();
          lines.back().push_back(q - Eigen::Vector2d(dx, q.y() - prev.y()));
        }
      }
      lines.back().push_back(q);
    }
  }
  // Unwrapped line ends lie a whole number of periods off the domain: fold each piece by the
  // period that brings its middle inside.
  for (std::size_t c = 0; c < cylinders; ++c) {
    if (out[c].empty()) continue;
    const double l = s.period[c];
    double lo = 1e300;
    for (const SpiralPoint& p : s.points) if (std::size_t(p.cylinder) == c) lo = std::min(lo, p.uv.x());
    for (auto& piece : out[c]) {
      const Eigen::Vector2d mid = 0.5 * (piece.front() + piece.back());
      const double shift = std::floor((mid.x() - lo) / l) * l;
      for (auto& q : piece) q.x() -= shift;
    }
  }
  return out;
}

void write_spiral_obj(const fs::path& path, const Spiral& s) {
  std::ostringstream out;
  out << "# zipit spiral: " << s.points.size() << " samples, length " << s.length << "\n";
  for (const SpiralPoint& p : s.points) {
    out << "v " << exact_num(p.position.x()) << " " << exact_num(p.position.y()) << " " << exact_num(p.position.z()) << "\n";
  }
  std::size_t start = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (i + 1 == s.points.size() || s.is_turn(i)) {
      if (i > start) {
        out << "l";
        for (std::size_t k = start; k <= i; ++k) out << " " << k + 1;
        out << "\n";
      }
      start = i + 1;
    }
  }
  write_file_atomically(path, out.str(), "OBJ file");
}

} // namespace zipit
