#include "plan_reader.h"

#include "json_view.h"

namespace hp {
namespace {

Vec3 point3(const JsonView& v) {
  if (v.size() != 3) v.fail("expected [x, y, z] in metres");
  return {v[0].number(), v[1].number(), v[2].number()};
}

}  // namespace

double PlanMissionDoc::leg_depart_s(std::size_t k) const {
  if (!schedule) return 0.0;
  return k == 0 ? schedule->release_s : schedule->stops.at(k - 1).depart_s;
}

const PlanHangarDoc* PlanDoc::hangar(const std::string& id) const {
  for (const auto& h : hangars)
    if (h.id == id) return &h;
  return nullptr;
}

PlanDoc read_plan(const std::string& file) {
  const nlohmann::json doc = parse_json_file(file);
  const JsonView top(doc, file);
  PlanDoc p;
  p.file = file;
  if (top.at("format").string() != "hangarplan.plan/1") top.at("format").fail("expected \"hangarplan.plan/1\"");
  const JsonView world = top.at("world");
  p.world_kind = world.at("kind").string();
  if (p.world_kind == "grid") {
    p.rows = static_cast<int>(world.at("rows").integer());
    p.cols = static_cast<int>(world.at("cols").integer());
    p.cell_m = world.at("cell_m").positive();
    if (p.rows <= 0 || p.cols <= 0 || p.rows > 10000 || p.cols > 10000) world.fail("rows and cols must be in [1, 10000]");
    const JsonView heights = world.at("heights_m");
    if (heights.size() != static_cast<std::size_t>(p.rows)) heights.fail("expected one row per grid row");
    for (int r = 0; r < p.rows; ++r) {
      if (heights[r].size() != static_cast<std::size_t>(p.cols)) heights[r].fail("expected one value per grid column");
      for (int c = 0; c < p.cols; ++c) p.heights_m.push_back(static_cast<int>(heights[r][c].integer()));
    }
  } else if (p.world_kind == "mesh") {
    const JsonView sources = world.at("sources");
    for (std::size_t k = 0; k < sources.size(); ++k) p.sources.push_back(sources[k].string());
    if (auto s = world.find("scale")) p.scale = s->positive();
    if (auto u = world.find("up")) p.up = u->string();
    if (auto o = world.find("offset_m")) p.offset_m = point3(*o);
  } else {
    world.at("kind").fail("expected \"grid\" or \"mesh\"");
  }
  if (auto o = world.find("origin")) {
    p.origin = {o->at("lat").number(), o->at("lon").number(), o->has("alt_m") ? o->at("alt_m").number() : 0.0, true};
    if (std::abs(p.origin.lat) > 90 || std::abs(p.origin.lon) > 180) o->fail("latitude or longitude out of range");
  }
  const JsonView layers = top.at("layers_m");
  for (std::size_t k = 0; k < layers.size(); ++k) p.layers_m.push_back(static_cast<int>(layers[k].integer()));
  p.speed_mps = top.at("drone").at("speed_mps").positive();
  p.range_m = top.at("drone").at("range_m").positive();
  const JsonView hangars = top.at("hangars");
  for (std::size_t k = 0; k < hangars.size(); ++k)
    p.hangars.push_back({hangars[k].at("id").string(),
                         {hangars[k].at("x_m").number(), hangars[k].at("y_m").number(), hangars[k].at("z_m").number()}});
  const JsonView missions = top.at("missions");
  for (std::size_t k = 0; k < missions.size(); ++k) {
    const JsonView m = missions[k];
    PlanMissionDoc md;
    md.id = m.at("id").string();
    md.start = m.at("start").string();
    md.goal = m.at("goal").string();
    md.layer_m = static_cast<int>(m.at("layer_m").integer());
    const JsonView legs = m.at("legs");
    for (std::size_t l = 0; l < legs.size(); ++l) {
      const JsonView leg = legs[l];
      if (!leg.at("verified").at("collision_free").boolean())
        leg.at("verified").at("collision_free").fail("this leg is not verified collision-free; refusing to export it");
      PlanLegDoc ld{leg.at("from").string(), leg.at("to").string(), leg.at("length_m").number(), {}};
      const JsonView w = leg.at("waypoints_m");
      if (w.size() < 2) w.fail("expected at least two waypoints");
      for (std::size_t i = 0; i < w.size(); ++i) ld.waypoints_m.push_back(point3(w[i]));
      if (!p.hangar(ld.from)) leg.at("from").fail("unknown hangar \"" + ld.from + "\"");
      if (!p.hangar(ld.to)) leg.at("to").fail("unknown hangar \"" + ld.to + "\"");
      md.legs.push_back(std::move(ld));
    }
    if (auto s = m.find("schedule")) {
      PlanScheduleDoc sd;
      sd.strategy = s->at("strategy").string();
      sd.release_s = s->at("release_s").number();
      sd.flight_s = s->at("flight_s").number();
      sd.charge_s = s->at("charge_s").number();
      sd.total_s = s->at("total_s").number();
      sd.soc_at_goal = s->at("soc_at_goal").number();
      const JsonView stops = s->at("stops");
      if (stops.size() + 1 != md.legs.size() && !md.legs.empty()) stops.fail("expected one stop between consecutive legs");
      for (std::size_t i = 0; i < stops.size(); ++i)
        sd.stops.push_back({stops[i].at("hangar").string(), stops[i].at("arrive_s").number(), stops[i].at("soc_arrive").number(),
                            stops[i].at("soc_target").number(), stops[i].at("charge_s").number(), stops[i].at("depart_s").number()});
      md.schedule = std::move(sd);
    }
    p.missions.push_back(std::move(md));
  }
  return p;
}

}  // namespace hp
