#pragma once
// What every benchmark of hangarbench measures with: a monotonic clock and the process's peak memory.

#include <sys/resource.h>

#include <chrono>

namespace hp {

inline double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The peak resident memory of this process so far.
inline double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace hp
