// Nesting on a raster of the sheets, with free rotation.
//
// Pieces are long curved strips: their boxes would waste most of a sheet, and a strip that is
// longer than the bed's side only fits near the diagonal, so a nester limited to quarter turns
// leaves most sheets empty. Here each piece is rasterized (conservatively: every cell a
// triangle touches) in every turn that fits the bed (a turn every few degrees, plus small
// tilts of its own fitting rotation), and placed where its centre of area sits lowest on the
// first sheet with room, over all those turns: strips settle side by side and into each
// other's concavities. A cell test against the sheet's free runs keeps the margin between
// pieces. A few piece orders are tried (zipper order, and the start first then the largest);
// the one with the fewest sheets wins, zipper order on a tie.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "zipit/unfold/detail/nesting.hpp"

namespace zipit::detail {

namespace {

constexpr double pi = 3.14159265358979323846;

// The raster: cells of `cell` mm on the bed less its margins, nx by ny per sheet.
struct Raster {
  double cell = 1;
  int nx = 0, ny = 0;
  int gap = 0; // the margin between pieces, in cells
};

// Cells [lo, hi] of one raster row.
struct Run {
  int row, lo, hi;
};

// A piece in one turn, lower-left at the origin, as the raster sees it.
struct Shape {
  double turn = 0;                 // radians added to the piece's rotation
  std::vector<Eigen::Vector2d> pos; // mm, turned and moved to the origin
  std::vector<Run> own;            // cells the piece covers
  std::vector<Run> keep;           // the same grown by the gap: must be free
  int max_x = 0, max_y = 0;        // last lower-left cell that keeps the piece inside the bed
  double centre_y = 0;             // mean row of the covered cells
  long cells = 0;                  // covered cells
};

// Exact coverage per row band: the x range of each triangle within the band.
std::vector<char> coverage_mask(const PieceDraft& piece, const std::vector<Eigen::Vector2d>& pos, int w, int h,
                                double cell) {
  std::vector<char> mask(std::size_t(w) * std::size_t(h), 0);
  for (const auto& t : piece.triangles) {
    const Eigen::Vector2d q[3] = {pos[std::size_t(t[0])], pos[std::size_t(t[1])], pos[std::size_t(t[2])]};
    const double ylo = std::min({q[0].y(), q[1].y(), q[2].y()}), yhi = std::max({q[0].y(), q[1].y(), q[2].y()});
    for (int row = std::max(0, int(ylo / cell)); row <= std::min(h - 1, int(yhi / cell)); ++row) {
      const double y0 = std::max(ylo, row * cell), y1 = std::min(yhi, (row + 1) * cell);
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
      for (int col = std::max(0, int(xlo / cell)); col <= std::min(w - 1, int(xhi / cell)); ++col) {
        mask[std::size_t(row) * std::size_t(w) + std::size_t(col)] = 1;
      }
    }
  }
  return mask;
}

std::vector<Run> runs_of(const std::vector<char>& mask, int w, int h, int dx, int dy) {
  std::vector<Run> runs;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w;) {
      if (!mask[std::size_t(y) * std::size_t(w) + std::size_t(x)]) {
        ++x;
        continue;
      }
      const int lo = x;
      while (x < w && mask[std::size_t(y) * std::size_t(w) + std::size_t(x)]) ++x;
      runs.push_back({y + dy, lo + dx, x - 1 + dx});
    }
  }
  return runs;
}

// The piece turned by `turn` from its current frame, if it fits W x H then.
bool make_shape(const PieceDraft& piece, double turn, double W, double H, const Raster& r, Shape& sh) {
  const double c = std::cos(turn), s = std::sin(turn);
  sh = Shape();
  sh.turn = turn;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& p : piece.positions) {
    sh.pos.emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    lo = lo.cwiseMin(sh.pos.back()), hi = hi.cwiseMax(sh.pos.back());
  }
  // The fitting rotation fits to round-off (bed_fit_rotation's slack); so does a piece here.
  constexpr double slack = 1e-6;
  const Eigen::Vector2d size = hi - lo;
  if (size.x() > W + slack || size.y() > H + slack) return false;
  for (auto& p : sh.pos) p -= lo;
  const int w = int(std::floor(size.x() / r.cell)) + 1, h = int(std::floor(size.y() / r.cell)) + 1;
  sh.max_x = std::max(0, int(std::floor((W - size.x()) / r.cell)));
  sh.max_y = std::max(0, int(std::floor((H - size.y()) / r.cell)));
  const std::vector<char> mask = coverage_mask(piece, sh.pos, w, h, r.cell);
  sh.own = runs_of(mask, w, h, 0, 0);
  double rows = 0;
  for (const Run& run : sh.own) {
    sh.cells += run.hi - run.lo + 1;
    rows += double(run.hi - run.lo + 1) * run.row;
  }
  sh.centre_y = sh.cells ? rows / double(sh.cells) : 0;
  // Grown by the gap in both directions (a square: conservative on the diagonal).
  const int g = r.gap, gw = w + 2 * g, gh = h + 2 * g;
  std::vector<char> across(std::size_t(gw) * std::size_t(h), 0), grown(std::size_t(gw) * std::size_t(gh), 0);
  for (const Run& run : sh.own) {
    for (int x = run.lo; x <= run.hi + 2 * g; ++x) across[std::size_t(run.row) * std::size_t(gw) + std::size_t(x)] = 1;
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < gw; ++x) {
      if (!across[std::size_t(y) * std::size_t(gw) + std::size_t(x)]) continue;
      for (int gy = y; gy <= y + 2 * g; ++gy) grown[std::size_t(gy) * std::size_t(gw) + std::size_t(x)] = 1;
    }
  }
  sh.keep = runs_of(grown, gw, gh, -g, -g);
  // Rows far apart first: a collision shows up after few tests.
  std::stable_sort(sh.keep.begin(), sh.keep.end(), [](const Run& a, const Run& b) {
    return std::make_pair((a.row + 64) % 8, a.row) < std::make_pair((b.row + 64) % 8, b.row);
  });
  return true;
}

// The turns tried: every `step` around the circle, and small tilts of the piece's own fitting
// rotation and its half turn (a strip that just fits the bed fits only near those).
std::vector<Shape> shapes_of(const PieceDraft& piece, double W, double H, const Raster& r) {
  std::vector<double> turns;
  const double step = 5 * pi / 180;
  for (int k = 0; k < 72; ++k) turns.push_back(k * step);
  for (double tilt : {-2.5, -1.0, 1.0, 2.5}) turns.push_back(tilt * pi / 180), turns.push_back(pi + tilt * pi / 180);
  std::vector<Shape> shapes;
  Shape sh;
  for (double t : turns) {
    if (make_shape(piece, t, W, H, r, sh)) shapes.push_back(std::move(sh));
  }
  if (shapes.empty()) {
    throw std::logic_error("unfold: a piece does not fit the bed in its fitting rotation (" + std::to_string(W) + " x " +
                           std::to_string(H) + " mm)");
  }
  return shapes;
}

// One sheet's raster: per cell whether a piece covers it, and how many free cells follow it in
// its row (itself included), which answers "is this run free" in one look.
class SheetRaster {
public:
  SheetRaster(int nx, int ny) : nx_(nx), ny_(ny), occupied_(std::size_t(nx) * std::size_t(ny), 0), free_right_(occupied_.size()) {
    for (int y = 0; y < ny_; ++y) refresh(y);
    free_cells_ = long(nx) * long(ny);
  }
  long free_cells() const { return free_cells_; }

  bool fits(const Shape& sh, int x, int y) const {
    for (const Run& run : sh.keep) {
      const int gy = y + run.row;
      if (gy < 0 || gy >= ny_) continue; // in the sheet's margin: no piece there
      const int lo = std::max(0, x + run.lo), hi = std::min(nx_ - 1, x + run.hi);
      if (lo > hi) continue;
      if (free_right_[std::size_t(gy) * std::size_t(nx_) + std::size_t(lo)] < hi - lo + 1) return false;
    }
    return true;
  }

  void put(const Shape& sh, int x, int y) {
    std::vector<int> rows;
    for (const Run& run : sh.own) {
      const int gy = y + run.row;
      for (int gx = x + run.lo; gx <= x + run.hi; ++gx) {
        char& c = occupied_[std::size_t(gy) * std::size_t(nx_) + std::size_t(gx)];
        free_cells_ -= c == 0;
        c = 1;
      }
      if (rows.empty() || rows.back() != gy) rows.push_back(gy);
    }
    for (int gy : rows) refresh(gy); // after all runs of a row are in
  }

private:
  void refresh(int y) {
    int run = 0;
    for (int x = nx_ - 1; x >= 0; --x) {
      const std::size_t i = std::size_t(y) * std::size_t(nx_) + std::size_t(x);
      run = occupied_[i] ? 0 : run + 1;
      free_right_[i] = run;
    }
  }
  int nx_, ny_;
  std::vector<char> occupied_;
  std::vector<int> free_right_;
  long free_cells_ = 0;
};

// Where a piece goes on one sheet: its shape and lower-left cell.
struct Place {
  const Shape* shape = nullptr;
  int x = 0, y = 0;
  double score = 1e300;
};

// The place with the lowest centre of area over all turns (then the leftmost).
Place lowest_place(const SheetRaster& sheet, const std::vector<Shape>& shapes) {
  Place best;
  for (const Shape& sh : shapes) {
    if (sh.cells > sheet.free_cells()) continue;
    for (int y = 0; y <= sh.max_y && y + sh.centre_y < best.score; ++y) {
      bool found = false;
      for (int x = 0; x <= sh.max_x; ++x) {
        if (!sheet.fits(sh, x, y)) continue;
        const double score = y + sh.centre_y + 1e-6 * x;
        if (score < best.score) best = {&sh, x, y, score};
        found = true;
        break;
      }
      if (found) break;
    }
  }
  return best;
}

struct Nesting {
  std::vector<Place> places; // per piece
  std::vector<int> sheet_of; // per piece
  int sheets = 0;
};

Nesting nest_in_order(const std::vector<std::vector<Shape>>& shapes, const std::vector<int>& order, const Raster& r,
                      bool roll) {
  Nesting n;
  n.places.resize(shapes.size());
  n.sheet_of.assign(shapes.size(), 0);
  std::vector<SheetRaster> sheets;
  for (int i : order) {
    for (std::size_t s = 0;; ++s) {
      if (s == sheets.size()) sheets.emplace_back(r.nx, r.ny);
      const Place p = lowest_place(sheets[s], shapes[std::size_t(i)]);
      if (!p.shape) {
        if (roll) throw std::logic_error("unfold: a piece found no place on the roll");
        if (s + 1 == sheets.size() && sheets[s].free_cells() == long(r.nx) * long(r.ny)) {
          throw std::logic_error("unfold: a piece found no place on an empty sheet");
        }
        continue;
      }
      sheets[s].put(*p.shape, p.x, p.y);
      n.places[std::size_t(i)] = p;
      n.sheet_of[std::size_t(i)] = int(s);
      break;
    }
  }
  n.sheets = int(sheets.size());
  return n;
}

} // namespace

int nest_pieces(std::vector<PieceDraft>& pieces, const UnfoldOptions& options, double& roll_length) {
  const bool roll = options.roll_width > 0;
  const double m = options.margin;
  const double W = (roll ? options.roll_width : options.bed_width) - 2 * m;
  double H = roll ? 0 : options.bed_height - 2 * m;
  Raster r;
  r.cell = std::max(0.25, std::sqrt(W * (roll ? W * 2 / 3 : H) / 60000.0));
  r.gap = int(std::ceil(m / r.cell));
  if (roll) {
    // Long enough for every piece stacked one above the other in its fitting rotation.
    for (const PieceDraft& piece : pieces) {
      double h = 0;
      for (const auto& p : piece.positions) h = std::max(h, p.y());
      H += h + m + 3 * r.cell;
    }
  }
  r.nx = int(std::ceil(W / r.cell)) + 1, r.ny = int(std::ceil(H / r.cell)) + 1;
  std::vector<std::vector<Shape>> shapes;
  for (const PieceDraft& piece : pieces) shapes.push_back(shapes_of(piece, W, H, r));

  // Zipper order, and the start first then the largest: P1 (the zipper's start) always first,
  // so it and START are on sheet 1.
  std::vector<int> zipper(pieces.size());
  std::iota(zipper.begin(), zipper.end(), 0);
  std::vector<int> largest = zipper;
  if (largest.size() > 1) {
    std::stable_sort(largest.begin() + 1, largest.end(),
                     [&](int a, int b) { return pieces[std::size_t(a)].area > pieces[std::size_t(b)].area; });
  }
  Nesting best = nest_in_order(shapes, zipper, r, roll);
  if (!roll && best.sheets > 1 && largest != zipper) {
    Nesting n = nest_in_order(shapes, largest, r, roll);
    if (n.sheets < best.sheets) best = std::move(n);
  }

  double top = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    PieceDraft& piece = pieces[i];
    const Place& p = best.places[i];
    piece.positions = p.shape->pos;
    for (auto& q : piece.positions) {
      q += Eigen::Vector2d(m + p.x * r.cell, m + p.y * r.cell);
      top = std::max(top, q.y());
    }
    piece.rotation = std::fmod(piece.rotation + p.shape->turn, 2 * pi);
    piece.sheet = best.sheet_of[i];
  }
  roll_length = roll ? top + m : 0;
  return best.sheets;
}

} // namespace zipit::detail
