#pragma once
// The interface of every local (leg) planner: IRRT, RRT, RRT*, the optimal planner. A planner is
// built over one LayerSpace and knows nothing else of the world.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "hangarplan/geometry/vec.h"
#include "hangarplan/planning/termination.h"

namespace hp {

class LayerSpace;

struct LegQuery {
  Vec2 start;
  Vec2 goal;
  std::uint64_t seed = 0;
};

struct LegSolution {
  bool solved = false;
  std::vector<Vec2> path;  // start ... goal, horizontal, every segment checked free
  double length_m = 0.0;   // horizontal length of path
  std::size_t iterations = 0;
  int paths_found = 0;
  StopReason stopped_by = StopReason::completed;  // its own rule, or the limit that ended it
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  virtual std::string_view name() const = 0;
  virtual LegSolution solve(const LegQuery& query, const Termination& termination) = 0;
  // Drops all state of the previous solve.
  virtual void clear() = 0;
};

double polyline_length(const std::vector<Vec2>& path);

}  // namespace hp
