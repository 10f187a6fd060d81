#pragma once
// hangarplan check PLAN.json: the fleet check of a plan from the file alone (fleet_check.h): pads
// that exist and hold one drone at a time, every stop inside its mission's booking, and the exact
// closest approach of every pair of flight segments against the separation rule. Prints every
// violation; exit 0 if there is none, 1 if there are.

#include <ostream>
#include <string>

namespace hp {

// json_file: also the result as JSON (hangarplan.check/1, docs/FORMATS.md), written atomically.
int run_check_command(const std::string& plan_file, std::ostream& out, const std::string& json_file = "");

}  // namespace hp
