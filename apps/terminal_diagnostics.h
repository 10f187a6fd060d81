#pragma once
// The CLI's Diagnostics: warnings on stderr, a progress bar for long stages (voxelizing a city) drawn
// only on a terminal (a log gets nothing), and the stages' times kept for the summary line.

#include <cstdio>
#include <string>

#include <unistd.h>

#include "hangarplan/geometry/diagnostics.h"

namespace hp {

class TerminalDiagnostics final : public Diagnostics {
 public:
  TerminalDiagnostics() : terminal_(::isatty(2) != 0) {}
  ~TerminalDiagnostics() override { end_line(); }

  void warning(std::string_view message) override {
    end_line();
    std::fprintf(stderr, "warning: %.*s\n", static_cast<int>(message.size()), message.data());
  }
  void progress(std::string_view stage, double fraction) override {
    if (!terminal_) return;
    const int percent = static_cast<int>(fraction * 100.0);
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
  bool drawn_ = false;
  int last_percent_ = -1;
  std::string last_stage_;
  StageSeconds timings_;
};

}  // namespace hp
