#include "hangarplan/geometry/polygon_triangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <cstdint>
#include <list>

namespace hp {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;  // rings crossed from the outside: odd inside the polygon
};
struct VertexInfo {
  std::uint32_t index = UINT32_MAX;  // none: a Steiner point where constraints cross
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Flood fill from the infinite face: each constrained edge crossed adds one to the nesting level.
void mark_nesting(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::list<Cdt::Edge> border;
  auto fill = [&](Cdt::Face_handle start, int level) {
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained({f, i})) border.push_back({f, i});
        else queue.push_back(n);
      }
    }
  };
  fill(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) fill(n, e.first->info().nesting + 1);
  }
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(const std::vector<std::vector<Vec3>>& rings) {
  if (rings.empty() || rings[0].size() < 3) return {};
  // Newell's normal of the outer ring; its largest component picks the plane to project onto.
  Vec3 n{};
  const auto& outer = rings[0];
  for (std::size_t i = 0; i < outer.size(); ++i) {
    const Vec3 a = outer[i], b = outer[(i + 1) % outer.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  if (ax + ay + az == 0.0) return {};
  auto project = [&](Vec3 p) {
    if (az >= ax && az >= ay) return K::Point_2(p.x, p.y);
    if (ax >= ay) return K::Point_2(p.y, p.z);
    return K::Point_2(p.z, p.x);
  };
  if (rings.size() == 1 && outer.size() == 3) return {{0, 1, 2}};  // the common case needs no triangulation
  Cdt cdt;
  std::uint32_t index = 0;
  for (const auto& ring : rings) {
    if (ring.size() < 3) {
      index += static_cast<std::uint32_t>(ring.size());
      continue;
    }
    std::vector<Cdt::Vertex_handle> handles;
    for (const Vec3& p : ring) {
      Cdt::Vertex_handle v = cdt.insert(project(p));
      if (v->info().index == UINT32_MAX) v->info().index = index;  // a point given twice keeps its first index
      handles.push_back(v);
      ++index;
    }
    for (std::size_t i = 0; i < handles.size(); ++i)
      if (handles[i] != handles[(i + 1) % handles.size()]) cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
  }
  if (cdt.dimension() != 2) return {};  // every point on one line (or one point): no area
  mark_nesting(cdt);
  std::vector<std::array<std::uint32_t, 3>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    const std::array<std::uint32_t, 3> t{f->vertex(0)->info().index, f->vertex(1)->info().index, f->vertex(2)->info().index};
    // Rings that cross themselves or each other add Steiner points, which have no index: such faces are dropped.
    if (t[0] != UINT32_MAX && t[1] != UINT32_MAX && t[2] != UINT32_MAX) out.push_back(t);
  }
  return out;
}

}  // namespace hp
