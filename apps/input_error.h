#pragma once
// The error of everything read from outside: names the file and, where there is one, the key path
// or line, so that a user can find what is wrong.

#include <stdexcept>
#include <string>

namespace hp {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& where, const std::string& what)
      : std::runtime_error(file + (where.empty() ? "" : ": " + where) + ": " + what) {}
};

}  // namespace hp
