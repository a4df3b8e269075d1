// Nesting on a raster of the sheets: the first piece (the zipper's start) first, then the
// others in the order below, each at the lowest, then leftmost free place on the first sheet
// where it fits, in its fitting rotation or that turned by a half or a quarter turn when it
// stays inside the bed. Pieces are long curved strips, so boxes would waste most of the sheet.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "zipit/unfold/detail/nesting.hpp"

namespace zipit::detail {

namespace {

constexpr double pi = 3.14159265358979323846;

using Cell = std::pair<int, int>;

// The raster: cells of cell_mm on the bed less its margins, nx by ny per sheet.
struct Raster {
  double cell_mm;
  int nx, ny;
  int gap; // the margin between pieces, in cells
};

// A piece in one quarter turn, lower-left at the origin, as the raster sees it.
struct Shape {
  int turn = 0; // quarter turns from the piece's fitting rotation
  std::vector<Eigen::Vector2d> pos;
  std::vector<Cell> own;  // cells the piece covers
  std::vector<Cell> keep; // the same grown by the gap: must be free
  int w = 0, h = 0;
  int max_x = 0, max_y = 0; // last lower-left cell that keeps the piece inside the bed
};

// Exact coverage per row band: the x range of each triangle within the band.
std::vector<char> coverage_mask(const PieceDraft& piece, const Shape& sh, double cell_mm) {
  std::vector<char> mask(std::size_t(sh.w) * std::size_t(sh.h), 0);
  for (const auto& t : piece.triangles) {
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
  return mask;
}

// The covered cells, and the cells that must be free: the grown mask reaches `gap` cells
// beyond the piece's box on every side, where the gap to a neighbour matters most.
void covered_and_kept_cells(const std::vector<char>& mask, int gap, Shape& sh) {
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
  std::stable_partition(sh.keep.begin(), sh.keep.end(), [](const Cell& c) { return (c.first + c.second) % 7 == 0; });
}

// The piece in each quarter turn that fits the bed (W x H).
std::vector<Shape> shapes_of(const PieceDraft& piece, double W, double H, const Raster& r) {
  std::vector<Shape> shapes;
  for (int turn = 0; turn < 4; ++turn) {
    const double c = std::cos(turn * pi / 2), sn = std::sin(turn * pi / 2);
    Shape sh;
    sh.turn = turn;
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const auto& p : piece.positions) {
      sh.pos.emplace_back(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
      lo = lo.cwiseMin(sh.pos.back()), hi = hi.cwiseMax(sh.pos.back());
    }
    // The fitting rotation fits to round-off (bed_fit_rotation's slack); so does a piece here.
    constexpr double slack = 1e-6;
    if (hi.x() - lo.x() > W + slack || hi.y() - lo.y() > H + slack) continue;
    for (auto& p : sh.pos) p -= lo;
    sh.w = int(std::floor((hi.x() - lo.x()) / r.cell_mm)) + 1;
    sh.h = int(std::floor((hi.y() - lo.y()) / r.cell_mm)) + 1;
    sh.max_x = std::max(0, int(std::floor((W - (hi.x() - lo.x())) / r.cell_mm)));
    sh.max_y = std::max(0, int(std::floor((H - (hi.y() - lo.y())) / r.cell_mm)));
    if (sh.max_x < 0 || sh.max_y < 0) continue;
    covered_and_kept_cells(coverage_mask(piece, sh, r.cell_mm), r.gap, sh);
    shapes.push_back(std::move(sh));
  }
  if (shapes.empty()) {
    throw std::logic_error("unfold: a piece does not fit the bed in its fitting rotation (" + std::to_string(W) + " x " +
                           std::to_string(H) + " mm)");
  }
  return shapes;
}

bool free_at(const std::vector<char>& occupied, const Raster& r, const Shape& sh, int x, int y) {
  for (const auto& [cx, cy] : sh.keep) {
    const int gx = x + cx, gy = y + cy;
    if (gx < 0 || gy < 0 || gx >= r.nx || gy >= r.ny) continue; // in the sheet's margin: no piece there
    if (occupied[std::size_t(gy) * std::size_t(r.nx) + std::size_t(gx)]) return false;
  }
  return true;
}

// The lowest, then leftmost free place on one sheet over all turns: its shape or null.
const Shape* lowest_place(const std::vector<char>& occupied, const Raster& r, const std::vector<Shape>& shapes,
                          int& best_x, int& best_y) {
  best_y = r.ny, best_x = r.nx;
  const Shape* best = nullptr;
  for (const Shape& sh : shapes) {
    for (int y = 0; y <= sh.max_y && y <= best_y; ++y) {
      bool found = false;
      for (int x = 0; x <= sh.max_x; ++x) {
        if (y == best_y && x >= best_x) break;
        if (free_at(occupied, r, sh, x, y)) {
          best_y = y, best_x = x, best = &sh;
          found = true;
          break;
        }
      }
      if (found) break;
    }
  }
  return best;
}

} // namespace

int nest_pieces(std::vector<PieceDraft>& pieces, const UnfoldOptions& options, double& roll_length) {
  const bool roll = options.roll_width > 0;
  const double m = options.margin;
  const double W = (roll ? options.roll_width : options.bed_width) - 2 * m;
  double H = roll ? W * 2 / 3 : options.bed_height - 2 * m;
  Raster r;
  r.cell_mm = std::max(0.5, std::sqrt(W * H / 60000.0));
  r.gap = int(std::ceil(m / r.cell_mm));
  if (roll) {
    // Long enough for every piece stacked one above the other in its fitting rotation.
    H = 0;
    for (const PieceDraft& piece : pieces) {
      double h = 0;
      for (const auto& p : piece.positions) h = std::max(h, p.y());
      H += h + m + r.cell_mm;
    }
  }
  r.nx = int(std::ceil(W / r.cell_mm)) + 1, r.ny = int(std::ceil(H / r.cell_mm)) + 1;
  std::vector<std::vector<char>> sheets_occupied;
  // The start first, so P1 and START are on sheet 1; then by area, largest first.
  std::vector<int> order(pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  if (order.size() > 1) {
    std::stable_sort(order.begin() + 1, order.end(),
                     [&](int a, int b) { return pieces[std::size_t(a)].area > pieces[std::size_t(b)].area; });
  }
  double top = 0;
  for (int i : order) {
    PieceDraft& piece = pieces[std::size_t(i)];
    const std::vector<Shape> shapes = shapes_of(piece, W, H, r);
    for (std::size_t sheet = 0;; ++sheet) {
      if (sheet == sheets_occupied.size()) sheets_occupied.emplace_back(std::size_t(r.nx) * std::size_t(r.ny), 0);
      std::vector<char>& occupied = sheets_occupied[sheet];
      int x = 0, y = 0;
      const Shape* best = lowest_place(occupied, r, shapes, x, y);
      if (!best) {
        if (roll) throw std::logic_error("unfold: a piece found no place on the roll");
        continue;
      }
      for (const auto& [cx, cy] : best->own) occupied[std::size_t(y + cy) * std::size_t(r.nx) + std::size_t(x + cx)] = 1;
      piece.positions = best->pos;
      for (auto& q : piece.positions) {
        q += Eigen::Vector2d(m + x * r.cell_mm, m + y * r.cell_mm);
        top = std::max(top, q.y());
      }
      piece.rotation = std::fmod(piece.rotation + best->turn * pi / 2, 2 * pi);
      piece.sheet = int(sheet);
      break;
    }
  }
  roll_length = roll ? top + m : 0;
  return int(sheets_occupied.size());
}

} // namespace zipit::detail
