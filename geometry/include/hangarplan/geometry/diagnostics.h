#pragma once
// What the libraries have to say while they work, passed in by the caller (as Recast's rcContext):
// warnings, the progress of long stages and the time each stage took. The libraries never write to
// the terminal; the CLI's sink draws a progress bar and prints warnings, the benchmark's collects
// the timings, tests pass a silent one or one that records.

#include <string_view>

namespace hp {

class Diagnostics {
 public:
  virtual ~Diagnostics() = default;
  // Something probably worth a look, though the work goes on (names the file or key where it can).
  virtual void warning(std::string_view message) { (void)message; }
  // fraction in [0, 1]; called often, so implementations should throttle their output.
  virtual void progress(std::string_view stage, double fraction) {
    (void)stage;
    (void)fraction;
  }
  // A finished stage and its wall-clock time.
  virtual void timing(std::string_view stage, double seconds) {
    (void)stage;
    (void)seconds;
  }
};

// The sink that says nothing, for callers that want nothing.
Diagnostics& silent_diagnostics();

}  // namespace hp
