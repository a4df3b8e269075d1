#include "interrupt.hpp"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <pthread.h>
#include <string>
#include <system_error>
#include <thread>
#include <unistd.h>
#include <vector>

namespace zipit::cli {
namespace fs = std::filesystem;

namespace {

// Recursive: a commit holds it (hold_interrupts()) while it unregisters its folders. Both are
// never destroyed, so a signal during exit() finds them intact.
std::recursive_mutex& paths_mutex() {
  static auto* m = new std::recursive_mutex;
  return *m;
}

std::vector<fs::path>& paths() {
  static auto* registered = new std::vector<fs::path>;
  return *registered;
}

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  return set;
}

// The main thread may still be writing into a folder while it is removed; a file created after
// the listing makes the last rmdir fail, so the removal is tried again a few times.
void remove_registered() {
  for (const fs::path& p : paths()) {
    for (int attempt = 0; attempt < 5; ++attempt) {
      std::error_code ec;
      fs::remove_all(p, ec);
      if (!fs::exists(fs::symlink_status(p, ec))) break;
    }
  }
}

void wait_and_clean_up(sigset_t set) {
  int signal = 0;
  if (sigwait(&set, &signal) != 0) return;
  std::lock_guard<std::recursive_mutex> lock(paths_mutex()); // held until _exit: no commit starts after this
  const bool removing = !paths().empty();
  remove_registered();
  const char* name = signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "SIGHUP";
  const std::string message = std::string("\nzipit: interrupted (") + name + ")" +
                              (removing ? "; the unfinished output was removed\n" : "\n");
  const ssize_t ignored = write(STDERR_FILENO, message.data(), message.size());
  (void)ignored;
  _exit(128 + signal);
}

} // namespace

void watch_interrupts() {
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(wait_and_clean_up, set).detach();
}

void remove_on_interrupt(const fs::path& path) {
  std::lock_guard<std::recursive_mutex> lock(paths_mutex());
  paths().push_back(path);
}

void keep_on_interrupt(const fs::path& path) {
  std::lock_guard<std::recursive_mutex> lock(paths_mutex());
  auto& p = paths();
  p.erase(std::remove(p.begin(), p.end(), path), p.end());
}

std::unique_lock<std::recursive_mutex> hold_interrupts() {
  return std::unique_lock<std::recursive_mutex>(paths_mutex());
}

} // namespace zipit::cli
