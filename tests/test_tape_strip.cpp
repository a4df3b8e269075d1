#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "option_checks.hpp"
#include "zipit/plan/tape_strip.hpp"

using namespace zipit;

namespace {

bool is_number(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

TapeStripOptions options(double length, double page_height) {
  TapeStripOptions o;
  o.zipper_length = length;
  o.page_width = 210;
  o.page_height = page_height;
  return o;
}

} // namespace

TEST_CASE("tape strip: bad options are named by their field", "[plan][tape]") {
  CHECK(test::rejected_option(options(1000, 297)).empty());
  const std::vector<std::pair<std::function<void(TapeStripOptions&)>, std::string>> cases{
      {[](TapeStripOptions& o) { o.zipper_length = 0; }, "tape.zipper_length"},
      {[](TapeStripOptions& o) { o.marker_spacing = std::nan(""); }, "tape.marker_spacing"},
      {[](TapeStripOptions& o) { o.page_width = 90; }, "tape.page_width"},
      {[](TapeStripOptions& o) { o.page_height = 30; }, "tape.page_height"},
      {[](TapeStripOptions& o) { o.row_pitch = -1; }, "tape.row_pitch"},
  };
  for (const auto& [change, path] : cases) {
    TapeStripOptions o = options(1000, 297);
    change(o);
    CHECK(test::rejected_option(o) == path);
  }
}

TEST_CASE("tape strip: rows of whole marker spacings cover the zipper, pages hold what fits", "[plan][tape]") {
  for (double length : {37.0, 950.0, 10234.5}) {
    for (double height : {0.0, 297.0}) {
      INFO("length " << length << ", page height " << height);
      const TapeStripOptions o = options(length, height);
      const TapeStripLayout l = tape_strip_layout(o);
      CHECK(std::fmod(l.row_length, o.marker_spacing) == 0);
      CHECK(l.row_length <= o.page_width - 2 * o.margin);
      CHECK(l.rows * l.row_length >= length);
      CHECK((l.rows - 1) * l.row_length < length);
      CHECK(l.pages == (l.rows + l.rows_per_page - 1) / l.rows_per_page);
      if (height == 0) CHECK(l.pages == 1);
      const std::vector<PlanSheet> pages = tape_strip_pages(o);
      REQUIRE(int(pages.size()) == l.pages);

      // Every marker number once; within a row (same height) numbers lie marker_spacing apart.
      std::map<long, Eigen::Vector2d> numbers;
      double tape_drawn = 0;
      for (std::size_t p = 0; p < pages.size(); ++p) {
        const PlanSheet& page = pages[p];
        CHECK_NOTHROW(validate(page));
        for (const PlanPath& m : page.marks) {
          for (const Eigen::Vector2d& q : m.points) {
            CHECK(q.x() >= 0);
            CHECK(q.x() <= page.width_mm);
            CHECK(q.y() >= 0);
            CHECK(q.y() <= page.height_mm);
          }
          const Eigen::Vector2d d = m.points.back() - m.points.front();
          if (d.y() == 0 && d.x() > 20) tape_drawn += d.x(); // the rows (and one 100 mm scale bar)
        }
        for (const PlanText& t : page.labels) {
          if (t.angle_deg == 0 && t.height_mm == 4 && is_number(t.text)) {
            const long k = std::stol(t.text);
            CHECK(numbers.count(k) == 0);
            numbers[k] = t.position + Eigen::Vector2d(0, -1e4 * double(p)); // pages apart
          }
        }
      }
      CHECK(tape_drawn - 100.0 * double(pages.size()) == Approx(length).margin(1e-6));
      const long last = long(std::floor(length / o.marker_spacing));
      CHECK(long(numbers.size()) == last);
      for (long k = 2; k <= last; ++k) {
        if (numbers[k].y() == numbers[k - 1].y()) CHECK(numbers[k].x() - numbers[k - 1].x() == Approx(o.marker_spacing));
        else CHECK(numbers[k].y() < numbers[k - 1].y()); // the next row is below
      }
    }
  }
}
