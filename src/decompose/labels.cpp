#include "zipit/decompose/labels.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>
#include <system_error>

#include "zipit/mesh/detail/atomic_file.hpp"
#include "zipit/mesh/detail/input_file.hpp"
#include "zipit/mesh/detail/text_lines.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {
namespace fs = std::filesystem;

namespace {

using detail::quoted;
using detail::write_file_atomically;

const char* const label_rule = "use -1 to remove a face, 0, 1, 2, ... for cylinders";


// Where label i came from, for messages: "SOURCE, line L" for files, "face i" for code.
struct Origin {
  std::string source;                      // empty for labels made in code
  const std::vector<std::size_t>* lines;   // line of each label, or null
  std::string at(std::size_t i) const {
    return lines ? source + ", line " + std::to_string((*lines)[i]) : "face " + std::to_string(i);
  }
  std::string whole() const { return source.empty() ? "" : source + ": "; }
};

// The checks shared by files and code, after the count is known to match.
void check_values(const FaceLabels& labels, const Origin& origin) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < removed_label) {
      throw Error(origin.at(i) + ": label " + std::to_string(labels[i]) + " is not allowed; " +
                  label_rule);
    }
  }
  // Sorted distinct cylinder labels must read 0, 1, 2, ...; the first mismatch is the gap.
  FaceLabels used;
  for (int l : labels) if (l >= 0) used.push_back(l);
  if (used.empty()) {
    throw Error(origin.whole() + "every one of the " + std::to_string(labels.size()) +
                " faces is labelled -1 (removed), so there is no cylinder; " + label_rule);
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (used[k] == int(k)) continue;
    const int missing = int(k);
    const auto above = std::find_if(labels.begin(), labels.end(), [&](int l) { return l > missing; });
    const std::size_t i = std::size_t(above - labels.begin());
    throw Error(origin.at(i) + ": label " + std::to_string(labels[i]) + " is used but label " +
                std::to_string(missing) +
                " never is; number cylinders 0, 1, 2, ... without gaps");
  }
}

int parse_label(const std::string& token, const std::string& source, std::size_t line) {
  const std::string where = source + ", line " + std::to_string(line) + ": ";
  const std::string shown = token.size() > 24 ? token.substr(0, 24) + "..." : token;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (token.size() > 1 && token[0] == '+' && std::isdigit(static_cast<unsigned char>(token[1]))) ++begin;
  int value = 0;
  const auto [stop, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    throw Error(where + "'" + shown + "' is too large for a label; " + label_rule);
  }
  if (ec != std::errc() || stop != end) {
    throw Error(where + "'" + shown + "' is not an integer; " + label_rule);
  }
  return value;
}

// The rest of a `cut` line: vertex indices, the first possibly repeated at the end.
LabelsCut parse_cut(std::istringstream& tokens, const std::string& source, std::size_t line) {
  LabelsCut cut;
  cut.line = line;
  cut.origin = source + ", line " + std::to_string(line);
  const char* const rule = "a cut line is 'cut' and the mesh vertex indices (0, 1, 2, ...) of a closed edge cycle";
  for (std::string token; tokens >> token;) {
    const std::string shown = token.size() > 24 ? token.substr(0, 24) + "..." : token;
    long long value = 0;
    const auto [stop, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || stop != token.data() + token.size() || value < 0) {
      throw Error(cut.origin + ": '" + shown + "' is not a vertex index; " + rule);
    }
    cut.vertices.push_back(value);
  }
  if (cut.vertices.size() > 1 && cut.vertices.front() == cut.vertices.back()) cut.vertices.pop_back();
  if (cut.vertices.size() < 3) {
    throw Error(cut.origin + ": a cut needs at least 3 vertices (got " + std::to_string(cut.vertices.size()) + "); " + rule);
  }
  return cut;
}

} // namespace

LabelsFile parse_labels_file(std::istream& in, std::size_t face_count, const std::string& source_name) {
  LabelsFile file;
  FaceLabels& labels = file.labels;
  std::vector<std::size_t> lines; // line of each label, for messages
  const std::size_t expected = std::min<std::size_t>(face_count, std::size_t(1) << 24); // sane reserve
  labels.reserve(expected);
  lines.reserve(expected);
  std::size_t total = 0, line_no = 0, first_extra_line = 0;
  std::string line, token;
  detail::skip_byte_order_mark(in, source_name);
  while (std::getline(in, line)) {
    ++line_no;
    line.erase(std::min(line.find('#'), line.size()));
    std::istringstream tokens(line);
    token.clear();
    if (tokens >> token && token == "cut") {
      file.cuts.push_back(parse_cut(tokens, source_name, line_no));
      continue;
    }
    for (bool more = !token.empty(); more; more = bool(tokens >> token)) {
      const int value = parse_label(token, source_name, line_no);
      if (++total > face_count) { // keep counting so the message can say how many there are
        if (!first_extra_line) first_extra_line = line_no;
        continue;
      }
      labels.push_back(value);
      lines.push_back(line_no);
    }
  }
  if (in.bad()) throw Error("failed while reading " + source_name);
  const std::string faces = " the mesh has " + std::to_string(face_count) + " faces";
  if (total > face_count) {
    throw Error(source_name + ", line " + std::to_string(first_extra_line) + ": label number " +
                std::to_string(face_count + 1) + " is one too many: there are " +
                std::to_string(total) + " labels but" + faces + "; give one label per face");
  }
  if (total == 0) {
    throw Error(source_name + " holds no labels (0 labels, " + std::to_string(line_no) +
                " lines) but" + faces + "; give one label per face");
  }
  if (total < face_count) {
    throw Error(source_name + ": only " + std::to_string(total) + " labels (the last on line " +
                std::to_string(lines.back()) + ") but" + faces + "; give one label per face");
  }
  check_values(labels, Origin{source_name, &lines});
  return file;
}

FaceLabels parse_labels(std::istream& in, std::size_t face_count, const std::string& source_name) {
  LabelsFile file = parse_labels_file(in, face_count, source_name);
  if (!file.cuts.empty()) {
    throw Error(file.cuts.front().origin + ": a cut line needs the mesh to cut; read the file with read_labels_file()");
  }
  return std::move(file.labels);
}

LabelsFile read_labels_file(const fs::path& path, std::size_t face_count) {
  detail::check_input_file(path, "labels file");
  std::ifstream in = detail::open_input_file(path, "labels file");
  return parse_labels_file(in, face_count, "labels file " + quoted(path));
}

FaceLabels read_labels(const fs::path& path, std::size_t face_count) {
  detail::check_input_file(path, "labels file");
  std::ifstream in = detail::open_input_file(path, "labels file");
  return parse_labels(in, face_count, "labels file " + quoted(path));
}

void write_labels(const fs::path& path, const FaceLabels& labels, const std::string& comment) {
  write_labels(path, labels, comment, {});
}

void write_labels(const fs::path& path, const FaceLabels& labels, const std::string& comment,
                  const std::vector<std::vector<std::size_t>>& cuts) {
  check_labels(labels, labels.size());
  const int cylinders = *std::max_element(labels.begin(), labels.end()) + 1;
  std::ostringstream out;
  out << "# zipit face labels: one integer per face, in the mesh's face order.\n"
         "# -1 removes the face (holes, open boundaries); 0, 1, 2, ... name the cylinders,\n"
         "# numbered without gaps. '#' starts a comment; any whitespace separates labels.\n";
  std::istringstream comment_lines(comment);
  for (std::string line; std::getline(comment_lines, line);) out << "# " << line << "\n";
  out << "# " << labels.size() << " faces, " << cylinders << " cylinders\n";
  for (int l : labels) out << l << "\n";
  if (!cuts.empty()) {
    out << "# edge cuts: 'cut' and a closed cycle of mesh vertex indices; the surface is cut open along each\n";
  }
  for (const auto& cut : cuts) {
    out << "cut";
    for (std::size_t v : cut) out << " " << v;
    out << "\n";
  }
  write_file_atomically(path, out.str(), "labels file");
}

void check_labels(const FaceLabels& labels, std::size_t face_count) {
  if (labels.size() != face_count) {
    throw Error(std::to_string(labels.size()) + " labels for a mesh of " +
                std::to_string(face_count) + " faces; give one label per face, in face order");
  }
  check_values(labels, Origin{"", nullptr});
}

} // namespace zipit
