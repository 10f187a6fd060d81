#pragma once
// Numbers into text for messages, tables and files, without a fixed-size buffer that could cut them short.

#include <string>

namespace hp {

// printf into a string of whatever length it needs.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));
// The value with that many decimals ("%.*f").
std::string fixed(double value, int decimals);

}  // namespace hp
