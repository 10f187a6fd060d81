#pragma once
// Where a user gives each Setting (geometry/errors.h): the one table that turns a library's
// SettingError into the InputError a user can act on, naming the scenario's key path (or the
// command's option where no scenario holds it). Every library error about a setting passes through it.

#include <string>

#include "hangarplan/geometry/errors.h"

namespace hp {

// The scenario key path of a setting ("world.resolution_m"), or the option ("--data").
const char* setting_key(Setting setting);

// The InputError of a SettingError met while building what `file` describes.
[[noreturn]] void throw_input_error(const std::string& file, const SettingError& e);

}  // namespace hp
