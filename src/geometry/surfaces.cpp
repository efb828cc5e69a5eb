// The silo's surfaces as triangles (surfaces.hpp). The floor, a polygon with
// the outlet as a hole, is triangulated by CGAL's constrained Delaunay
// triangulation, keeping the faces between the outline and the hole (odd
// nesting level, found by a flood fill across the constraints).

#include "silo/geometry/surfaces.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <deque>

#include "silo/geometry/shapes.hpp"

namespace silo::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;  // 0 outside the outline, 1 between it and the hole, 2 in the hole
};
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fb =
    CGAL::Triangulation_face_base_with_info_2<FaceInfo, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

void insert_loop(Cdt& cdt, const std::vector<Vec2>& loop) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[(i + 1) % loop.size()];
    cdt.insert_constraint(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()));
  }
}

// Each face's nesting level: the fewest constrained edges crossed from the
// infinite face (a 0-1 breadth-first search: a neighbour across no
// constraint goes to the front of the queue, across one to the back, so
// faces are settled in order of their level).
void mark_nesting(Cdt& cdt) {
  std::deque<std::pair<Cdt::Face_handle, int>> todo{{cdt.infinite_face(), 0}};
  while (!todo.empty()) {
    const auto [f, level] = todo.front();
    todo.pop_front();
    if (f->info().nesting != -1) continue;
    f->info().nesting = level;
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle n = f->neighbor(i);
      if (n->info().nesting != -1) continue;
      if (cdt.is_constrained({f, i}))
        todo.emplace_back(n, level + 1);
      else
        todo.emplace_front(n, level);
    }
  }
}

}  // namespace

std::vector<Triangle> plane_polygon(const std::vector<Vec2>& outline, const std::vector<Vec2>& hole,
                                    double z) {
  Cdt cdt;
  insert_loop(cdt, outline);
  if (!hole.empty()) insert_loop(cdt, hole);
  mark_nesting(cdt);
  std::vector<Triangle> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting != 1) continue;
    Vec3 v[3];
    for (int i = 0; i < 3; ++i) v[i] = Vec3(f->vertex(i)->point().x(), f->vertex(i)->point().y(), z);
    out.push_back({v[0], v[1], v[2]});  // CGAL's faces run counter-clockwise: the normal is +z
  }
  return out;
}

namespace {

// The quad p0 p1 q1 q0 (p along the lower rim, q above it) as two triangles;
// for a counter-clockwise rim seen from above the normal points out of the
// section, so the inward triangles run the other way.
void inward_quad(std::vector<Triangle>& out, const Vec3& p0, const Vec3& p1, const Vec3& q1, const Vec3& q0) {
  out.push_back({p0, q1, p1});
  out.push_back({p0, q0, q1});
}

std::vector<Vec3> at_height(const std::vector<Vec2>& loop, double z) {
  std::vector<Vec3> out;
  for (const Vec2& v : loop) out.emplace_back(v.x(), v.y(), z);
  return out;
}

void side_band(std::vector<Triangle>& out, const std::vector<Vec3>& lower, const std::vector<Vec3>& upper) {
  for (std::size_t i = 0; i < lower.size(); ++i) {
    const std::size_t j = (i + 1) % lower.size();
    inward_quad(out, lower[i], lower[j], upper[j], upper[i]);
  }
}

}  // namespace

Vec3 Triangle::normal() const { return (b - a).cross(c - a).normalized(); }
double Triangle::area_m2() const { return 0.5 * (b - a).cross(c - a).norm(); }

std::vector<Vec2> outlet_outline(const Outlet& o, int segments) {
  std::vector<Vec2> out;
  if (o.shape == OutletShape::circle) {
    const SiloSection circle = make_circle(o.size_m, segments, CircleMode::area_preserving);
    for (const Vec2& v : circle.vertices()) out.push_back(o.centre + v);
  } else if (o.shape == OutletShape::rectangle) {
    const double hx = 0.5 * o.size_m, hy = 0.5 * (o.depth_m > 0.0 ? o.depth_m : o.size_m);
    for (const Vec2& c : {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)})
      out.push_back(o.centre + c);
  }
  return out;
}

SiloSurfaces silo_surfaces(const SiloGeometry& g, int outlet_segments) {
  SiloSurfaces s;
  const std::vector<Vec2>& rim = g.section.vertices();
  side_band(s.walls, at_height(rim, 0.0), at_height(rim, g.height_m));
  const std::vector<Vec2> hole = outlet_outline(g.outlet, outlet_segments);
  const double floor_z = g.has_hopper() ? -g.hopper_height_m : 0.0;
  if (!hole.empty()) s.outlet = plane_polygon(hole, {}, floor_z);
  if (!g.has_hopper()) {
    s.floor = plane_polygon(rim, hole, 0.0);
    return s;
  }
  const SiloSection bottom = g.section.scaled(g.hopper_scale(g.hopper_height_m), g.outlet.centre);
  side_band(s.hopper, at_height(bottom.vertices(), -g.hopper_height_m), at_height(rim, 0.0));
  s.floor = plane_polygon(bottom.vertices(), hole, floor_z);
  return s;
}

}  // namespace silo::geometry
