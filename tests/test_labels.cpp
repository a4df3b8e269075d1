#include <catch2/catch.hpp>

#include <sstream>

#include "test_support.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/decompose/labels.hpp"
#include "zipit/mesh/shapes.hpp"

using namespace zipit;
using Catch::Matchers::Contains;

namespace {
FaceLabels parse(const std::string& text, std::size_t faces) {
  std::istringstream in(text);
  return parse_labels(in, faces, "t.labels");
}
} // namespace

TEST_CASE("labels: write then read gives the same labels", "[labels]") {
  test::ScratchDir dir;
  TShapeOptions o;
  o.resolution = 4;
  o.closed = true; // has -1 labels too
  const TShape tee = make_t_shape(o);
  write_labels(dir / "t.labels", tee.labels, "the paper's T\nthree regions");
  CHECK(read_labels(dir / "t.labels", tee.mesh.number_of_faces()) == tee.labels);
  CHECK_FALSE(std::filesystem::exists(dir / "t.labels.tmp"));

  std::ifstream in(dir / "t.labels");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.rfind("# zipit face labels", 0) == 0);
  CHECK_THAT(text, Contains("# the paper's T\n# three regions\n"));
}

TEST_CASE("labels: comments, blank lines and several labels per line are accepted", "[labels]") {
  CHECK(parse("# header\n\n0 0 1   # two cylinders\n\t1 -1\r\n+2 #\n2", 7) ==
        FaceLabels{0, 0, 1, 1, -1, 2, 2});
  CHECK(parse("0#no space before the comment\n", 1) == FaceLabels{0});
}

TEST_CASE("labels: a UTF-8 byte-order mark is skipped, UTF-16 is named", "[labels]") {
  CHECK(parse("\xEF\xBB\xBF" "0 1\n1\n", 3) == FaceLabels{0, 1, 1});
  CHECK(parse("\xEF\xBB\xBF# comment first\n0\n", 1) == FaceLabels{0});
  REQUIRE_THROWS_WITH(parse(std::string("\xFF\xFE" "0\0 \0", 6), 1), Contains("t.labels is UTF-16"));
  // Only at the start: a mark inside the text is an error like any other stray bytes.
  REQUIRE_THROWS_WITH(parse("0\n\xEF\xBB\xBF" "1\n", 2), Contains("line 2:") && Contains("is not an integer"));
}

TEST_CASE("labels: bad text is refused with the line number and the problem", "[labels][errors]") {
  SECTION("not an integer") {
    REQUIRE_THROWS_WITH(parse("0 0\n1 1.5\n", 4), Contains("t.labels, line 2: '1.5' is not an integer"));
    REQUIRE_THROWS_WITH(parse("# c\n\nabc 0\n", 2), Contains("line 3: 'abc' is not an integer"));
    REQUIRE_THROWS_WITH(parse("0 3x\n", 2), Contains("line 1: '3x' is not an integer"));
    REQUIRE_THROWS_WITH(parse("0 - 1\n", 3), Contains("line 1: '-' is not an integer"));
  }
  SECTION("too large for an int") {
    REQUIRE_THROWS_WITH(parse("0\n1\n99999999999\n", 3),
                        Contains("line 3: '99999999999' is too large for a label"));
  }
  SECTION("negative other than -1") {
    REQUIRE_THROWS_WITH(parse("0 1\n-2\n", 3),
                        Contains("line 2: label -2 is not allowed") &&
                            Contains("use -1 to remove a face, 0, 1, 2, ... for cylinders"));
  }
  SECTION("fewer labels than faces") {
    REQUIRE_THROWS_WITH(parse("0 0\n1\n\n", 5),
                        Contains("only 3 labels (the last on line 2)") && Contains("the mesh has 5 faces"));
  }
  SECTION("more labels than faces") {
    REQUIRE_THROWS_WITH(parse("0 0\n1 1\n1 0 0\n", 4),
                        Contains("t.labels, line 3: label number 5 is one too many") &&
                            Contains("there are 7 labels but the mesh has 4 faces"));
  }
  SECTION("gap in the cylinder labels") {
    REQUIRE_THROWS_WITH(parse("0 1\n1\n-1\n3 0\n3\n", 7),
                        Contains("line 4: label 3 is used but label 2 never is") &&
                            Contains("number cylinders 0, 1, 2, ... without gaps"));
    REQUIRE_THROWS_WITH(parse("1 1\n", 2), Contains("line 1: label 1 is used but label 0 never is"));
  }
  SECTION("every face removed") {
    REQUIRE_THROWS_WITH(parse("-1 -1\n-1\n", 3), Contains("t.labels: every one of the 3 faces is labelled -1"));
  }
}

TEST_CASE("labels: bad files are refused with a message naming the file", "[labels][errors]") {
  test::ScratchDir dir;
  SECTION("missing file") {
    REQUIRE_THROWS_WITH(read_labels(dir / "nope.labels", 3), Contains("nope.labels' does not exist"));
  }
  SECTION("directory") {
    std::filesystem::create_directories(dir / "folder.labels");
    REQUIRE_THROWS_WITH(read_labels(dir / "folder.labels", 3), Contains("is a directory"));
  }
  SECTION("a symbolic link loop is named by the system's reason") {
    std::filesystem::create_symlink(dir / "b.labels", dir / "a.labels");
    std::filesystem::create_symlink(dir / "a.labels", dir / "b.labels");
    REQUIRE_THROWS_WITH(read_labels(dir / "a.labels", 3),
                        Contains("cannot read labels file") && Contains("symbolic links") && !Contains("does not exist"));
  }
  SECTION("empty file") {
    REQUIRE_THROWS_WITH(read_labels(test::write_text(dir / "e.labels", ""), 3),
                        Contains("e.labels' holds no labels (0 labels") && Contains("the mesh has 3 faces"));
    REQUIRE_THROWS_WITH(read_labels(test::write_text(dir / "c.labels", "# only a comment\n"), 3),
                        Contains("holds no labels (0 labels, 1 lines)"));
  }
  SECTION("errors inside the file name the file and the line") {
    REQUIRE_THROWS_WITH(read_labels(test::write_text(dir / "b.labels", "0\n0\nx\n"), 3),
                        Contains("labels file '") && Contains("b.labels', line 3: 'x' is not an integer"));
  }
  SECTION("unwritable path") {
    REQUIRE_THROWS_WITH(write_labels(dir / "no/such/folder/t.labels", {0, 0}), Contains("does not exist"));
    std::filesystem::create_directories(dir / "taken");
    REQUIRE_THROWS_WITH(write_labels(dir / "taken", {0, 0}), Contains("cannot write labels file"));
    CHECK_FALSE(std::filesystem::exists(dir / "taken.tmp"));
  }
  SECTION("invalid labels are not written") {
    REQUIRE_THROWS_WITH(write_labels(dir / "g.labels", {0, 2}), Contains("face 1: label 2 is used but label 1"));
    CHECK_FALSE(std::filesystem::exists(dir / "g.labels"));
  }
}

TEST_CASE("labels: check_labels names the face instead of a line", "[labels][errors]") {
  CHECK_NOTHROW(check_labels({0, -1, 1, 0}, 4));
  REQUIRE_THROWS_WITH(check_labels({0, 1}, 3), Contains("2 labels for a mesh of 3 faces"));
  REQUIRE_THROWS_WITH(check_labels({0, 1, -5}, 3), Contains("face 2: label -5 is not allowed"));
  REQUIRE_THROWS_WITH(check_labels({0, 3, 1}, 3), Contains("face 1: label 3 is used but label 2 never is"));
  REQUIRE_THROWS_WITH(check_labels({-1, -1}, 2), Contains("every one of the 2 faces is labelled -1"));
}
