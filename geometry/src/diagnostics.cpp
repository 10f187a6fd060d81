#include "hangarplan/geometry/diagnostics.h"

namespace hp {

Diagnostics& silent_diagnostics() {
  static Diagnostics silent;
  return silent;
}

}  // namespace hp
