#include "zipit/plan/label_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "zipit/plan/detail/sheet_lines.hpp"

namespace zipit {

using Eigen::Vector2d;
using detail::Grid;
using detail::SheetLines;
using detail::box_bounds;
using detail::perp;
using detail::inside;
using Box = std::array<Vector2d, 4>;

namespace {

constexpr double char_width = 0.95; // per mm of capital height
constexpr double clearance = 0.25;  // per mm of capital height, all round


// Number of UTF-8 code points (a multi-byte character is one glyph wide).
std::size_t glyphs(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xc0u) != 0x80u;
  return n;
}

// Projections of both shapes' points on the axis do not overlap.
bool separated(const Vector2d& axis, const Vector2d* a, std::size_t na, const Vector2d* b, std::size_t nb) {
  double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
  for (std::size_t i = 0; i < na; ++i) amin = std::min(amin, a[i].dot(axis)), amax = std::max(amax, a[i].dot(axis));
  for (std::size_t i = 0; i < nb; ++i) bmin = std::min(bmin, b[i].dot(axis)), bmax = std::max(bmax, b[i].dot(axis));
  return amax <= bmin || bmax <= amin;
}

} // namespace

Box label_box(const PlanText& t) {
  const double h = t.height_mm;
  const double half_w = 0.5 * char_width * h * double(glyphs(t.text)) + clearance * h;
  const double half_h = 0.5 * h + clearance * h;
  const double a = t.angle_deg * M_PI / 180;
  const Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const Vector2d c = t.position;
  return {c - half_w * u - half_h * v, c + half_w * u - half_h * v, c + half_w * u + half_h * v,
          c - half_w * u + half_h * v};
}

bool boxes_overlap(const Box& a, const Box& b) {
  for (const Box* s : {&a, &b}) {
    for (int i = 0; i < 2; ++i) {
      const Vector2d axis = perp((*s)[std::size_t(i + 1)] - (*s)[std::size_t(i)]);
      if (separated(axis, a.data(), 4, b.data(), 4)) return false;
    }
  }
  return true;
}

bool box_meets_segment(const Box& box, const Vector2d& p, const Vector2d& q) {
  const Vector2d seg[2] = {p, q};
  for (int i = 0; i < 2; ++i) {
    const Vector2d axis = perp(box[std::size_t(i + 1)] - box[std::size_t(i)]);
    if (separated(axis, box.data(), 4, seg, 2)) return false;
  }
  if ((q - p).squaredNorm() > 0 && separated(perp(q - p), box.data(), 4, seg, 2)) return false;
  return true;
}

int place_labels(PlanSheet& sheet, const std::vector<LabelRequest>& requests) {
  SheetLines lines;
  for (const PlanPath& p : sheet.cut) lines.add(p);
  for (const PlanPath& p : sheet.marks) lines.add(p);
  std::vector<Box> placed;
  Grid placed_grid(10);
  auto take = [&](const PlanText& t) {
    const Box b = label_box(t);
    Vector2d lo, hi;
    box_bounds(b, lo, hi);
    placed_grid.add(lo, hi, placed.size());
    placed.push_back(b);
    sheet.labels.push_back(t);
  };
  for (const PlanText& t : sheet.labels) { // labels already there stay where they are
    const Box b = label_box(t);
    Vector2d lo, hi;
    box_bounds(b, lo, hi);
    placed_grid.add(lo, hi, placed.size());
    placed.push_back(b);
  }
  int dropped = 0;
  for (const LabelRequest& r : requests) {
    bool done = false;
    for (std::size_t ci = 0; ci < r.candidates.size(); ++ci) {
      const PlanText& t = r.candidates[ci];
      const Box b = label_box(t);
      Vector2d lo, hi;
      box_bounds(b, lo, hi);
      if (lo.x() < 0 || lo.y() < 0 || hi.x() > sheet.width_mm || hi.y() > sheet.height_mm) continue;
      if (r.within >= 0 && ci < r.within_count && std::size_t(r.within) < sheet.cut.size() && !inside(sheet.cut[std::size_t(r.within)], t.position)) {
        continue;
      }
      if (lines.meet(b)) continue;
      if (placed_grid.any(lo, hi, [&](std::size_t k) { return boxes_overlap(b, placed[k]); })) continue;
      take(t);
      done = true;
      break;
    }
    if (!done && r.keep && !r.candidates.empty()) {
      take(r.candidates.front());
      done = true;
    }
    dropped += !done;
  }
  return dropped;
}

LabelCollisions count_label_collisions(const PlanSheet& sheet) {
  LabelCollisions c;
  SheetLines cuts;
  for (const PlanPath& p : sheet.cut) cuts.add(p);
  std::vector<Box> boxes;
  for (const PlanText& t : sheet.labels) boxes.push_back(label_box(t));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    c.label_cut += cuts.meet(boxes[i]);
    for (std::size_t j = i + 1; j < boxes.size(); ++j) c.label_label += boxes_overlap(boxes[i], boxes[j]);
  }
  return c;
}

} // namespace zipit
