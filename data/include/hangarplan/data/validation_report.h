#pragma once
// The validation report (format hangarplan.validation/1, docs/FORMATS.md): what `validate` found.

#include <string>

#include "hangarplan/planning/grid_validation.h"

namespace hp {

// The JSON text, one key per line, ending with a newline.
std::string validation_report_json(const GridValidation& validation, const std::string& scenario_file);

}  // namespace hp
