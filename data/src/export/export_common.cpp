#include <algorithm>
#include <cctype>
#include <cstdarg>
#include <cstdio>

#include "hangarplan/data/exporters.h"
#include "hangarplan/data/utc_time.h"
#include "hangarplan/planning/mesh_plan_world.h"

namespace hp {

SelectedMesh plan_world_mesh(const PlanDoc& plan) {
  const MeshWorldDoc& m = *plan.mesh();
  return select_classes(import_meshes(mesh_import_config(m.source, plan.origin)).mesh, m.classes);
}

std::string layer_colour(const PlanDoc& plan, int layer_m) {
  static const char* palette[] = {"#d7301f", "#fc8d59", "#1a9850", "#2166ac", "#762a83", "#8c510a"};
  const auto it = std::find(plan.layers_m.begin(), plan.layers_m.end(), layer_m);
  const std::size_t k = it == plan.layers_m.end() ? 0 : static_cast<std::size_t>(it - plan.layers_m.begin());
  return palette[k % 6];
}

std::string flight_name(const PlanDoc& plan, const PlanMissionDoc& m, std::size_t leg) {
  std::string name = "mission-" + m.id + "-leg-" + std::to_string(leg + 1) + "-" + m.legs[leg].from + "-" + m.legs[leg].to + "-at-" +
                     utc_compact_after(plan.epoch_utc, m.legs[leg].times_s.front());
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return name;
}

}  // namespace hp
