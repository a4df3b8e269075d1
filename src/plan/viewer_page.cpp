#include "zipit/plan/viewer_page.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <ostream>
#include <sstream>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/mesh/simplify.hpp"

namespace zipit {
namespace detail {
const char* viewer_template_text(); // generated from src/plan/viewer/viewer.html
}

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// The template's data slot, replaced by the JSON.
constexpr const char* data_slot = "/*ZIPIT_DATA*/null";

// Fixed decimals, locale-independent, never "-0": the same input gives the same bytes.
std::string fixed(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0) r = 0;
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, r, std::chars_format::fixed, decimals);
  std::string s(buf, res.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

// A JSON string; '<' is escaped too so no text can close the page's <script> element.
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += char(c);
    else if (c == '<') out += "\\u003c";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(c));
      out += buf;
    } else out += char(c);
  }
  return out + "\"";
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* const table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i], b = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                        c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t n = (a << 16) | (b << 8) | c;
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

void put_u32(std::vector<unsigned char>& bytes, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<unsigned char>((v >> (8 * k)) & 0xff));
}

// Little-endian Float32 (what a browser's Float32Array reads on every common machine).
std::string float32s(const std::vector<double>& values) {
  std::vector<unsigned char> bytes;
  bytes.reserve(values.size() * 4);
  for (double v : values) {
    // A double beyond float's range has no float (the conversion would be undefined).
    if (!(std::abs(v) <= double(std::numeric_limits<float>::max()))) {
      throw Error("viewer page: a value (" + std::to_string(v) + ") is not finite or too large for the page");
    }
    const float f = static_cast<float>(v);
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    put_u32(bytes, bits);
  }
  return json_string(base64(bytes));
}

std::string uint32s(const std::vector<std::uint32_t>& values) {
  std::vector<unsigned char> bytes;
  bytes.reserve(values.size() * 4);
  for (std::uint32_t v : values) put_u32(bytes, v);
  return json_string(base64(bytes));
}

void check_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw Error(std::string("viewer page: ") + what + " has a non-finite coordinate");
}

std::vector<double> flat_rows(const Eigen::MatrixXd& M, const char* what) {
  std::vector<double> out;
  out.reserve(std::size_t(M.size()));
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) check_finite(M(i, j), what), out.push_back(M(i, j));
  }
  return out;
}

std::vector<std::uint32_t> flat_indices(const Eigen::MatrixXi& F, Eigen::Index vertices, const char* what) {
  if (F.size() > 0 && F.cols() != 3) throw Error(std::string("viewer page: ") + what + " must be n by 3");
  std::vector<std::uint32_t> out;
  out.reserve(std::size_t(F.size()));
  for (Eigen::Index i = 0; i < F.rows(); ++i) {
    for (int j = 0; j < 3; ++j) {
      if (F(i, j) < 0 || F(i, j) >= vertices) {
        throw Error(std::string("viewer page: ") + what + " row " + std::to_string(i) + " has index " +
                    std::to_string(F(i, j)) + " outside the " + std::to_string(vertices) + " vertices");
      }
      out.push_back(std::uint32_t(F(i, j)));
    }
  }
  return out;
}

std::string points2(const std::vector<Vector2d>& points, const char* what) {
  std::string out = "[";
  for (std::size_t i = 0; i < points.size(); ++i) {
    check_finite(points[i].x(), what), check_finite(points[i].y(), what);
    out += (i ? "," : "") + fixed(points[i].x(), 2) + "," + fixed(points[i].y(), 2);
  }
  return out + "]";
}

std::string polylines3(const std::vector<std::vector<Vector3d>>& lines, const char* what) {
  std::string out = "[";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::vector<double> flat;
    for (const Vector3d& p : lines[k]) {
      for (int j = 0; j < 3; ++j) check_finite(p[j], what), flat.push_back(p[j]);
    }
    out += (k ? "," : "") + float32s(flat);
  }
  return out + "]";
}

std::string spans(const std::vector<ZipperSpan>& list) {
  std::string out = "[";
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ZipperSpan& s = list[i];
    out += std::string(i ? "," : "") + "[" + fixed(s.from_mm, 1) + "," + fixed(s.to_mm, 1) + "," +
           std::to_string(s.first_marker) + "," + std::to_string(s.last_marker) + "]";
  }
  return out + "]";
}

std::string sheet_json(const PlanSheet& sheet) {
  validate(sheet);
  auto paths = [](const std::vector<PlanPath>& list) {
    std::string out = "[";
    for (std::size_t i = 0; i < list.size(); ++i) {
      out += std::string(i ? "," : "") + "{\"closed\":" + (list[i].closed ? "true" : "false") +
             ",\"p\":" + points2(list[i].points, "a sheet path") + "}";
    }
    return out + "]";
  };
  std::string labels = "[";
  for (std::size_t i = 0; i < sheet.labels.size(); ++i) {
    const PlanText& t = sheet.labels[i];
    labels += std::string(i ? "," : "") + "[" + fixed(t.position.x(), 2) + "," + fixed(t.position.y(), 2) + "," +
              fixed(t.height_mm, 2) + "," + fixed(t.angle_deg, 2) + "," + json_string(t.text) + "]";
  }
  labels += "]";
  return "{\"w\":" + fixed(sheet.width_mm, 2) + ",\"h\":" + fixed(sheet.height_mm, 2) + ",\"cut\":" + paths(sheet.cut) +
         ",\"marks\":" + paths(sheet.marks) + ",\"labels\":" + labels + "}";
}

// The page's data: see the template's readData() for how it is read back.
std::string data_json(const ViewerInput& in) {
  if (in.V.size() > 0 && in.V.cols() != 3) throw Error("viewer page: V must be n by 3");
  if (in.ghost_V.size() > 0 && in.ghost_V.cols() != 3) throw Error("viewer page: ghost_V must be n by 3");
  const Eigen::Index faces = in.F.rows();
  if (in.zip_at.size() != faces) throw Error("viewer page: zip_at needs one value per face");
  if (in.face_piece.size() != faces) throw Error("viewer page: face_piece needs one value per face");
  if (in.curve.size() != in.curve_arc.size()) throw Error("viewer page: curve and curve_arc differ in length");
  std::vector<double> zip(static_cast<std::size_t>(faces));
  std::vector<std::uint32_t> piece(static_cast<std::size_t>(faces));
  for (Eigen::Index f = 0; f < faces; ++f) {
    check_finite(in.zip_at[f], "zip_at");
    zip[std::size_t(f)] = in.zip_at[f];
    if (in.face_piece[f] < 0 || std::size_t(in.face_piece[f]) >= in.pieces.size()) {
      throw Error("viewer page: face " + std::to_string(f) + " is in piece " + std::to_string(in.face_piece[f]) +
                  ", not one of the " + std::to_string(in.pieces.size()) + " pieces");
    }
    piece[std::size_t(f)] = std::uint32_t(in.face_piece[f]);
  }
  std::vector<double> curve;
  for (std::size_t i = 0; i < in.curve.size(); ++i) {
    for (int j = 0; j < 3; ++j) check_finite(in.curve[i][j], "the curve"), curve.push_back(in.curve[i][j]);
    check_finite(in.curve_arc[i], "the curve's arc length");
  }
  check_finite(in.zipper_length, "zipper_length");
  check_finite(in.marker_spacing, "marker_spacing");
  for (int j = 0; j < 3; ++j) check_finite(in.up[j], "up");

  std::ostringstream o;
  o << "{\"version\":1,\"title\":" << json_string(in.title) << ",\"zipper_length\":" << fixed(in.zipper_length, 2)
    << ",\"marker_spacing\":" << fixed(in.marker_spacing, 3) << ",\"up\":[" << fixed(in.up.x(), 6) << ","
    << fixed(in.up.y(), 6) << "," << fixed(in.up.z(), 6) << "]"
    << ",\"ribbon\":{\"vertices\":" << in.V.rows() << ",\"V\":" << float32s(flat_rows(in.V, "V"))
    << ",\"F\":" << uint32s(flat_indices(in.F, in.V.rows(), "F")) << ",\"zip_at\":" << float32s(zip)
    << ",\"piece\":" << uint32s(piece) << "}"
    << ",\"ghost\":{\"V\":" << float32s(flat_rows(in.ghost_V, "ghost_V"))
    << ",\"F\":" << uint32s(flat_indices(in.ghost_F, in.ghost_V.rows(), "ghost_F")) << "}"
    << ",\"curve\":" << float32s(curve) << ",\"curve_arc\":" << float32s(in.curve_arc)
    << ",\"holes\":" << polylines3(in.holes, "a hole") << ",\"handle_cuts\":" << polylines3(in.handle_cuts, "a handle cut")
    << ",\"sheets\":[";
  for (std::size_t k = 0; k < in.sheets.size(); ++k) o << (k ? "," : "") << sheet_json(in.sheets[k]);
  o << "],\"pieces\":[";
  for (std::size_t i = 0; i < in.pieces.size(); ++i) {
    const ViewerPiece& p = in.pieces[i];
    if (p.sheet < 0 || std::size_t(p.sheet) >= in.sheets.size()) {
      throw Error("viewer page: piece " + std::to_string(i + 1) + " is on sheet " + std::to_string(p.sheet + 1) +
                  " of " + std::to_string(in.sheets.size()));
    }
    o << (i ? "," : "") << "{\"sheet\":" << p.sheet << ",\"outline\":" << points2(p.outline, "a piece outline")
      << ",\"left\":" << spans(p.left) << ",\"right\":" << spans(p.right) << "}";
  }
  o << "]}";
  return o.str();
}

Vector3d surface_point(const Mesh& mesh, Vertex v) {
  const Point_3& p = mesh.point(v);
  return {p.x(), p.y(), p.z()};
}

} // namespace

const std::string& viewer_template() {
  static const std::string text = detail::viewer_template_text();
  return text;
}

ViewerInput viewer_input(const Ribbon& ribbon, const Layout& layout, const CutPlan& plan) {
  ViewerInput in;
  const Mesh& m = ribbon.mesh();
  in.V = ribbon.V();
  in.F = ribbon.F();
  in.zipper_length = plan.zipper_length > 0 ? plan.zipper_length : zipper_length(ribbon);
  in.marker_spacing = plan.marker_spacing > 0 ? plan.marker_spacing : 50;
  in.sheets = plan.sheets;

  in.zip_at = Eigen::VectorXd::Zero(Eigen::Index(m.number_of_faces()));
  for (Face f : m.faces()) {
    double s = std::numeric_limits<double>::infinity();
    for (Vertex v : ribbon.corners(f)) {
      if (ribbon.side(v) != RibbonSide::open) s = std::min(s, ribbon.arc_length(v));
    }
    in.zip_at[Eigen::Index(f.idx())] = std::isfinite(s) ? s : 0;
  }

  in.face_piece = Eigen::VectorXi::Zero(Eigen::Index(m.number_of_faces()));
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    const FlatPiece& p = layout.pieces[i];
    for (Face f : p.mesh().faces()) in.face_piece[Eigen::Index(p.ribbon_face(f).idx())] = int(i);
  }

  const SewingGuide guide = make_sewing_guide(ribbon, layout, in.marker_spacing);
  in.pieces.resize(layout.pieces.size());
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    const FlatPiece& p = layout.pieces[i];
    in.pieces[i].sheet = p.sheet;
    for (Halfedge h : p.outline()) in.pieces[i].outline.push_back(p.position(p.mesh().source(h)));
  }
  for (const SewingStep& s : guide.steps) {
    ViewerPiece& p = in.pieces.at(std::size_t(s.piece - 1));
    p.left = s.left;
    p.right = s.right;
  }

  // The curve: the left copies of the zipper, in arc length order. The holes: runs of the
  // boundary cycle (vertex i to i + 1) between two open-boundary vertices.
  std::vector<Vertex> left;
  for (Vertex v : m.vertices()) {
    if (ribbon.side(v) == RibbonSide::left) left.push_back(v);
  }
  std::stable_sort(left.begin(), left.end(),
                   [&](Vertex a, Vertex b) { return ribbon.arc_length(a) < ribbon.arc_length(b); });
  for (Vertex v : left) in.curve.push_back(ribbon.position(v)), in.curve_arc.push_back(ribbon.arc_length(v));

  const std::size_t n = m.number_of_vertices();
  std::vector<Vector3d> run;
  auto flush = [&] {
    if (run.size() >= 2) in.holes.push_back(run);
    run.clear();
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vertex a(static_cast<Mesh::size_type>(i)), b(static_cast<Mesh::size_type>((i + 1) % n));
    if (ribbon.side(a) == RibbonSide::open && ribbon.side(b) == RibbonSide::open) {
      if (run.empty()) run.push_back(ribbon.position(a));
      run.push_back(ribbon.position(b));
    } else {
      flush();
    }
  }
  flush();
  return in;
}

void set_viewer_ghost(ViewerInput& input, const Mesh& surface, std::size_t max_faces) {
  Mesh ghost = surface;
  if (ghost.number_of_faces() > max_faces) {
    try {
      simplify_mesh(ghost, max_faces);
    } catch (const Error&) {
      ghost = surface; // the ghost is only a backdrop: drawn at full detail if it cannot be collapsed
    }
  }
  if (ghost.has_garbage()) ghost.collect_garbage();
  input.ghost_V.resize(Eigen::Index(ghost.number_of_vertices()), 3);
  for (Vertex v : ghost.vertices()) {
    const Point_3& p = ghost.point(v);
    input.ghost_V.row(Eigen::Index(v.idx())) << p.x(), p.y(), p.z();
  }
  input.ghost_F.resize(Eigen::Index(ghost.number_of_faces()), 3);
  Eigen::Index row = 0;
  for (Face f : ghost.faces()) {
    int j = 0;
    for (Vertex v : ghost.vertices_around_face(ghost.halfedge(f))) {
      if (j < 3) input.ghost_F(row, j) = int(v.idx());
      ++j;
    }
    if (j == 3) ++row; // zipit meshes are triangles; anything else is skipped
  }
  input.ghost_F.conservativeResize(row, 3);
}

void set_viewer_holes(ViewerInput& input, const Mesh& surface, const std::vector<int>& face_cylinder,
                      const std::vector<std::vector<Eigen::Vector3d>>& handle_cuts) {
  auto kept = [&](Face f) {
    if (f == Mesh::null_face()) return false;
    return face_cylinder.empty() || (f.idx() < face_cylinder.size() && face_cylinder[f.idx()] >= 0);
  };
  std::set<std::array<double, 3>> on_cut;
  for (const auto& cut : handle_cuts) {
    for (const Vector3d& p : cut) on_cut.insert({p.x(), p.y(), p.z()});
  }
  auto cut_point = [&](Vertex v) {
    const Point_3& p = surface.point(v);
    return on_cut.count({p.x(), p.y(), p.z()}) > 0;
  };
  // The border halfedges (kept face on their left), by source vertex, then chained.
  std::multimap<Vertex, Halfedge> from;
  for (Halfedge h : surface.halfedges()) {
    if (!kept(surface.face(h)) || kept(surface.face(surface.opposite(h)))) continue;
    if (cut_point(surface.source(h)) && cut_point(surface.target(h))) continue;
    from.emplace(surface.source(h), h);
  }
  input.holes.clear();
  while (!from.empty()) {
    Halfedge h = from.begin()->second;
    from.erase(from.begin());
    std::vector<Vector3d> loop{surface_point(surface, surface.source(h))};
    for (;;) {
      const Vertex t = surface.target(h);
      loop.push_back(surface_point(surface, t));
      const auto next = from.find(t);
      if (next == from.end()) break;
      h = next->second;
      from.erase(next);
    }
    if (loop.size() >= 3) input.holes.push_back(std::move(loop));
  }
}

void write_viewer_html(std::ostream& out, const ViewerInput& input) {
  const std::string data = data_json(input);
  const std::string& page = viewer_template();
  const std::size_t slot = page.find(data_slot);
  if (slot == std::string::npos) throw std::logic_error("viewer page: the template has no data slot");
  out.write(page.data(), std::streamsize(slot));
  out << data;
  out << page.substr(slot + std::strlen(data_slot));
}

void write_viewer_html(const std::filesystem::path& path, const ViewerInput& input) {
  std::ostringstream text;
  write_viewer_html(text, input);
  detail::write_file_atomically(path, text.str(), "viewer page");
}

} // namespace zipit
