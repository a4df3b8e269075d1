#include "staged_output.hpp"

#include <system_error>
#include <unistd.h>

#include "interrupt.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit::cli {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& message) { throw zipit::Error(message); }

} // namespace

StagedOutputDir::StagedOutputDir(const fs::path& dir) {
  try {
    open(dir);
  } catch (...) {
    remove_uncommitted();
    throw;
  }
}

StagedOutputDir::~StagedOutputDir() { remove_uncommitted(); }

fs::path StagedOutputDir::file(const std::string& name) {
  names_.push_back(name);
  return staging_ / name;
}

void StagedOutputDir::commit() {
  const auto interrupts_wait = hold_interrupts();
  std::error_code ec;
  if (!fs::exists(target_, ec)) {
    fs::rename(staging_, target_, ec);
    if (ec) fail("cannot create output folder '" + target_.string() + "': " + ec.message());
  } else {
    for (const std::string& name : names_) {
      fs::rename(staging_ / name, target_ / name, ec);
      if (ec) fail("cannot write '" + (target_ / name).string() + "': " + ec.message());
    }
    fs::remove_all(staging_, ec);
  }
  keep_on_interrupt(staging_);
  if (!created_parent_.empty()) keep_on_interrupt(created_parent_);
  staging_.clear();
  committed_ = true;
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

void StagedOutputDir::open(const fs::path& dir) {
  target_ = fs::absolute(dir).lexically_normal();
  if (!target_.has_filename()) target_ = target_.parent_path(); // "out/" -> "out"
  std::error_code ec;
  const fs::file_status st = fs::status(target_, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    fail("output folder '" + dir.string() + "' exists and is not a folder; choose another --out");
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
