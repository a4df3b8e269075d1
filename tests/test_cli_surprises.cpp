// The command line without surprises (issue 21): --version, the progress line, plurals, output
// folders, decompose without -o, warnings for poor choices, --up auto, and the README's option
// lists against --help.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../src/cli/plural.hpp"
#include "../src/cli/progress_line.hpp"
#include "cli_support.hpp"
#include "test_support.hpp"
#include "zipit/mesh/mesh_io.hpp"
#include "zipit/mesh/shapes.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using zipit::test::Run;
using zipit::test::zipit_cli;

namespace {

// A terminal line as a terminal shows it: `\r` returns, ESC [K clears to the end, `\n` ends the
// line. Calls `check(visible, cursor)` before every return and line end, where text right of
// the cursor is what an update left behind.
template <class Check>
void replay_terminal(const std::string& bytes, Check check) {
  std::string line;
  std::size_t cursor = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const char c = bytes[i];
    if (c == '\r' || c == '\n') {
      // A terminal's "\r\n" (a pty turns each \n into it) is one line end, checked at its \r.
      if (!(c == '\n' && i > 0 && bytes[i - 1] == '\r')) check(line, cursor);
      cursor = 0;
      if (c == '\n') line.clear();
    } else if (c == '\x1b' && bytes.compare(i, 3, "\x1b[K") == 0) {
      line.resize(cursor);
      i += 2;
    } else {
      if (cursor < line.size()) line[cursor] = c;
      else line.push_back(c);
      ++cursor;
    }
  }
}

std::string stdout_of(const zipit::test::ScratchDir& dir) { return zipit::test::read_text(dir / "stdout.txt"); }

// The --long flags in `text`'s option lines (CLI11's help: lines starting with "-").
std::set<std::string> help_flags(const std::string& help) {
  std::set<std::string> flags;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) {
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos || line[start] != '-') continue;
    const std::string names = line.substr(start, line.find(' ', start) - start);
    static const std::regex flag("--[a-z][a-z0-9-]*");
    for (std::sregex_iterator m(names.begin(), names.end(), flag), end; m != end; ++m) {
      if (m->str() != "--help") flags.insert(m->str());
    }
  }
  return flags;
}

std::set<std::string> flags_in(const std::string& text) {
  std::set<std::string> flags;
  static const std::regex flag("--[a-z][a-z0-9-]*");
  for (std::sregex_iterator m(text.begin(), text.end(), flag), end; m != end; ++m) flags.insert(m->str());
  return flags;
}

// The lines of the README's command-line block that belong to `zipit SUBCOMMAND` (its first
// line and the indented lines after it), comments after '#' left out.
std::string readme_usage(const std::string& readme, const std::string& subcommand) {
  const std::string marker = "## Command line\n\n```sh\n";
  const std::size_t block = readme.find(marker);
  REQUIRE(block != std::string::npos);
  const std::size_t start = block + marker.size(), end = readme.find("```\n", start);
  REQUIRE(end != std::string::npos);
  std::istringstream in(readme.substr(start, end - start));
  std::string usage;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("zipit ", 0) == 0) inside = line.rfind("zipit " + subcommand + " ", 0) == 0;
    if (inside) usage += line.substr(0, line.find('#')) + "\n";
  }
  return usage;
}

// The flags named in the first column of the README's table of `zipit make`'s options.
std::set<std::string> readme_make_table_flags(const std::string& readme) {
  const std::size_t table = readme.find("| option | default | what it does |");
  REQUIRE(table != std::string::npos);
  std::set<std::string> flags;
  std::istringstream in(readme.substr(table));
  std::string line;
  std::getline(in, line);
  std::getline(in, line); // the |---| row
  while (std::getline(in, line) && line.rfind("|", 0) == 0) {
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (const std::string& f : flags_in(first)) flags.insert(f);
  }
  return flags;
}

nlohmann::json report_of(const fs::path& out) {
  std::ifstream in(out / "report.json");
  return nlohmann::json::parse(in);
}

} // namespace

TEST_CASE("cli surprises: a progress update leaves nothing of a longer one behind", "[cli][progress]") {
  const std::string bytes = zipit::cli::progress_update("param: iteration   11  energy 19.800000") +
                            zipit::cli::progress_update("param: iteration   12  energy 8.955980") + "\n";
  std::vector<std::string> shown;
  replay_terminal(bytes, [&](const std::string& line, std::size_t cursor) {
    CHECK(line.size() == cursor);
    shown.push_back(line);
  });
  CHECK(shown.back() == "param: iteration   12  energy 8.955980");
  // What the old updates did (a bare \r): the replay sees the stale digit.
  bool stale = false;
  replay_terminal("\rparam: iteration   11  energy 19.800000\rparam: iteration   12  energy 8.955980\n",
                  [&](const std::string& line, std::size_t cursor) { stale = stale || line.size() != cursor; });
  CHECK(stale);
}

TEST_CASE("cli surprises: counts are singular for one", "[cli]") {
  CHECK(zipit::cli::count_of(1, "sheet") == "1 sheet");
  CHECK(zipit::cli::count_of(0, "sheet") == "0 sheets");
  CHECK(zipit::cli::count_of(std::size_t(3), "piece") == "3 pieces");
  CHECK(zipit::cli::count_of(1, "vertex", "vertices") == "1 vertex");
  CHECK(zipit::cli::count_of(2, "vertex", "vertices") == "2 vertices");
}

#ifdef ZIPIT_CLI_PATH

TEST_CASE("cli surprises: zipit --version prints the project's version", "[cli]") {
  zipit::test::ScratchDir dir;
  const Run run = zipit_cli("--version", dir);
  REQUIRE(run.exit_code == 0);
  const std::string cmake = zipit::test::read_text(fs::path(ZIPIT_SOURCE_DIR) / "CMakeLists.txt");
  std::smatch m;
  REQUIRE(std::regex_search(cmake, m, std::regex("project\\(zipit VERSION ([0-9.]+)")));
  CHECK(stdout_of(dir) == "zipit " + m[1].str() + "\n");
}

TEST_CASE("cli surprises: the progress line on a terminal is cleared before each rewrite", "[cli][progress]") {
  if (std::system("command -v script > /dev/null 2>&1") != 0) {
    WARN("skipped: no `script` program to run zipit on a terminal");
    return;
  }
  zipit::test::ScratchDir dir;
  // script(1) runs zipit on a pseudo-terminal, so stderr is a terminal and the progress shows.
  const std::string command = std::string(ZIPIT_CLI_PATH) + " make " + zipit::test::t_shape_args() +
                              " --stop-after spiral --out " + (dir / "out").string();
  const std::string script = "script -qec " + zipit::test::quoted(command) + " /dev/null > " +
                             (dir / "tty.txt").string() + " 2>&1";
  REQUIRE(std::system(script.c_str()) == 0);
  const std::string tty = zipit::test::read_text(dir / "tty.txt");
  REQUIRE_THAT(tty, Contains("energy"));
  int updates = 0;
  replay_terminal(tty, [&](const std::string& line, std::size_t cursor) {
    INFO("line as shown: '" << line << "'");
    CHECK(line.size() == cursor);
    ++updates;
  });
  CHECK(updates > 3);
}

TEST_CASE("cli surprises: one sheet is '1 sheet'", "[cli]") {
  zipit::test::ScratchDir dir;
  const Run run = zipit_cli("make " + zipit::test::t_shape_args() + " --bed 3000x3000 --out " + (dir / "out").string(), dir);
  REQUIRE(run.exit_code == 0);
  REQUIRE(report_of(dir / "out")["unfold"]["sheets"] == 1);
  const std::string out = stdout_of(dir);
  CHECK_THAT(out, Contains(" 1 sheet of 3000x3000 mm"));
  CHECK_THAT(out, !Contains("1 sheets"));
  CHECK_THAT(zipit::test::read_text(dir / "out" / "preview.svg"), Contains("on 1 sheet<") || Contains("on 1 sheet\""));
}

TEST_CASE("cli surprises: every subcommand creates its output folder or refuses naming it", "[cli]") {
  zipit::test::ScratchDir dir;
  SECTION("shape -o into folders that do not exist yet") {
    const Run run = zipit_cli("shape t -o " + (dir / "new" / "sub" / "t.off").string(), dir);
    REQUIRE(run.exit_code == 0);
    CHECK(fs::is_regular_file(dir / "new" / "sub" / "t.off"));
    CHECK(fs::is_regular_file(dir / "new" / "sub" / "t.labels"));
  }
  SECTION("shape -o below a file is refused, naming the folder") {
    zipit::test::write_text(dir / "plain", "not a folder\n");
    const Run run = zipit_cli("shape tube -o " + (dir / "plain" / "x.off").string(), dir);
    zipit::test::check_one_line_error(run, "-o: cannot create the folder");
    CHECK_THAT(run.err, Contains("plain"));
  }
  SECTION("decompose -o and param --out into folders that do not exist yet") {
    zipit::write_mesh(dir / "capsule.off", zipit::make_capsule({1.0, 4.0, 24}));
    const std::string mesh = (dir / "capsule.off").string();
    REQUIRE(zipit_cli("decompose " + mesh + " --auto 3 -o " + (dir / "a" / "b" / "seg").string(), dir).exit_code == 0);
    CHECK(fs::is_regular_file(dir / "a" / "b" / "seg.labels"));
    CHECK(fs::is_regular_file(dir / "a" / "b" / "seg.labels.svg"));
    REQUIRE(zipit_cli("param " + mesh + " --auto 3 --quiet --out " + (dir / "c" / "d").string(), dir).exit_code == 0);
    CHECK(fs::is_regular_file(dir / "c" / "d" / "param.obj"));
  }
}

TEST_CASE("cli surprises: decompose --auto without -o writes beside the mesh under a free name", "[cli]") {
  zipit::test::ScratchDir dir;
  zipit::write_mesh(dir / "capsule.off", zipit::make_capsule({1.0, 4.0, 24}));
  const std::string mesh = (dir / "capsule.off").string();
  REQUIRE(zipit_cli("decompose " + mesh + " --auto 3", dir).exit_code == 0);
  CHECK_THAT(stdout_of(dir), Contains("capsule.labels"));
  for (const char* f : {"capsule.labels", "capsule.labels.svg", "capsule.labels.ply"}) CHECK(fs::is_regular_file(dir / f));
  const std::string first = zipit::test::read_text(dir / "capsule.labels");
  zipit::test::write_text(dir / "capsule.labels", first + "# edited by hand\n");

  // A second run must not touch the first run's (edited) labels.
  REQUIRE(zipit_cli("decompose " + mesh + " --auto 3", dir).exit_code == 0);
  CHECK(zipit::test::read_text(dir / "capsule.labels") == first + "# edited by hand\n");
  for (const char* f : {"capsule-2.labels", "capsule-2.labels.svg", "capsule-2.labels.ply"}) CHECK(fs::is_regular_file(dir / f));

  // Checking a labels file writes nothing.
  const std::set<std::string> before = zipit::test::entries(dir.path());
  REQUIRE(zipit_cli("decompose " + mesh + " --labels " + (dir / "capsule.labels").string(), dir).exit_code == 0);
  CHECK(zipit::test::entries(dir.path()) == before);

  REQUIRE(zipit_cli("decompose --help", dir).exit_code == 0);
  CHECK_THAT(stdout_of(dir), Contains("Without -o") && Contains("beside the mesh"));
}

TEST_CASE("cli surprises: legal but poor choices warn on stderr, naming the option", "[cli][warnings]") {
  zipit::test::ScratchDir dir;
  SECTION("a width wider than a cylinder can wind round, and a shape far from the surface") {
    const Run run = zipit_cli("make " + zipit::test::t_shape_args() + " --width 200 --quiet --out " + (dir / "out").string(), dir);
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.err, Contains("zipit: warning: --width 200 mm gives cylinder") && Contains("windings (fewer than one turn"));
    CHECK_THAT(run.err, Contains("zipit: warning: the zipped shape is up to") && Contains("a narrower --width than 200 mm"));
    const nlohmann::json report = report_of(dir / "out");
    CHECK(report["ribbon"]["hausdorff_rel"].get<double>() > 0.05);
  }
  SECTION("a zipper far longer than the default width gives") {
    const Run run = zipit_cli("make " + zipit::test::t_shape_args() + " --width 6 --stop-after spiral --quiet --out " +
                                  (dir / "out").string(), dir);
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.err, Contains("zipit: warning: --width 6 mm makes") && Contains("times the default width's"));
    CHECK(report_of(dir / "out")["spiral"]["length_mm"].get<double>() > 3 * 10000 * 0.9);
  }
  SECTION("the defaults on the T warn about none of these") {
    const Run run = zipit_cli("make " + zipit::test::t_shape_args() + " --quiet --out " + (dir / "out").string(), dir);
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.err, !Contains("windings (fewer") && !Contains("m of zipper") && !Contains("zipped shape is up to"));
  }
}

TEST_CASE("cli surprises: --up auto picks the axis and says so in report.json; --up wins", "[cli][up]") {
  zipit::test::ScratchDir dir;
  const std::string t = zipit::test::t_shape_args() + " --stop-after spiral --quiet --out " + (dir / "out").string();
  REQUIRE(zipit_cli("make " + t, dir).exit_code == 0);
  CHECK(report_of(dir / "out")["input"]["up"]["axis"] == "z");
  CHECK(report_of(dir / "out")["input"]["up"]["detected"] == true);
  REQUIRE(zipit_cli("make " + t + " --up -y", dir).exit_code == 0);
  CHECK(report_of(dir / "out")["input"]["up"]["axis"] == "-y");
  CHECK(report_of(dir / "out")["input"]["up"]["detected"] == false);
  zipit::test::check_one_line_error(zipit_cli("make " + t + " --up sideways", dir), "--up 'sideways' is not an axis");
}

TEST_CASE("cli surprises: the README's command lines and option table list exactly --help's flags", "[cli][readme]") {
  const std::string readme = zipit::test::read_text(fs::path(ZIPIT_SOURCE_DIR) / "README.md");
  zipit::test::ScratchDir dir;
  for (const std::string sub : {"info", "shape", "decompose", "param", "make"}) {
    REQUIRE(zipit_cli(sub + " --help", dir).exit_code == 0);
    const std::set<std::string> help = help_flags(stdout_of(dir));
    INFO("zipit " << sub);
    CHECK(!help.empty());
    CHECK(flags_in(readme_usage(readme, sub)) == help);
    if (sub == "make") CHECK(readme_make_table_flags(readme) == help);
  }
}

#endif
