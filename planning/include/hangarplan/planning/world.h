#pragma once
// What the mission pipeline and every planner see of a world, grid or mesh (or a test's fake): its
// hangars, a LayerSpace per layer, the footprint whose obstacles count as buildings for the
// priority, and the world's own check of a flown leg. Nothing else of the world reaches them.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/mission_planner.h"

namespace hp {

class World {
 public:
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  virtual ~World() = default;

  virtual const std::vector<Hangar>& hangars() const = 0;
  // Ascending layers, by altitude in metres.
  virtual std::map<int, const LayerSpace*> layers() const = 0;
  virtual const LayerSpace& footprint() const = 0;
  // The world's verdict on a flown leg (take-off, the path at the layer, landing).
  virtual LegCheck check_leg(const std::vector<Vec3>& waypoints_m) const = 0;
  // A key of everything the layer spaces and check_leg answer from (obstacles, layers, clearance),
  // so that legs planned in it can be kept (leg_store.h); nothing: legs are not kept.
  virtual std::optional<std::uint64_t> content_key() const { return std::nullopt; }
  // Whether its layer spaces and check_leg may be called from several threads at once (legs are then
  // planned on every core).
  virtual bool concurrent_queries() const { return false; }
};

// A mission's start and goal as hangar indices of its world.
struct MissionEnds {
  int start = 0;
  int goal = 0;
};

}  // namespace hp
