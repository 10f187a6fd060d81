#pragma once
// plan.json (format hangarplan.plan/1, the contract in DESIGN.md).

#include <string>

#include <nlohmann/json.hpp>

#include "plan_pipeline.h"
#include "scenario.h"

namespace hp {

inline constexpr const char* kPlanFormat = "hangarplan.plan/1";

// Only planned missions are written (the caller decides whether to write a partial plan at all).
nlohmann::ordered_json plan_to_json(const Scenario& scenario, const ScenarioPlan& plan);

}  // namespace hp
