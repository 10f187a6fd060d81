#include "hangarplan/data/validation_report.h"

#include <nlohmann/json.hpp>

namespace hp {

std::string validation_report_json(const GridValidation& v, const std::string& scenario_file) {
  using Json = nlohmann::ordered_json;
  const GridWorld& w = v.grid.world;
  Json g = {{"rows", w.rows()}, {"cols", w.cols()}, {"cell_m", v.cell_m}, {"origin_m", {v.grid.origin.x, v.grid.origin.y}},
            {"hangar_cells_cleared", v.grid.cleared}};
  Json heights = Json::array();
  for (int r = 0; r < w.rows(); ++r) {
    Json row = Json::array();
    for (int c = 0; c < w.cols(); ++c) row.push_back(w.height_m({r, c}));
    heights.push_back(row);
  }
  g["heights_m"] = heights;
  Json layers = Json::array();
  for (const LayerAgreement& a : v.layers)
    layers.push_back({{"layer_m", a.layer_m}, {"cells", a.cells}, {"grid_blocked", a.grid_blocked}, {"geometry_present", a.geometry_present},
                      {"agree", a.agree}, {"grid_free_but_geometry", a.grid_free_but_geometry}, {"grid_blocked_but_free", a.grid_blocked_but_free}});
  Json missions = Json::array();
  for (const MissionValidation& m : v.missions) {
    Json j = {{"id", m.id}};
    j["planned"] = m.planned;
    if (!m.planned) {
      j["failure"] = m.failure;
      missions.push_back(j);
      continue;
    }
    Json legs = Json::array();
    for (const LegValidation& l : m.legs)
      legs.push_back({{"from", l.from}, {"to", l.to}, {"length_m", l.length_m}, {"collision_free", l.collision_free},
                      {"min_clearance_m", l.min_clearance_m}, {"problem", l.problem}});
    j["layer_m"] = m.layer_m;
    j["legs"] = legs;
    j["legs_colliding"] = m.legs_colliding;
    j["min_clearance_m"] = m.min_clearance_m;
    missions.push_back(j);
  }
  const Json report = {{"format", "hangarplan.validation/1"},
                       {"scenario", scenario_file},
                       {"clearance_m", v.clearance_m},
                       {"grid", g},
                       {"layers", layers},
                       {"missions", missions},
                       {"summary", {{"missions_planned", v.missions_planned}, {"legs", v.legs}, {"legs_colliding", v.legs_colliding},
                                    {"min_clearance_m", v.legs ? v.min_clearance_m : 0.0}}}};
  return report.dump(1) + "\n";
}

}  // namespace hp
