#pragma once
// The CLI's Diagnostics: warnings on stderr, a progress bar for long stages (voxelizing a city) drawn
// on a terminal (a log gets a line a minute, once a run has taken a minute: a short run writes none),
// and the stages' times kept for the summary line. Not for concurrent calls (as Diagnostics says,
// the libraries call it one call at a time).

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "hangarplan/geometry/diagnostics.h"

namespace hp {

class TerminalDiagnostics final : public Diagnostics {
 public:
  // log_every: how often a log (stderr not a terminal) gets a progress line, and how long a run goes
  // before the first.
  explicit TerminalDiagnostics(std::chrono::steady_clock::duration log_every = std::chrono::minutes(1))
      : terminal_(::isatty(2) != 0), log_every_(log_every) {}
  ~TerminalDiagnostics() override { end_line(); }

  void warning(std::string_view message) override {
    end_line();
    std::fprintf(stderr, "warning: %.*s\n", static_cast<int>(message.size()), message.data());
  }
  void progress(std::string_view stage, double fraction) override {
    const int percent = static_cast<int>(fraction * 100.0);
    if (!terminal_) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_line_ < log_every_) return;
      last_line_ = now;
      std::fprintf(stderr, "progress: %.*s %d%%\n", static_cast<int>(stage.size()), stage.data(), percent);
      return;
    }
    if (percent == last_percent_ && stage == last_stage_) return;
    last_percent_ = percent;
    last_stage_ = std::string(stage);
    const int filled = percent / 4;
    std::fprintf(stderr, "\r%-11s [%-25s] %3d%%", last_stage_.c_str(), std::string(static_cast<std::size_t>(filled), '#').c_str(), percent);
    std::fflush(stderr);
    drawn_ = true;
  }
  void timing(BuildStage stage, double seconds) override { timings_.add(stage, seconds); }

  // Seconds of a stage, 0 if it did not run.
  double seconds(BuildStage stage) const { return timings_[stage]; }

 private:
  void end_line() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }
  bool terminal_;
  std::chrono::steady_clock::duration log_every_;
  std::chrono::steady_clock::time_point last_line_ = std::chrono::steady_clock::now();  // a log's last progress line (or the start)
  bool drawn_ = false;
  int last_percent_ = -1;
  std::string last_stage_;
  StageSeconds timings_;
};

}  // namespace hp
