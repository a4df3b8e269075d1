#include "zipit/decompose/segmentation_view.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include <CGAL/boost/graph/iterator.h>
#include <Eigen/Geometry>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/decompose/detail/svg_text.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {
namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

using detail::hex;
using detail::num;
using detail::quoted;
using detail::scaled;
using detail::text_width;
using detail::xml_escape;
using detail::write_file_atomically;


Vector3d to_eigen(const Point_3& p) { return {p.x(), p.y(), p.z()}; }






constexpr double caption_px = 20, font_px = 13, title_px = 16, pad_px = 12, row_px = 20;

// Orthonormal picture frame: x to the right, y up (flipped to SVG's downward y when drawing),
// depth along the viewing direction. Fitted so the whole mesh is centred in the view's box.
struct Camera {
  Vector3d right, up, forward;
  double scale = 1, x0 = 0, y0 = 0;
  double box_w = 0, box_h = 0;
  double sx(const Vector3d& p) const { return x0 + scale * p.dot(right); }
  double sy(const Vector3d& p) const { return y0 - scale * p.dot(up); }
};

Camera fit_camera(const Mesh& mesh, const SvgView& view) {
  Camera cam;
  cam.forward = view.direction.normalized();
  cam.up = (view.up - view.up.dot(cam.forward) * cam.forward).normalized();
  cam.right = cam.forward.cross(cam.up);
  cam.box_w = view.width_px;
  cam.box_h = view.height_px;
  double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
  for (Vertex v : mesh.vertices()) {
    const Vector3d p = to_eigen(mesh.point(v));
    lo_x = std::min(lo_x, p.dot(cam.right));
    hi_x = std::max(hi_x, p.dot(cam.right));
    lo_y = std::min(lo_y, p.dot(cam.up));
    hi_y = std::max(hi_y, p.dot(cam.up));
  }
  if (lo_x > hi_x) return cam; // no vertices: nothing to draw
  const double w = view.width_px - 2 * view.margin_px, h = view.height_px - 2 * view.margin_px;
  // A flat mesh seen edge-on has zero extent in one direction: fit the other.
  double scale = HUGE_VAL;
  if (hi_x > lo_x) scale = std::min(scale, w / (hi_x - lo_x));
  if (hi_y > lo_y) scale = std::min(scale, h / (hi_y - lo_y));
  cam.scale = std::isfinite(scale) ? scale : 1.0;
  if (view.shrink_box) { // only ever smaller than asked, but wide enough for the caption
    const double caption_w = view.caption.empty() ? 0 : text_width(view.caption, font_px);
    cam.box_w = std::min(view.width_px,
                         std::max(cam.scale * (hi_x - lo_x), caption_w) + 2 * view.margin_px);
    cam.box_h = std::min(view.height_px, cam.scale * (hi_y - lo_y) + 2 * view.margin_px);
  }
  cam.x0 = cam.box_w / 2 - cam.scale * (lo_x + hi_x) / 2;
  cam.y0 = cam.box_h / 2 + cam.scale * (lo_y + hi_y) / 2;
  return cam;
}

void check_mesh_colors(const Mesh& mesh, std::size_t color_count) {
  if (mesh.has_garbage()) {
    throw Error("the mesh has removed elements; call collect_garbage() before drawing it");
  }
  if (color_count != mesh.number_of_faces()) {
    throw Error(std::to_string(color_count) + " face colours for a mesh of " +
                std::to_string(mesh.number_of_faces()) + " faces; give one per face");
  }
}


void check_segmentation(const Mesh& mesh, const FaceLabels& labels) {
  if (mesh.has_garbage()) {
    throw Error("the mesh has removed elements; call collect_garbage() before drawing it");
  }
  if (labels.size() != mesh.number_of_faces()) {
    throw Error(std::to_string(labels.size()) + " labels for a mesh of " +
                std::to_string(mesh.number_of_faces()) +
                " faces; give one label per face, in face order");
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < removed_label) {
      throw Error("face " + std::to_string(i) + ": label " + std::to_string(labels[i]) +
                  " is not allowed; use -1 to remove a face, 0, 1, 2, ... for cylinders");
    }
  }
}

} // namespace

void SvgView::validate() const {
  if (!direction.allFinite() || direction.norm() == 0) throw Error("SvgView: direction must be a non-zero vector");
  if (!up.allFinite() || up.norm() == 0) throw Error("SvgView: up must be a non-zero vector");
  if (up.normalized().cross(direction.normalized()).norm() < 1e-6) {
    throw Error("SvgView: up is parallel to the viewing direction; pick an up across it");
  }
  for (double v : {width_px, height_px}) {
    if (!std::isfinite(v) || v <= 0) throw Error("SvgView: width_px and height_px must be positive");
  }
  if (!std::isfinite(margin_px) || margin_px < 0 || 2 * margin_px >= std::min(width_px, height_px)) {
    throw Error("SvgView: margin_px must be >= 0 and leave room inside the box");
  }
  if (!std::isfinite(stroke_px) || stroke_px < 0) throw Error("SvgView: stroke_px must be >= 0");
  for (double v : {ambient, back_face, outline}) {
    if (!(v >= 0 && v <= 1)) throw Error("SvgView: ambient, back_face and outline must be in [0, 1]");
  }
}

Eigen::Vector2d svg_view_size(const Mesh& mesh, const SvgView& view) {
  view.validate();
  const Camera cam = fit_camera(mesh, view);
  return {cam.box_w, cam.box_h + (view.caption.empty() ? 0 : caption_px)};
}

void write_svg_view(std::ostream& out, const Mesh& mesh, const FaceColors& colors,
                    const SvgView& view, double x_px, double y_px) {
  view.validate();
  check_mesh_colors(mesh, colors.size());
  const Camera cam = fit_camera(mesh, view);

  struct Drawn {
    double depth;
    Face face;
  };
  std::vector<Drawn> order;
  for (Face f : mesh.faces()) {
    if (!colors[f.idx()]) continue;
    Vector3d centroid = Vector3d::Zero();
    int corners = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      centroid += to_eigen(mesh.point(v));
      ++corners;
    }
    order.push_back({(centroid / corners).dot(cam.forward), f});
  }
  // Painter's algorithm: farthest first; ties by face index so the output is deterministic.
  std::sort(order.begin(), order.end(), [](const Drawn& a, const Drawn& b) {
    return a.depth != b.depth ? a.depth > b.depth : a.face < b.face;
  });

  out << "<g transform=\"translate(" << num(x_px) << "," << num(y_px) << ")\" stroke-width=\""
      << num(view.stroke_px) << "\" stroke-linejoin=\"round\">\n";
  std::vector<Vector3d> corners;
  for (const Drawn& d : order) {
    corners.clear();
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(d.face), mesh)) {
      corners.push_back(to_eigen(mesh.point(v)));
    }
    // Newell's normal: right for any planar polygon, and an average for a non-planar one.
    Vector3d n = Vector3d::Zero();
    for (std::size_t i = 0; i < corners.size(); ++i) {
      n += corners[i].cross(corners[(i + 1) % corners.size()]);
    }
    const double cosine = n.norm() > 0 ? -n.normalized().dot(cam.forward) : 0; // > 0: faces the eye
    double light = view.ambient + (1 - view.ambient) * std::abs(cosine);
    if (cosine < 0) light *= view.back_face;
    const Rgb fill = scaled(*colors[d.face.idx()], light);
    out << "<polygon points=\"";
    for (std::size_t i = 0; i < corners.size(); ++i) {
      out << (i ? " " : "") << num(cam.sx(corners[i])) << "," << num(cam.sy(corners[i]));
    }
    out << "\" fill=\"" << hex(fill) << "\"";
    if (view.stroke_px > 0) out << " stroke=\"" << hex(scaled(fill, view.outline)) << "\"";
    out << "/>\n";
  }
  if (!view.caption.empty()) {
    out << "<text x=\"" << num(cam.box_w / 2) << "\" y=\"" << num(cam.box_h + 14)
        << "\" text-anchor=\"middle\" font-size=\"" << num(font_px) << "\">"
        << xml_escape(view.caption) << "</text>\n";
  }
  out << "</g>\n";
}

void write_svg_figure(std::ostream& out, const Mesh& mesh, const FaceColors& colors,
                      const SvgFigure& figure) {
  if (figure.views.empty()) throw Error("SvgFigure: needs at least one view");
  for (const SvgView& view : figure.views) view.validate();
  check_mesh_colors(mesh, colors.size());

  const double top = pad_px + (figure.title.empty() ? 0 : title_px + 14);
  double views_w = 0, views_h = 0;
  std::vector<Eigen::Vector2d> sizes;
  for (const SvgView& view : figure.views) {
    sizes.push_back(svg_view_size(mesh, view));
    views_w += sizes.back().x() + (views_w > 0 ? pad_px : 0);
    views_h = std::max(views_h, sizes.back().y());
  }
  double legend_w = 0;
  for (const SvgLegendEntry& e : figure.legend) {
    legend_w = std::max(legend_w, 22 + text_width(e.text, font_px));
  }
  const double legend_h = row_px * double(figure.legend.size());
  double width = pad_px + views_w + (legend_w > 0 ? 2 * pad_px + legend_w : 0) + pad_px;
  if (!figure.title.empty()) width = std::max(width, 2 * pad_px + text_width(figure.title, title_px));
  const double height = top + std::max(views_h, legend_h) + pad_px;

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
      << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"" << num(width) << "\" height=\"" << num(height) << "\" fill=\"#ffffff\"/>\n";
  if (!figure.title.empty()) {
    out << "<text x=\"" << num(pad_px) << "\" y=\"" << num(pad_px + title_px) << "\" font-size=\""
        << num(title_px) << "\" font-weight=\"bold\">" << xml_escape(figure.title) << "</text>\n";
  }
  double x = pad_px;
  for (std::size_t i = 0; i < figure.views.size(); ++i) {
    write_svg_view(out, mesh, colors, figure.views[i], x, top);
    x += sizes[i].x() + pad_px;
  }
  const double legend_x = x + pad_px;
  for (std::size_t i = 0; i < figure.legend.size(); ++i) {
    const double y = top + row_px * double(i);
    out << "<rect x=\"" << num(legend_x) << "\" y=\"" << num(y + 3) << "\" width=\"14\" height=\"14\" fill=\""
        << hex(figure.legend[i].color) << "\" stroke=\"#404040\" stroke-width=\"0.5\"/>\n"
        << "<text x=\"" << num(legend_x + 22) << "\" y=\"" << num(y + 15) << "\" font-size=\""
        << num(font_px) << "\">" << xml_escape(figure.legend[i].text) << "</text>\n";
  }
  out << "</svg>\n";
}

void write_svg_figure(const fs::path& path, const Mesh& mesh, const FaceColors& colors,
                      const SvgFigure& figure) {
  std::ostringstream out;
  write_svg_figure(out, mesh, colors, figure);
  write_file_atomically(path, out.str(), "SVG file");
}

Rgb region_color(int label) {
  if (label < 0) return {200, 200, 200};
  // Tableau 10 without its grey (kept for removed faces), plus a dark indigo.
  static const std::array<Rgb, 10> palette{{{31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                                            {214, 39, 40}, {148, 103, 189}, {140, 86, 75},
                                            {227, 119, 194}, {188, 189, 34}, {23, 190, 207},
                                            {57, 59, 121}}};
  if (label < int(palette.size())) return palette[std::size_t(label)];
  // Beyond the palette: hues a golden angle apart, alternating brightness, so neighbouring
  // labels stay distinct.
  const double hue = std::fmod(double(label) * 137.50776405, 360.0) / 60.0;
  const double s = 0.7, v = label % 2 ? 0.62 : 0.9;
  const double c = v * s, xx = c * (1 - std::abs(std::fmod(hue, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (int(hue) % 6) {
  case 0: r = c, g = xx; break;
  case 1: r = xx, g = c; break;
  case 2: g = c, b = xx; break;
  case 3: g = xx, b = c; break;
  case 4: r = xx, b = c; break;
  default: r = c, b = xx; break;
  }
  auto byte = [&](double u) { return static_cast<unsigned char>(std::lround(255 * (u + m))); };
  return {byte(r), byte(g), byte(b)};
}

void SegmentationViewOptions::validate() const {
  if (!std::isfinite(view_size_px) || view_size_px < 32) {
    throw Error("SegmentationViewOptions: view_size_px must be at least 32");
  }
}

void write_segmentation_svg(const fs::path& path, const Mesh& mesh, const FaceLabels& labels,
                            const SegmentationViewOptions& options) {
  options.validate();
  check_segmentation(mesh, labels);

  std::map<int, std::size_t> counts; // ordered: the legend lists regions by number
  for (int l : labels) ++counts[l];
  FaceColors colors(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] >= 0 || options.draw_removed) colors[i] = region_color(labels[i]);
  }

  // Look along the shortest bounding-box axis, where the mesh is flattest and shows most.
  Vector3d lo = Vector3d::Constant(HUGE_VAL), hi = Vector3d::Constant(-HUGE_VAL);
  for (Vertex v : mesh.vertices()) {
    lo = lo.cwiseMin(to_eigen(mesh.point(v)));
    hi = hi.cwiseMax(to_eigen(mesh.point(v)));
  }
  Eigen::Index axis = 0;
  (hi - lo).minCoeff(&axis);
  const char* axis_name[] = {"x", "y", "z"};
  const Vector3d a = Vector3d::Unit(axis);
  const Vector3d up = axis == 1 ? Vector3d::UnitZ() : Vector3d::UnitY();

  SvgFigure figure;
  for (int side : {-1, 1}) {
    SvgView view;
    view.direction = side * a;
    view.up = up;
    view.width_px = view.height_px = options.view_size_px;
    view.caption = std::string(side < 0 ? "front, looking along -" : "back, looking along +") +
                   axis_name[axis];
    figure.views.push_back(view);
  }
  const std::size_t regions = counts.size() - counts.count(removed_label);
  figure.title = !options.title.empty()
                     ? options.title
                     : "segmentation: " + std::to_string(regions) + " regions, " +
                           std::to_string(labels.size()) + " faces";
  for (const auto& [label, count] : counts) {
    if (label == removed_label) continue;
    figure.legend.push_back({region_color(label), "region " + std::to_string(label) + ": " +
                                                      std::to_string(count) + " faces"});
  }
  if (counts.count(removed_label)) {
    figure.legend.push_back({region_color(removed_label),
                             "removed (-1): " + std::to_string(counts[removed_label]) + " faces" +
                                 (options.draw_removed ? "" : ", not drawn")});
  }
  write_svg_figure(path, mesh, colors, figure);
}

void write_segmentation_ply(const fs::path& path, const Mesh& mesh, const FaceLabels& labels) {
  check_segmentation(mesh, labels);
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(9); // float precision: enough to view, compact
  out << "ply\nformat ascii 1.0\n"
      << "comment zipit segmentation: face colour = region; light grey = removed (label -1)\n"
      << "element vertex " << mesh.number_of_vertices() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "element face " << mesh.number_of_faces() << "\n"
      << "property list uchar int vertex_indices\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (Vertex v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    out << float(p.x()) << " " << float(p.y()) << " " << float(p.z()) << "\n";
  }
  for (Face f : mesh.faces()) {
    out << mesh.degree(f);
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) out << " " << v.idx();
    const Rgb c = region_color(labels[f.idx()]);
    out << " " << int(c.r) << " " << int(c.g) << " " << int(c.b) << "\n";
  }
  write_file_atomically(path, out.str(), "PLY file");
}

} // namespace zipit
