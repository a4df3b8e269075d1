#include "zipit/plan/sheet_furniture.hpp"

#include <algorithm>
#include <cmath>

#include "zipit/plan/detail/sheet_lines.hpp"
#include "zipit/plan/label_layout.hpp"

namespace zipit {

using Eigen::Vector2d;
using Box = std::array<Vector2d, 4>;
using detail::inside;

namespace {

std::string whole(double v) {
  const double r = std::round(v);
  if (std::abs(v - r) < 1e-9) return std::to_string(long(r));
  std::string s = std::to_string(std::round(v * 10) / 10);
  return s.substr(0, s.find('.') + 2);
}

// Labels and lines laid out around (0, 0) (the block's top-left corner), to be moved as one.
struct Block {
  std::vector<PlanText> labels;
  std::vector<PlanPath> paths;
  Vector2d lo = Vector2d::Zero(), hi = Vector2d::Zero(); // extent, clearance included

  void fit() {
    bool first = true;
    auto grow = [&](const Vector2d& p) {
      if (first) lo = hi = p, first = false;
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    };
    for (const PlanText& t : labels) {
      for (const Vector2d& c : label_box(t)) grow(c);
    }
    for (const PlanPath& p : paths) std::for_each(p.points.begin(), p.points.end(), grow);
    lo.array() -= 1;
    hi.array() += 1;
  }
};

class FreeSpace {
public:
  explicit FreeSpace(const PlanSheet& sheet) : sheet_(sheet) {
    for (const PlanPath& p : sheet.cut) lines_.add(p);
    for (const PlanPath& p : sheet.marks) lines_.add(p);
    for (const PlanText& t : sheet.labels) labels_.push_back(label_box(t));
  }

  // The first top-left corner, scanning rows from the top of the sheet, where the block fits.
  bool find(const Block& b, Vector2d& at) const {
    const double margin = 3, step = 5;
    const Vector2d size = b.hi - b.lo;
    for (double y = sheet_.height_mm - margin; y - size.y() >= margin; y -= step) {
      for (double x = margin; x + size.x() <= sheet_.width_mm - margin; x += step) {
        const Vector2d shift = Vector2d(x, y) - Vector2d(b.lo.x(), b.hi.y());
        const Box box{b.lo + shift, Vector2d(b.hi.x(), b.lo.y()) + shift, b.hi + shift, Vector2d(b.lo.x(), b.hi.y()) + shift};
        if (lines_.meet(box)) continue;
        bool clear = true;
        for (const Box& l : labels_) clear = clear && !boxes_overlap(box, l);
        const Vector2d centre = 0.5 * (box[0] + box[2]);
        for (const PlanPath& p : sheet_.cut) clear = clear && !inside(p, centre);
        if (!clear) continue;
        at = shift;
        return true;
      }
    }
    return false;
  }

private:
  const PlanSheet& sheet_;
  detail::SheetLines lines_;
  std::vector<Box> labels_;
};

// Places the block on the sheet; false if it fits nowhere. first_label / first_mark: where its
// items start in the sheet's lists.
bool put(PlanSheet& sheet, Block b, std::size_t& first_label, std::size_t& first_mark) {
  b.fit();
  Vector2d shift;
  if (!FreeSpace(sheet).find(b, shift)) return false;
  first_label = sheet.labels.size();
  first_mark = sheet.marks.size();
  for (PlanText t : b.labels) {
    t.position += shift;
    sheet.labels.push_back(t);
  }
  for (PlanPath p : b.paths) {
    for (Vector2d& q : p.points) q += shift;
    sheet.marks.push_back(p);
  }
  return true;
}

} // namespace

std::string sheet_title(const SheetFurniture& f, const PlanSheet& sheet) {
  std::string model = f.model;
  for (char& c : model) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?'; // a label is one line
  }
  return model + " - sheet " + std::to_string(f.sheet) + " of " + std::to_string(f.sheets) + " - bed " +
         whole(sheet.width_mm) + " x " + whole(sheet.height_mm) + " mm";
}

int add_sheet_furniture(PlanSheet& sheet, const SheetFurniture& f) {
  const double h = f.text_mm;
  int missing = 0;
  std::size_t label = 0, mark = 0;

  Block title;
  title.labels.push_back({Vector2d(0, 0), 1.5 * h, 0, sheet_title(f, sheet)});
  if (put(sheet, title, label, mark)) sheet.title = int(label); else ++missing;

  // The scale bar: 100 mm between two end ticks, its length written over it.
  Block scale;
  scale.paths.push_back({{Vector2d(0, 0), Vector2d(100, 0)}, false});
  scale.paths.push_back({{Vector2d(0, -0.5 * h), Vector2d(0, 0.5 * h)}, false});
  scale.paths.push_back({{Vector2d(100, -0.5 * h), Vector2d(100, 0.5 * h)}, false});
  scale.labels.push_back({Vector2d(50, 1.3 * h), h, 0, "100 mm"});
  if (put(sheet, scale, label, mark)) sheet.scale_bar = int(mark); else ++missing;

  // The legend: one block where there is room, else line by line wherever each fits.
  const double lh = 0.75 * h;
  const std::vector<std::string> lines{
      "red: cut through - blue: engrave",
      "1, 2, 3 ...: zipper marks, one every " + whole(f.marker_spacing) + " mm",
      "tape A / tape B: sew this edge to that zipper tape",
      "zipping: mark k of tape A meets mark k of tape B",
      "START / END: ends of the zipper, on both tapes",
      "Pn: piece n - Cn: sew to the other edge Cn"};
  auto line_at = [&](const std::string& text, double y) {
    // Left-aligned: each line centred on half its own width.
    const Box b = label_box(PlanText{Vector2d::Zero(), lh, 0, text});
    return PlanText{Vector2d(0.5 * (b[1].x() - b[0].x()), y), lh, 0, text};
  };
  Block legend;
  for (std::size_t i = 0; i < lines.size(); ++i) legend.labels.push_back(line_at(lines[i], -1.7 * lh * double(i)));
  if (!put(sheet, legend, label, mark)) {
    for (const std::string& text : lines) {
      Block one;
      one.labels.push_back(line_at(text, 0));
      if (!put(sheet, one, label, mark)) {
        ++missing;
        break;
      }
    }
  }
  return missing;
}

} // namespace zipit
