#include "hangarplan/planning/termination.h"

#include <algorithm>

namespace hp {

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::completed: return "completed";
    case StopReason::iterations: return "iterations";
    case StopReason::clock: return "clock";
  }
  return "completed";
}

double Termination::remaining_s() const {
  return std::max(0.0, std::chrono::duration<double>(deadline_ - std::chrono::steady_clock::now()).count());
}

}  // namespace hp
