#include "hangarplan/planning/path_shortcut.h"

namespace hp {

std::vector<Vec2> shortcut_path(const LayerSpace& space, const std::vector<Vec2>& path) {
  if (path.size() < 3) return path;
  std::vector<Vec2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !space.segment_free(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace hp
