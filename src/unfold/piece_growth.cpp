// Growing the flat pieces: the ribbon's triangles laid out one by one along its dual tree.
//
// Why the piece count is the fewest: cuts are made at rulings on the spine (the dual tree's
// longest path), and with branches laid out before the spine goes on, a piece is the run of
// triangles between two spine cuts. Whether a run can be one piece (no self-overlap, fits the
// bed in some rotation) is monotone: every sub-run of a run that fits also fits, being a subset
// of its triangles laid out the same way. For such a property, growing each piece as far as it
// goes (greedy longest-fit) gives the fewest pieces: by induction, the greedy's k-th cut lies
// at least as far along as the k-th cut of any valid cutting, so no cutting ends with fewer.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>

#include <CGAL/convex_hull_2.h>
#include <Eigen/Geometry>

#include "zipit/mesh/error.hpp"
#include "zipit/ribbon/detail/disk_mesh.hpp"
#include "zipit/unfold/bed_fit.hpp"
#include "zipit/unfold/detail/sliver_thickness.hpp"
#include "zipit/unfold/detail/nesting.hpp"

namespace zipit::detail {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr int kAngles = 90; // the quick bed test tries every 2 degrees before the exact one

using Corners = std::array<Eigen::Vector2d, 3>;

// The third corner of a triangle laid out on the left of the directed edge p -> q.
Eigen::Vector2d apex(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double dp, double dq) {
  const Eigen::Vector2d e = q - p;
  const double len = e.norm();
  // A zero-length edge (two ribbon vertices on one point, as a winding that ends on a loop can
  // give) leaves the direction free: any point dp from p is exact, and the triangle is degenerate.
  if (!(len > 1e-12 * std::max({1.0, dp, dq}))) return p + Eigen::Vector2d(dp, 0);
  const Eigen::Vector2d u = e / len, n(-u.y(), u.x());
  const double along = (dp * dp - dq * dq + len * len) / (2 * len);
  const double across = std::sqrt(std::max(0.0, dp * dp - along * along));
  return p + along * u + across * n;
}

// The quick bed test: extents of a point set in kAngles turned frames. A fit here is a fit;
// no fit here still needs the exact test (bed_fit_rotation).
struct Extents {
  std::array<double, kAngles> lo_u, hi_u, lo_v, hi_v, c, s;
  Extents() {
    for (int k = 0; k < kAngles; ++k) c[std::size_t(k)] = std::cos(pi * k / kAngles), s[std::size_t(k)] = std::sin(pi * k / kAngles);
    clear();
  }
  void clear() {
    lo_u.fill(1e300), lo_v.fill(1e300);
    hi_u.fill(-1e300), hi_v.fill(-1e300);
  }
  void add(const Eigen::Vector2d& p) {
    for (std::size_t i = 0; i < std::size_t(kAngles); ++i) {
      const double u = c[i] * p.x() + s[i] * p.y(), v = -s[i] * p.x() + c[i] * p.y();
      lo_u[i] = std::min(lo_u[i], u), hi_u[i] = std::max(hi_u[i], u);
      lo_v[i] = std::min(lo_v[i], v), hi_v[i] = std::max(hi_v[i], v);
    }
  }
  bool fits_with(const Eigen::Vector2d& p, double w, double h) const {
    for (std::size_t i = 0; i < std::size_t(kAngles); ++i) {
      const double u = c[i] * p.x() + s[i] * p.y(), v = -s[i] * p.x() + c[i] * p.y();
      const double du = std::max(hi_u[i], u) - std::min(lo_u[i], u);
      const double dv = std::max(hi_v[i], v) - std::min(lo_v[i], v);
      if (du <= w && dv <= h) return true;
    }
    return false;
  }
};

// The triangles placed in a piece, bucketed by a square grid of their bounding boxes: the
// overlap test only looks at triangles near the new one.
class TriangleGrid {
public:
  explicit TriangleGrid(double cell) : cell_(cell) {}
  void insert(const Corners& c, Face f) {
    for_cells(c, 0, [&](std::uint64_t key) { cells_[key].push_back(f); });
  }
  // Whether `hit` holds for some triangle in a cell the box of `c`, grown by `margin`, touches.
  template <class Hit> bool any_near(const Corners& c, double margin, Hit&& hit) const {
    bool found = false;
    for_cells(c, margin, [&](std::uint64_t key) {
      if (found) return;
      const auto it = cells_.find(key);
      if (it == cells_.end()) return;
      for (Face o : it->second) {
        if (hit(o)) {
          found = true;
          return;
        }
      }
    });
    return found;
  }

private:
  template <class Visit> void for_cells(const Corners& c, double margin, Visit&& visit) const {
    const Eigen::Vector2d pad = Eigen::Vector2d::Constant(margin);
    const Eigen::Vector2d lo = c[0].cwiseMin(c[1]).cwiseMin(c[2]) - pad, hi = c[0].cwiseMax(c[1]).cwiseMax(c[2]) + pad;
    for (long x = long(std::floor(lo.x() / cell_)); x <= long(std::floor(hi.x() / cell_)); ++x)
      for (long y = long(std::floor(lo.y() / cell_)); y <= long(std::floor(hi.y() / cell_)); ++y)
        visit(std::uint64_t(std::uint32_t(x)) << 32 | std::uint32_t(y));
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Face>> cells_;
};

std::vector<Eigen::Vector2d> hull_points(std::vector<Eigen::Vector2d> points) {
  std::vector<Point_2> in, out;
  for (const auto& p : points) in.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  points.clear();
  for (const Point_2& p : out) points.emplace_back(p.x(), p.y());
  return points;
}

// The distance between a point and a segment, and the closest point's parameter on it.
std::pair<double, double> point_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
  const Eigen::Vector2d e = r - q;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - q).dot(e) / len2, 0.0, 1.0) : 0.0;
  return {(q + t * e - p).norm(), t};
}

// Pieces shorter than this along the zipper are slivers: two mean ruling lengths.
double sliver_length(const Ribbon& ribbon) {
  double sum = 0;
  std::size_t n = 0;
  for (Edge e : ribbon.mesh().edges()) {
    if (!ribbon.is_ruling(e)) continue;
    sum += (ribbon.position(ribbon.mesh().vertex(e, 0)) - ribbon.position(ribbon.mesh().vertex(e, 1))).norm();
    ++n;
  }
  return n ? 2 * sum / double(n) : 0;
}

// Whether the border edge from a to b carries the zipper: both ends on one side of the curve.
bool zipper_edge(const Ribbon& ribbon, Vertex a, Vertex b) {
  const RibbonSide sa = ribbon.side(a);
  return sa != RibbonSide::open && sa == ribbon.side(b);
}

// One greedy pass (see grow_greedy). A piece starts at a root triangle and grows depth first
// over the opposite halfedges of its triangles, the spine's next triangle last; a triangle that
// does not fit ends the piece at the last spine ruling behind it, whose far side is given back
// and becomes the next piece's root.
class PieceGrowth {
public:
  PieceGrowth(const Ribbon& ribbon, const GrowthPlan& plan);
  Growth run();

private:
  // A piece's first triangle: `entry` is its halfedge on the cut edge it shares with `parent`
  // (no parent: the ribbon's first triangle).
  struct Root {
    Face face, parent;
    Halfedge entry;
  };
  // A triangle to lay out next to its parent: `entry` is its halfedge on the edge they share.
  struct Step {
    Face face, parent;
    Halfedge entry;
  };
  // A laid out triangle, with the piece's vertex and stack sizes before it, for a roll-back.
  struct Node {
    Face face, parent;
    Halfedge entry;
    std::size_t vertices_before, stack_before;
  };

  int piece_of(Face f) const { return f == Face() ? -1 : piece_of_[f.idx()]; }
  bool on_spine(Face f) const { return f != Face() && spine_at_[f.idx()] >= 0; }
  int local(Vertex v) const { return local_stamp_[v.idx()] == piece_ ? local_of_[v.idx()] : -1; }
  double length(Vertex a, Vertex b) const { return (p3_[a.idx()] - p3_[b.idx()]).norm(); }
  Corners corners_of(Face f) const;
  void place(Vertex v, const Eigen::Vector2d& p);

  void grow_piece(const Root& root);
  void lay_out_root(const Root& root);
  void push_children(Face f, Face parent);
  bool fits_bed(const Eigen::Vector2d& p);
  bool overlaps(const Corners& tri, const Step& step, bool with_clearance) const;
  // Whether the piece carries two widths of zipper on a side: no longer a sliver.
  bool long_enough() const { return std::max(zipper_[0], zipper_[1]) >= two_widths_; }
  void count_zipper(Face f);
  // The closest points of two triangles on the piece's outline, and their places along the border.
  struct Gap {
    double distance = std::numeric_limits<double>::infinity();
    double at_a = 0, at_b = 0;
    Eigen::Vector2d midpoint = Eigen::Vector2d::Zero(); // between the two closest points
  };
  bool inside_piece(const Eigen::Vector2d& p, const Corners& adding) const;
  bool border_position(Vertex a, Vertex b, double t, Face adding, double& at) const;
  Gap gap(Face adding, const std::array<Vertex, 3>& va, const Corners& ca, const std::array<Vertex, 3>& vb, const Corners& cb) const;
  double border_distance(double x, double y) const;
  bool near_tip(double at) const;
  void add(const Step& step, Vertex w, const Eigen::Vector2d& pw, const Corners& tri);
  void cut(const Step& step);
  void give_back(Face face, Face parent, Halfedge entry);
  void roll_back(std::size_t node);
  PieceDraft settle() const;

  const Ribbon& ribbon_;
  const Mesh& mesh_;
  const GrowthPlan& plan_;
  const double W_, H_; // the bed less its margins
  std::vector<Eigen::Vector3d> p3_;
  double cell_ = 0;
  // Two triangles of a piece closer than the clearance are a near-overlap unless their closest
  // points lie at most this far apart along the ribbon's border (which holds every vertex).
  double neighbourhood_ = 0;
  std::vector<double> border_at_; // per vertex its arc length along the border loop
  double border_length_ = 0;
  // Where the zipper meets the open boundary (its ends, its Fermat turns), along the border:
  // the ribbon tapers to a point there by design, and within two_widths_ of such a point on both
  // sides a small gap is the taper, not a fold (as the plan's check: two ribbon widths, the
  // mean ruling length; also the zipper a piece needs before a near-overlap is cut).
  std::vector<double> tips_;
  double two_widths_ = 0;
  std::array<double, 2> zipper_{0, 0}; // zipper edges' length in the piece, left and right
  std::vector<int> piece_of_, spine_at_, local_of_, local_stamp_;
  std::vector<std::size_t> node_of_; // per face its index in order_, while in the current piece
  std::vector<Root> roots_;
  Growth out_;

  // The piece being grown.
  int piece_ = -1;
  Face root_face_;
  std::vector<Vertex> verts_;
  std::vector<Eigen::Vector2d> pos_;
  std::vector<Eigen::Vector2d> hull_; // a point set with the piece's convex hull
  std::size_t hull_upto_ = 0;         // pos_[hull_upto_..] are not in hull_ yet
  TriangleGrid grid_{1};
  Extents ext_;
  std::vector<Node> order_;
  std::vector<Step> stack_;
};

PieceGrowth::PieceGrowth(const Ribbon& ribbon, const GrowthPlan& plan)
    : ribbon_(ribbon), mesh_(ribbon.mesh()), plan_(plan), W_(plan.width), H_(plan.height) {
  for (Vertex v : mesh_.vertices()) p3_.push_back(ribbon.position(v));
  // Grid cells about two mean edges wide.
  double sum = 0;
  for (Face f : mesh_.faces()) {
    const auto c = ribbon.corners(f);
    sum += length(c[0], c[1]) + length(c[1], c[2]) + length(c[2], c[0]);
  }
  cell_ = std::max(1e-9, 2 * sum / (3.0 * double(mesh_.number_of_faces())));
  neighbourhood_ = 5 * plan.clearance;
  border_at_.assign(mesh_.number_of_vertices(), std::numeric_limits<double>::quiet_NaN());
  if (plan.clearance > 0) {
    for (Halfedge start : mesh_.halfedges()) {
      if (!mesh_.is_border(start)) continue;
      if (!std::isnan(border_at_[mesh_.target(start).idx()])) continue;
      Halfedge h = start;
      auto zipper = [&](Halfedge g) { return zipper_edge(ribbon, mesh_.source(g), mesh_.target(g)); };
      do { // one loop (a disk has one)
        border_at_[mesh_.target(h).idx()] = border_length_;
        if (zipper(h) != zipper(mesh_.next(h))) tips_.push_back(border_length_);
        border_length_ += length(mesh_.target(h), mesh_.target(mesh_.next(h)));
        h = mesh_.next(h);
      } while (h != start);
      break;
    }
    two_widths_ = sliver_length(ribbon);
  }
  piece_of_.assign(mesh_.number_of_faces(), -1);
  spine_at_.assign(mesh_.number_of_faces(), -1);
  for (std::size_t t = 0; t < plan.spine.size(); ++t) spine_at_[plan.spine[t].idx()] = int(t);
  node_of_.assign(mesh_.number_of_faces(), 0);
  local_of_.assign(mesh_.number_of_vertices(), -1);
  local_stamp_.assign(mesh_.number_of_vertices(), -1);
}

Growth PieceGrowth::run() {
  const Face first = plan_.spine.empty() ? *mesh_.faces().begin() : plan_.spine.front();
  roots_.push_back({first, Face(), first_halfedge(mesh_, first)});
  auto grow_all = [&] {
    while (!roots_.empty()) {
      const Root root = roots_.back();
      roots_.pop_back();
      if (piece_of(root.face) >= 0) continue;
      grow_piece(root);
      out_.pieces.push_back(settle());
    }
  };
  grow_all();
  // Faces the pieces never reached (none in a disk) start pieces of their own.
  for (Face f : mesh_.faces()) {
    if (piece_of(f) >= 0) continue;
    roots_.push_back({f, Face(), first_halfedge(mesh_, f)});
    grow_all();
  }
  return std::move(out_);
}

Corners PieceGrowth::corners_of(Face f) const {
  const auto c = ribbon_.corners(f);
  return {pos_[std::size_t(local(c[0]))], pos_[std::size_t(local(c[1]))], pos_[std::size_t(local(c[2]))]};
}

void PieceGrowth::place(Vertex v, const Eigen::Vector2d& p) {
  local_stamp_[v.idx()] = piece_;
  local_of_[v.idx()] = int(verts_.size());
  verts_.push_back(v);
  pos_.push_back(p);
}

void PieceGrowth::grow_piece(const Root& root) {
  piece_ = int(out_.pieces.size());
  root_face_ = root.face;
  if (root.parent != Face() && piece_of(root.parent) >= 0) {
    const Edge e = mesh_.edge(root.entry);
    out_.cuts.push_back({mesh_.source(root.entry), mesh_.target(root.entry), piece_of(root.parent), piece_, ribbon_.is_ruling(e)});
    const bool spine_edge = on_spine(root.face) && on_spine(root.parent);
    out_.spine_cuts.push_back(spine_edge ? std::max(spine_at_[root.face.idx()], spine_at_[root.parent.idx()]) : -1);
  }
  verts_.clear();
  pos_.clear();
  zipper_ = {0, 0};
  hull_.clear();
  hull_upto_ = 0;
  grid_ = TriangleGrid(cell_);
  ext_.clear();
  order_.clear();
  stack_.clear();
  lay_out_root(root);
  while (!stack_.empty()) {
    const Step step = stack_.back();
    stack_.pop_back();
    if (piece_of(step.face) >= 0 || piece_of(step.parent) != piece_) continue;
    const Vertex u = mesh_.source(step.entry), v = mesh_.target(step.entry), w = mesh_.target(mesh_.next(step.entry));
    if (local(u) < 0 || local(v) < 0) continue;
    const Eigen::Vector2d pu = pos_[std::size_t(local(u))], pv = pos_[std::size_t(local(v))];
    const Eigen::Vector2d pw = apex(pu, pv, length(u, w), length(v, w));
    const Corners tri{pu, pv, pw};
    const bool in_bed = fits_bed(pw);
    // Coming too close is cut only once the piece is two widths long: cutting a shorter one
    // would leave a sliver, worse to sew than the narrow gap (the plan's check reports that).
    const bool overlap = in_bed && overlaps(tri, step, long_enough());
    if (in_bed && !overlap) {
      add(step, w, pw, tri);
      continue;
    }
    overlap ? ++out_.overlap_cuts : ++out_.bed_cuts;
    cut(step);
  }
}

// The root triangle with its cut edge first, so the piece starts at it.
void PieceGrowth::lay_out_root(const Root& root) {
  const Vertex a = mesh_.source(root.entry), b = mesh_.target(root.entry), c = mesh_.target(mesh_.next(root.entry));
  place(a, {0, 0});
  place(b, {length(a, b), 0});
  place(c, apex(pos_[0], pos_[1], length(a, c), length(b, c)));
  if (!bed_fit_rotation(pos_, W_, H_)) {
    std::ostringstream s;
    s << "the bed (less its margins: " << W_ << " x " << H_
      << " mm) is smaller than one triangle of the ribbon; give a larger bed or a narrower ribbon";
    throw OptionError("unfold.bed_width", s.str());
  }
  for (const auto& p : pos_) ext_.add(p);
  piece_of_[root.face.idx()] = piece_;
  count_zipper(root.face);
  node_of_[root.face.idx()] = 0;
  order_.push_back({root.face, root.parent, root.entry, 0, 0});
  grid_.insert(corners_of(root.face), root.face);
  push_children(root.face, root.parent);
}

// The free neighbours across f's three edges, each to be laid out next to f: the spine's next
// triangle first on the stack, so it comes last and a piece is a run along the spine. A forced
// cut on the way starts a later piece instead.
void PieceGrowth::push_children(Face f, Face parent) {
  Halfedge h = first_halfedge(mesh_, f);
  Step spine_next{Face(), Face(), Halfedge()};
  std::vector<Step> branches;
  for (int k = 0; k < 3; ++k, h = mesh_.next(h)) {
    const Halfedge across = mesh_.opposite(h);
    const Face n = mesh_.face(across);
    if (n == Face() || n == parent || piece_of(n) >= 0) continue;
    if (on_spine(f) && on_spine(n)) {
      const int t = std::max(spine_at_[f.idx()], spine_at_[n.idx()]);
      if (std::size_t(t) < plan_.forced.size() && plan_.forced[std::size_t(t)]) {
        roots_.push_back({n, f, across});
        continue;
      }
      spine_next = {n, f, across};
    } else {
      branches.push_back({n, f, across});
    }
  }
  if (spine_next.face != Face()) stack_.push_back(spine_next);
  stack_.insert(stack_.end(), branches.begin(), branches.end());
}

// Whether the piece with p added fits the bed in some rotation: the quick sampled test, then
// the exact one over the convex hull.
bool PieceGrowth::fits_bed(const Eigen::Vector2d& p) {
  if (!std::isfinite(W_) && !std::isfinite(H_)) return true;
  if (ext_.fits_with(p, W_, H_)) return true;
  if (hull_upto_ < pos_.size()) {
    hull_.insert(hull_.end(), pos_.begin() + long(hull_upto_), pos_.end());
    hull_ = hull_points(std::move(hull_));
    hull_upto_ = pos_.size();
  }
  std::vector<Eigen::Vector2d> with = hull_;
  with.push_back(p);
  return bool(bed_fit_rotation(with, W_, H_));
}

// Whether the new triangle's interior meets a triangle of the piece other than its parent, or
// comes closer than the clearance to one far from it along the ribbon's border (the outline
// would come back within a kerf or two of itself: material too thin to cut or hold a stitch).
bool PieceGrowth::overlaps(const Corners& tri, const Step& step, bool with_clearance) const {
  const double clearance = with_clearance ? plan_.clearance : 0;
  // tri's corners: the entry edge's ends, then the apex
  const std::array<Vertex, 3> mine{mesh_.source(step.entry), mesh_.target(step.entry), mesh_.target(mesh_.next(step.entry))};
  return grid_.any_near(tri, clearance, [&](Face o) {
    if (o == step.parent || piece_of(o) != piece_) return false;
    const Corners other = corners_of(o);
    if (triangles_overlap(tri, other)) return true;
    if (!(clearance > 0)) return false;
    const Gap g = gap(step.face, mine, tri, ribbon_.corners(o), other);
    // Material between the two points (a taper or a neck narrower than the clearance) is the
    // ribbon's own width, which no cut changes; only an empty gap is a fold to cut.
    return g.distance < clearance && border_distance(g.at_a, g.at_b) > neighbourhood_ &&
           !(near_tip(g.at_a) && near_tip(g.at_b)) && !inside_piece(g.midpoint, tri);
  });
}

// Whether p lies strictly inside a triangle of the piece or the one being added.
bool PieceGrowth::inside_piece(const Eigen::Vector2d& p, const Corners& adding) const {
  auto inside = [&p](const Corners& c) {
    auto side = [&p](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
    };
    const double s0 = side(c[0], c[1]), s1 = side(c[1], c[2]), s2 = side(c[2], c[0]);
    return (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
  };
  if (inside(adding)) return true;
  return grid_.any_near({p, p, p}, 0, [&](Face q) { return piece_of(q) == piece_ && inside(corners_of(q)); });
}

// Where the point at t on the edge from a to b lies along the ribbon's border (an edge across
// the ribbon with the piece on one side only, `adding` counted in: a cut, the outline there, at
// its nearer end); false for an edge with the piece on both sides.
bool PieceGrowth::border_position(Vertex a, Vertex b, double t, Face adding, double& at) const {
  const Halfedge h = mesh_.halfedge(a, b);
  if (h != Halfedge() && mesh_.is_border(h)) {
    at = std::fmod(border_at_[a.idx()] + t * length(a, b), border_length_);
  } else if (h != Halfedge() && mesh_.is_border(mesh_.opposite(h))) {
    at = std::fmod(border_at_[b.idx()] + (1 - t) * length(a, b), border_length_);
  } else {
    auto in_piece = [&](Face f) { return f == adding || piece_of(f) == piece_; };
    if (t > 1e-9 && t < 1 - 1e-9 && h != Halfedge() && in_piece(mesh_.face(h)) && in_piece(mesh_.face(mesh_.opposite(h)))) {
      return false;
    }
    at = border_at_[(t < 0.5 ? a : b).idx()];
  }
  return true;
}

double PieceGrowth::border_distance(double x, double y) const {
  const double d = std::abs(x - y);
  return std::min(d, border_length_ - d);
}

bool PieceGrowth::near_tip(double at) const {
  for (double t : tips_) {
    if (border_distance(at, t) <= two_widths_) return true;
  }
  return false;
}

// The closest pair of points of two interior-disjoint triangles that lie on the piece's outline
// (every corner does; a point inside an edge with the piece on both sides is skipped): a corner
// of one and a point of an edge of the other.
PieceGrowth::Gap PieceGrowth::gap(Face adding, const std::array<Vertex, 3>& va, const Corners& ca, const std::array<Vertex, 3>& vb,
                                  const Corners& cb) const {
  Gap best;
  auto visit = [&](const Corners& cx, const std::array<Vertex, 3>& vx, const Corners& cy, const std::array<Vertex, 3>& vy,
                   bool x_is_a) {
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        const auto [d, t] = point_segment(cx[i], cy[j], cy[(j + 1) % 3]);
        double at_y = 0;
        if (d > best.distance + 1e-9 || !border_position(vy[j], vy[(j + 1) % 3], t, adding, at_y)) continue;
        const double at_x = border_at_[vx[i].idx()];
        const bool closer = d < best.distance - 1e-9;
        // Ties (a corner both share, or touching): the pair nearest along the border.
        if (!closer && border_distance(at_x, at_y) >= border_distance(best.at_a, best.at_b)) continue;
        best.distance = std::min(best.distance, d);
        best.at_a = x_is_a ? at_x : at_y;
        best.at_b = x_is_a ? at_y : at_x;
        best.midpoint = 0.5 * (cx[i] + cy[j] + t * (cy[(j + 1) % 3] - cy[j]));
      }
    }
  };
  visit(ca, va, cb, vb, true);
  visit(cb, vb, ca, va, false);
  return best;
}

void PieceGrowth::add(const Step& step, Vertex w, const Eigen::Vector2d& pw, const Corners& tri) {
  node_of_[step.face.idx()] = order_.size();
  order_.push_back({step.face, step.parent, step.entry, verts_.size(), stack_.size()});
  place(w, pw);
  ext_.add(pw);
  piece_of_[step.face.idx()] = piece_;
  count_zipper(step.face);
  grid_.insert(tri, step.face);
  push_children(step.face, step.parent);
}

// The piece ends before `step`, at the last ruling of the spine it reached: the step's own
// edge when it is one, else one behind, whose far side is given back. Without such a ruling,
// at the last spine edge reached; failing that (the branch of the root's own triangle does not
// fit) the step's triangle alone starts a later piece.
void PieceGrowth::cut(const Step& step) {
  Face y = step.face, parent = step.parent;
  Halfedge entry = step.entry;
  auto up = [&] {
    y = parent;
    const Node& n = order_[node_of_[y.idx()]];
    parent = n.parent, entry = n.entry;
  };
  // In a branch (a fill hanging off the spine, possibly long where a fill joins distant parts
  // of the curve): cut the branch at its nearest ruling behind the step; the piece goes on.
  if (!on_spine(y)) {
    while (!on_spine(y) && y != root_face_) {
      if (ribbon_.is_ruling(mesh_.edge(entry))) return give_back(y, parent, entry);
      up();
    }
    return give_back(step.face, step.parent, step.entry); // no ruling in the branch: cut here
  }
  // On the spine: the piece ends at the last spine ruling it reached.
  Face fallback, fallback_parent;
  Halfedge fallback_entry;
  while (y != root_face_ && on_spine(y)) {
    if (ribbon_.is_ruling(mesh_.edge(entry))) return give_back(y, parent, entry);
    if (fallback == Face()) fallback = y, fallback_parent = parent, fallback_entry = entry;
    if (piece_of(parent) != piece_) break;
    up();
  }
  give_back(fallback, fallback_parent, fallback_entry);
}

// Adds f's edges along the zipper (on the ribbon's border, both ends on one side) to the piece's.
void PieceGrowth::count_zipper(Face f) {
  for (Halfedge h : CGAL::halfedges_around_face(mesh_.halfedge(f), mesh_)) {
    const Vertex a = mesh_.source(h), b = mesh_.target(h);
    if (!mesh_.is_border(mesh_.opposite(h)) || !zipper_edge(ribbon_, a, b)) continue;
    zipper_[ribbon_.side(a) == RibbonSide::left ? 0 : 1] += length(a, b);
  }
}

// Gives `face` (and its subtree, all laid out after it) back, to start a later piece.
void PieceGrowth::give_back(Face face, Face parent, Halfedge entry) {
  if (piece_of(face) == piece_) roll_back(node_of_[face.idx()]);
  roots_.push_back({face, parent, entry});
}

// Gives the subtree from order_[node] on back: it has not been laid out.
void PieceGrowth::roll_back(std::size_t node) {
  const Node cn = order_[node];
  for (std::size_t i = node; i < order_.size(); ++i) piece_of_[order_[i].face.idx()] = -1;
  order_.resize(node);
  stack_.resize(cn.stack_before);
  for (std::size_t i = cn.vertices_before; i < verts_.size(); ++i) local_stamp_[verts_[i].idx()] = -1;
  verts_.resize(cn.vertices_before);
  pos_.resize(cn.vertices_before);
  ext_.clear();
  for (const auto& p : pos_) ext_.add(p);
  hull_.clear();
  hull_upto_ = 0;
  zipper_ = {0, 0};
  for (const Node& n : order_) count_zipper(n.face);
}

// The piece turned into its best bed rotation and moved to the origin.
PieceDraft PieceGrowth::settle() const {
  const double r = bed_fit_rotation(pos_, W_, H_).value_or(0.0);
  const double c = std::cos(r), s = std::sin(r);
  PieceDraft draft;
  draft.vertices = verts_;
  draft.rotation = r;
  for (const auto& p : pos_) draft.positions.emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  Eigen::Vector2d lo = draft.positions[0];
  for (const auto& p : draft.positions) lo = lo.cwiseMin(p);
  for (auto& p : draft.positions) p -= lo;
  for (const Node& node : order_) {
    const auto t = ribbon_.corners(node.face);
    draft.faces.push_back(node.face);
    draft.triangles.push_back({local(t[0]), local(t[1]), local(t[2])});
  }
  return draft;
}

// Dual-tree distances from `from` and the predecessor of each face on its path.
std::vector<int> dual_bfs(const Mesh& m, Face from, std::vector<Face>& pred) {
  std::vector<int> dist(m.number_of_faces(), -1);
  pred.assign(m.number_of_faces(), Face());
  std::queue<Face> q;
  dist[from.idx()] = 0;
  q.push(from);
  while (!q.empty()) {
    const Face f = q.front();
    q.pop();
    for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const Face n = m.face(m.opposite(h));
      if (n == Face() || dist[n.idx()] >= 0) continue;
      dist[n.idx()] = dist[f.idx()] + 1;
      pred[n.idx()] = f;
      q.push(n);
    }
  }
  return dist;
}

// Per spine edge index t (between spine[t - 1] and spine[t]) whether it is a ruling and its
// place along the zipper on each side: the arc length of its end on the left and on the right
// side (NaN where that end is on the open boundary). Index 0 and spine.size() are the ribbon's
// ends: 0 and the zipper's length on both sides.
struct SpineEdges {
  std::vector<char> ruling;
  std::vector<std::array<double, 2>> arc; // left, right
  /// The zipper a run from edge t1 to edge t2 > t1 carries on its longer side: the largest
  /// advance of the two sides (a run along a cap's fill advances on one side only).
  double run(int t1, int t2) const {
    const auto& a = arc[std::size_t(t1)];
    const auto& b = arc[std::size_t(t2)];
    bool compared = false;
    double out = 0;
    for (int s = 0; s < 2; ++s) {
      if (std::isnan(a[std::size_t(s)]) || std::isnan(b[std::size_t(s)])) continue;
      out = std::max(out, b[std::size_t(s)] - a[std::size_t(s)]), compared = true;
    }
    if (compared) return out;
    // No side on both (an edge of a cap's fill against one of the other cap's): their places.
    auto place = [](const std::array<double, 2>& x) { return std::isnan(x[0]) ? x[1] : std::isnan(x[1]) ? x[0] : std::max(x[0], x[1]); };
    return std::max(0.0, place(b) - place(a));
  }
};

SpineEdges spine_edges(const Ribbon& ribbon, const std::vector<Face>& spine) {
  const Mesh& m = ribbon.mesh();
  const double nan = std::numeric_limits<double>::quiet_NaN(), total = zipper_length(ribbon);
  SpineEdges se{std::vector<char>(spine.size() + 1, 0), std::vector<std::array<double, 2>>(spine.size() + 1, {nan, nan})};
  se.arc.front() = {0.0, 0.0};
  se.arc.back() = {total, total};
  for (std::size_t t = 1; t < spine.size(); ++t) {
    for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(spine[t]), m)) {
      if (m.face(m.opposite(h)) != spine[t - 1]) continue;
      se.ruling[t] = ribbon.is_ruling(m.edge(h));
      for (Vertex v : {m.source(h), m.target(h)}) {
        if (ribbon.side(v) != RibbonSide::open) se.arc[t][ribbon.side(v) == RibbonSide::left ? 0 : 1] = ribbon.arc_length(v);
      }
    }
  }
  return se;
}

// The spine cuts of a pass, sorted. Cuts off the spine (a fill's branch cut from its piece)
// are left out: the runs between the spine cuts are what slivers are measured on.
std::vector<int> sorted_spine_cuts(const Growth& g) {
  std::vector<int> out;
  for (int t : g.spine_cuts) {
    if (t >= 0) out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace

std::vector<Face> ribbon_spine(const Ribbon& ribbon) {
  const Mesh& m = ribbon.mesh();
  if (m.number_of_faces() == 0) return {};
  // From the triangle holding the zipper's start to the one holding its end (two-sided
  // vertices only: open-boundary points carry no zipper position).
  Face a = *m.faces().begin(), b = a;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Face f : m.faces()) {
    for (Vertex v : ribbon.corners(f)) {
      if (ribbon.side(v) == RibbonSide::open) continue;
      if (ribbon.arc_length(v) < lo) lo = ribbon.arc_length(v), a = f;
      if (ribbon.arc_length(v) > hi) hi = ribbon.arc_length(v), b = f;
    }
  }
  std::vector<Face> pred;
  // Out to the farthest triangle beyond each end, so the spine runs from leaf to leaf.
  auto extend = [&](Face end, Face other) {
    const std::vector<int> from_other = dual_bfs(m, other, pred);
    const std::vector<int> from_end = dual_bfs(m, end, pred);
    Face best = end;
    for (Face f : m.faces()) {
      // Beyond `end`: farther from `other` by exactly the distance to `end`.
      if (from_other[f.idx()] == from_other[end.idx()] + from_end[f.idx()] && from_end[f.idx()] > from_end[best.idx()]) best = f;
    }
    return best;
  };
  const Face start = extend(a, b), finish = extend(b, a);
  dual_bfs(m, finish, pred);
  std::vector<Face> spine;
  for (Face f = start; f != Face(); f = pred[f.idx()]) spine.push_back(f);
  return spine;
}

Growth grow_greedy(const Ribbon& ribbon, const GrowthPlan& plan) { return PieceGrowth(ribbon, plan).run(); }

namespace {

GrowthPlan bed_plan(const std::vector<Face>& spine, const UnfoldOptions& options) {
  GrowthPlan plan;
  plan.spine = spine;
  plan.width = options.bed_width - 2 * options.margin;
  plan.height = options.bed_height - 2 * options.margin;
  plan.clearance = options.clearance;
  if (options.roll_width > 0) {
    plan.width = options.roll_width - 2 * options.margin;
    plan.height = std::numeric_limits<double>::infinity();
  }
  return plan;
}

// Slivers: a piece shorter than two ribbon widths along the zipper is lengthened by moving
// one of its cuts away from it, to a ruling that leaves its neighbour no sliver either; the
// move is kept only if the pieces stay as few (each run still fits, found by growing again).
Growth avoid_slivers(const Ribbon& ribbon, const GrowthPlan& plan, Growth best);

} // namespace

Growth grow_in_band(const Ribbon& ribbon, const std::vector<Face>& spine, const UnfoldOptions& options, double band) {
  GrowthPlan plan = bed_plan(spine, options);
  if (std::isfinite(plan.height)) plan.height *= band;
  Growth g = grow_greedy(ribbon, plan);
  return avoid_slivers(ribbon, plan, std::move(g));
}

Growth grow_pieces(const Ribbon& ribbon, const std::vector<Face>& spine, const UnfoldOptions& options) {
  GrowthPlan plan = bed_plan(spine, options);
  Growth best = grow_greedy(ribbon, plan);
  // Among cuttings with that few pieces, the one whose pieces fit the narrowest band of the bed
  // (bed width x a fraction of its height, found by bisection): long narrow pieces nest several
  // to a sheet, where pieces spanning the bed's diagonal would each take a sheet of their own.
  if (std::isfinite(plan.height) && best.pieces.size() > 1) {
    double lo = 0, hi = 1;
    for (int step = 0; step < 6; ++step) {
      GrowthPlan band = plan;
      band.height = plan.height * 0.5 * (lo + hi);
      bool as_few = false;
      try {
        Growth g = grow_greedy(ribbon, band);
        if (g.pieces.size() <= best.pieces.size()) best = std::move(g), as_few = true;
      } catch (const OptionError&) { // a triangle wider than the band
      }
      (as_few ? hi : lo) = 0.5 * (lo + hi);
    }
    plan.height *= hi;
  }
  return avoid_slivers(ribbon, plan, std::move(best));
}

namespace {

// Per piece of a pass whether the plan's sliver check would flag it (less than `sliver`, two
// widths, of zipper on its longer side, or thinner than half a width by 2 area / perimeter, a
// taper along the open boundary at its widest), and
// the run between spine cuts it lies on (-1 for a piece off the spine).
struct PieceShapes {
  std::vector<char> sliver;
  std::vector<int> run;
  int slivers() const { return int(std::count(sliver.begin(), sliver.end(), char(1))); }
};

PieceShapes piece_shapes(const Ribbon& ribbon, const Growth& g, const std::vector<int>& spine_at,
                         const std::vector<int>& cuts, double sliver) {
  const Mesh& m = ribbon.mesh();
  std::vector<int> owner(m.number_of_faces(), -1);
  for (std::size_t i = 0; i < g.pieces.size(); ++i) {
    for (Face f : g.pieces[i].faces) owner[f.idx()] = int(i);
  }
  PieceShapes out;
  for (std::size_t i = 0; i < g.pieces.size(); ++i) {
    double area = 0, perimeter = 0;
    std::array<double, 2> zipper{0, 0};
    double open = 0;   // along the open boundary, where the ribbon tapers by design
    double widest = 0; // the longest ruling
    int first = std::numeric_limits<int>::max();
    for (Face f : g.pieces[i].faces) {
      if (spine_at[f.idx()] >= 0) first = std::min(first, spine_at[f.idx()]);
      const auto c = ribbon.corners(f);
      area += 0.5 * (ribbon.position(c[1]) - ribbon.position(c[0])).cross(ribbon.position(c[2]) - ribbon.position(c[0])).norm();
      for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        if (ribbon.is_ruling(m.edge(h))) {
          widest = std::max(widest, (ribbon.position(m.source(h)) - ribbon.position(m.target(h))).norm());
        }
        const bool border = m.is_border(m.opposite(h));
        if (!border && owner[m.face(m.opposite(h)).idx()] == int(i)) continue; // inside the piece
        const Vertex a = m.source(h), b = m.target(h);
        const double length = (ribbon.position(a) - ribbon.position(b)).norm();
        perimeter += length;
        if (border && zipper_edge(ribbon, a, b)) zipper[ribbon.side(a) == RibbonSide::left ? 0 : 1] += length;
        else if (border) open += length;
      }
    }
    const double width = sliver / 2; // two mean ruling lengths
    out.sliver.push_back(std::max(zipper[0], zipper[1]) < sliver ||
                         sliver_thickness(area, perimeter, open, widest, width) < width / 2);
    out.run.push_back(first == std::numeric_limits<int>::max()
                          ? -1
                          : int(std::upper_bound(cuts.begin(), cuts.end(), first) - cuts.begin()));
  }
  return out;
}

Growth avoid_slivers(const Ribbon& ribbon, const GrowthPlan& plan, Growth best) {
  std::vector<int> cuts = sorted_spine_cuts(best);
  if (cuts.empty()) return best; // no cut on the spine to move
  const SpineEdges se = spine_edges(ribbon, plan.spine);
  const double sliver = sliver_length(ribbon);
  const int n = int(plan.spine.size());
  std::vector<int> spine_at(ribbon.mesh().number_of_faces(), -1);
  for (int t = 0; t < n; ++t) spine_at[plan.spine[std::size_t(t)].idx()] = t;
  PieceShapes shapes = piece_shapes(ribbon, best, spine_at, cuts, sliver);
  // edge(i): the spine edge of cut i, or the ribbon's ends for i = -1 and i = #cuts
  auto edge = [&](int i) { return i < 0 ? 0 : i >= int(cuts.size()) ? n : cuts[std::size_t(i)]; };
  // A cut goes to a ruling; one that is not at a ruling (a run with none, as the fill around
  // a cap's last winding) may go to any spine edge.
  auto may_cut = [&](int cut, int t) { return se.ruling[std::size_t(t)] || !se.ruling[std::size_t(cut)]; };
  std::vector<char> tried(cuts.size() + 1, 0);
  for (int round = 0; round <= int(cuts.size()); ++round) {
    int run = -1; // piece i of the spine runs from cut i - 1 to cut i
    for (std::size_t i = 0; i < shapes.sliver.size(); ++i) {
      if (shapes.sliver[i] && shapes.run[i] >= 0 && !tried[std::size_t(shapes.run[i])]) run = shapes.run[i];
    }
    if (run < 0) break;
    tried[std::size_t(run)] = 1;
    // The cut before the run moved back, or the one after it moved on, to the nearest edge that
    // gives the run `want` of zipper, leaving its neighbour two widths: too short a run gets two
    // widths, a thin one (already long enough) one and two more to reach where it is wider.
    std::vector<std::vector<int>> options;
    auto consider = [&](int which, int t) {
      std::vector<int> c = cuts;
      c[std::size_t(which)] = t;
      if (std::find(options.begin(), options.end(), c) == options.end()) options.push_back(c);
    };
    const double now = se.run(edge(run - 1), edge(run));
    for (double want : {sliver, now + 0.5 * sliver, now + sliver}) {
      if (want <= now) continue;
      if (run > 0) {
        const int cut = edge(run - 1), next = edge(run), prev = edge(run - 2);
        for (int t = cut - 1; t > prev; --t) {
          if (!may_cut(cut, t) || se.run(t, next) < want) continue;
          if (se.run(prev, t) >= sliver) consider(run - 1, t);
          break;
        }
      }
      if (run < int(cuts.size())) {
        const int cut = edge(run), prev = edge(run - 1), next = edge(run + 1);
        for (int t = cut + 1; t < next; ++t) {
          if (!may_cut(cut, t) || se.run(prev, t) < want) continue;
          if (se.run(t, next) >= sliver) consider(run, t);
          break;
        }
      }
    }
    for (const std::vector<int>& c : options) {
      GrowthPlan forced = plan;
      forced.forced.assign(std::size_t(n) + 1, 0);
      for (int t : c) forced.forced[std::size_t(t)] = 1;
      Growth g = grow_greedy(ribbon, forced);
      std::vector<int> regrown = sorted_spine_cuts(g);
      if (g.pieces.size() != best.pieces.size() || regrown.size() != cuts.size()) continue;
      PieceShapes s = piece_shapes(ribbon, g, spine_at, regrown, sliver);
      if (s.slivers() >= shapes.slivers()) continue;
      g.overlap_cuts = best.overlap_cuts, g.bed_cuts = best.bed_cuts; // why the cuts are needed
      best = std::move(g);
      cuts = std::move(regrown);
      shapes = std::move(s);
      break;
    }
  }
  return best;
}

} // namespace

} // namespace zipit::detail
