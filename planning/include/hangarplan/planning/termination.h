#pragma once
// When a planner must stop, the one rule every planner honours (ours, the optimal planner and the
// OMPL adapter): an iteration budget (deterministic) and a wall-clock cap (a safety net so that
// nothing hangs; a run stopped by the clock is flagged, as it may differ between machines).

#include <chrono>
#include <cstddef>

namespace hp {

// Why a planner stopped: it finished by its own rule (a path, or as many paths as it wanted), or one
// of the two limits ended it.
enum class StopReason { completed, iterations, clock };

// "completed", "iterations", "clock" (as plan.json writes it).
const char* stop_reason_name(StopReason reason);

class Termination {
 public:
  explicit Termination(std::size_t max_iterations, double max_time_s = 30.0)
      : max_iterations_(max_iterations), deadline_(std::chrono::steady_clock::now() +
                                                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(max_time_s))) {}

  std::size_t max_iterations() const { return max_iterations_; }
  bool out_of_time() const { return std::chrono::steady_clock::now() >= deadline_; }
  // Seconds left on the clock (0 when out of time), for planners that run on time (OMPL's).
  double remaining_s() const;
  // The check at the top of a planner's loop: the budget, and every 256 iterations the clock. On
  // true, `reason` says which limit stopped it.
  bool should_stop(std::size_t iteration, StopReason& reason) const {
    if (iteration >= max_iterations_) {
      reason = StopReason::iterations;
      return true;
    }
    if ((iteration & 255) == 0 && out_of_time()) {
      reason = StopReason::clock;
      return true;
    }
    return false;
  }

 private:
  std::size_t max_iterations_;
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace hp
