// `zipit make` as a user runs it on the bundled T shape (data/t_shape.off with the paper's
// labels): the files of the command-line contract, the report's keys and figures, the sheets read
// back as SVG and DXF, the zipper markers, the seam allowance, determinism, --stop-after, and bad
// input (exit 2, one line on stderr, no output folder).
//
// A successful run takes about half a second, so each distinct command line runs once and its
// folder is shared by the test cases that look at it (make_run below).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <Eigen/Core>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "dxf_reader.hpp"

#ifdef ZIPIT_CLI_PATH // the program is built (ZIPIT_BUILD_CLI)

#include <nlohmann/json.hpp>

using nlohmann::json;
using zipit::test::check_one_line_error;
using zipit::test::entries;
using zipit::test::project_data;
using zipit::test::quoted;
using zipit::test::svg_group;
using zipit::test::Run;
using zipit::test::t_shape_args;
using Catch::Matchers::Contains;
using Eigen::Vector2d;
namespace fs = std::filesystem;
namespace test = zipit::test;

namespace {

using zipit::test::dxf::Entity;
using zipit::test::dxf::read_entities;
using zipit::test::dxf::read_groups;

// ---- the project's data and running the program ---------------------------------------------


json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// One run of `zipit make T --quiet --out DIR EXTRA`, kept for the whole test program.
struct MakeRun {
  std::unique_ptr<test::ScratchDir> dir;
  fs::path out;
  Run run{};
  json report;
};

// The run for `extra`, made on first use; `copy` > 0 makes another, independent run of the same
// command line (for the determinism test).
const MakeRun& make_run(const std::string& extra = "", int copy = 0) {
  static std::map<std::string, MakeRun> runs;
  const std::string key = extra + "#" + std::to_string(copy);
  auto it = runs.find(key);
  if (it == runs.end()) {
    MakeRun r;
    r.dir = std::make_unique<test::ScratchDir>();
    r.out = *r.dir / "out";
    r.run = test::zipit_cli("make " + t_shape_args() + " " + extra + " --quiet --out " + quoted(r.out), *r.dir);
    if (r.run.exit_code == 0 && fs::is_regular_file(r.out / "report.json")) r.report = read_json(r.out / "report.json");
    it = runs.emplace(key, std::move(r)).first;
  }
  return it->second;
}

// The run for `extra`, which must have succeeded.
const MakeRun& good_run(const std::string& extra = "", int copy = 0) {
  const MakeRun& r = make_run(extra, copy);
  INFO("zipit make ... " << extra << "\nstderr: " << r.run.err);
  REQUIRE(r.run.exit_code == 0);
  REQUIRE(r.report.is_object());
  return r;
}

// Runs the Python 3 script `script` (which must start by importing what it needs inside
// `try: ... except ImportError: sys.exit(77)`) with `args`, output into `log`, with the first
// interpreter that has those modules: Debian's, where apt-installed modules such as ezdxf live,
// then the one on PATH. Returns the script's exit code, or -1 when no interpreter has them.
// (No separate probe: starting the pyenv shim costs about a second.)
int run_python(const fs::path& script, const std::string& args, const fs::path& log) {
  for (const std::string py : {"/usr/bin/python3", "python3"}) {
    const int status = std::system((py + " " + quoted(script) + " " + args + " > " + quoted(log) + " 2>&1").c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 77 && code != 127) return code;
  }
  return -1;
}

// ---- the output folder ----------------------------------------------------------------------

// sheet-NN.EXT in `dir`, in sheet order (NN has at least two digits).
std::vector<std::string> sheet_files(const fs::path& dir, const std::string& ext) {
  const std::regex name(R"(sheet-(\d{2,})\.)" + ext);
  std::vector<std::pair<int, std::string>> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    std::smatch m;
    if (std::regex_match(n, m, name)) found.emplace_back(std::stoi(m[1].str()), n);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> names;
  for (const auto& f : found) names.push_back(f.second);
  return names;
}

std::string sheet_name(int k, const std::string& ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "sheet-%02d.%s", k, ext.c_str());
  return buf;
}


// `value` with every object key that contains "seconds" removed, recursively (timings).
json without_timings(const json& value) {
  if (value.is_object()) {
    json out = json::object();
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it.key().find("seconds") == std::string::npos) out[it.key()] = without_timings(it.value());
    }
    return out;
  }
  if (value.is_array()) {
    json out = json::array();
    for (const json& v : value) out.push_back(without_timings(v));
    return out;
  }
  return value;
}

// ---- sheet SVGs -----------------------------------------------------------------------------


// Contents of the <text> elements, in document order.
std::vector<std::string> svg_texts(const std::string& fragment) {
  static const std::regex text(R"(<text[^>]*>([^<]*)</text>)");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(fragment.begin(), fragment.end(), text); it != std::sregex_iterator(); ++it) {
    out.push_back((*it)[1].str());
  }
  return out;
}

struct SvgPath {
  std::vector<Vector2d> points; // SVG coordinates (y down)
  bool closed = false;
  std::string d;                // the attribute as written
};

// The <path d="M x y L x y x y ... [Z]"/> elements (the sheet writer's syntax).
std::vector<SvgPath> svg_paths(const std::string& fragment) {
  static const std::regex path(R"re(<path d="([^"]*)")re");
  std::vector<SvgPath> out;
  for (auto it = std::sregex_iterator(fragment.begin(), fragment.end(), path); it != std::sregex_iterator(); ++it) {
    SvgPath p;
    p.d = (*it)[1].str();
    std::istringstream in(p.d);
    std::vector<double> numbers;
    for (std::string token; in >> token;) {
      if (token == "Z") {
        p.closed = true;
        continue;
      }
      if (token[0] == 'M' || token[0] == 'L') token = token.substr(1);
      if (!token.empty()) numbers.push_back(std::stod(token));
    }
    REQUIRE(numbers.size() % 2 == 0);
    for (std::size_t k = 0; k + 1 < numbers.size(); k += 2) p.points.emplace_back(numbers[k], numbers[k + 1]);
    out.push_back(std::move(p));
  }
  return out;
}

struct Sheet {
  std::string svg, mark, cut;
  std::vector<SvgPath> cuts, marks;
  std::vector<std::string> texts; // of the mark layer
};

Sheet read_sheet(const fs::path& file) {
  Sheet s;
  s.svg = test::read_text(file);
  s.mark = svg_group(s.svg, "mark");
  s.cut = svg_group(s.svg, "cut");
  s.cuts = svg_paths(s.cut);
  s.marks = svg_paths(s.mark);
  s.texts = svg_texts(s.mark);
  return s;
}

std::vector<Sheet> read_sheets(const MakeRun& r) {
  std::vector<Sheet> sheets;
  for (const std::string& name : sheet_files(r.out, "svg")) sheets.push_back(read_sheet(r.out / name));
  return sheets;
}

bool is_integer(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// ---- plane geometry for outlines ------------------------------------------------------------

double area(const std::vector<Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector2d& u = p[i];
    const Vector2d& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return std::abs(a) / 2;
}

bool inside(const Vector2d& q, const std::vector<Vector2d>& p) {
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y() > q.y()) != (p[j].y() > q.y()) &&
        q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x()) {
      in = !in;
    }
  }
  return in;
}

double distance_to_outline(const Vector2d& q, const std::vector<Vector2d>& p) {
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector2d a = p[i], b = p[(i + 1) % p.size()];
    const double len2 = (b - a).squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * (b - a) - q).norm());
  }
  return best;
}

double cross(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Whether segments ab and cd cross at a point interior to both.
bool segments_cross(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Pairs of non-adjacent edges of the closed outline that cross.
int self_crossings(const std::vector<Vector2d>& p) {
  const std::size_t n = p.size();
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      count += segments_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]);
    }
  }
  return count;
}

// Whether two closed outlines overlap: an edge of one crosses an edge of the other, or one holds
// a vertex of the other.
bool outlines_overlap(const std::vector<Vector2d>& p, const std::vector<Vector2d>& q) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (segments_cross(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()])) return true;
    }
  }
  return inside(p.front(), q) || inside(q.front(), p);
}

struct Box {
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
};

Box box_of(const std::vector<Vector2d>& p) {
  Box b;
  for (const Vector2d& q : p) {
    b.x0 = std::min(b.x0, q.x());
    b.y0 = std::min(b.y0, q.y());
    b.x1 = std::max(b.x1, q.x());
    b.y1 = std::max(b.y1, q.y());
  }
  return b;
}


// ---- OBJ ------------------------------------------------------------------------------------

struct Obj {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f; // 0-based
  int objects = 0;                   // "o" lines
};

Obj read_obj(const fs::path& path) {
  std::ifstream in(path);
  Obj obj;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      s >> p.x() >> p.y() >> p.z();
      REQUIRE(s);
      obj.v.push_back(p);
    } else if (tag == "f") {
      std::array<int, 3> t{};
      s >> t[0] >> t[1] >> t[2];
      REQUIRE(s);
      std::string more;
      CHECK_FALSE(s >> more); // triangles only
      for (int& i : t) --i;
      obj.f.push_back(t);
    } else if (tag == "o") {
      ++obj.objects;
    }
  }
  return obj;
}

TEST_CASE("cli make: --heights changes the curve between the loops, not its ends", "[cli][make]") {
  const MakeRun& r = good_run("--stop-after spiral --heights surface");
  const MakeRun& plain = good_run("--stop-after spiral --heights parameter");
  CHECK(r.report["spiral"]["heights"] == "surface");
  CHECK(plain.report["spiral"]["heights"] == "parameter");
  CHECK(good_run("--stop-after spiral").report["spiral"]["heights"] == plain.report["spiral"]["heights"]);
  CHECK(test::read_text(r.out / "spiral.obj") != test::read_text(plain.out / "spiral.obj"));
  CHECK(r.report["spiral"]["passing"] == plain.report["spiral"]["passing"]);
  CHECK(r.report["spiral"]["windings"] == plain.report["spiral"]["windings"]);
  CHECK(r.report["spiral"]["samples"] == plain.report["spiral"]["samples"]);
}

// ---- bad input --------------------------------------------------------------------------------

// Runs `PREFIX zipit ARGS` (PREFIX e.g. "setpriv ... "), output captured in `dir`.
Run run_prefixed(const std::string& prefix, const std::string& args, const test::ScratchDir& dir) {
  const fs::path err_file = dir / "stderr.txt";
  const std::string command = prefix + std::string(ZIPIT_CLI_PATH) + " " + args + " > " + quoted(dir / "stdout.txt") +
                              " 2> " + quoted(err_file);
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_text(err_file)};
}


} // namespace

// ---- the contract ---------------------------------------------------------------------------
//
// One test case with a section per aspect, so that ctest (one process per test case) makes the
// run once for all of them.

namespace {

// Every file of the contract, one SVG/DXF pair per sheet, nothing else, no staging folder left.
void check_files() {
  const MakeRun& r = good_run();
  // --quiet: no progress, no summary; only the sewability warning, when there are violations.
  const bool violations = !r.report["sewability"]["violations"].empty();
  CHECK(r.run.err.empty() == !violations);
  if (violations) CHECK(r.run.err.rfind("zipit: warning: ", 0) == 0);
  const int sheets = r.report["unfold"]["sheets"].get<int>();
  REQUIRE(sheets >= 1);
  const std::vector<std::string> svgs = sheet_files(r.out, "svg"), dxfs = sheet_files(r.out, "dxf");
  REQUIRE(int(svgs.size()) == sheets);
  REQUIRE(int(dxfs.size()) == sheets);
  std::set<std::string> expected{"ribbon.obj", "flat.obj", "preview.svg", "spiral.svg", "spiral.obj", "report.json",
                                 "sewing.svg", "tape.svg", "viewer.html", ".zipit-manifest"};
  if (!r.report["pdf"].is_null()) expected.insert("plans.pdf");
  for (int k = 1; k <= sheets; ++k) {
    CHECK(svgs[std::size_t(k - 1)] == sheet_name(k, "svg"));
    CHECK(dxfs[std::size_t(k - 1)] == sheet_name(k, "dxf"));
    expected.insert(sheet_name(k, "svg"));
    expected.insert(sheet_name(k, "dxf"));
  }
  CHECK(entries(r.out) == expected); // nothing else, nothing missing
  for (const std::string& name : expected) {
    INFO(name);
    CHECK(fs::file_size(r.out / name) > 0);
  }
  CHECK(entries(r.dir->path()) == std::set<std::string>{"out", "stdout.txt", "stderr.txt"}); // no staging left
  CHECK(test::tags_balanced(test::read_text(r.out / "preview.svg")));
  CHECK(test::tags_balanced(test::read_text(r.out / "spiral.svg")));
}

// Every key of the contract, with figures that make sense for the T.
void check_report() {
  const MakeRun& r = good_run();
  const json& rep = r.report;
  const std::vector<std::pair<std::string, std::vector<std::string>>> contract{
      {"input", {"vertices", "faces", "components", "genus"}},
      {"decomposition", {"cylinders", "interfaces", "order"}},
      {"param", {"solver", "iterations", "seconds", "energy", "flipped", "constraint_residual"}},
      {"spiral", {"length_mm", "windings", "spacing_cv"}},
      {"ribbon", {"triangles", "interior_vertices", "width_mean_mm", "width_cv", "min_turn_radius_mm", "hausdorff_rel",
                  "mean_distance_rel"}},
      {"unfold", {"max_edge_error_mm", "pieces", "sheets", "utilization"}},
      {"zipper", {"length_mm", "markers", "side_mismatch_mm"}},
      {"seconds", {"total"}}};
  for (const auto& [section, keys] : contract) {
    INFO("section " << section);
    REQUIRE(rep.contains(section));
    for (const std::string& key : keys) {
      INFO("key " << key);
      CHECK(rep[section].contains(key));
    }
  }

  // input: what data/t_shape.off holds (its OFF header: "OFF\nV F 0").
  std::ifstream off(project_data("t_shape.off"));
  std::string magic;
  long vertices = 0, faces = 0;
  off >> magic >> vertices >> faces;
  REQUIRE(magic == "OFF");
  CHECK(rep["input"]["vertices"] == vertices);
  CHECK(rep["input"]["faces"] == faces);
  CHECK(rep["input"]["components"] == 1);
  CHECK(rep["input"]["genus"] == 0);

  // decomposition: the paper's three cylinders, traversed once each.
  const int cylinders = rep["decomposition"]["cylinders"].get<int>();
  CHECK(cylinders == 3);
  CHECK(rep["decomposition"]["interfaces"].get<int>() >= 2);
  std::vector<int> order = rep["decomposition"]["order"].get<std::vector<int>>();
  std::sort(order.begin(), order.end());
  CHECK(order == std::vector<int>{0, 1, 2});

  const json& p = rep["param"];
  CHECK(p["solver"] == "newton");
  CHECK(p["iterations"].get<int>() >= 1);
  CHECK(p["flipped"] == 0);
  CHECK(p["constraint_residual"].get<double>() < 1e-6);
  CHECK(p["energy"].get<double>() >= 4.0 - 1e-9); // 4 is an isometry
  CHECK(p["seconds"].get<double>() >= 0);

  const json& s = rep["spiral"];
  const double length = s["length_mm"].get<double>();
  CHECK(length > 0);
  REQUIRE(s["windings"].is_array());
  CHECK(int(s["windings"].size()) == cylinders);
  for (const json& w : s["windings"]) CHECK(w.get<double>() > 0);
  CHECK(s["spacing_cv"].get<double>() >= 0);

  const json& rb = rep["ribbon"];
  CHECK(rb["interior_vertices"] == 0); // developable: every vertex on the boundary
  const long triangles = rb["triangles"].get<long>();
  CHECK(triangles > 0);
  if (rb.contains("vertices")) CHECK(triangles == rb["vertices"].get<long>() - 2); // a triangulated disk
  CHECK(rb["width_mean_mm"].get<double>() > 0);
  CHECK(rb["width_cv"].get<double>() >= 0);
  CHECK(rb["min_turn_radius_mm"].get<double>() > 0);
  CHECK(rb["hausdorff_rel"].get<double>() > 0);
  CHECK(rb["hausdorff_rel"].get<double>() < 0.05); // the zipped ribbon lies on the shape
  CHECK(rb["mean_distance_rel"].get<double>() >= 0);
  CHECK(rb["mean_distance_rel"].get<double>() <= rb["hausdorff_rel"].get<double>());

  const json& u = rep["unfold"];
  CHECK(u["max_edge_error_mm"].get<double>() < 1e-6); // the unfolding is isometric
  CHECK(u["sheets"].get<int>() >= 1);
  CHECK(u["pieces"].get<int>() >= u["sheets"].get<int>());
  CHECK(u["utilization"].get<double>() > 0);
  CHECK(u["utilization"].get<double>() <= 1);
  if (u.contains("flipped")) CHECK(u["flipped"] == 0);

  const json& z = rep["zipper"];
  const double zipper = z["length_mm"].get<double>();
  CHECK(zipper == Approx(length).epsilon(1e-9)); // the zipper runs along the whole curve
  CHECK(z["markers"] == 2 * long(std::floor(zipper / 50)) + 4); // both sides every 50 mm, START and END on both
  CHECK(z["side_mismatch_mm"].get<double>() < 1e-6);

  const json& t = rep["seconds"];
  CHECK(t["total"].get<double>() > 0);
  for (auto it = t.begin(); it != t.end(); ++it) {
    INFO("seconds." << it.key());
    CHECK(it.value().get<double>() >= 0);
    CHECK(it.value().get<double>() <= t["total"].get<double>());
  }
}

// The sheets of `r` are true millimetres at a w x h bed; their outlines are closed, simple, on the
// bed less its 5 mm margin and apart from each other.
void check_sheets(const MakeRun& r, int w, int h) {
  INFO("bed " << w << "x" << h);
  CHECK(r.report["unfold"]["bed_mm"] == json::array({w, h}));
  const std::string header = "width=\"" + std::to_string(w) + "mm\" height=\"" + std::to_string(h) + "mm\" viewBox=\"0 0 " +
                             std::to_string(w) + " " + std::to_string(h) + "\"";
  const std::vector<std::string> names = sheet_files(r.out, "svg");
  REQUIRE(!names.empty());
  for (const std::string& name : names) {
    INFO(name);
    const Sheet s = read_sheet(r.out / name);
    CHECK(test::count(s.svg, header) == 1);
    CHECK(test::tags_balanced(s.svg));
    CHECK(s.svg.find("<g id=\"mark\"") < s.svg.find("<g id=\"cut\"")); // engraving before cutting
    REQUIRE(!s.cuts.empty());
    for (std::size_t i = 0; i < s.cuts.size(); ++i) {
      INFO("outline " << i);
      const SvgPath& c = s.cuts[i];
      CHECK(c.closed);
      CHECK(c.points.size() >= 3);
      CHECK(self_crossings(c.points) == 0);
      const Box b = box_of(c.points);
      CHECK(b.x0 >= 5 - 1e-3);
      CHECK(b.y0 >= 5 - 1e-3);
      CHECK(b.x1 <= w - 5 + 1e-3);
      CHECK(b.y1 <= h - 5 + 1e-3);
      for (std::size_t j = 0; j < i; ++j) {
        INFO("and outline " << j);
        CHECK_FALSE(outlines_overlap(c.points, s.cuts[j].points));
      }
    }
  }
}

// An XML parser accepts every sheet; it sees the layers and texts the checks here read.
void check_sheet_xml() {
  const MakeRun& r = good_run();
  const test::ScratchDir work; // scripts and their output (not in the run's folder)
  test::write_text(work / "svg_texts.py", R"(import sys
try:
    import xml.etree.ElementTree as ET
except ImportError:
    sys.exit(77)
SVG = '{http://www.w3.org/2000/svg}'
for f in sys.argv[1:]:
    root = ET.parse(f).getroot()
    assert root.tag == SVG + 'svg', root.tag
    layers = {g.get('id'): g for g in root.findall(SVG + 'g')}
    assert sorted(layers) == ['cut', 'mark'], sorted(layers)
    assert not list(layers['cut'].iter(SVG + 'text')), f + ': text in the cut layer'
    assert len(list(layers['cut'].iter(SVG + 'path'))) >= 1, f + ': nothing to cut'
    for t in layers['mark'].iter(SVG + 'text'):
        print(t.text)
)");
  std::string files;
  std::vector<std::string> texts;
  for (const std::string& name : sheet_files(r.out, "svg")) {
    files += " " + quoted(r.out / name);
    for (const std::string& t : read_sheet(r.out / name).texts) texts.push_back(t);
  }
  const fs::path listed = work / "svg_texts.txt";
  const int status = run_python(work / "svg_texts.py", files, listed);
  if (status == -1) {
    WARN("python3 not found: sheet SVGs not parsed as XML");
    return;
  }
  const std::string out = test::read_text(listed);
  INFO(out.substr(0, 2000));
  REQUIRE(status == 0);
  std::vector<std::string> parsed;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) parsed.push_back(line);
  CHECK(parsed == texts);
}

// Zipper markers come in numbered pairs, START and END on both sides; piece and cut labels.
void check_markers() {
  const MakeRun& r = good_run();
  const double length = r.report["zipper"]["length_mm"].get<double>();
  const long n = long(std::floor(length / 50));
  const long pieces = r.report["unfold"]["pieces"].get<long>();
  const long cuts = r.report["unfold"].value("cuts", -1L);
  REQUIRE(n >= 1);

  std::map<long, int> numbers;
  std::map<std::string, int> words;
  std::size_t ticks = 0, closed_marks = 0, sheets = 0, titles = 0;
  for (const Sheet& s : read_sheets(r)) {
    ++sheets;
    for (const std::string& t : s.texts) {
      if (is_integer(t)) ++numbers[std::stol(t)];
      else if (t.find(" - sheet ") != std::string::npos) ++titles;
      else if (t != "tape A" && t != "tape B" && t != "100 mm" && t.find(": ") == std::string::npos) ++words[t];
    }
    for (const SvgPath& m : s.marks) (m.closed ? closed_marks : ticks) += 1;
  }
  for (long k = 1; k <= n; ++k) {
    INFO("marker " << k);
    CHECK(numbers[k] == 2); // once on each side of the zipper
  }
  CHECK(int(numbers.size()) == n); // no number outside 1..floor(L/50)
  for (const char* end : {"START A", "START B", "END A", "END B"}) CHECK(words[end] == 1);
  CHECK(titles == sheets);
  for (long k = 1; k <= pieces; ++k) {
    INFO("piece " << k);
    CHECK(words["P" + std::to_string(k)] == 1);
  }
  if (cuts >= 0) {
    for (long k = 1; k <= cuts; ++k) {
      INFO("cut " << k);
      CHECK(words["C" + std::to_string(k)] == 2); // one on each piece of the cut
    }
    CHECK(long(words.size()) == 4 + pieces + cuts); // nothing else is written on the sheets
    // One tick per numbered marker and for START and END, one on each side of every cut, and
    // the scale bar's line and end ticks on every sheet.
    long scale_bars = 0;
    for (const std::string& f : sheet_files(r.out, "svg")) {
      scale_bars += test::read_text(r.out / f).find("id=\"scale-bar\"") != std::string::npos;
    }
    // (the scale bar's own line carries an id, which this reader skips: its two end ticks count)
    CHECK(long(ticks) == r.report["zipper"]["markers"].get<long>() + 2 * cuts + 2 * scale_bars);
  }
  CHECK(closed_marks == 0); // no sewing lines without a seam allowance
  CHECK(r.report["zipper"]["markers"] == 2 * n + 4);
}

// The DXF sheets hold closed CUT polylines matching the SVG; ezdxf reads them.
void check_dxf() {
  const MakeRun& r = good_run();
  const std::vector<std::string> dxfs = sheet_files(r.out, "dxf"), svgs = sheet_files(r.out, "svg");
  REQUIRE(dxfs.size() == svgs.size());
  REQUIRE(!dxfs.empty());
  const double height = r.report["unfold"]["bed_mm"][1].get<double>();
  for (std::size_t k = 0; k < dxfs.size(); ++k) {
    INFO(dxfs[k]);
    const std::string dxf = test::read_text(r.out / dxfs[k]);
    CHECK(dxf.find("AC1009") != std::string::npos);
    const std::vector<Entity> entities = read_entities(read_groups(dxf));
    const Sheet svg = read_sheet(r.out / svgs[k]);
    std::vector<const Entity*> cut;
    std::size_t texts = 0;
    for (const Entity& e : entities) {
      if (e.type == "POLYLINE" && e.value(8) == "CUT") cut.push_back(&e);
      if (e.type == "TEXT") {
        CHECK(e.value(8) == "MARK");
        ++texts;
      }
    }
    REQUIRE(cut.size() == svg.cuts.size());
    CHECK(texts == svg.texts.size());
    for (std::size_t i = 0; i < cut.size(); ++i) {
      INFO("CUT polyline " << i);
      CHECK((std::stoi(cut[i]->value(70)) & 1) == 1); // closed
      CHECK(cut[i]->vertices.size() >= 3);
      // The same outline as in the SVG (which rounds to 0.001 mm and has y down).
      REQUIRE(cut[i]->vertices.size() == svg.cuts[i].points.size());
      double worst = 0;
      for (std::size_t j = 0; j < cut[i]->vertices.size(); ++j) {
        const Vector2d a = cut[i]->vertices[j];
        const Vector2d b(svg.cuts[i].points[j].x(), height - svg.cuts[i].points[j].y());
        worst = std::max(worst, (a - b).norm());
      }
      CHECK(worst < 2e-3);
    }
  }

  const test::ScratchDir work; // scripts and their output (not in the run's folder)
  test::write_text(work / "check_dxf.py", R"(import sys
try:
    import ezdxf
except ImportError:
    sys.exit(77)
doc = ezdxf.readfile(sys.argv[1])
assert doc.dxfversion == "AC1009", doc.dxfversion
auditor = doc.audit()
assert not auditor.has_errors, [str(e) for e in auditor.errors]
msp = doc.modelspace()
cuts = [e for e in msp.query("POLYLINE") if e.dxf.layer == "CUT"]
assert cuts, "nothing to cut"
assert all(p.is_closed for p in cuts), "an open CUT polyline"
assert all(t.dxf.layer == "MARK" for t in msp.query("TEXT"))
print(len(cuts))
)");
  const fs::path log = work / "check_dxf.txt";
  const int status = run_python(work / "check_dxf.py", quoted(r.out / dxfs[0]), log);
  if (status == -1) {
    WARN("python3 with ezdxf not found (Debian package python3-ezdxf): independent DXF check skipped");
    return;
  }
  INFO(test::read_text(log));
  REQUIRE(status == 0);
  CHECK(test::read_text(log) == std::to_string(read_sheet(r.out / svgs[0]).cuts.size()) + "\n");
}

// ribbon.obj is the report's triangulated disk, flat.obj its pieces.
void check_ribbon_obj() {
  const MakeRun& r = good_run();
  const Obj ribbon = read_obj(r.out / "ribbon.obj");
  const json& rb = r.report["ribbon"];
  CHECK(long(ribbon.f.size()) == rb["triangles"].get<long>());
  if (rb.contains("vertices")) CHECK(long(ribbon.v.size()) == rb["vertices"].get<long>());
  REQUIRE(ribbon.v.size() >= 3);
  CHECK(ribbon.f.size() == ribbon.v.size() - 2); // a disk triangulated without interior vertices

  // Every edge bounds one or two triangles, consistently oriented; the boundary edges form one
  // cycle through every vertex (so no vertex is interior and the disk is a single piece).
  std::map<std::pair<int, int>, int> directed;
  std::map<std::pair<int, int>, int> undirected;
  const int nv = int(ribbon.v.size());
  for (const auto& t : ribbon.f) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      REQUIRE((a >= 0 && a < nv && b >= 0 && b < nv && a != b));
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
    }
  }
  int repeated_directed = 0, overused = 0;
  for (const auto& [e, n] : directed) repeated_directed += n > 1;
  std::vector<std::vector<int>> boundary(static_cast<std::size_t>(nv));
  std::size_t boundary_edges = 0;
  for (const auto& [e, n] : undirected) {
    overused += n > 2;
    if (n == 1) {
      ++boundary_edges;
      boundary[std::size_t(e.first)].push_back(e.second);
      boundary[std::size_t(e.second)].push_back(e.first);
    }
  }
  CHECK(repeated_directed == 0);
  CHECK(overused == 0);
  CHECK(boundary_edges == ribbon.v.size());
  const bool degree_two = std::all_of(boundary.begin(), boundary.end(), [](const auto& b) { return b.size() == 2; });
  CHECK(degree_two);
  if (degree_two) {
    std::size_t steps = 0;
    for (int prev = -1, at = 0; steps == 0 || at != 0; ++steps) {
      const int next = boundary[std::size_t(at)][0] != prev ? boundary[std::size_t(at)][0] : boundary[std::size_t(at)][1];
      prev = at;
      at = next;
      if (steps > ribbon.v.size()) break;
    }
    CHECK(steps == ribbon.v.size()); // one loop through all vertices
  }

  const Obj flat = read_obj(r.out / "flat.obj");
  CHECK(flat.objects == r.report["unfold"]["pieces"].get<int>());
  CHECK(flat.f.size() == ribbon.f.size()); // every triangle laid flat once
  CHECK(std::all_of(flat.v.begin(), flat.v.end(), [](const Eigen::Vector3d& p) { return p.z() == 0; }));
  CHECK(flat.v.size() >= ribbon.v.size()); // vertices on cuts appear in both pieces
}

} // namespace

TEST_CASE("cli make: the T shape gives the files and report of the contract", "[cli][make]") {
  SECTION("every file, one SVG and DXF per sheet") { check_files(); }
  SECTION("report.json: every key, sound figures") { check_report(); }
  SECTION("sheet SVGs at 600x400 mm, outlines on the bed and apart") { check_sheets(good_run(), 600, 400); }
  SECTION("sheet SVGs parse as XML") { check_sheet_xml(); }
  SECTION("zipper markers in numbered pairs, START and END on both sides") { check_markers(); }
  SECTION("DXF sheets") { check_dxf(); }
  SECTION("ribbon.obj and flat.obj") { check_ribbon_obj(); }
}

TEST_CASE("cli make: --bed 500x300 gives 500x300 mm sheets", "[cli][make]") {
  check_sheets(good_run("--bed 500x300"), 500, 300);
}

TEST_CASE("cli make: --seam-allowance 3 puts a 3 mm border around every outline", "[cli][make]") {
  // make leaves room for the allowance, so the layout may differ from the run without it: each
  // cut outline is checked against its own sewing line, engraved in the same order.
  const MakeRun& wide = good_run("--seam-allowance 3");
  const std::vector<Sheet> b = read_sheets(wide);
  std::size_t pieces = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    INFO("sheet " << k + 1);
    std::vector<const SvgPath*> sewing;
    for (const SvgPath& m : b[k].marks) {
      if (m.closed) sewing.push_back(&m);
    }
    REQUIRE(sewing.size() == b[k].cuts.size());
    for (std::size_t i = 0; i < b[k].cuts.size(); ++i, ++pieces) {
      INFO("outline " << i);
      const std::vector<Vector2d>& line = sewing[i]->points;     // the sewing line
      const std::vector<Vector2d>& outer = b[k].cuts[i].points;  // what is cut now
      CHECK(b[k].cuts[i].closed);
      CHECK(area(outer) > area(line));
      CHECK(self_crossings(outer) == 0);
      // Offset edges lie 3 mm out (the outline is first simplified by at most 0.01 mm).
      int outside = 0, too_close = 0;
      for (const Vector2d& p : line) {
        outside += !inside(p, outer);
        too_close += distance_to_outline(p, outer) < 3 - 0.02;
      }
      CHECK(outside == 0);
      CHECK(too_close == 0);
      int within = 0, near = 0;
      for (const Vector2d& p : outer) {
        within += inside(p, line);
        near += distance_to_outline(p, line) < 3 - 0.02;
      }
      CHECK(within == 0);
      CHECK(near == 0);
      const Box ba = box_of(line), bb = box_of(outer);
      CHECK(ba.x0 - bb.x0 >= 3 - 0.02);
      CHECK(ba.y0 - bb.y0 >= 3 - 0.02);
      CHECK(bb.x1 - ba.x1 >= 3 - 0.02);
      CHECK(bb.y1 - ba.y1 >= 3 - 0.02);
    }
  }
  CHECK(long(pieces) == wide.report["unfold"]["pieces"].get<long>());
}

// The layout leaves room for the allowance (the margin grows by it) and offset_outline cuts sharp
// corners at its mitre limit, so grown outlines stay on their sheet and clear of each other.
TEST_CASE("cli make: --seam-allowance outlines stay on their sheet and clear of each other",
          "[cli][make]") {
  const MakeRun& wide = good_run("--seam-allowance 3");
  const double w = wide.report["unfold"]["bed_mm"][0].get<double>(), h = wide.report["unfold"]["bed_mm"][1].get<double>();
  const std::vector<Sheet> sheets = read_sheets(wide);
  REQUIRE(!sheets.empty());
  for (std::size_t k = 0; k < sheets.size(); ++k) {
    INFO("sheet " << k + 1);
    const std::vector<SvgPath>& cuts = sheets[k].cuts;
    for (std::size_t i = 0; i < cuts.size(); ++i) {
      INFO("outline " << i);
      const Box b = box_of(cuts[i].points);
      CHECK(b.x0 >= 0);
      CHECK(b.y0 >= 0);
      CHECK(b.x1 <= w);
      CHECK(b.y1 <= h);
      for (std::size_t j = 0; j < i; ++j) {
        INFO("and outline " << j);
        CHECK_FALSE(outlines_overlap(cuts[i].points, cuts[j].points));
      }
    }
  }
}

// ---- determinism ----------------------------------------------------------------------------

// Everything but the timings. (The ribbon's fill regions must be triangulated deterministically:
// CGAL's triangulate_hole_polyline with its default 3D Delaunay search space is not - the same
// 197-vertex polygon gave different triangulations from one call to the next - which made this
// fail in about half the runs before the fill moved to a CDT in the uv domain.)
TEST_CASE("cli make: a torus (genus 1) opened by its labels file gives every output", "[cli][make]") {
  const test::ScratchDir dir;
  const fs::path out = dir / "out";
  const Run run = test::zipit_cli("make " + quoted(project_data("torus.off")) + " --labels " +
                                      quoted(project_data("torus.labels")) + " --quiet --out " + quoted(out),
                                  dir);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json report = read_json(out / "report.json");
  CHECK(report["input"]["genus"] == 1);
  const int sheets = report["unfold"]["sheets"].get<int>();
  CHECK(sheets >= 1);
  std::set<std::string> expected{"ribbon.obj", "flat.obj", "preview.svg", "spiral.svg", "spiral.obj", "report.json",
                                 "sewing.svg", "tape.svg", "viewer.html", ".zipit-manifest"};
  if (!report["pdf"].is_null()) expected.insert("plans.pdf");
  for (int k = 1; k <= sheets; ++k) {
    const std::string n = (k < 10 ? "0" : "") + std::to_string(k);
    expected.insert("sheet-" + n + ".svg");
    expected.insert("sheet-" + n + ".dxf");
  }
  CHECK(entries(out) == expected);
  CHECK(report["ribbon"]["interior_vertices"] == 0);
  CHECK(report["zipper"]["side_mismatch_mm"].get<double>() < 1e-6);
  CHECK(report["unfold"]["max_edge_error_mm"].get<double>() < 1e-6);
}

TEST_CASE("cli make: --up turns the preview's 3D view and nothing else", "[cli][make]") {
  const MakeRun& z = good_run();
  const MakeRun& y = good_run("--up y");
  REQUIRE(y.run.exit_code == 0);
  CHECK(test::read_text(y.out / "preview.svg") != test::read_text(z.out / "preview.svg"));
  for (const char* name : {"ribbon.obj", "flat.obj", "sheet-01.svg", "sheet-01.dxf"}) {
    INFO(name);
    CHECK(test::read_text(y.out / name) == test::read_text(z.out / name));
  }
}

TEST_CASE("cli make: viewer.html is named in the report and the manifest; --no-viewer skips it", "[cli][make][viewer]") {
  const MakeRun& with = good_run();
  CHECK(with.report["viewer"]["file"] == "viewer.html");
  CHECK(with.report["viewer"]["bytes"].get<std::uintmax_t>() == fs::file_size(with.out / "viewer.html"));
  CHECK(with.report["viewer"]["pieces"] == with.report["unfold"]["pieces"]);
  const std::string manifest = test::read_text(with.out / ".zipit-manifest");
  CHECK(manifest.find("\nviewer.html\n") != std::string::npos);
  const std::string page = test::read_text(with.out / "viewer.html");
  CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(page.find("/*ZIPIT_DATA*/") == std::string::npos); // the data is in

  const MakeRun& without = good_run("--no-viewer");
  CHECK(!fs::exists(without.out / "viewer.html"));
  CHECK(without.report["viewer"].is_null());
  const std::vector<std::string> files = without.report["files"].get<std::vector<std::string>>();
  CHECK(std::find(files.begin(), files.end(), "viewer.html") == files.end());
  CHECK(test::read_text(without.out / ".zipit-manifest").find("viewer.html") == std::string::npos);
  // Everything else is the same run.
  for (const char* name : {"ribbon.obj", "sheet-01.svg", "preview.svg"}) {
    INFO(name);
    CHECK(test::read_text(without.out / name) == test::read_text(with.out / name));
  }
}

TEST_CASE("cli make: two runs give byte-identical files", "[cli][make]") {
  const MakeRun& one = good_run();
  const MakeRun& two = good_run("", 1);
  std::set<std::string> names = entries(one.out);
  CHECK(names == entries(two.out));
  names.erase("report.json");
  for (const std::string& name : names) {
    INFO(name);
    CHECK(test::read_text(one.out / name) == test::read_text(two.out / name));
  }
  const json a = without_timings(one.report), b = without_timings(two.report);
  CHECK(a.dump(2) == b.dump(2));
}

// ---- --stop-after ---------------------------------------------------------------------------

TEST_CASE("cli make: --stop-after spiral writes the curve of a full run and its report only", "[cli][make]") {
  const MakeRun& r = good_run("--stop-after spiral");
  CHECK(entries(r.out) == std::set<std::string>{"spiral.obj", "spiral.svg", "report.json", ".zipit-manifest"});
  CHECK(sheet_files(r.out, "svg").empty());
  CHECK(sheet_files(r.out, "dxf").empty());
  for (const char* section : {"input", "decomposition", "param", "spiral", "seconds"}) {
    INFO(section);
    CHECK(r.report.contains(section));
  }
  for (const char* section : {"ribbon", "unfold", "zipper"}) {
    INFO(section);
    CHECK_FALSE(r.report.contains(section));
  }
  // The same curve and figures as the full run's, to the byte: the stages up to the curve are
  // deterministic.
  const MakeRun& full = good_run();
  for (const char* name : {"spiral.obj", "spiral.svg"}) {
    INFO(name);
    CHECK(test::read_text(r.out / name) == test::read_text(full.out / name));
  }
  for (const char* section : {"input", "decomposition", "param", "spiral"}) {
    INFO(section);
    CHECK(without_timings(r.report[section]) == without_timings(full.report[section]));
  }
}

// ---- bad input --------------------------------------------------------------------------------

TEST_CASE("cli make: --out naming an existing file fails and leaves the file alone", "[cli][make][errors]") {
  test::ScratchDir dir;
  const std::string t = t_shape_args();
  {
    const fs::path file = test::write_text(dir / "precious.txt", "mine\n");
    const Run run = test::zipit_cli("make " + t + " --quiet --out " + quoted(file), dir);
    check_one_line_error(run, "not a folder");
    CHECK(test::read_text(file) == "mine\n");
    CHECK(entries(dir.path()) == std::set<std::string>{"precious.txt", "stdout.txt", "stderr.txt"});
  }
}

TEST_CASE("cli make: --out inside a read-only folder fails and leaves nothing", "[cli][make][errors]") {
  test::ScratchDir dir;
  const std::string t = t_shape_args();
  {
    const fs::path ro = dir / "ro";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                            fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    std::string prefix;
    const bool writable = std::ofstream(ro / "probe").good();
    if (writable) {
      // Root ignores permissions: run the program as nobody instead, if that can be done.
      fs::remove(ro / "probe");
      const std::string nobody = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
      if (std::system((nobody + "test -r " + quoted(project_data("t_shape.off")) + " 2>/dev/null").c_str()) == 0 &&
          std::system((nobody + "test -x " + quoted(ZIPIT_CLI_PATH) + " 2>/dev/null").c_str()) == 0 &&
          std::system((nobody + "test -w " + quoted(ro) + " 2>/dev/null").c_str()) != 0) {
        prefix = nobody;
      }
    }
    if (writable && prefix.empty()) {
      WARN("running as root and cannot drop to another user: read-only output folder not tested");
    } else {
      const Run run = run_prefixed(prefix, "make " + t + " --quiet --out " + quoted(ro / "out"), dir);
      check_one_line_error(run, "cannot");
      CHECK(entries(ro).empty()); // neither the folder nor a staging folder
    }
    fs::permissions(ro, fs::perms::owner_all);
  }
}

#endif // ZIPIT_CLI_PATH

TEST_CASE("cli make: --pieces packed trades pieces for sheets; fewest is the default; others are refused", "[cli][make]") {
  const json& fewest = good_run().report["unfold"];
  const json& packed = good_run("--pieces packed").report["unfold"];
  CHECK(fewest["pieces_goal"] == "fewest");
  CHECK(packed["pieces_goal"] == "packed");
  CHECK(packed["sheets"].get<int>() <= fewest["sheets"].get<int>());
  CHECK(packed["pieces"].get<int>() >= fewest["pieces"].get<int>());
  CHECK(packed["utilization"].get<double>() >= fewest["utilization"].get<double>() - 1e-12);
  const MakeRun& bad = make_run("--pieces fewer");
  CHECK(bad.run.exit_code == 2);
  check_one_line_error(bad.run, "--pieces");
}

TEST_CASE("cli make: --roll lays every piece on one roll and reports the length used; pieces list", "[cli][make]") {
  const MakeRun& r = good_run("--roll 600");
  const json& u = r.report["unfold"];
  CHECK(u["sheets"].get<int>() == 1);
  const double length = u["roll_length_mm"].get<double>();
  CHECK(length > 0);
  CHECK(u["bed_mm"][0].get<double>() == 600);
  CHECK(u["bed_mm"][1].get<double>() == Approx(length));
  CHECK(u["pieces_unbounded_bed"].get<int>() <= u["pieces"].get<int>());
  const json& pieces = r.report["pieces"];
  REQUIRE(pieces.size() == u["pieces"].get<std::size_t>());
  double top = 0;
  for (const json& p : pieces) {
    CHECK(p["sheet"].get<int>() == 1);
    CHECK(p["position"][0].get<double>() + p["size_mm"][0].get<double>() <= 600 - 5 + 1e-6);
    top = std::max(top, p["position"][1].get<double>() + p["size_mm"][1].get<double>());
  }
  CHECK(top + 5 == Approx(length)); // the margin after the last piece
  // The default run's list: P1 on sheet 1 with no previous piece, neighbours both ways.
  const json& list = good_run().report["pieces"];
  REQUIRE(!list.empty());
  CHECK(list[0]["sheet"].get<int>() == 1);
  CHECK(list[0]["neighbours"]["previous"].is_null());
  for (const json& p : list) {
    if (p["neighbours"]["next"].is_null()) continue;
    const json& next = list[p["neighbours"]["next"].get<std::size_t>() - 1];
    CHECK(next["neighbours"]["all"].dump().find(std::to_string(p["piece"].get<int>())) != std::string::npos);
  }
  // --roll and --bed exclude each other.
  CHECK(make_run("--roll 600 --bed 600x400").run.exit_code != 0);
}
