#include "hangarplan/geometry/city_generator.h"

#include <cmath>

#include "hangarplan/geometry/rng.h"

namespace hp {

void add_box(TriangleMesh& mesh, Vec2 centre, Vec2 half, double rotation_rad, double base_m, double top_m) {
  const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  const Vec2 corners[4] = {{-half.x, -half.y}, {half.x, -half.y}, {half.x, half.y}, {-half.x, half.y}};
  for (double z : {base_m, top_m})
    for (Vec2 k : corners) mesh.vertices.push_back({centre.x + c * k.x - s * k.y, centre.y + s * k.x + c * k.y, z});
  // Counter-clockwise seen from outside: bottom (down), top (up), four sides.
  const std::uint32_t faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                      {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (const auto& f : faces) mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
}

TriangleMesh generate_city(const CityConfig& config) {
  Rng rng(mix64(config.seed ^ hash_name("city")));
  TriangleMesh mesh;
  const double pitch = config.block_m + config.street_m;
  auto height = [&]() {
    const double u = rng.uniform();
    if (u < 0.62) return 8.0 + 20.0 * rng.uniform();    // houses, under the 30 m layer
    if (u < 0.84) return 32.0 + 45.0 * rng.uniform();   // mid-rise: block 30 and 60 m
    if (u < 0.95) return 80.0 + 45.0 * rng.uniform();   // high-rise: up to the 120 m layer
    return 130.0 + 70.0 * rng.uniform();                // towers above the ceiling
  };
  for (int by = 0; by < config.blocks; ++by)
    for (int bx = 0; bx < config.blocks; ++bx) {
      const double x0 = bx * pitch + 0.5 * config.street_m, y0 = by * pitch + 0.5 * config.street_m;
      const double lot = 0.5 * config.block_m;
      if (rng.uniform() < 0.25) {  // one large building over the whole block, sometimes rotated
        if (rng.uniform() < config.open_lot_share) continue;
        const double rotation = rng.uniform() < 0.3 ? 0.25 * M_PI * rng.uniform() : 0.0;
        const double half = (rotation > 0.0 ? 0.34 : 0.45) * config.block_m;
        // The draws in their own statements: the order of a call's arguments is the compiler's choice
        // (GCC and clang differ), and the city must not depend on it.
        const double top_m = height();
        const double depth = half * (0.6 + 0.4 * rng.uniform());
        add_box(mesh, {x0 + lot, y0 + lot}, {half, depth}, rotation, 0.0, top_m);
        continue;
      }
      for (int q = 0; q < 4; ++q) {  // four lots
        if (rng.uniform() < config.open_lot_share) continue;
        const Vec2 centre{x0 + (q % 2 + 0.5) * lot, y0 + (q / 2 + 0.5) * lot};
        const double inset = 3.0 + 4.0 * rng.uniform();
        add_box(mesh, centre, {0.5 * lot - inset, 0.5 * lot - inset}, 0.0, 0.0, height());
      }
    }
  return mesh;
}

}  // namespace hp
