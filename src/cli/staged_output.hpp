#pragma once
// An output folder filled all at once (`zipit make` and `zipit param` --out).
#include <filesystem>
#include <string>
#include <vector>

namespace zipit::cli {

/// Files go into a hidden sibling folder (.NAME.tmp-PID) first and are moved into place by
/// commit(). Until then (and when anything fails, or the run is interrupted: see interrupt.hpp)
/// the target is left as it was: a new folder appears complete or not at all; in an existing
/// one only the files written are replaced. Folders created on the way to it are removed again
/// if nothing was committed.
///
/// The folder ends up holding exactly this run's files: commit() writes a manifest
/// (output_manifest.hpp) naming them and removes the files an earlier run listed in its manifest
/// that this run did not write. A folder holding anything else (a file zipit did not write) is
/// refused when opened, naming that file, unless `force`: then the run goes ahead and leaves
/// such files alone (zipit never removes a file it did not write).
class StagedOutputDir {
public:
  /// Creates the staging folder (and missing parents); throws zipit::Error naming the folder,
  /// or the first foreign file of an existing folder when not `force`.
  explicit StagedOutputDir(const std::filesystem::path& dir, bool force = false);
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;
  ~StagedOutputDir();

  /// Where to write file `name` before commit().
  std::filesystem::path file(const std::string& name);

  /// The names given to file() so far, in that order.
  const std::vector<std::string>& names() const { return names_; }

  /// Moves the written files into the target folder, writes its manifest and removes the files
  /// of the earlier run that this one did not write.
  void commit();

private:
  void open(const std::filesystem::path& dir, bool force);
  void replace_in_existing_folder();
  void remove_uncommitted();

  std::filesystem::path target_, staging_, created_parent_;
  std::vector<std::string> names_;
  bool committed_ = false;
};

} // namespace zipit::cli
