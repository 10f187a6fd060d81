#pragma once
// A plan as plan.json: from the pipeline's results to a PlanDoc, and a PlanDoc to its text.

#include <string>

#include "hangarplan/data/plan_document.h"
#include "hangarplan/planning/pipeline.h"

namespace hp {

// Only planned missions are in it (the caller decides whether to write a partial plan at all).
PlanDoc plan_document(const Scenario& scenario, const ScenarioPlan& plan);
// The JSON text, one key per line (nlohmann's indent 1), ending with a newline.
std::string plan_json(const PlanDoc& plan);

}  // namespace hp
