#pragma once
// The manifest zipit leaves in an output folder: the names of the files its last run wrote
// there, so the next run can tell its own files (to replace or remove) from a user's (to refuse).
#include <filesystem>
#include <set>
#include <string>

namespace zipit::cli {

/// The manifest's file name inside an output folder.
inline const char* const manifest_name = ".zipit-manifest";

/// The file names listed by `dir`'s manifest; empty when it has none. Only plain names of
/// files in the folder itself are taken (no '/', not "." or ".."), so a tampered manifest can
/// never make zipit remove anything outside the folder.
std::set<std::string> read_manifest(const std::filesystem::path& dir);

/// The manifest's text for these names: a comment line, then one name a line.
std::string manifest_text(const std::set<std::string>& names);

/// The first entry of `dir` (sorted by name) that is neither the manifest nor listed in it, or
/// "" when every entry is zipit's.
std::string first_foreign_entry(const std::filesystem::path& dir);

} // namespace zipit::cli
