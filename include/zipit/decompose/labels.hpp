#pragma once
// Per-face labels: which cylinder each face belongs to, and the text file that stores them.
//
// File format: whitespace-separated integers (any number per line), one per face in the mesh's
// face order; `#` starts a comment that runs to the end of the line. -1 removes a face (holes,
// open boundaries); 0, 1, 2, ... name the cylinders, numbered without gaps. A UTF-8 byte-order
// mark at the start (Windows editors write one) is skipped. For example
//
//   # left arm, right arm, stem
//   0 0 0 1 1
//   2 2 -1   # a removed face
//
// Edge cuts (curve cuts, the paper's kitten: a handle opened along edges, no face removed): a
// line that starts with the word `cut` holds one closed cycle of mesh vertex indices (0-based,
// in the mesh file's vertex order), each joined to the next by a mesh edge and the last back to
// the first (writing the first again at the end is allowed). At least 3 vertices, none twice,
// none on the mesh's border or on another cut. The surface is cut open along it before the
// labels are read as cylinders, so the cut's two sides become two open boundaries:
//
//   cut 12 13 40 41 17   # around the handle
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace zipit {

/// One label per face, indexed by `f.idx()`: -1 removes the face, 0..K-1 name the K cylinders.
using FaceLabels = std::vector<int>;

/// The label that removes a face.
constexpr int removed_label = -1;

/// One `cut` line of a labels file: its vertex indices as written (the repeated first vertex at
/// the end dropped) and its line, for messages. Checked against the mesh by make_edge_cut().
struct LabelsCut {
  std::vector<long long> vertices;
  std::size_t line = 0;
  std::string origin; ///< "SOURCE, line L"
};

/// A labels file: the face labels and the edge cuts.
struct LabelsFile {
  FaceLabels labels;
  std::vector<LabelsCut> cuts;
};

/// Parses labels text with `cut` lines (see the format above) for a mesh of `face_count` faces.
/// Strict like parse_labels(); a `cut` line must hold only non-negative integers, at least 3.
LabelsFile parse_labels_file(std::istream& in, std::size_t face_count, const std::string& source_name);

/// Reads a labels file with `cut` lines; throws like read_labels().
LabelsFile read_labels_file(const std::filesystem::path& path, std::size_t face_count);

/// Parses labels text for a mesh of `face_count` faces. Strict: throws zipit::Error, starting
/// with `source_name` and the line number, for a token that is not an integer (or does not fit an
/// int), a negative label other than -1, a `cut` line (those need parse_labels_file()), fewer or more labels than faces, a gap in the cylinder
/// labels (0, 1, 3 without 2) and labels that remove every face.
FaceLabels parse_labels(std::istream& in, std::size_t face_count, const std::string& source_name);

/// Reads a labels file (see parse_labels()). Also throws zipit::Error for a missing or unreadable
/// file, a directory and an empty file.
FaceLabels read_labels(const std::filesystem::path& path, std::size_t face_count);

/// Writes `labels` (checked with check_labels()) as a labels file: a `#` header explaining the
/// format, each line of `comment` as a `#` line, then one label per line. The file appears only
/// once complete. Throws zipit::Error if the labels are invalid or the file cannot be written.
void write_labels(const std::filesystem::path& path, const FaceLabels& labels,
                  const std::string& comment = "");
/// The same with one `cut` line per entry of `cuts` (vertex indices) after the labels.
void write_labels(const std::filesystem::path& path, const FaceLabels& labels, const std::string& comment,
                  const std::vector<std::vector<std::size_t>>& cuts);

/// The checks of parse_labels() for labels made in code: count, range, no gaps, at least one
/// cylinder. Messages name the face index instead of a line.
void check_labels(const FaceLabels& labels, std::size_t face_count);

} // namespace zipit
