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

// Colour of interface i: distinct from the fixed colours above (no blue, red or grey).
Rgb interface_color(std::size_t i) {
  static const std::array<Rgb, 8> palette{{{255, 127, 14}, {44, 160, 44}, {148, 103, 189},
                                           {140, 86, 75}, {227, 119, 194}, {188, 189, 34},
                                           {23, 190, 207}, {255, 187, 0}}};
  if (i < palette.size()) return palette[i];
  return region_color(int(10 + i - palette.size()));
}


// One chart's place in the figure: uv (u, v) goes to (x0 + s (u - lo.x), y0 + s (hi.y - v)).
struct Placement {
  Vector2d lo, hi;
  double x0 = 0, y0 = 0;
  double caption_y = 0; ///< baseline of the caption under it
};

struct LegendEntry {
  Rgb color;
  std::string text;
  bool dot = false;
};

struct Figure {
  double scale = 1;
  std::string title;
  std::vector<Placement> place;
  std::vector<std::string> captions;
  std::vector<LegendEntry> legend;
  std::vector<Vector2d> legend_at;
  double width = 0, height = 0, legend_y = 0;
};

// Room around the domains: junction dots may stick out of one.
double figure_margin(const ParamSvgOptions& o) { return pad_px + o.junction_px; }

// Each chart's uv bounding box and caption.
void measure_domains(const CylinderAtlas& atlas, Figure& fig) {
  fig.place.resize(atlas.size());
  for (std::size_t c = 0; c < atlas.size(); ++c) {
    const AtlasChart& chart = atlas.chart(int(c));
    Placement& p = fig.place[c];
    p.lo = Vector2d::Constant(HUGE_VAL);
    p.hi = Vector2d::Constant(-HUGE_VAL);
    for (const Vector2d& uv : chart.uv) {
      p.lo = p.lo.cwiseMin(uv);
      p.hi = p.hi.cwiseMax(uv);
    }
    if (chart.uv.empty()) p.lo = p.hi = Vector2d::Zero();
    fig.captions.push_back("cylinder " + std::to_string(c) + ": l = " + short_num(chart.period) +
                           ", h = " + short_num(chart.height));
  }
}

// One common scale: the tallest domain domain_height_px tall, unless the widest would not fit a
// row, or shrinking by at most half gets all domains into one row (as in the paper's figure).
double figure_scale(const Figure& fig, const ParamSvgOptions& options) {
  if (options.scale_px > 0) return options.scale_px;
  const double margin = figure_margin(options);
  double max_h = 0, max_w = 0, sum_w = 0;
  for (const Placement& p : fig.place) {
    max_h = std::max(max_h, p.hi.y() - p.lo.y());
    max_w = std::max(max_w, p.hi.x() - p.lo.x());
  }
  double s = max_h > 0 ? options.domain_height_px / max_h : HUGE_VAL;
  if (max_w > 0) s = std::min(s, (options.max_width_px - 2 * margin) / max_w);
  for (const Placement& p : fig.place) sum_w += p.hi.x() - p.lo.x();
  const double one_row = (options.max_width_px - 2 * margin - options.gap_px * double(fig.place.size() - 1)) / sum_w;
  if (sum_w > 0 && one_row < s && one_row >= 0.5 * s) s = one_row;
  return std::isfinite(s) && s > 0 ? s : 1.0;
}

std::string figure_title(const CylinderAtlas& atlas, const ParamSvgOptions& options) {
  if (!options.title.empty()) return options.title;
  const std::size_t k = atlas.size();
  std::size_t faces = 0;
  for (const AtlasChart& chart : atlas.charts()) faces += chart.mesh.number_of_faces();
  return "parameterization: " + std::to_string(k) + (k == 1 ? " cylinder, " : " cylinders, ") +
         std::to_string(faces) + " faces" + (atlas.source().empty() ? "" : ", " + atlas.source());
}

// Left to right in chart order, starting a new row where the next domain would pass
// max_width_px; within a row domains stand on one line, captions on one line under it.
// Returns the baseline of the last row's captions.
double place_rows(Figure& fig, const ParamSvgOptions& options) {
  const std::size_t k = fig.place.size();
  const double margin = figure_margin(options);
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
  fig.width = std::max(widest_row, 2 * pad_px + text_width(fig.title, title_px));
  return last_caption;
}

// Legend entries flow left to right under the domains, wrapping at the figure's width.
void place_legend(const CylinderAtlas& atlas, double last_caption, Figure& fig) {
  fig.legend_y = last_caption + caption_px - 8;
  fig.legend = {{open_color, "open boundary", false}, {seam_color, "seam (both copies)", false}};
  for (std::size_t i = 0; i < atlas.interfaces().size(); ++i) {
    const AtlasInterface& arc = atlas.interfaces()[i];
    fig.legend.push_back({interface_color(i),
                          "interface " + std::to_string(i) + ": cylinders " + std::to_string(arc.chart_a) + "-" +
                              std::to_string(arc.chart_b),
                          false});
  }
  if (!atlas.junctions().empty()) fig.legend.push_back({junction_color, "junction (every copy)", true});
  double lx = pad_px, ly = fig.legend_y;
  for (const LegendEntry& e : fig.legend) {
    const double w = 30 + text_width(e.text, font_px) + pad_px;
    if (lx > pad_px && lx + w > fig.width - pad_px) {
      lx = pad_px;
      ly += row_px;
    }
    fig.legend_at.emplace_back(lx, ly);
    lx += w;
  }
  fig.height = ly + row_px + pad_px;
}

Figure lay_out(const CylinderAtlas& atlas, const ParamSvgOptions& options) {
  Figure fig;
  measure_domains(atlas, fig);
  fig.scale = figure_scale(fig, options);
  fig.title = figure_title(atlas, options);
  place_legend(atlas, place_rows(fig, options), fig);
  return fig;
}

// Per chart: far-loop edges on an interface, by the vertex they leave along the loop -> the
// interface. Edges on no interface (a lone tube's second open end) are not in it.
std::vector<std::map<Vertex, std::size_t>> interface_edges(const CylinderAtlas& atlas) {
  std::vector<std::map<Vertex, std::size_t>> edges(atlas.size());
  for (std::size_t i = 0; i < atlas.interfaces().size(); ++i) {
    const AtlasInterface& arc = atlas.interfaces()[i];
    for (const InterfaceEdge& e : arc.edges) {
      edges[std::size_t(arc.chart_a)][e.a[0]] = i;
      edges[std::size_t(arc.chart_b)][e.b[1]] = i; // chart_b's far loop walks it b[1] -> b[0]
    }
  }
  return edges;
}

std::vector<std::set<Vertex>> junction_vertices(const CylinderAtlas& atlas) {
  std::vector<std::set<Vertex>> copies(atlas.size());
  for (const AtlasJunction& j : atlas.junctions()) {
    for (const auto& [chart, v] : j.copies) copies[std::size_t(chart)].insert(v);
  }
  return copies;
}

void write_header(std::ostream& out, const Figure& fig) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(fig.width) << "\" height=\""
      << num(fig.height) << "\" viewBox=\"0 0 " << num(fig.width) << " " << num(fig.height)
      << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"" << num(fig.width) << "\" height=\"" << num(fig.height) << "\" fill=\"#ffffff\"/>\n"
      << "<text x=\"" << num(pad_px) << "\" y=\"" << num(pad_px + title_px) << "\" font-size=\""
      << num(title_px) << "\" font-weight=\"bold\">" << xml_escape(fig.title) << "</text>\n";
}

// Draws one chart in its placement.
class ChartDrawing {
public:
  ChartDrawing(std::ostream& out, const AtlasChart& chart, const Placement& p, double scale)
      : out_(out), chart_(chart), p_(p), scale_(scale) {}

  std::string sx(double u) const { return num(p_.x0 + scale_ * (u - p_.lo.x())); }
  std::string sy(double v) const { return num(p_.y0 + scale_ * (p_.hi.y() - v)); }
  std::string sx(Vertex v) const { return sx(chart_.uv[v.idx()].x()); }
  std::string sy(Vertex v) const { return sy(chart_.uv[v.idx()].y()); }

  // Triangles, in face order.
  void triangles(const Rgb& fill, const ParamSvgOptions& options) {
    const Mesh& mesh = chart_.mesh;
    out_ << "<g stroke-width=\"" << num(options.triangle_px) << "\" stroke-linejoin=\"round\">\n";
    for (Face f : mesh.faces()) {
      out_ << "<polygon points=\"";
      std::size_t i = 0;
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) out_ << (i++ ? " " : "") << sx(v) << "," << sy(v);
      out_ << "\" fill=\"" << hex(fill) << "\"";
      if (options.triangle_px > 0) out_ << " stroke=\"" << hex(scaled(fill, 0.72)) << "\"";
      out_ << "/>\n";
    }
    out_ << "</g>\n";
  }

  // Seams dashed, under the loops so the loops' colours win at the corners; the far loop in
  // runs of one interface's colour (edges on no interface blue), then the open loop blue.
  void boundaries(const std::map<Vertex, std::size_t>& interface_of, const ParamSvgOptions& options) {
    out_ << "<g stroke-width=\"" << num(options.boundary_px)
         << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
    const std::string dash = " stroke-dasharray=\"" + num(3 * options.boundary_px) + "," +
                             num(2 * options.boundary_px) + "\"";
    polyline(chart_.seam_a, seam_color, dash.c_str());
    polyline(chart_.seam_b, seam_color, dash.c_str());
    for (const std::vector<Vertex>* loop : {&chart_.far_loop, &chart_.open_loop}) {
      const std::vector<Vertex>& L = *loop;
      auto color_of = [&](std::size_t e) -> long { // interface index, or -1 for an open edge
        if (loop == &chart_.open_loop) return -1;
        const auto it = interface_of.find(L[e]);
        return it == interface_of.end() ? -1 : long(it->second);
      };
      std::size_t start = 0;
      for (std::size_t e = 0; e + 1 < L.size(); ++e) {
        if (e + 2 == L.size() || color_of(e + 1) != color_of(e)) {
          const long id = color_of(e);
          polyline(std::vector<Vertex>(L.begin() + long(start), L.begin() + long(e) + 2),
                   id < 0 ? open_color : interface_color(std::size_t(id)), "");
          start = e + 1;
        }
      }
    }
    out_ << "</g>\n";
  }

  void curves(const std::vector<std::vector<Vector2d>>& lines, double width_px) {
    for (const auto& line : lines) {
      if (line.size() < 2) continue;
      out_ << "<polyline points=\"";
      for (std::size_t i = 0; i < line.size(); ++i) out_ << (i ? " " : "") << sx(line[i].x()) << "," << sy(line[i].y());
      out_ << "\" fill=\"none\" stroke=\"#111111\" stroke-width=\"" << num(width_px) << "\"/>\n";
    }
  }

  void junctions(const std::set<Vertex>& copies, double radius_px) {
    for (Vertex v : chart_.mesh.vertices()) {
      if (!copies.count(v)) continue;
      out_ << "<circle cx=\"" << sx(v) << "\" cy=\"" << sy(v) << "\" r=\"" << num(radius_px) << "\" fill=\""
           << hex(junction_color) << "\" stroke=\"#ffffff\" stroke-width=\"0.8\"/>\n";
    }
  }

  void caption(const std::string& text) {
    const double centre = p_.x0 + scale_ * (p_.hi.x() - p_.lo.x()) / 2;
    out_ << "<text x=\"" << num(centre) << "\" y=\"" << num(p_.caption_y) << "\" text-anchor=\"middle\" font-size=\""
         << num(font_px) << "\">" << xml_escape(text) << "</text>\n";
  }

private:
  void polyline(const std::vector<Vertex>& path, const Rgb& color, const char* extra) {
    if (path.size() < 2) return;
    out_ << "<polyline points=\"";
    for (std::size_t i = 0; i < path.size(); ++i) out_ << (i ? " " : "") << sx(path[i]) << "," << sy(path[i]);
    out_ << "\" fill=\"none\" stroke=\"" << hex(color) << "\"" << extra << "/>\n";
  }

  std::ostream& out_;
  const AtlasChart& chart_;
  const Placement& p_;
  double scale_;
};

void write_legend(std::ostream& out, const Figure& fig) {
  for (std::size_t i = 0; i < fig.legend.size(); ++i) {
    const LegendEntry& e = fig.legend[i];
    const double lx = fig.legend_at[i].x(), ly = fig.legend_at[i].y();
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
}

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

void write_param_svg(std::ostream& out, const CylinderAtlas& atlas, const ParamSvgOptions& options) {
  options.validate();
  const Figure fig = lay_out(atlas, options);
  const std::vector<std::map<Vertex, std::size_t>> interface_of = interface_edges(atlas);
  const std::vector<std::set<Vertex>> junctions = junction_vertices(atlas);
  write_header(out, fig);
  for (std::size_t c = 0; c < atlas.size(); ++c) {
    ChartDrawing draw(out, atlas.chart(int(c)), fig.place[c], fig.scale);
    out << "<g id=\"cylinder_" << c << "\">\n";
    draw.triangles(towards_white(region_color(int(c)), 0.85), options);
    draw.boundaries(interface_of[c], options);
    if (c < options.curves.size()) draw.curves(options.curves[c], options.curve_px); // the spiral's lines
    if (options.junction_px > 0) draw.junctions(junctions[c], options.junction_px);
    draw.caption(fig.captions[c]);
    out << "</g>\n";
  }
  write_legend(out, fig);
  out << "</svg>\n";
}

void write_param_svg(const fs::path& path, const CylinderAtlas& atlas, const ParamSvgOptions& options) {
  std::ostringstream out;
  write_param_svg(out, atlas, options);
  write_file_atomically(path, out.str(), "SVG file");
}

void write_param_obj(const fs::path& path, const CylinderAtlas& atlas) {
  std::ostringstream out;
  std::size_t faces = 0;
  for (const AtlasChart& c : atlas.charts()) faces += c.mesh.number_of_faces();
  out << "# zipit parameterization: " << atlas.size() << " cut cylinders, " << faces << " faces\n"
      << "# v = 3D position of a cut-mesh vertex, vt = its uv (flattened domain, mesh units)\n";
  std::size_t base = 1; // OBJ indices are 1-based and count over the whole file
  for (std::size_t c = 0; c < atlas.size(); ++c) {
    const Mesh& mesh = atlas.chart(int(c)).mesh;
    const std::vector<Vector2d>& uv = atlas.chart(int(c)).uv;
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

std::vector<std::vector<std::vector<Eigen::Vector2d>>> spiral_polylines(const CylinderAtlas& atlas, const Spiral& s) {
  const std::size_t cylinders = atlas.size();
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
