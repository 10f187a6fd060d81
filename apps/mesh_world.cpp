#include "mesh_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "atomic_file.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/voxelizer.h"
#include "hangarplan/planning/hangar_layout.h"
#include "input_error.h"

namespace hp {
namespace {

constexpr const char* kCacheVersion = "hangarplan-voxels/1";

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// OctoMap reports its file I/O on std::cout, std::cerr and C's stderr; keep them quiet while it works.
class QuietStreams {
 public:
  QuietStreams() : out_(std::cout.rdbuf(sink_.rdbuf())), err_(std::cerr.rdbuf(sink_.rdbuf())) {
    std::fflush(stderr);
    saved_fd_ = ::dup(2);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
      ::dup2(null_fd, 2);
      ::close(null_fd);
    }
  }
  ~QuietStreams() {
    std::fflush(stderr);
    if (saved_fd_ >= 0) {
      ::dup2(saved_fd_, 2);
      ::close(saved_fd_);
    }
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }

 private:
  std::ostringstream sink_;
  std::streambuf* out_;
  std::streambuf* err_;
  int saved_fd_ = -1;
};

std::string cache_key(const MeshSpec& m, bool fill) {
  std::uint64_t h = hash_name(kCacheVersion);
  for (const std::string& path : m.sources) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    h = hash_name(bytes, hash_name(std::to_string(bytes.size()), h));
  }
  char params[256];
  std::snprintf(params, sizeof params, "%.17g|%s|%.17g|%.17g|%.17g|%.17g|%d", m.scale, m.up.c_str(), m.offset_m.x, m.offset_m.y,
                m.offset_m.z, m.resolution_m, fill ? 1 : 0);
  h = hash_name(params, h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// The scene's footprint padded, with its corners on multiples of the lattice step (which is a multiple
// of nothing in particular, so lattice points get round coordinates).
Rect padded_xy(const Box3& b, double pad, double step) {
  return {{std::floor((b.min.x - pad) / step) * step, std::floor((b.min.y - pad) / step) * step},
          {std::ceil((b.max.x + pad) / step) * step, std::ceil((b.max.y + pad) / step) * step}};
}

}  // namespace

std::string default_cache_dir() {
  if (const char* d = std::getenv("HANGARPLAN_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/hangarplan";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/hangarplan";
  return "";
}

MeshPlanWorld::MeshPlanWorld(const Scenario& s, const MeshWorldOptions& options) : scenario_(s) {
  const MeshSpec& m = *s.mesh;
  clearance_m_ = s.drone.clearance_m();
  top_layer_m_ = s.layers_m.back();
  auto t0 = std::chrono::steady_clock::now();
  // The cache keeps the imported triangles beside the octree: a cached scene is not parsed again.
  const std::string dir = options.cache_dir;
  const std::string key = dir.empty() ? "" : cache_key(m, m.fill_interior);
  const std::string file = dir.empty() ? "" : dir + "/" + key + ".bt";
  const std::string mesh_file = dir.empty() ? "" : dir + "/" + key + ".mesh";
  std::optional<ImportedMesh> cached_mesh;
  if (!mesh_file.empty() && std::filesystem::exists(mesh_file)) {
    std::ifstream in(mesh_file, std::ios::binary);
    cached_mesh = deserialize(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  }
  if (cached_mesh) {
    imported_ = std::move(*cached_mesh);
  } else {
    try {
      imported_ = import_meshes({m.sources, m.scale, m.up == "y" ? UpAxis::y : UpAxis::z, m.offset_m});
    } catch (const MeshImportError& e) {
      throw InputError(s.file, "world.sources", e.what());
    }
    for (const ImportedFile& f : imported_.report.files)
      if (f.unused_vertices > 10 * f.triangles)
        std::cerr << "warning: " << f.path << ": " << f.unused_vertices << " vertices are used by no triangle (meshes sharing one "
                  << "buffer?); they were skipped, but assimp read them all: a welded copy loads far faster\n";
    if (!mesh_file.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      try {
        write_file_atomically(mesh_file, serialize(imported_));
      } catch (const InputError& e) {
        std::cerr << "warning: mesh cache not written: " << e.what() << "\n";
      }
    }
  }
  timings_.import_s = seconds_since(t0);
  const Box3 bounds = imported_.report.bounds;
  const double r = m.resolution_m;
  // The octree works in a frame centred on the scene (OctoMap covers +-32768 voxels around its origin).
  tree_offset_ = {std::round(0.5 * (bounds.min.x + bounds.max.x) / r) * r, std::round(0.5 * (bounds.min.y + bounds.max.y) / r) * r, 0.0};

  t0 = std::chrono::steady_clock::now();
  if (!file.empty() && std::filesystem::exists(file)) {
    auto tree = std::make_shared<octomap::OcTree>(r);
    QuietStreams quiet;
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::istringstream stream(bytes);
    if (tree->readBinary(stream) && tree->getResolution() == r) {
      tree_ = tree;
      timings_.from_cache = true;
    }
  }
  if (!tree_) {
    TriangleMesh local = imported_.mesh;
    for (Vec3& v : local.vertices) v = {v.x - tree_offset_.x, v.y - tree_offset_.y, v.z - tree_offset_.z};
    VoxelizeConfig config;
    config.resolution_m = r;
    config.fill_interior = m.fill_interior;
    config.max_memory_bytes = options.max_memory_bytes;
    VoxelGrid grid;
    try {
      grid = voxelize(local, config, options.progress);
      tree_ = build_octree(grid, options.progress);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.file, "world.resolution_m", e.what());
    }
    timings_.occupied_voxels = grid.occupied();
    if (!file.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      std::ostringstream bytes;
      {
        QuietStreams quiet;
        tree_->writeBinary(bytes);
      }
      try {
        write_file_atomically(file, bytes.str());
      } catch (const InputError& e) {
        std::cerr << "warning: voxel cache not written: " << e.what() << "\n";
      }
    }
  }
  timings_.voxelize_s = seconds_since(t0);
  timings_.cache_file = file;
  timings_.octree_nodes = tree_->size();

  t0 = std::chrono::steady_clock::now();
  collision_ = std::make_unique<OctreeCollision>(tree_, tree_offset_);
  distance_ = std::make_unique<MeshDistance>(imported_.mesh);
  const Rect area = padded_xy(bounds, std::max(2.0 * m.lattice_m, 2.0 * clearance_m_ + r), m.lattice_m);
  for (int h : s.layers_m)
    spaces_.push_back(std::make_unique<MeshLayerSpace>(
        rasterize_layer(collision_->voxels(), tree_offset_, area, r, h - clearance_m_, h + clearance_m_, clearance_m_), h, m.lattice_m));
  // For the priority's building share: footprints of anything over 2 m.
  footprint_ = std::make_unique<MeshLayerSpace>(rasterize_layer(collision_->voxels(), tree_offset_, area, r, 2.0, 1e6, clearance_m_), 0.0, m.lattice_m);
  timings_.layers_s = seconds_since(t0);

  place_hangars(s);
}

std::map<int, const LayerSpace*> MeshPlanWorld::layers() const {
  std::map<int, const LayerSpace*> out;
  for (const auto& sp : spaces_) out[static_cast<int>(sp->altitude_m())] = sp.get();
  return out;
}

double MeshPlanWorld::pad_height(Vec2 xy) const { return std::max(0.0, distance_->top_at(xy.x, xy.y).value_or(0.0)); }

double MeshPlanWorld::pad_lift_m() const { return clearance_m_ + 2.0 * scenario_.mesh->resolution_m; }

bool MeshPlanWorld::climb_free(Vec3 pad) const {
  const double start = pad.z + pad_lift_m();
  return !collision_->capsule_hits({pad.x, pad.y, start}, {pad.x, pad.y, top_layer_m_}, clearance_m_);
}

void MeshPlanWorld::place_hangars(const Scenario& s) {
  const double r = s.mesh->resolution_m;
  std::map<std::string, int> by_id;
  auto add = [&](const std::string& id, Vec2 xy, std::optional<double> z, const std::string& where) {
    const Vec3 pad{xy.x, xy.y, z.value_or(pad_height(xy))};
    if (!climb_free(pad))
      throw InputError(s.file, where, "no free climb from a pad at (" + std::to_string(xy.x) + ", " + std::to_string(xy.y) + ", " +
                                          std::to_string(pad.z) + ") to the top layer with " + std::to_string(clearance_m_) +
                                          " m clearance");
    by_id[id] = static_cast<int>(hangars_.size());
    hangars_.push_back({id, pad});
    return static_cast<int>(hangars_.size()) - 1;
  };
  for (const HangarEntry& e : s.hangars.list) add(e.id, *e.where.xy_m, e.z_m, e.where.path);

  // Mission ends: a listed hangar or a point that becomes one.
  std::vector<std::pair<Vec2, std::string>> points;  // endpoints that are not listed hangars
  auto end_of = [&](const Endpoint& e) -> std::optional<int> {
    if (e.hangar) {
      auto f = by_id.find(*e.hangar);
      if (f == by_id.end()) throw InputError(s.file, e.path + ".hangar", "unknown hangar \"" + *e.hangar + "\"");
      return f->second;
    }
    for (std::size_t k = 0; k < hangars_.size(); ++k)
      if (hangars_[k].xy() == *e.xy_m) return static_cast<int>(k);
    return std::nullopt;
  };

  if (s.hangars.generated()) {
    // Candidate pads: a coarse lattice over the scene, on free ground or on flat, low roofs.
    const Rect area = spaces_.front()->bounds();
    const double step = std::max(s.mesh->lattice_m, s.hangars.spacing_m / 6.0);
    std::vector<Vec2> candidates;
    for (double y = area.min.y + step; y < area.max.y - step * 0.5; y += step)
      for (double x = area.min.x + step; x < area.max.x - step * 0.5; x += step) {
        const Vec2 p{x, y};
        const double z = pad_height(p);
        bool flat = z < s.layers_m.front() - clearance_m_ - r;
        for (Vec2 d : {Vec2{clearance_m_, 0}, Vec2{-clearance_m_, 0}, Vec2{0, clearance_m_}, Vec2{0, -clearance_m_}})
          flat = flat && std::fabs(pad_height(p + d) - z) < 0.25;
        if (flat && climb_free({x, y, z})) candidates.push_back(p);
      }
    std::vector<std::size_t> required;
    for (const MissionSpec& m : s.missions)
      for (const Endpoint* e : {&m.start, &m.goal}) {
        if (e->hangar) throw InputError(s.file, e->path + ".hangar", "hangars are generated; give the endpoint as xy_m");
        auto f = std::find(candidates.begin(), candidates.end(), *e->xy_m);
        if (f == candidates.end()) {
          candidates.push_back(*e->xy_m);
          f = candidates.end() - 1;
        }
        required.push_back(static_cast<std::size_t>(f - candidates.begin()));
      }
    Rng rng(mix64(s.seed ^ hash_name("hangars")));
    const HangarLayoutResult layout = generate_hangar_layout(candidates, required, s.hangars.spacing_m, s.drone.charge_range_m(), rng);
    if (!layout.error.empty()) throw InputError(s.file, "hangars", layout.error);
    std::vector<std::size_t> sites = layout.sites;
    std::sort(sites.begin(), sites.end(), [&](std::size_t a, std::size_t b) {
      return std::make_pair(candidates[a].y, candidates[a].x) < std::make_pair(candidates[b].y, candidates[b].x);
    });
    for (std::size_t k : sites) add("H" + std::to_string(hangars_.size() + 1), candidates[k], std::nullopt, "hangars");
  }
  for (const MissionSpec& m : s.missions) {
    MissionEnds ends;
    int* slot[2] = {&ends.start, &ends.goal};
    const Endpoint* e[2] = {&m.start, &m.goal};
    for (int k = 0; k < 2; ++k) {
      auto found = end_of(*e[k]);
      if (!found) {
        std::string id = "H" + std::to_string(hangars_.size() + 1);
        while (by_id.count(id)) id += "'";
        found = add(id, *e[k]->xy_m, std::nullopt, e[k]->path);
      }
      *slot[k] = *found;
    }
    if (ends.start == ends.goal) throw InputError(s.file, m.path + ".goal", "the goal equals the start of mission " + m.id);
    ends_.push_back(ends);
  }
}

std::vector<Vec3> MeshPlanWorld::checked_path(const std::vector<Vec3>& w) const {
  std::vector<Vec3> path = w;
  const double lift = pad_lift_m();
  if (path.size() >= 2) {
    path.front().z = std::min(path.front().z + lift, std::max(path.front().z, path[1].z));
    path.back().z = std::min(path.back().z + lift, std::max(path.back().z, path[path.size() - 2].z));
  }
  return path;
}

LegCheck MeshPlanWorld::check_leg(const std::vector<Vec3>& waypoints_m) const {
  LegCheck check;
  check.checker = "fcl capsule vs octree + cgal distance to the triangles";
  const std::vector<Vec3> path = checked_path(waypoints_m);
  double clearance = 1e9;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (collision_->fcl_capsule_hits(path[k], path[k + 1], clearance_m_)) {  // FCL alone: the authority, independent of the index
      char buffer[200];
      std::snprintf(buffer, sizeof buffer, "segment %zu from (%.1f, %.1f, %.1f) to (%.1f, %.1f, %.1f) touches the octree", k, path[k].x,
                    path[k].y, path[k].z, path[k + 1].x, path[k + 1].y, path[k + 1].z);
      check.problem = buffer;
      check.min_clearance_m = distance_->segment_distance(path[k], path[k + 1], 100.0);
      return check;
    }
    clearance = std::min(clearance, distance_->segment_distance(path[k], path[k + 1], 100.0));
  }
  check.min_clearance_m = clearance;
  check.collision_free = clearance >= clearance_m_;
  if (!check.collision_free) check.problem = "comes within " + std::to_string(clearance) + " m of a triangle";
  return check;
}

nlohmann::ordered_json MeshPlanWorld::world_json() const {
  const MeshSpec& m = *scenario_.mesh;
  nlohmann::ordered_json w = {{"kind", "mesh"},
                              {"sources", m.sources},
                              {"scale", m.scale},
                              {"up", m.up},
                              {"offset_m", {m.offset_m.x, m.offset_m.y, m.offset_m.z}},
                              {"resolution_m", m.resolution_m},
                              {"lattice_m", m.lattice_m},
                              {"fill", m.fill_interior ? "solid" : "surface"},
                              {"clearance_m", clearance_m_}};
  if (const auto& o = scenario_.origin) w["origin"] = {{"lat", o->lat}, {"lon", o->lon}, {"alt_m", o->alt_m}};
  const Box3 b = imported_.report.bounds;
  w["bounds_m"] = {{b.min.x, b.min.y, b.min.z}, {b.max.x, b.max.y, b.max.z}};
  w["triangles"] = imported_.report.triangles;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const ImportedFile& f : imported_.report.files)
    files.push_back({{"path", f.path}, {"meshes", f.meshes}, {"triangles", f.triangles}, {"dropped_degenerate", f.dropped_degenerate},
                     {"dropped_non_triangle", f.dropped_non_triangle}, {"unused_vertices", f.unused_vertices}});
  w["import"] = files;
  return w;
}

std::string MeshPlanWorld::summary() const {
  const ImportReport& r = imported_.report;
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "mesh world: %zu file(s), %zu triangles (%zu degenerate and %zu non-triangle faces dropped), %.0f x %.0f x %.0f m; "
                "octree of %zu nodes at %.2f m, %s in %.2f s; import %.2f s, layers %.2f s",
                r.files.size(), r.triangles, r.dropped_degenerate, r.dropped_non_triangle, r.bounds.max.x - r.bounds.min.x,
                r.bounds.max.y - r.bounds.min.y, r.bounds.max.z - r.bounds.min.z, timings_.octree_nodes, scenario_.mesh->resolution_m,
                timings_.from_cache ? "loaded from the cache" : "voxelized", timings_.voxelize_s, timings_.import_s, timings_.layers_s);
  return buffer;
}

}  // namespace hp
