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
class StagedOutputDir {
public:
  /// Creates the staging folder (and missing parents); throws zipit::Error naming the folder.
  explicit StagedOutputDir(const std::filesystem::path& dir);
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;
  ~StagedOutputDir();

  /// Where to write file `name` before commit().
  std::filesystem::path file(const std::string& name);

  /// Moves the written files into the target folder.
  void commit();

private:
  void open(const std::filesystem::path& dir);
  void remove_uncommitted();

  std::filesystem::path target_, staging_, created_parent_;
  std::vector<std::string> names_;
  bool committed_ = false;
};

} // namespace zipit::cli
