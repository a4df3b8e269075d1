#include "staged_output.hpp"

#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "interrupt.hpp"
#include "output_manifest.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::cli {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& message) { throw zipit::Error(message); }

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) fail("cannot write '" + path.string() + "'");
}

} // namespace

StagedOutputDir::StagedOutputDir(const fs::path& dir, bool force) {
  try {
    open(dir, force);
  } catch (...) {
    remove_uncommitted();
    throw;
  }
}

StagedOutputDir::~StagedOutputDir() { remove_uncommitted(); }

fs::path StagedOutputDir::file(const std::string& name) {
  if (name == manifest_name) throw std::logic_error("StagedOutputDir: the manifest's name is taken");
  names_.push_back(name);
  return staging_ / name;
}

void StagedOutputDir::commit() {
  const auto interrupts_wait = hold_interrupts();
  std::error_code ec;
  const std::set<std::string> written(names_.begin(), names_.end());
  write_text(staging_ / manifest_name, manifest_text(written));
  if (!fs::exists(target_, ec)) {
    fs::rename(staging_, target_, ec);
    if (ec) fail("cannot create output folder '" + target_.string() + "': " + ec.message());
  } else {
    replace_in_existing_folder();
  }
  keep_on_interrupt(staging_);
  if (!created_parent_.empty()) keep_on_interrupt(created_parent_);
  staging_.clear();
  committed_ = true;
}

// While files move, the folder's manifest lists both runs' files, so whatever moment an outside
// failure stops this at, every file of zipit's in the folder is listed.
void StagedOutputDir::replace_in_existing_folder() {
  std::error_code ec;
  const std::set<std::string> written(names_.begin(), names_.end());
  const std::set<std::string> earlier = read_manifest(target_);
  std::set<std::string> both = earlier;
  both.insert(written.begin(), written.end());
  const fs::path interim = staging_ / (std::string(manifest_name) + ".both");
  write_text(interim, manifest_text(both));
  fs::rename(interim, target_ / manifest_name, ec);
  if (ec) fail("cannot write '" + (target_ / manifest_name).string() + "': " + ec.message());
  for (const std::string& name : written) {
    fs::rename(staging_ / name, target_ / name, ec);
    if (ec) fail("cannot write '" + (target_ / name).string() + "': " + ec.message());
  }
  for (const std::string& name : earlier) {
    const fs::path stale = target_ / name;
    if (!written.count(name) && fs::symlink_status(stale, ec).type() == fs::file_type::regular) {
      fs::remove(stale, ec);
    }
  }
  fs::rename(staging_ / manifest_name, target_ / manifest_name, ec);
  if (ec) fail("cannot write '" + (target_ / manifest_name).string() + "': " + ec.message());
  fs::remove_all(staging_, ec);
}

void StagedOutputDir::remove_uncommitted() {
  const auto interrupts_wait = hold_interrupts();
  std::error_code ec;
  if (!staging_.empty()) {
    fs::remove_all(staging_, ec);
    keep_on_interrupt(staging_);
  }
  if (!committed_ && !created_parent_.empty()) {
    fs::remove_all(created_parent_, ec);
    keep_on_interrupt(created_parent_);
  }
}

void StagedOutputDir::open(const fs::path& dir, bool force) {
  target_ = fs::absolute(dir).lexically_normal();
  if (!target_.has_filename()) target_ = target_.parent_path(); // "out/" -> "out"
  std::error_code ec;
  const fs::file_status st = fs::status(target_, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    fail("output folder '" + dir.string() + "' exists and is not a folder; choose another --out");
  }
  if (fs::is_directory(st) && !force) {
    const std::string foreign = first_foreign_entry(target_);
    if (!foreign.empty()) {
      fail("output folder '" + dir.string() + "' holds '" + foreign +
           "', which zipit did not write; choose an empty or new --out, or add --force to write there "
           "anyway (files zipit did not write are left alone)");
    }
  }
  // Create missing parent folders, remembering the topmost one made so it can go again.
  for (fs::path p = target_.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_parent_ = p;
    if (p == p.parent_path()) break;
  }
  if (!created_parent_.empty()) {
    remove_on_interrupt(created_parent_); // before it exists: no moment in which it is unregistered
    fs::create_directories(target_.parent_path(), ec);
    if (ec) fail("cannot create folder '" + target_.parent_path().string() + "': " + ec.message());
  }
  staging_ = target_.parent_path() / ("." + target_.filename().string() + ".tmp-" + std::to_string(getpid()));
  remove_on_interrupt(staging_);
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    const fs::path failed = staging_;
    keep_on_interrupt(staging_);
    staging_.clear();
    fail("cannot write into '" + failed.parent_path().string() + "': " +
         (ec ? ec.message() : std::string("cannot create a folder there")));
  }
}

} // namespace zipit::cli
