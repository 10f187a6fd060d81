#pragma once
// A progress bar on stderr for long stages (voxelizing a city), drawn only on a terminal.

#include <cstdio>
#include <string>

#include <unistd.h>

#include "hangarplan/geometry/progress.h"

namespace hp {

class StderrProgressBar final : public Progress {
 public:
  StderrProgressBar() : enabled_(::isatty(2) != 0) {}
  ~StderrProgressBar() override {
    if (drawn_) std::fputc('\n', stderr);
  }
  void update(std::string_view stage, double fraction) override {
    if (!enabled_) return;
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent == last_percent_ && stage == last_stage_) return;
    last_percent_ = percent;
    last_stage_ = std::string(stage);
    const int filled = percent / 4;
    std::fprintf(stderr, "\r%-11s [%-25s] %3d%%", last_stage_.c_str(), std::string(static_cast<std::size_t>(filled), '#').c_str(), percent);
    std::fflush(stderr);
    drawn_ = true;
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  int last_percent_ = -1;
  std::string last_stage_;
};

}  // namespace hp
