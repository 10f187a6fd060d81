#pragma once
// A plan as plan.json: from the pipeline's results to a PlanDoc, and a PlanDoc to its text.

#include <string>

#include "hangarplan/data/plan_document.h"
#include "hangarplan/planning/pipeline.h"

namespace hp {

// Only planned missions are in it (the caller decides whether to write a partial plan at all).
PlanDoc plan_document(const Scenario& scenario, const ScenarioPlan& plan);
// One planned mission (its plan, its times, its delay against itself alone) as plan.json lists it.
PlanMissionDoc mission_document(const MissionResult& result, const TimedMission& timed, double release_s, double delay_s,
                                const std::vector<Hangar>& hangars);
// Its object in plan.json's "missions", on one line (the reservation store keeps it so).
std::string mission_json_text(const PlanMissionDoc& mission);
// The JSON text, one key per line (nlohmann's indent 1), ending with a newline.
std::string plan_json(const PlanDoc& plan);

}  // namespace hp
