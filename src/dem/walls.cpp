#include "silo/dem/walls.hpp"

#include <algorithm>

namespace silo::dem {

Vec3 nearest_on_side(const SideFacet& f, double height_m, const Vec3& c, double& t_m) {
  const Vec2 p(c.x(), c.y());
  t_m = (p - f.a).dot(f.tangent);
  const double t = std::clamp(t_m, 0.0, f.length_m);
  const Vec2 q = f.a + t * f.tangent;
  return {q.x(), q.y(), std::clamp(c.z(), 0.0, height_m)};
}

namespace {

// Nearest point of the rim of an opening to a plan point p inside it.
Vec2 rim_point(const geometry::Outlet& o, const Vec2& p) {
  const Vec2 q = p - o.centre;
  if (o.shape == geometry::OutletShape::circle) {
    const double n = q.norm();
    const Vec2 dir = n > 0.0 ? Vec2(q / n) : Vec2(1.0, 0.0);  // the centre: any rim point is nearest
    return o.centre + 0.5 * o.size_m * dir;
  }
  // Rectangle: push the coordinate of the nearest side onto it.
  const double hx = 0.5 * o.size_m, hy = 0.5 * o.depth_m;
  const double gaps[4] = {hx - q.x(), hx + q.x(), hy - q.y(), hy + q.y()};
  const int k = static_cast<int>(std::min_element(gaps, gaps + 4) - gaps);
  Vec2 r = q;
  if (k < 2)
    r.x() = k == 0 ? hx : -hx;
  else
    r.y() = k == 2 ? hy : -hy;
  return o.centre + r;
}

}  // namespace

WallPoint3 Walls::nearest(std::size_t f, const Vec3& c) const {
  WallPoint3 w;
  if (is_floor(f)) {
    const Vec2 p(c.x(), c.y());
    if (outlet_open && outlet.contains(p)) {
      const Vec2 r = rim_point(outlet, p);
      w.point = Vec3(r.x(), r.y(), 0.0);
      w.distance_m = (c - w.point).norm();
      w.counted = w.distance_m > 0.0;
      return w;
    }
    w.point = Vec3(c.x(), c.y(), 0.0);
    w.distance_m = c.z();
    w.counted = c.z() > 0.0;
    return w;
  }
  const SideFacet& s = sides[f];
  double t = 0.0;
  w.point = nearest_on_side(s, height_m, c, t);
  w.distance_m = (c - w.point).norm();
  const bool on_start = t <= 0.0;
  const bool on_end = t >= s.length_m;
  w.counted = c.z() > 0.0 && !on_end && (!on_start || s.reflex_start);
  return w;
}

double Walls::distance(std::size_t f, const Vec3& c) const {
  if (is_floor(f)) {
    if (outlet_open && outlet.contains(Vec2(c.x(), c.y()))) return nearest(f, c).distance_m;
    return std::abs(c.z());
  }
  double t = 0.0;
  return (c - nearest_on_side(sides[f], height_m, c, t)).norm();
}

Walls make_walls(const geometry::SiloSection& section, double height_m) {
  Walls w;
  w.height_m = height_m;
  const auto& edges = section.edges();
  const std::size_t n = edges.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& e = edges[i];
    const auto& prev = edges[(i + n - 1) % n];
    // CCW polygon: a right turn from the previous edge into this one (negative
    // cross product) makes the start vertex reflex.
    const double turn = prev.tangent.x() * e.tangent.y() - prev.tangent.y() * e.tangent.x();
    w.sides.push_back({e.a, e.tangent, e.outward_normal, e.length_m, turn < 0.0});
  }
  return w;
}

}  // namespace silo::dem
