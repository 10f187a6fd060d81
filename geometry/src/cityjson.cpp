#include "hangarplan/geometry/cityjson.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/polygon_triangulation.h"

namespace hp {
namespace {

using json = nlohmann::json;

int surface_depth(const std::string& type) {
  if (type == "MultiSurface" || type == "CompositeSurface") return 1;
  if (type == "Solid") return 2;
  if (type == "MultiSolid" || type == "CompositeSolid") return 3;
  return 0;  // not a surface geometry
}

double lod_value(const json& lod) {
  if (lod.is_number()) return lod.get<double>();
  if (lod.is_string()) {
    try {
      return std::stod(lod.get<std::string>());
    } catch (const std::exception&) {
    }
  }
  return -1.0;
}

class Reader {
 public:
  Reader(const std::string& file, const CityJsonOptions& options, CityJsonModel& out) : file_(file), options_(options), out_(out) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw MeshImportError(file_, (where_.empty() ? "" : where_ + ": ") + (path.empty() ? "" : path + ": ") + what);
  }

  const json& member(const json& v, const char* key, const std::string& path) const {
    if (!v.is_object()) fail(path, "expected an object");
    const auto f = v.find(key);
    if (f == v.end()) fail(path, std::string("missing \"") + key + "\"");
    return *f;
  }

  void header(const json& doc) {
    if (!doc.is_object()) fail("", "expected a JSON object at the top");
    const json& type = member(doc, "type", "");
    if (!type.is_string() || type.get<std::string>() != "CityJSON")
      fail("type", "not a CityJSON file (expected \"CityJSON\", got " + type.dump() + ")");
    const json& version = member(doc, "version", "");
    if (!version.is_string()) fail("version", "expected a string such as \"2.0\"");
    out_.version = version.get<std::string>();
    // The versions the specification has (1.0's files say "1.0", some its patch level).
    constexpr std::array<const char*, 8> kVersions{"0.8", "0.9", "1.0", "1.0.1", "1.0.2", "1.0.3", "1.1", "2.0"};
    if (std::find(kVersions.begin(), kVersions.end(), out_.version) == kVersions.end())
      fail("version", "CityJSON " + version.dump() + " is not a version of the specification read here (0.8, 0.9, 1.0, 1.1 and 2.0 are)");
    if (const auto t = doc.find("transform"); t != doc.end()) {
      scale_ = triple(member(*t, "scale", "transform"), "transform.scale");
      translate_ = triple(member(*t, "translate", "transform"), "transform.translate");
      for (int k = 0; k < 3; ++k)
        if (!(scale_[static_cast<std::size_t>(k)] != 0.0))
          fail("transform.scale[" + std::to_string(k) + "]", "a scale of 0 flattens every vertex onto one plane: check the file's transform");
      integer_vertices_ = true;
    }
    if (const auto m = doc.find("metadata"); m != doc.end() && m->is_object())
      if (const auto r = m->find("referenceSystem"); r != m->end() && r->is_string()) out_.reference_system = r->get<std::string>();
    if (const auto t = doc.find("geometry-templates"); t != doc.end()) {
      templates_json_ = member(*t, "templates", "geometry-templates");  // kept: a CityJSONSeq's header line goes
      templates_ = &templates_json_;
      const json& tv = member(*t, "vertices-templates", "geometry-templates");
      if (!templates_->is_array() || !tv.is_array()) fail("geometry-templates", "expected arrays of templates and vertices");
      for (std::size_t k = 0; k < tv.size(); ++k) {
        const auto p = triple(tv[k], "geometry-templates.vertices-templates[" + std::to_string(k) + "]");
        template_vertices_.push_back({p[0], p[1], p[2]});
      }
    }
  }

  // Vertices through the transform (a file without one stores them as they are).
  std::vector<Vec3> vertices(const json& list, const std::string& path) const {
    if (!list.is_array()) fail(path, "expected an array of vertices");
    std::vector<Vec3> out;
    out.reserve(list.size());
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto p = triple(list[k], path + "[" + std::to_string(k) + "]");
      if (integer_vertices_ && !(list[k][0].is_number_integer() && list[k][1].is_number_integer() && list[k][2].is_number_integer()))
        fail(path + "[" + std::to_string(k) + "]", "with a \"transform\", vertices are integers (the specification's compressed form): got " + list[k].dump());
      const Vec3 v{p[0] * scale_[0] + translate_[0], p[1] * scale_[1] + translate_[1], p[2] * scale_[2] + translate_[2]};
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || std::fabs(v.x) > 1e12 || std::fabs(v.y) > 1e12 || std::fabs(v.z) > 1e12)
        fail(path + "[" + std::to_string(k) + "]", "a vertex beyond 1e12 (after the transform): check the file's transform");
      out.push_back(v);
    }
    return out;
  }

  void objects(const json& city_objects, const std::vector<Vec3>& verts) {
    if (!city_objects.is_object()) fail("CityObjects", "expected an object of city objects");
    const std::size_t total = city_objects.size();
    std::size_t done = 0;
    for (const auto& [id, object] : city_objects.items()) {
      if (options_.progress && ++done % 4096 == 0) options_.progress(static_cast<double>(done) / static_cast<double>(total));
      const std::string path = "CityObjects." + id;
      const json& type = member(object, "type", path);
      if (!type.is_string()) fail(path + ".type", "expected a string");
      const auto g = object.find("geometry");
      if (g == object.end()) continue;
      if (!g->is_array()) fail(path + ".geometry", "expected an array");
      // The level of detail to take: per object.
      std::optional<std::size_t> chosen;
      double chosen_lod = 0.0;
      std::vector<std::pair<std::size_t, double>> surfaces;
      for (std::size_t k = 0; k < g->size(); ++k) {
        const json& geometry = (*g)[k];
        const std::string gpath = path + ".geometry[" + std::to_string(k) + "]";
        const json& gtype = member(geometry, "type", gpath);
        if (!gtype.is_string()) fail(gpath + ".type", "expected a string");
        const json* lod_source = &geometry;
        if (gtype.get<std::string>() == "GeometryInstance") lod_source = &template_of(geometry, gpath);
        else if (surface_depth(gtype.get<std::string>()) == 0) {
          ++out_.skipped_geometries;
          continue;
        }
        const auto lod = lod_source->find("lod");
        surfaces.push_back({k, lod == lod_source->end() ? 0.0 : lod_value(*lod)});
      }
      if (surfaces.empty()) continue;
      const double wanted = options_.lod ? lod_value(json(*options_.lod)) : 1e9;
      for (const auto& [k, lod] : surfaces)
        if (lod <= wanted && (!chosen || lod > chosen_lod)) chosen = k, chosen_lod = lod;
      if (!chosen) {  // nothing at or below the wanted LoD: the lowest
        chosen = surfaces.front().first, chosen_lod = surfaces.front().second;
        for (const auto& [k, lod] : surfaces)
          if (lod < chosen_lod) chosen = k, chosen_lod = lod;
      }
      out_.skipped_geometries += surfaces.size() - 1;
      // Several geometries of the chosen LoD (rare) are all taken.
      for (const auto& [k, lod] : surfaces)
        if (lod == chosen_lod) geometry((*g)[k], type.get<std::string>(), verts, path + ".geometry[" + std::to_string(k) + "]");
      ++out_.objects;
    }
  }

  std::string where_;  // "line 12" in a CityJSONSeq

 private:
  std::array<double, 3> triple(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() < 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      fail(path, "expected [x, y, z] numbers");
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }

  const json& template_of(const json& instance, const std::string& path) const {
    if (!templates_) fail(path, "a GeometryInstance, but the file has no geometry-templates");
    const json& t = member(instance, "template", path);
    if (!t.is_number_unsigned() || t.get<std::size_t>() >= templates_->size())
      fail(path + ".template", "expected a template index below " + std::to_string(templates_->size()));
    return (*templates_)[t.get<std::size_t>()];
  }

  void geometry(const json& g, const std::string& object_type, const std::vector<Vec3>& verts, const std::string& path) {
    const std::string type = g.at("type").get<std::string>();
    if (type == "GeometryInstance") {
      const json& t = template_of(g, path);
      const json& ref = member(g, "boundaries", path);
      if (!ref.is_array() || ref.size() != 1 || !ref[0].is_number_unsigned() || ref[0].get<std::size_t>() >= verts.size())
        fail(path + ".boundaries", "expected [the index of the reference point]");
      const json& m = member(g, "transformationMatrix", path);
      if (!m.is_array() || m.size() != 16 || !std::all_of(m.begin(), m.end(), [](const json& x) { return x.is_number(); }))
        fail(path + ".transformationMatrix", "expected 16 numbers (row by row)");
      // p = reference point + M (v, 1), M row-major.
      const Vec3 origin = verts[ref[0].get<std::size_t>()];
      std::vector<Vec3> placed;
      for (const Vec3& v : template_vertices_) {
        auto row = [&](int r) { return m[4 * r].get<double>() * v.x + m[4 * r + 1].get<double>() * v.y + m[4 * r + 2].get<double>() * v.z + m[4 * r + 3].get<double>(); };
        const Vec3 q{origin.x + row(0), origin.y + row(1), origin.z + row(2)};
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || std::fabs(q.x) > 1e12 || std::fabs(q.y) > 1e12 || std::fabs(q.z) > 1e12)
          fail(path + ".transformationMatrix", "places a template vertex beyond 1e12");
        placed.push_back(q);
      }
      const json& tt = member(t, "type", path + " (its template)");
      if (!tt.is_string() || surface_depth(tt.get<std::string>()) == 0) fail(path, "its template is not a surface geometry");
      surfaces(t, tt.get<std::string>(), object_type, placed, path + " (template)");
      return;
    }
    surfaces(g, type, object_type, verts, path);
  }

  void surfaces(const json& g, const std::string& type, const std::string& object_type, const std::vector<Vec3>& verts,
                const std::string& path) {
    const json& boundaries = member(g, "boundaries", path);
    const json* semantic_surfaces = nullptr;
    const json* values = nullptr;
    if (const auto s = g.find("semantics"); s != g.end() && s->is_object()) {
      const auto surf = s->find("surfaces");
      const auto vals = s->find("values");
      if (surf != s->end() && surf->is_array() && vals != s->end()) semantic_surfaces = &*surf, values = &*vals;
    }
    walk(boundaries, surface_depth(type), values, semantic_surfaces, object_type, verts, path + ".boundaries");
  }

  // depth: levels above the surfaces (1: boundaries is a list of surfaces).
  void walk(const json& b, int depth, const json* values, const json* semantic_surfaces, const std::string& object_type,
            const std::vector<Vec3>& verts, const std::string& path) {
    if (!b.is_array()) fail(path, "expected an array");
    if (values && !values->is_array()) values = nullptr;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const json* v = values && k < values->size() ? &(*values)[k] : nullptr;
      const std::string p = path + "[" + std::to_string(k) + "]";
      if (depth > 1) {
        walk(b[k], depth - 1, v, semantic_surfaces, object_type, verts, p);
        continue;
      }
      std::string name = object_type;
      if (v && v->is_number_unsigned() && semantic_surfaces && v->get<std::size_t>() < semantic_surfaces->size()) {
        const json& s = (*semantic_surfaces)[v->get<std::size_t>()];
        if (s.is_object())
          if (const auto t = s.find("type"); t != s.end() && t->is_string()) name += "/" + t->get<std::string>();
      }
      polygon(b[k], name, verts, p);
    }
  }

  void polygon(const json& surface, const std::string& class_name, const std::vector<Vec3>& verts, const std::string& path) {
    if (!surface.is_array() || surface.empty()) fail(path, "expected a surface: an array of rings");
    std::vector<std::vector<Vec3>> rings;
    for (std::size_t r = 0; r < surface.size(); ++r) {
      const json& ring = surface[r];
      if (!ring.is_array()) fail(path + "[" + std::to_string(r) + "]", "expected a ring: an array of vertex indices");
      std::vector<Vec3> points;
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (!ring[i].is_number_unsigned() || ring[i].get<std::size_t>() >= verts.size())
          fail(path + "[" + std::to_string(r) + "][" + std::to_string(i) + "]",
               "expected a vertex index below " + std::to_string(verts.size()) + ", got " + ring[i].dump());
        points.push_back(verts[ring[i].get<std::size_t>()]);
      }
      if (points.size() > 1 && points.front() == points.back()) points.pop_back();  // a closed ring, as some writers give
      rings.push_back(std::move(points));
    }
    for (std::size_t r = 1; r < rings.size(); ++r)
      if (const auto outside = vertex_outside(rings[0], rings[r]))
        fail(path + "[" + std::to_string(r) + "]", "a hole whose vertex " + std::to_string(*outside) +
                                                      " lies outside its surface's outer ring (ring 0): the hole would be a surface of its own");
    const auto triangles = triangulate_polygon(rings);
    if (triangles.empty()) {
      ++out_.degenerate_polygons;
      return;
    }
    const auto base = static_cast<std::uint32_t>(out_.mesh.vertices.size());
    for (const auto& ring : rings) out_.mesh.vertices.insert(out_.mesh.vertices.end(), ring.begin(), ring.end());
    const std::uint16_t cls = class_of(class_name);
    for (const auto& t : triangles) {
      out_.mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
      out_.mesh.triangle_class.push_back(cls);
    }
  }

  // The first vertex of `hole` outside `outer` (seen along the outer ring's normal; on its edges is
  // inside, to a millionth of its size), if any; nothing for a degenerate outer ring.
  static std::optional<std::size_t> vertex_outside(const std::vector<Vec3>& outer, const std::vector<Vec3>& hole) {
    Vec3 n{0, 0, 0};  // Newell's normal
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const Vec3& a = outer[i];
      const Vec3& b = outer[(i + 1) % outer.size()];
      n = n + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    }
    const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    if (!(ax + ay + az > 0.0)) return std::nullopt;
    // Drop the normal's largest axis.
    auto flat = [&](const Vec3& p) { return az >= ax && az >= ay ? Vec2{p.x, p.y} : ax >= ay ? Vec2{p.y, p.z} : Vec2{p.x, p.z}; };
    std::vector<Vec2> ring;
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    for (const Vec3& p : outer) {
      ring.push_back(flat(p));
      lo_x = std::min(lo_x, ring.back().x), hi_x = std::max(hi_x, ring.back().x), lo_y = std::min(lo_y, ring.back().y), hi_y = std::max(hi_y, ring.back().y);
    }
    const double tolerance = 1e-6 * std::max(hi_x - lo_x, hi_y - lo_y);
    for (std::size_t k = 0; k < hole.size(); ++k) {
      const Vec2 q = flat(hole[k]);
      bool inside = false, on_edge = false;
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[j], b = ring[i];
        const Vec2 ab{b.x - a.x, b.y - a.y};
        const double len2 = ab.x * ab.x + ab.y * ab.y;
        const double u = len2 > 0.0 ? std::clamp(((q.x - a.x) * ab.x + (q.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0.0;
        if (std::hypot(a.x + u * ab.x - q.x, a.y + u * ab.y - q.y) <= tolerance) on_edge = true;
        if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x)) inside = !inside;
      }
      if (!inside && !on_edge) return k;
    }
    return std::nullopt;
  }

  std::uint16_t class_of(const std::string& name) {
    const auto f = class_index_.find(name);
    if (f != class_index_.end()) return f->second;
    if (out_.mesh.class_names.size() >= 65535) fail("", "more than 65535 classes of surfaces");
    out_.mesh.class_names.push_back(name);
    return class_index_[name] = static_cast<std::uint16_t>(out_.mesh.class_names.size() - 1);
  }

  const std::string& file_;
  const CityJsonOptions& options_;
  CityJsonModel& out_;
  std::array<double, 3> scale_{1.0, 1.0, 1.0}, translate_{0.0, 0.0, 0.0};
  bool integer_vertices_ = false;  // a transform is given
  json templates_json_;
  const json* templates_ = nullptr;
  std::vector<Vec3> template_vertices_;
  std::map<std::string, std::uint16_t> class_index_;
};

// Deeper than any CityJSON (its boundaries nest 5 levels, its objects a few more; attributes are a
// user's, so some room): refused before a DOM is built for it.
constexpr int kMaxJsonDepth = 256;

// The nesting of [ and { outside strings, scanned before parsing.
int json_depth(const std::string& text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > kMaxJsonDepth) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

json parse(const std::string& text, const std::string& file, const std::string& where) {
  if (json_depth(text) > kMaxJsonDepth)
    throw MeshImportError(file, (where.empty() ? "" : where + ": ") + "nested deeper than " + std::to_string(kMaxJsonDepth) +
                                    " levels: no CityJSON is (a damaged or a hostile file)");
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range (1e999)
    throw MeshImportError(file, (where.empty() ? "" : where + ": ") + "not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

bool is_cityjson_name(const std::string& path) {
  std::string p = path;
  std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (p.size() > 4 && p.compare(p.size() - 4, 4, ".zip") == 0) p.resize(p.size() - 4);
  auto ends = [&](const std::string& s) { return p.size() >= s.size() && p.compare(p.size() - s.size(), s.size(), s) == 0; };
  return ends(".json") || ends(".jsonl");
}

CityJsonModel read_cityjson(const std::string& text, const std::string& file, const CityJsonOptions& options) {
  CityJsonModel model;
  Reader reader(file, options, model);
  // CityJSONSeq: a header line, then a feature a line.
  const std::size_t first_end = text.find('\n');
  const bool sequence = first_end != std::string::npos && text.find_first_not_of(" \t\r\n", first_end) != std::string::npos &&
                        text.find("\"CityJSONFeature\"") != std::string::npos;
  if (!sequence) {
    const json doc = parse(text, file, "");
    reader.header(doc);
    reader.objects(reader.member(doc, "CityObjects", ""), reader.vertices(reader.member(doc, "vertices", ""), "vertices"));
    return model;
  }
  std::istringstream lines(text);
  std::string line;
  std::size_t number = 0;
  bool have_header = false;
  while (std::getline(lines, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    reader.where_ = "line " + std::to_string(number);
    const json doc = parse(line, file, reader.where_);
    if (!have_header) {
      reader.header(doc);
      have_header = true;
      continue;
    }
    const json& type = reader.member(doc, "type", "");
    if (!type.is_string() || type.get<std::string>() != "CityJSONFeature") reader.fail("type", "expected \"CityJSONFeature\", got " + type.dump());
    reader.objects(reader.member(doc, "CityObjects", ""), reader.vertices(reader.member(doc, "vertices", ""), "vertices"));
  }
  return model;
}

}  // namespace hp
