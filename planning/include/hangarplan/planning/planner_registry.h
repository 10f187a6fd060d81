#pragma once
// The local planners by kind and name, so that scenarios, the CLI and the benchmark pick them the
// same way: a name is parsed once (parse_planner) at the edge.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hangarplan/planning/irrt.h"
#include "hangarplan/planning/local_planner.h"
#include "hangarplan/planning/rrt.h"

namespace hp {

enum class PlannerKind { irrt, irrt_paper, rrt, rrtstar, optimal, lattice };

struct PlannerParams {
  IrrtParams irrt;
  RrtParams rrt;
};

// irrt, irrt-paper, rrt, rrtstar, optimal, lattice.
const std::vector<std::string>& planner_names();
// The names for people: "irrt, irrt-paper, ..., optimal or lattice".
std::string planner_list();
std::optional<PlannerKind> parse_planner(const std::string& name);
const char* planner_name(PlannerKind kind);
std::unique_ptr<LocalPlanner> make_planner(PlannerKind kind, const LayerSpace& space, const PlannerParams& params);
// The iteration budget of one leg: the configured one, and for the lattice searches (optimal,
// lattice), whose iteration is an expansion and not a tree sample, at least kSearchIterations.
inline constexpr std::size_t kSearchIterations = 10000000;
bool searches_lattice(std::string_view planner);
std::size_t leg_iterations_for(std::string_view planner, std::size_t configured);

// A key of the planner and every parameter it plans with (the leg store's): a new parameter goes in here.
std::uint64_t planner_settings_key(PlannerKind kind, const PlannerParams& params);

}  // namespace hp
