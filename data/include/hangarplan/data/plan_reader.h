#pragma once
// plan.json read back: strict, with key paths in errors, refusing any leg that the planner did not
// verify collision-free and within range.

#include <string>

#include "hangarplan/data/plan_document.h"

namespace hp {

// Throws InputError (file, key path) on a malformed plan or an unverified leg.
PlanDoc read_plan(const std::string& file);
// The same from the text itself (file names it in errors).
PlanDoc parse_plan(const std::string& text, const std::string& file);

}  // namespace hp
