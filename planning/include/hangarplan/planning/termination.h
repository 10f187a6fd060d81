#pragma once
// When a planner must stop: an iteration budget (deterministic) and a wall-clock cap (a safety net
// so that nothing hangs; a run stopped by the clock is flagged, as it may differ between machines).

#include <chrono>
#include <cstddef>

namespace hp {

class Termination {
 public:
  explicit Termination(std::size_t max_iterations, double max_time_s = 30.0)
      : max_iterations_(max_iterations), deadline_(std::chrono::steady_clock::now() +
                                                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(max_time_s))) {}

  std::size_t max_iterations() const { return max_iterations_; }
  bool out_of_iterations(std::size_t done) const { return done >= max_iterations_; }
  bool out_of_time() const { return std::chrono::steady_clock::now() >= deadline_; }
  // The check at the top of a planner's loop: the budget, and every 256 iterations the clock (which
  // sets stopped_by_time).
  bool should_stop(std::size_t iteration, bool& stopped_by_time) const {
    if (out_of_iterations(iteration)) return true;
    if ((iteration & 255) == 0 && out_of_time()) return stopped_by_time = true;
    return false;
  }

 private:
  std::size_t max_iterations_;
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace hp
