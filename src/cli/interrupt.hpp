#pragma once
// Ctrl-C, `kill` and `timeout` leave nothing of a run behind: SIGINT, SIGTERM and SIGHUP are
// blocked in every thread and taken by one watcher thread with sigwait(). Being an ordinary
// thread, not a signal handler, the watcher may lock a mutex and remove folders recursively
// (nftw, std::filesystem and malloc are not async-signal-safe, so a handler could only unlink
// and rmdir paths computed in advance, and could not know the files written since). It removes
// every path registered below and exits with 128 + the signal number (130, 143, 129).
#include <filesystem>
#include <mutex>

namespace zipit::cli {

/// Blocks the signals and starts the watcher. Call first in main(), before any other thread
/// exists (threads inherit the signal mask, so OpenMP's workers never see the signals either).
void watch_interrupts();

/// While registered, an interrupt removes `path` and everything in it. Register a folder
/// before creating it, so there is no moment in which it exists unregistered.
void remove_on_interrupt(const std::filesystem::path& path);
void keep_on_interrupt(const std::filesystem::path& path);

/// Held while files are moved into place: an interrupt waits until the move is done, and a
/// move cannot start once the watcher has begun removing.
std::unique_lock<std::recursive_mutex> hold_interrupts();

} // namespace zipit::cli
