#pragma once
// Small helpers shared by the benchmark programs: wall-clock timing and peak memory.
#include <chrono>
#include <sys/resource.h>

namespace zipit::bench {

class Stopwatch {
public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  std::chrono::steady_clock::time_point start_;
};

/// Peak resident set size of this process so far, in MiB.
inline double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0; // Linux reports KiB
}

} // namespace zipit::bench
