// Growing the flat pieces: the ribbon's triangles laid out one by one along its dual tree.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "zipit/mesh/error.hpp"
#include "zipit/ribbon/detail/disk_mesh.hpp"
#include "zipit/unfold/detail/nesting.hpp"

namespace zipit::detail {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr int kAngles = 36; // bed fit is tried every 5 degrees

using Corners = std::array<Eigen::Vector2d, 3>;

// The third corner of a triangle laid out on the left of the directed edge p -> q.
Eigen::Vector2d apex(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double dp, double dq) {
  const Eigen::Vector2d e = q - p;
  const double len = e.norm();
  const Eigen::Vector2d u = e / len, n(-u.y(), u.x());
  const double along = (dp * dp - dq * dq + len * len) / (2 * len);
  const double across = std::sqrt(std::max(0.0, dp * dp - along * along));
  return p + along * u + across * n;
}

// The bed test: extents of a point set in kAngles turned frames.
struct Extents {
  std::array<double, kAngles> lo_u, hi_u, lo_v, hi_v;
  Extents() { clear(); }
  void clear() {
    lo_u.fill(1e300), lo_v.fill(1e300);
    hi_u.fill(-1e300), hi_v.fill(-1e300);
  }
  static double cs(int k, bool sine) {
    const double a = pi * k / kAngles;
    return sine ? std::sin(a) : std::cos(a);
  }
  void add(const Eigen::Vector2d& p) {
    for (int k = 0; k < kAngles; ++k) {
      const double c = cs(k, false), s = cs(k, true);
      const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
      const auto i = std::size_t(k);
      lo_u[i] = std::min(lo_u[i], u), hi_u[i] = std::max(hi_u[i], u);
      lo_v[i] = std::min(lo_v[i], v), hi_v[i] = std::max(hi_v[i], v);
    }
  }
  // Best fitting frame (smallest box area) or -1.
  int fit(double w, double h) const {
    int best = -1;
    double area = 1e300;
    for (int k = 0; k < kAngles; ++k) {
      const auto i = std::size_t(k);
      const double du = hi_u[i] - lo_u[i], dv = hi_v[i] - lo_v[i];
      if (du <= w && dv <= h && du * dv < area) area = du * dv, best = k;
    }
    return best;
  }
  bool fits_with(const Eigen::Vector2d& p, double w, double h) const {
    for (int k = 0; k < kAngles; ++k) {
      const double c = cs(k, false), s = cs(k, true);
      const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
      const auto i = std::size_t(k);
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
    for_cells(c, [&](std::uint64_t key) { cells_[key].push_back(f); });
  }
  // Whether `hit` holds for some triangle in a cell the box of `c` touches.
  template <class Hit> bool any_near(const Corners& c, Hit&& hit) const {
    bool found = false;
    for_cells(c, [&](std::uint64_t key) {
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
  template <class Visit> void for_cells(const Corners& c, Visit&& visit) const {
    const Eigen::Vector2d lo = c[0].cwiseMin(c[1]).cwiseMin(c[2]), hi = c[0].cwiseMax(c[1]).cwiseMax(c[2]);
    for (long x = long(std::floor(lo.x() / cell_)); x <= long(std::floor(hi.x() / cell_)); ++x)
      for (long y = long(std::floor(lo.y() / cell_)); y <= long(std::floor(hi.y() / cell_)); ++y)
        visit(std::uint64_t(std::uint32_t(x)) << 32 | std::uint32_t(y));
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Face>> cells_;
};

// The pieces grown one after another. A piece starts at a root triangle and grows depth first
// over the opposite halfedges of its triangles; a triangle that does not fit becomes the root
// of a later piece, or, when a ruling lies a few steps back towards the piece's start, the
// subtree beyond that ruling is given back and starts the later piece there.
class PieceGrowth {
public:
  PieceGrowth(const Ribbon& ribbon, const UnfoldOptions& options);
  Growth run();

private:
  // A piece's first triangle: `entry` is its halfedge on the cut edge (a, b) it shares with
  // `parent` of piece `from_piece` (no parent: the ribbon's first triangle).
  struct Root {
    Face face, parent;
    Halfedge entry;
    Vertex a, b;
    int from_piece;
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
  int local(Vertex v) const { return local_stamp_[v.idx()] == piece_ ? local_of_[v.idx()] : -1; }
  double length(Vertex a, Vertex b) const { return (p3_[a.idx()] - p3_[b.idx()]).norm(); }
  Corners corners_of(Face f) const;
  void place(Vertex v, const Eigen::Vector2d& p);

  void grow_piece(const Root& root);
  void lay_out_root(const Root& root);
  void push_children(Face f, Face parent);
  bool overlaps(const Corners& tri, Face parent) const;
  void add(const Step& step, Vertex w, const Eigen::Vector2d& pw, const Corners& tri);
  void cut(const Step& step);
  long ruling_behind(Face f) const;
  void roll_back(std::size_t node);
  PieceDraft settle() const;

  const Ribbon& ribbon_;
  const Mesh& mesh_;
  const UnfoldOptions& options_;
  const double W_, H_; // the bed less its margins
  std::vector<Eigen::Vector3d> p3_;
  double cell_ = 0;
  std::vector<int> piece_of_, local_of_, local_stamp_;
  std::vector<std::size_t> node_of_; // per face its index in order_, while in the current piece
  std::vector<Root> roots_;
  Growth out_;

  // The piece being grown.
  int piece_ = -1;
  std::vector<Vertex> verts_;
  std::vector<Eigen::Vector2d> pos_;
  TriangleGrid grid_{1};
  Extents ext_;
  std::vector<Node> order_;
  std::vector<Step> stack_;
};

PieceGrowth::PieceGrowth(const Ribbon& ribbon, const UnfoldOptions& options)
    : ribbon_(ribbon), mesh_(ribbon.mesh()), options_(options), W_(options.bed_width - 2 * options.margin),
      H_(options.bed_height - 2 * options.margin) {
  for (Vertex v : mesh_.vertices()) p3_.push_back(ribbon.position(v));
  // Grid cells about two mean edges wide.
  double sum = 0;
  for (Face f : mesh_.faces()) {
    const auto c = ribbon.corners(f);
    sum += length(c[0], c[1]) + length(c[1], c[2]) + length(c[2], c[0]);
  }
  cell_ = std::max(1e-9, 2 * sum / (3.0 * double(mesh_.number_of_faces())));
  piece_of_.assign(mesh_.number_of_faces(), -1);
  node_of_.assign(mesh_.number_of_faces(), 0);
  local_of_.assign(mesh_.number_of_vertices(), -1);
  local_stamp_.assign(mesh_.number_of_vertices(), -1);
}

Growth PieceGrowth::run() {
  const Face first = *mesh_.faces().begin();
  roots_.push_back({first, Face(), first_halfedge(mesh_, first), Vertex(), Vertex(), -1});
  while (!roots_.empty()) {
    const Root root = roots_.back();
    roots_.pop_back();
    if (piece_of(root.face) >= 0) continue;
    grow_piece(root);
    out_.pieces.push_back(settle());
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
  if (root.parent != Face()) {
    out_.cuts.push_back({root.a, root.b, root.from_piece, piece_, ribbon_.is_ruling(mesh_.edge(root.entry))});
  }
  verts_.clear();
  pos_.clear();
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
    const bool in_bed = ext_.fits_with(pw, W_, H_ * options_.piece_height);
    const bool overlap = in_bed && overlaps(tri, step.parent);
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
  for (const auto& p : pos_) ext_.add(p);
  if (ext_.fit(W_, H_) < 0) {
    std::ostringstream s;
    s << "the bed " << options_.bed_width << "x" << options_.bed_height << " mm (less a " << options_.margin
      << " mm margin) is smaller than one triangle of the ribbon; give a larger bed or a narrower ribbon";
    throw OptionError("unfold.bed_width", s.str());
  }
  piece_of_[root.face.idx()] = piece_;
  node_of_[root.face.idx()] = 0;
  order_.push_back({root.face, root.parent, root.entry, 0, 0});
  grid_.insert(corners_of(root.face), root.face);
  push_children(root.face, root.parent);
}

// The free neighbours across f's three edges, in corner order, each to be laid out next to f.
void PieceGrowth::push_children(Face f, Face parent) {
  Halfedge h = first_halfedge(mesh_, f);
  for (int k = 0; k < 3; ++k, h = mesh_.next(h)) {
    const Halfedge across = mesh_.opposite(h);
    const Face n = mesh_.face(across);
    if (n != Face() && n != parent && piece_of(n) < 0) stack_.push_back({n, f, across});
  }
}

// Whether the new triangle's interior meets a triangle of the piece other than its parent.
bool PieceGrowth::overlaps(const Corners& tri, Face parent) const {
  return grid_.any_near(tri, [&](Face o) {
    return o != parent && piece_of(o) == piece_ && triangles_overlap(tri, corners_of(o));
  });
}

void PieceGrowth::add(const Step& step, Vertex w, const Eigen::Vector2d& pw, const Corners& tri) {
  node_of_[step.face.idx()] = order_.size();
  order_.push_back({step.face, step.parent, step.entry, verts_.size(), stack_.size()});
  place(w, pw);
  ext_.add(pw);
  piece_of_[step.face.idx()] = piece_;
  grid_.insert(tri, step.face);
  push_children(step.face, step.parent);
}

// The piece ends before `step`: at its own edge when that is a ruling or none is near,
// otherwise at the nearest ruling behind it, whose far side is given back.
void PieceGrowth::cut(const Step& step) {
  const long node = ribbon_.is_ruling(mesh_.edge(step.entry)) ? -1 : ruling_behind(step.parent);
  if (node < 0) {
    roots_.push_back({step.face, step.parent, step.entry, mesh_.source(step.entry), mesh_.target(step.entry), piece_});
    return;
  }
  const Node cn = order_[std::size_t(node)];
  // The cut edge's ends in the order of the triangle's corners.
  const Vertex apart = mesh_.target(mesh_.next(cn.entry));
  std::vector<Vertex> shared;
  for (Vertex x : ribbon_.corners(cn.face)) {
    if (x != apart) shared.push_back(x);
  }
  roll_back(std::size_t(node));
  roots_.push_back({cn.face, cn.parent, cn.entry, shared[0], shared[1], piece_});
}

// The node, at most ruling_search steps from f back towards the piece's root, that was laid
// out across a ruling; -1 if none.
long PieceGrowth::ruling_behind(Face f) const {
  for (int steps = 0; steps < options_.ruling_search; ++steps) {
    const Node& node = order_[node_of_[f.idx()]];
    if (piece_of(node.parent) != piece_) break; // the piece's root
    if (ribbon_.is_ruling(mesh_.edge(node.entry))) return long(node_of_[f.idx()]);
    f = node.parent;
  }
  return -1;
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
}

// The piece turned into its best bed frame and moved to the origin.
PieceDraft PieceGrowth::settle() const {
  int k = ext_.fit(W_, H_ * options_.piece_height);
  if (k < 0) k = std::max(0, ext_.fit(W_, H_)); // a root triangle taller than the band
  const double c = Extents::cs(k, false), s = Extents::cs(k, true);
  PieceDraft draft;
  draft.vertices = verts_;
  for (const auto& p : pos_) draft.positions.emplace_back(c * p.x() + s * p.y(), -s * p.x() + c * p.y());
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

} // namespace

Growth grow_pieces(const Ribbon& ribbon, const UnfoldOptions& options) {
  return PieceGrowth(ribbon, options).run();
}

} // namespace zipit::detail
