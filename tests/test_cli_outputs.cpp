// `zipit make`'s output folder holds exactly its run's files (the manifest), and the files for
// the person who sews: plans.pdf (read back with poppler), sewing.svg and tape.svg.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>

#include "cli_support.hpp"
#include "pdf_reader.hpp"
#include "test_support.hpp"

#ifdef ZIPIT_CLI_PATH
#include <nlohmann/json.hpp>

using nlohmann::json;
using zipit::test::entries;
using zipit::test::quoted;
using zipit::test::t_shape_args;
namespace fs = std::filesystem;
namespace test = zipit::test;
namespace pdf = zipit::test::pdf;

namespace {

json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

test::Run make(const fs::path& out, const std::string& extra, const test::ScratchDir& dir) {
  return test::zipit_cli("make " + t_shape_args() + " --quiet --out " + quoted(out) + " " + extra, dir);
}

// What the folder holds: every file's name and bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = test::read_text(e.path());
  return files;
}

// The files report.json names, and the manifest.
std::set<std::string> reported_files(const fs::path& out) {
  const json report = read_json(out / "report.json");
  std::set<std::string> names{".zipit-manifest"};
  for (const auto& f : report["files"]) names.insert(f.get<std::string>());
  return names;
}

bool has_sheet(const std::set<std::string>& names, int k) {
  return names.count("sheet-" + std::string(k < 10 ? "0" : "") + std::to_string(k) + ".svg") > 0;
}

} // namespace

TEST_CASE("cli make: a used --out ends up holding exactly the new run's files", "[cli][make][out]") {
  test::ScratchDir dir;
  const fs::path out = dir / "out";
  REQUIRE(make(out, "--bed 250x250", dir).exit_code == 0);
  const std::set<std::string> first = entries(out);
  const int many = read_json(out / "report.json")["unfold"]["sheets"].get<int>();
  CHECK(first == reported_files(out));
  CHECK(first.count("plans.pdf") + first.count("sewing.svg") + first.count("tape.svg") == 3);

  const test::Run second = make(out, "", dir);
  INFO(second.err);
  REQUIRE(second.exit_code == 0);
  const int few = read_json(out / "report.json")["unfold"]["sheets"].get<int>();
  REQUIRE(many > few); // otherwise this test shows nothing
  const std::set<std::string> now = entries(out);
  CHECK(now == reported_files(out));
  CHECK(has_sheet(now, few));
  CHECK_FALSE(has_sheet(now, few + 1));
  CHECK(test::read_text(out / ".zipit-manifest").find("sheet-" + std::string(many < 10 ? "0" : "") +
                                                      std::to_string(many) + ".svg") == std::string::npos);
  CHECK(entries(dir.path()) == std::set<std::string>{"out", "stdout.txt", "stderr.txt"}); // no staging left
}

TEST_CASE("cli make: a --out with a file zipit did not write is refused, unless --force", "[cli][make][out]") {
  test::ScratchDir dir;
  const fs::path out = dir / "out";
  REQUIRE(make(out, "--bed 250x250", dir).exit_code == 0);
  test::write_text(out / "notes.txt", "mine\n");
  const std::map<std::string, std::string> before = snapshot(out);

  const test::Run refused = make(out, "", dir);
  test::check_one_line_error(refused, "'notes.txt'");
  CHECK_THAT(refused.err, Catch::Matchers::Contains("--force"));
  CHECK(snapshot(out) == before); // nothing changed
  CHECK(entries(dir.path()) == std::set<std::string>{"out", "stdout.txt", "stderr.txt"});

  const test::Run forced = make(out, "--force", dir);
  INFO(forced.err);
  REQUIRE(forced.exit_code == 0);
  std::set<std::string> expected = reported_files(out);
  expected.insert("notes.txt"); // left alone: zipit removes only files it wrote
  CHECK(entries(out) == expected);
  CHECK(test::read_text(out / "notes.txt") == "mine\n");
  CHECK(test::read_text(out / ".zipit-manifest").find("notes.txt") == std::string::npos);
}

TEST_CASE("cli make: a manifest naming files outside --out removes nothing there", "[cli][make][out]") {
  test::ScratchDir dir;
  const fs::path out = dir / "out";
  fs::create_directories(out);
  test::write_text(dir / "victim.txt", "keep\n");
  test::write_text(out / ".zipit-manifest", "../victim.txt\n" + (dir / "victim.txt").string() + "\n");
  const test::Run run = make(out, "", dir);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(test::read_text(dir / "victim.txt") == "keep\n");
  CHECK(entries(out) == reported_files(out));
}

TEST_CASE("cli make: plans.pdf has a page per sheet at bed size, then the guide and the tape", "[cli][make][pdf]") {
  test::ScratchDir dir;
  const fs::path out = dir / "out";
  const test::Run run = make(out, "", dir);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json report = read_json(out / "report.json");
  if (report["pdf"].is_null()) {
    WARN("zipit was built without cairo: no plans.pdf");
    return;
  }
  const int sheets = report["unfold"]["sheets"].get<int>();
  const int guide = report["pdf"]["guide_pages"].get<int>(), tape = report["pdf"]["tape_pages"].get<int>();
  CHECK(guide >= 1);
  CHECK(tape >= 1);
  CHECK(report["pdf"]["pages"].get<int>() == sheets + guide + tape);
  CHECK(report["sewing"]["steps"].size() == report["unfold"]["pieces"].get<std::size_t>());
  CHECK(report["tape"]["rows"].get<int>() >= 1);
  if (!pdf::poppler_available()) {
    WARN("pdfinfo/pdftoppm not found (Debian poppler-utils): PDF read-back skipped");
    return;
  }
  const pdf::Info info = pdf::read_info(out / "plans.pdf", dir);
  INFO(info.text);
  REQUIRE(info.ok);
  CHECK(info.pages == sheets + guide + tape);
  for (int p = 0; p < info.pages; ++p) {
    INFO("page " << p + 1);
    CHECK(info.sizes[std::size_t(p)].width_pt == Approx(pdf::pt(600)).margin(0.01));
    CHECK(info.sizes[std::size_t(p)].height_pt == Approx(pdf::pt(400)).margin(0.01));
  }
  CHECK(pdf::render(out / "plans.pdf", 1, 20, dir).dark() > 100);
  CHECK(pdf::render(out / "plans.pdf", info.pages, 20, dir).dark() > 100);
  CHECK(test::tags_balanced(test::read_text(out / "sewing.svg")));
  CHECK(test::tags_balanced(test::read_text(out / "tape.svg")));
}

TEST_CASE("cli make: --paper letter tiles plans.pdf onto Letter pages", "[cli][make][pdf]") {
  test::ScratchDir dir;
  const fs::path out = dir / "out";
  const test::Run run = make(out, "--paper letter", dir);
  if (run.exit_code == 2 && run.err.find("without cairo") != std::string::npos) {
    WARN("zipit was built without cairo: --paper is refused");
    return;
  }
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json report = read_json(out / "report.json");
  CHECK(report["pdf"]["paper"] == "letter");
  int tiles = 0;
  for (const auto& t : report["pdf"]["tiles_per_sheet"]) tiles += t[0].get<int>() * t[1].get<int>();
  CHECK(tiles > report["unfold"]["sheets"].get<int>());
  if (!pdf::poppler_available()) return;
  const pdf::Info info = pdf::read_info(out / "plans.pdf", dir);
  INFO(info.text);
  REQUIRE(info.ok);
  CHECK(info.pages == report["pdf"]["pages"].get<int>());
  CHECK(info.pages == tiles + report["pdf"]["guide_pages"].get<int>() + report["pdf"]["tape_pages"].get<int>());
  for (const pdf::PageSize& z : info.sizes) {
    CHECK(std::min(z.width_pt, z.height_pt) == Approx(612).margin(0.01));
    CHECK(std::max(z.width_pt, z.height_pt) == Approx(792).margin(0.01));
  }
}

TEST_CASE("cli make: --paper other than a4 or letter is refused before the work", "[cli][make][errors]") {
  test::ScratchDir dir;
  const test::Run run = make(dir / "out", "--paper a3", dir);
  test::check_one_line_error(run, "--paper 'a3'");
  CHECK_FALSE(fs::exists(dir / "out"));
}

#endif // ZIPIT_CLI_PATH
