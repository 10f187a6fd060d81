#pragma once
// The errors of every library, by kind; only apps/ maps them to exit codes (README: "Errors").
//   InputError       something read from outside is wrong: names the file and, where there is one,
//                    the key path or line, so that a user can find it;
//   InfeasibleError  the input is well-formed but asks for what cannot be done (no hangar chain);
//   OutputError      a result cannot be written (a full disk, a missing folder), not the input's fault.
// Anything else that escapes (std::logic_error, std::bad_alloc, ...) is an internal error.

#include <stdexcept>
#include <string>

namespace hp {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& where, const std::string& what)
      : std::runtime_error(file + (where.empty() ? "" : ": " + where) + ": " + what) {}
};

class InfeasibleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& what) : std::runtime_error(path + ": " + what) {}
};

}  // namespace hp
