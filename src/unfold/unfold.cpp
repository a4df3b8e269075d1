#include "zipit/unfold/unfold.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh.hpp"

namespace zipit {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr int kAngles = 36; // bed fit is tried every 5 degrees

Point_2 p2(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

std::uint64_t edge_key(int a, int b) {
  const auto lo = std::uint64_t(std::min(a, b)), hi = std::uint64_t(std::max(a, b));
  return lo << 32 | hi;
}

// The third corner of a triangle laid out on the left of the directed edge p -> q.
Eigen::Vector2d apex(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double dp, double dq) {
  const Eigen::Vector2d e = q - p;
  const double len = e.norm();
  const Eigen::Vector2d u = e / len, n(-u.y(), u.x());
  const double along = (dp * dp - dq * dq + len * len) / (2 * len);
  const double across = std::sqrt(std::max(0.0, dp * dp - along * along));
  return p + along * u + across * n;
}

// Extents of a point set in kAngles rotated frames, for the bed test.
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
      lo_u[std::size_t(k)] = std::min(lo_u[std::size_t(k)], u), hi_u[std::size_t(k)] = std::max(hi_u[std::size_t(k)], u);
      lo_v[std::size_t(k)] = std::min(lo_v[std::size_t(k)], v), hi_v[std::size_t(k)] = std::max(hi_v[std::size_t(k)], v);
    }
  }
  // Best fitting frame (smallest box area) or -1.
  int fit(double w, double h) const {
    int best = -1;
    double area = 1e300;
    for (int k = 0; k < kAngles; ++k) {
      const double du = hi_u[std::size_t(k)] - lo_u[std::size_t(k)], dv = hi_v[std::size_t(k)] - lo_v[std::size_t(k)];
      if (du <= w && dv <= h && du * dv < area) area = du * dv, best = k;
    }
    return best;
  }
  bool fits_with(const Eigen::Vector2d& p, double w, double h) const {
    for (int k = 0; k < kAngles; ++k) {
      const double c = cs(k, false), s = cs(k, true);
      const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
      const double du = std::max(hi_u[std::size_t(k)], u) - std::min(lo_u[std::size_t(k)], u);
      const double dv = std::max(hi_v[std::size_t(k)], v) - std::min(lo_v[std::size_t(k)], v);
      if (du <= w && dv <= h) return true;
    }
    return false;
  }
};

} // namespace

void UnfoldOptions::validate() const {
  if (!(bed_width > 0) || !std::isfinite(bed_width)) throw OptionError("unfold.bed_width", "must be a positive number of mm");
  if (!(bed_height > 0) || !std::isfinite(bed_height)) {
    throw OptionError("unfold.bed_height", "must be a positive number of mm");
  }
  if (!(margin >= 0)) throw OptionError("unfold.margin", "must be a number of mm >= 0");
  if (2 * margin >= std::min(bed_width, bed_height)) {
    std::ostringstream s;
    s << "the bed " << bed_width << "x" << bed_height << " mm leaves no room inside the " << margin
      << " mm kept free at its edges; give a larger bed";
    throw OptionError(bed_width <= bed_height ? "unfold.bed_width" : "unfold.bed_height", s.str());
  }
  if (ruling_search < 0) throw OptionError("unfold.ruling_search", "must be >= 0");
  if (!(piece_height > 0 && piece_height <= 1)) throw OptionError("unfold.piece_height", "must be in (0, 1]");
}

bool triangles_overlap(const std::array<Eigen::Vector2d, 3>& a, const std::array<Eigen::Vector2d, 3>& b) {
  // Separating axis with exact orientation tests: the interiors are disjoint iff some edge of
  // either triangle has the whole other triangle on its outer side (or on its line).
  auto separated_by = [](const std::array<Eigen::Vector2d, 3>& s, const std::array<Eigen::Vector2d, 3>& t) {
    const bool ccw = CGAL::orientation(p2(s[0]), p2(s[1]), p2(s[2])) != CGAL::CLOCKWISE;
    for (int i = 0; i < 3; ++i) {
      const Point_2 p = p2(s[std::size_t(i)]), q = p2(s[std::size_t((i + 1) % 3)]);
      bool all_out = true;
      for (const auto& r : t) {
        const CGAL::Orientation o = CGAL::orientation(p, q, p2(r));
        if (o == (ccw ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN)) {
          all_out = false;
          break;
        }
      }
      if (all_out) return true;
    }
    return false;
  };
  return !separated_by(a, b) && !separated_by(b, a);
}

Layout unfold(const Ribbon& ribbon, const UnfoldOptions& options) {
  options.validate();
  const double W = options.bed_width - 2 * options.margin, H = options.bed_height - 2 * options.margin;
  const int nt = int(ribbon.triangles.size()), nv = int(ribbon.vertices.size());
  if (nt == 0) throw Error("the ribbon has no triangles");
  const auto& T = ribbon.triangles;
  auto P3 = [&](int v) -> const Eigen::Vector3d& { return ribbon.vertices[std::size_t(v)].position; };
  auto len3 = [&](int a, int b) { return (P3(a) - P3(b)).norm(); };

  std::unordered_map<std::uint64_t, std::vector<int>> by_edge;
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) by_edge[edge_key(T[std::size_t(t)][std::size_t(k)], T[std::size_t(t)][std::size_t((k + 1) % 3)])].push_back(t);
  }
  std::unordered_set<std::uint64_t> ruling_edges;
  for (const auto& r : ribbon.rulings) ruling_edges.insert(edge_key(int(r[0]), int(r[1])));

  Layout layout;
  std::vector<int> piece_of(static_cast<std::size_t>(nt), -1);
  std::vector<int> local_of(static_cast<std::size_t>(nv), -1), local_stamp(static_cast<std::size_t>(nv), -1);

  struct Root {
    int triangle, parent, u, v, from_piece;
  };
  std::vector<Root> roots{{0, -1, -1, -1, -1}};
  // Grid of placed triangles of the current piece, for the overlap test.
  double cell = 0;
  {
    double sum = 0;
    for (const auto& t : T) sum += len3(t[0], t[1]) + len3(t[1], t[2]) + len3(t[2], t[0]);
    cell = std::max(1e-9, 2 * sum / (3.0 * nt));
  }

  while (!roots.empty()) {
    const Root root = roots.back();
    roots.pop_back();
    if (piece_of[std::size_t(root.triangle)] >= 0) continue;
    const int pid = int(layout.pieces.size());
    layout.pieces.emplace_back();
    FlatPiece& piece = layout.pieces.back();
    if (root.parent >= 0) layout.cuts.push_back({root.u, root.v, root.from_piece, pid, ruling_edges.count(edge_key(root.u, root.v)) > 0});

    std::vector<Eigen::Vector2d> pos;   // local positions
    std::vector<int> verts;             // local -> ribbon vertex
    auto local = [&](int v) { return local_stamp[std::size_t(v)] == pid ? local_of[std::size_t(v)] : -1; };
    auto place = [&](int v, const Eigen::Vector2d& p) {
      local_stamp[std::size_t(v)] = pid;
      local_of[std::size_t(v)] = int(verts.size());
      verts.push_back(v);
      pos.push_back(p);
    };
    std::unordered_map<std::uint64_t, std::vector<int>> grid;
    auto cell_key = [&](long x, long y) { return std::uint64_t(std::uint32_t(x)) << 32 | std::uint32_t(y); };
    auto corners = [&](int t) {
      std::array<Eigen::Vector2d, 3> c;
      for (int k = 0; k < 3; ++k) c[std::size_t(k)] = pos[std::size_t(local(T[std::size_t(t)][std::size_t(k)]))];
      return c;
    };
    auto for_cells = [&](const std::array<Eigen::Vector2d, 3>& c, auto&& f) {
      Eigen::Vector2d lo = c[0].cwiseMin(c[1]).cwiseMin(c[2]), hi = c[0].cwiseMax(c[1]).cwiseMax(c[2]);
      for (long x = long(std::floor(lo.x() / cell)); x <= long(std::floor(hi.x() / cell)); ++x)
        for (long y = long(std::floor(lo.y() / cell)); y <= long(std::floor(hi.y() / cell)); ++y) f(cell_key(x, y));
    };
    Extents ext;

    // Depth-first growth. Each entry: triangle, its parent, the stack size when it was expanded.
    struct Node {
      int triangle, parent;
      std::size_t vertices_before, stack_before;
    };
    std::vector<Node> order;
    std::vector<std::array<int, 3>> stack; // triangle, parent, shared-edge-first-vertex (unused)
    // Root triangle.
    {
      const auto& t = T[std::size_t(root.triangle)];
      int a = t[0], b = t[1], c = t[2];
      if (root.parent >= 0) { // keep the cut edge first so the piece starts at it
        while (!((a == root.u && b == root.v) || (a == root.v && b == root.u))) std::tie(a, b, c) = std::make_tuple(b, c, a);
      }
      place(a, {0, 0});
      place(b, {len3(a, b), 0});
      place(c, apex(pos[0], pos[1], len3(a, c), len3(b, c)));
      for (int k = 0; k < 3; ++k) ext.add(pos[std::size_t(k)]);
      if (ext.fit(W, H) < 0) {
        std::ostringstream s;
        s << "the bed " << options.bed_width << "x" << options.bed_height << " mm (less a " << options.margin
          << " mm margin) is smaller than one triangle of the ribbon; give a larger bed or a narrower ribbon";
        throw OptionError("unfold.bed_width", s.str());
      }
      piece_of[std::size_t(root.triangle)] = pid;
      order.push_back({root.triangle, root.parent, 0, 0});
      for_cells(corners(root.triangle), [&](std::uint64_t k) { grid[k].push_back(root.triangle); });
    }
    auto push_children = [&](int t, int parent) {
      for (int k = 0; k < 3; ++k) {
        const auto& tt = T[std::size_t(t)];
        for (int n : by_edge[edge_key(tt[std::size_t(k)], tt[std::size_t((k + 1) % 3)])]) {
          if (n != t && n != parent && piece_of[std::size_t(n)] < 0) stack.push_back({n, t, 0});
        }
      }
    };
    push_children(root.triangle, root.parent);
    while (!stack.empty()) {
      const auto [t, q, unused] = stack.back();
      (void)unused;
      stack.pop_back();
      if (piece_of[std::size_t(t)] >= 0) continue;
      const auto& tt = T[std::size_t(t)];
      // Rotate so the shared edge comes first: (u, v) already placed, w new, on the left of u -> v.
      int k = 0;
      while (!(local(tt[std::size_t(k)]) >= 0 && local(tt[std::size_t((k + 1) % 3)]) >= 0 &&
               piece_of[std::size_t(q)] == pid)) {
        if (++k == 3) break;
      }
      if (k == 3) continue;
      const int u = tt[std::size_t(k)], v = tt[std::size_t((k + 1) % 3)], w = tt[std::size_t((k + 2) % 3)];
      const Eigen::Vector2d pw = apex(pos[std::size_t(local(u))], pos[std::size_t(local(v))], len3(u, w), len3(v, w));
      const std::array<Eigen::Vector2d, 3> tri{pos[std::size_t(local(u))], pos[std::size_t(local(v))], pw};
      bool ok = ext.fits_with(pw, W, H * options.piece_height);
      bool overlap = false;
      if (ok) {
        for_cells(tri, [&](std::uint64_t key) {
          if (overlap) return;
          auto it = grid.find(key);
          if (it == grid.end()) return;
          for (int o : it->second) {
            if (o == q || piece_of[std::size_t(o)] != pid) continue;
            if (triangles_overlap(tri, corners(o))) {
              overlap = true;
              return;
            }
          }
        });
        ok = !overlap;
      }
      if (!ok) {
        overlap ? ++layout.overlap_cuts : ++layout.bed_cuts;
        // Cut here, or a little earlier where the piece meets a ruling.
        int cut_node = -1;
        if (!ruling_edges.count(edge_key(u, v))) {
          std::unordered_map<int, std::size_t> index;
          for (std::size_t i = 0; i < order.size(); ++i) index[order[i].triangle] = i;
          int at = q;
          for (int steps = 0; steps < options.ruling_search && at >= 0; ++steps) {
            const Node& node = order[index.at(at)];
            if (node.parent < 0 || piece_of[std::size_t(node.parent)] != pid) break; // the piece's root
            const auto& a = T[std::size_t(at)];
            const auto& pa = T[std::size_t(node.parent)];
            std::vector<int> shared;
            for (int x : a) if (std::find(pa.begin(), pa.end(), x) != pa.end()) shared.push_back(x);
            if (shared.size() == 2 && ruling_edges.count(edge_key(shared[0], shared[1]))) {
              cut_node = int(index.at(at));
              break;
            }
            at = node.parent;
          }
        }
        if (cut_node < 0) {
          roots.push_back({t, q, u, v, pid});
          continue;
        }
        // Give the cut node's subtree back; it starts a piece of its own.
        const Node cn = order[std::size_t(cut_node)];
        const auto& a = T[std::size_t(cn.triangle)];
        const auto& pa = T[std::size_t(cn.parent)];
        std::vector<int> shared;
        for (int x : a) if (std::find(pa.begin(), pa.end(), x) != pa.end()) shared.push_back(x);
        for (std::size_t i = std::size_t(cut_node); i < order.size(); ++i) piece_of[std::size_t(order[i].triangle)] = -1;
        order.resize(std::size_t(cut_node));
        stack.resize(cn.stack_before);
        for (std::size_t i = cn.vertices_before; i < verts.size(); ++i) local_stamp[std::size_t(verts[i])] = -1;
        verts.resize(cn.vertices_before);
        pos.resize(cn.vertices_before);
        ext.clear();
        for (const auto& p : pos) ext.add(p);
        roots.push_back({cn.triangle, cn.parent, shared[0], shared[1], pid});
        continue;
      }
      order.push_back({t, q, verts.size(), stack.size()});
      place(w, pw);
      ext.add(pw);
      piece_of[std::size_t(t)] = pid;
      for_cells(tri, [&](std::uint64_t key) { grid[key].push_back(t); });
      push_children(t, q);
    }

    // Settle the piece: rotate into its best bed frame, collect triangles and the outline.
    int k = ext.fit(W, H * options.piece_height);
    if (k < 0) k = std::max(0, ext.fit(W, H)); // a root triangle taller than the band
    const double c = Extents::cs(k, false), s = Extents::cs(k, true);
    for (auto& p : pos) p = Eigen::Vector2d(c * p.x() + s * p.y(), -s * p.x() + c * p.y());
    Eigen::Vector2d lo = pos[0];
    for (const auto& p : pos) lo = lo.cwiseMin(p);
    for (auto& p : pos) p -= lo;
    piece.vertices = verts;
    piece.positions = pos;
    for (const Node& node : order) {
      piece.triangles.push_back(node.triangle);
      const auto& tt = T[std::size_t(node.triangle)];
      piece.local_triangles.push_back({local(tt[0]), local(tt[1]), local(tt[2])});
    }
    // Outline: directed edges without their reverse, chained.
    std::unordered_map<std::uint64_t, int> directed;
    for (const auto& lt : piece.local_triangles) {
      for (int e = 0; e < 3; ++e) directed[std::uint64_t(lt[std::size_t(e)]) << 32 | std::uint32_t(lt[std::size_t((e + 1) % 3)])] = 1;
    }
    std::unordered_map<int, int> next;
    for (const auto& [key, one] : directed) {
      (void)one;
      const int a = int(key >> 32), b = int(key & 0xffffffffu);
      if (!directed.count(std::uint64_t(b) << 32 | std::uint32_t(a))) next[a] = b;
    }
    int start = next.begin()->first;
    for (const auto& [a, b] : next) start = std::min(start, a), (void)b; // deterministic start
    for (int at = start, guard = 0; guard <= int(next.size()); ++guard) {
      piece.outline.push_back(at);
      at = next.at(at);
      if (at == start) break;
    }
  }

  // Areas, orientation, edge errors.
  for (FlatPiece& piece : layout.pieces) {
    for (std::size_t i = 0; i < piece.local_triangles.size(); ++i) {
      const auto& lt = piece.local_triangles[i];
      const Eigen::Vector2d a = piece.positions[std::size_t(lt[0])], b = piece.positions[std::size_t(lt[1])],
                            cc = piece.positions[std::size_t(lt[2])];
      const double area = 0.5 * ((b - a).x() * (cc - a).y() - (b - a).y() * (cc - a).x());
      piece.area += std::abs(area);
      layout.flipped += area < 0;
      for (int e = 0; e < 3; ++e) {
        const int x = lt[std::size_t(e)], y = lt[std::size_t((e + 1) % 3)];
        const double flat = (piece.positions[std::size_t(x)] - piece.positions[std::size_t(y)]).norm();
        layout.max_edge_error = std::max(layout.max_edge_error, std::abs(flat - len3(piece.vertices[std::size_t(x)], piece.vertices[std::size_t(y)])));
      }
    }
  }

  // Nesting on a raster of the sheets: largest pieces first, each at the lowest, then leftmost
  // free place on the first sheet where it fits, in any quarter turn that keeps it inside the
  // bed. Pieces are long curved strips, so boxes would waste most of the sheet.
  const double m = options.margin;
  const double cell_mm = std::max(0.5, std::sqrt(W * H / 60000.0));
  const int nx = int(std::ceil(W / cell_mm)) + 1, ny = int(std::ceil(H / cell_mm)) + 1;
  const int gap = int(std::ceil(m / cell_mm));
  std::vector<std::vector<char>> sheets_occupied;
  std::vector<int> by_area(layout.pieces.size());
  for (std::size_t i = 0; i < by_area.size(); ++i) by_area[i] = int(i);
  std::stable_sort(by_area.begin(), by_area.end(),
                   [&](int a, int b) { return layout.pieces[std::size_t(a)].area > layout.pieces[std::size_t(b)].area; });
  for (int i : by_area) {
    FlatPiece& piece = layout.pieces[std::size_t(i)];
    struct Shape {
      std::vector<Eigen::Vector2d> pos;    // turned, lower-left at the origin
      std::vector<std::pair<int, int>> own;  // cells the piece covers
      std::vector<std::pair<int, int>> keep; // the same grown by the gap: must be free
      int w = 0, h = 0;
      int max_x = 0, max_y = 0; // last lower-left cell that keeps the piece inside the bed
    };
    std::vector<Shape> shapes;
    for (int turn = 0; turn < 4; ++turn) {
      const double c = std::cos(turn * pi / 2), sn = std::sin(turn * pi / 2);
      Shape sh;
      Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
      for (const auto& p : piece.positions) {
        sh.pos.emplace_back(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
        lo = lo.cwiseMin(sh.pos.back()), hi = hi.cwiseMax(sh.pos.back());
      }
      if (hi.x() - lo.x() > W || hi.y() - lo.y() > H) continue;
      for (auto& p : sh.pos) p -= lo;
      sh.w = int(std::floor((hi.x() - lo.x()) / cell_mm)) + 1;
      sh.h = int(std::floor((hi.y() - lo.y()) / cell_mm)) + 1;
      sh.max_x = int(std::floor((W - (hi.x() - lo.x())) / cell_mm));
      sh.max_y = int(std::floor((H - (hi.y() - lo.y())) / cell_mm));
      if (sh.max_x < 0 || sh.max_y < 0) continue;
      // Exact coverage per row band: the x range of each triangle within the band.
      std::vector<char> mask(std::size_t(sh.w) * std::size_t(sh.h), 0);
      for (const auto& t : piece.local_triangles) {
        const Eigen::Vector2d q[3] = {sh.pos[std::size_t(t[0])], sh.pos[std::size_t(t[1])], sh.pos[std::size_t(t[2])]};
        const double ylo = std::min({q[0].y(), q[1].y(), q[2].y()}), yhi = std::max({q[0].y(), q[1].y(), q[2].y()});
        for (int row = int(ylo / cell_mm); row <= std::min(sh.h - 1, int(yhi / cell_mm)); ++row) {
          const double y0 = std::max(ylo, row * cell_mm), y1 = std::min(yhi, (row + 1) * cell_mm);
          double xlo = 1e300, xhi = -1e300;
          for (int e = 0; e < 3; ++e) {
            const Eigen::Vector2d a = q[e], b = q[(e + 1) % 3];
            if (a.y() >= y0 && a.y() <= y1) xlo = std::min(xlo, a.x()), xhi = std::max(xhi, a.x());
            for (double y : {y0, y1}) {
              if ((a.y() - y) * (b.y() - y) < 0) {
                const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
                xlo = std::min(xlo, x), xhi = std::max(xhi, x);
              }
            }
          }
          if (xlo > xhi) continue;
          for (int col = std::max(0, int(xlo / cell_mm)); col <= std::min(sh.w - 1, int(xhi / cell_mm)); ++col) {
            mask[std::size_t(row) * std::size_t(sh.w) + std::size_t(col)] = 1;
          }
        }
      }
      // The grown mask reaches `gap` cells beyond the piece's box on every side: the gap to a
      // neighbour matters most there.
      const int gw = sh.w + 2 * gap, gh = sh.h + 2 * gap;
      std::vector<char> grown(std::size_t(gw) * std::size_t(gh), 0);
      for (int y = 0; y < sh.h; ++y) {
        for (int x = 0; x < sh.w; ++x) {
          if (!mask[std::size_t(y) * std::size_t(sh.w) + std::size_t(x)]) continue;
          sh.own.push_back({x, y});
          for (int gy = y; gy <= y + 2 * gap; ++gy) {
            for (int gx = x; gx <= x + 2 * gap; ++gx) grown[std::size_t(gy) * std::size_t(gw) + std::size_t(gx)] = 1;
          }
        }
      }
      for (int y = 0; y < gh; ++y)
        for (int x = 0; x < gw; ++x)
          if (grown[std::size_t(y) * std::size_t(gw) + std::size_t(x)]) sh.keep.push_back({x - gap, y - gap});
      // Test the cells far from the first ones early: collisions show up sooner.
      std::stable_partition(sh.keep.begin(), sh.keep.end(), [](const std::pair<int, int>& c) { return (c.first + c.second) % 7 == 0; });
      shapes.push_back(std::move(sh));
    }
    if (shapes.empty()) throw std::logic_error("unfold: a piece does not fit the bed in any turn");
    auto free_at = [&](const std::vector<char>& occ, const Shape& sh, int x, int y) {
      for (const auto& [cx, cy] : sh.keep) {
        const int gx = x + cx, gy = y + cy;
        if (gx < 0 || gy < 0 || gx >= nx || gy >= ny) continue; // in the sheet's margin: no piece there
        if (occ[std::size_t(gy) * std::size_t(nx) + std::size_t(gx)]) return false;
      }
      return true;
    };
    bool placed = false;
    for (std::size_t sheet = 0; !placed; ++sheet) {
      if (sheet == sheets_occupied.size()) sheets_occupied.emplace_back(std::size_t(nx) * std::size_t(ny), 0);
      std::vector<char>& occ = sheets_occupied[sheet];
      // Lowest row first, then leftmost, over all turns.
      int best_y = ny, best_x = nx;
      const Shape* best = nullptr;
      for (const Shape& sh : shapes) {
        for (int y = 0; y <= sh.max_y && y <= best_y; ++y) {
          bool found = false;
          for (int x = 0; x <= sh.max_x; ++x) {
            if (y == best_y && x >= best_x) break;
            if (free_at(occ, sh, x, y)) {
              best_y = y, best_x = x, best = &sh;
              found = true;
              break;
            }
          }
          if (found) break;
        }
      }
      if (!best) continue;
      for (const auto& [cx, cy] : best->own) occ[std::size_t(best_y + cy) * std::size_t(nx) + std::size_t(best_x + cx)] = 1;
      piece.positions = best->pos;
      for (auto& q : piece.positions) q += Eigen::Vector2d(m + best_x * cell_mm, m + best_y * cell_mm);
      piece.sheet = int(sheet);
      placed = true;
    }
  }
  layout.sheets = int(sheets_occupied.size());
  layout.sheet_width = options.bed_width;
  layout.sheet_height = options.bed_height;
  double area = 0;
  for (const auto& p : layout.pieces) area += p.area;
  layout.utilization = layout.sheets ? area / (layout.sheets * options.bed_width * options.bed_height) : 0;
  return layout;
}

} // namespace zipit
