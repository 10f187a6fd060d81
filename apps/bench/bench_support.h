#pragma once
// What every benchmark of hangarbench measures with: a monotonic clock, the process's peak memory,
// the stages' times a build reports, and the output of a command it runs.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/errors.h"

namespace hp {

inline double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The peak resident memory of this process so far.
inline double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// The seconds of each stage a build reported (Diagnostics::timing), summed per stage.
class StageClock final : public Diagnostics {
 public:
  void timing(BuildStage stage, double seconds) override { seconds_.add(stage, seconds); }
  double operator[](BuildStage stage) const { return seconds_[stage]; }
  double total() const { return seconds_.total(); }

 private:
  StageSeconds seconds_;
};

// What a shell command prints on standard output.
inline std::string output_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw InfeasibleError("cannot run " + command);
  std::string out;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0;) out.append(buffer, n);
  return out;
}

}  // namespace hp
