#include "support/geometry_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace hp::test {
namespace {

Vec3 add(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 mul(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot3(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross3(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

Vec3 closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return add(a, mul(d1 / (d1 - d3), ab));
  const Vec3 cp = p - c;
  const double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return add(a, mul(d2 / (d2 - d6), ac));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return add(b, mul((d4 - d3) / ((d4 - d3) + (d5 - d6)), c - b));
  const double denom = 1.0 / (va + vb + vc);
  return add(a, add(mul(vb * denom, ab), mul(vc * denom, ac)));
}

double segment_segment(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = dot3(d1, d1), e = dot3(d2, d2), f = dot3(d2, r);
  double s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300) return distance(p1, p2);
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot3(d1, r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot3(d1, d2), denom = a * e - b * b;
      s = denom != 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return distance(add(p1, mul(s, d1)), add(p2, mul(t, d2)));
}

bool segment_hits_triangle(Vec3 p, Vec3 q, const Tri& t) {
  const Vec3 d = q - p, e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Vec3 h = cross3(d, e2);
  const double det = dot3(e1, h);
  if (std::fabs(det) < 1e-300) return false;
  const Vec3 s = p - t[0];
  const double u = dot3(s, h) / det;
  if (u < 0 || u > 1) return false;
  const Vec3 qv = cross3(s, e1);
  const double v = dot3(d, qv) / det;
  if (v < 0 || u + v > 1) return false;
  const double w = dot3(e2, qv) / det;
  return w >= 0 && w <= 1;
}

}  // namespace

std::vector<Tri> read_binary_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[80];
  std::uint32_t n = 0;
  in.read(header, 80);
  in.read(reinterpret_cast<char*>(&n), 4);
  std::vector<Tri> out;
  for (std::uint32_t k = 0; k < n && in; ++k) {
    float v[12];
    std::uint16_t attr;
    in.read(reinterpret_cast<char*>(v), sizeof v);
    in.read(reinterpret_cast<char*>(&attr), 2);
    out.push_back({Vec3{v[3], v[4], v[5]}, Vec3{v[6], v[7], v[8]}, Vec3{v[9], v[10], v[11]}});
  }
  return out;
}

double segment_triangle_distance(Vec3 p, Vec3 q, const Tri& t) {
  if (segment_hits_triangle(p, q, t)) return 0.0;
  double d = std::min(distance(p, closest_on_triangle(p, t[0], t[1], t[2])), distance(q, closest_on_triangle(q, t[0], t[1], t[2])));
  for (int e = 0; e < 3; ++e) d = std::min(d, segment_segment(p, q, t[e], t[(e + 1) % 3]));
  return d;
}

double segment_mesh_distance(Vec3 p, Vec3 q, const std::vector<Tri>& mesh, double cutoff) {
  double best = cutoff;
  const Vec3 lo{std::min(p.x, q.x) - cutoff, std::min(p.y, q.y) - cutoff, std::min(p.z, q.z) - cutoff};
  const Vec3 hi{std::max(p.x, q.x) + cutoff, std::max(p.y, q.y) + cutoff, std::max(p.z, q.z) + cutoff};
  for (const Tri& t : mesh) {
    const double x0 = std::min({t[0].x, t[1].x, t[2].x}), x1 = std::max({t[0].x, t[1].x, t[2].x});
    const double y0 = std::min({t[0].y, t[1].y, t[2].y}), y1 = std::max({t[0].y, t[1].y, t[2].y});
    const double z0 = std::min({t[0].z, t[1].z, t[2].z}), z1 = std::max({t[0].z, t[1].z, t[2].z});
    if (x1 < lo.x || x0 > hi.x || y1 < lo.y || y0 > hi.y || z1 < lo.z || z0 > hi.z) continue;
    best = std::min(best, segment_triangle_distance(p, q, t));
  }
  return best;
}

}  // namespace hp::test
