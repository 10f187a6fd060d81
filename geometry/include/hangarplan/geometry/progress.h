#pragma once
// Progress of a long stage, passed in by the caller (the CLI draws a bar on stderr; tests pass none).

#include <string_view>

namespace hp {

class Progress {
 public:
  virtual ~Progress() = default;
  // fraction in [0, 1]; called often, so implementations should throttle their output.
  virtual void update(std::string_view stage, double fraction) = 0;
};

}  // namespace hp
