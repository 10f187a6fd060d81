#pragma once
// What the libraries have to say while they work, passed in by the caller (as Recast's rcContext):
// warnings, the progress of long stages and the time each stage took. The libraries never write to
// the terminal; the CLI's sink draws a progress bar and prints warnings, the benchmark's collects
// the timings, tests pass a silent one or one that records.

#include <array>
#include <cstddef>
#include <string_view>

namespace hp {

// The timed stages of building a world, in order: a sink keeps them by this, never by a name.
enum class BuildStage { import, ground, voxelize, voxel_cache_load, layers, hangars };
inline constexpr std::size_t kBuildStages = 6;
constexpr std::string_view build_stage_name(BuildStage s) {
  constexpr std::array<std::string_view, kBuildStages> names{"import", "ground", "voxelize", "voxel cache load", "layers", "hangars"};
  return names[static_cast<std::size_t>(s)];
}

// Seconds per stage, summed.
class StageSeconds {
 public:
  void add(BuildStage s, double seconds) { seconds_[static_cast<std::size_t>(s)] += seconds; }
  double operator[](BuildStage s) const { return seconds_[static_cast<std::size_t>(s)]; }
  double total() const {
    double t = 0.0;
    for (double s : seconds_) t += s;
    return t;
  }

 private:
  std::array<double, kBuildStages> seconds_{};
};

// Threads: the libraries call a Diagnostics one call at a time (workers through a lock, as the tiles'
// SerialDiagnostics does; the fleet pass from its own thread), so an implementation need not be safe
// for concurrent calls.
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
  virtual void timing(BuildStage stage, double seconds) {
    (void)stage;
    (void)seconds;
  }
};

// The sink that says nothing, for callers that want nothing.
Diagnostics& silent_diagnostics();

}  // namespace hp
