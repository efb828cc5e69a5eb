#include "silo/dem/walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace silo::dem {

Vec3 nearest_on_side(const SideFacet& f, double height_m, const Vec3& c, double& t_m) {
  const Vec2 p(c.x(), c.y());
  t_m = (p - f.a).dot(f.tangent);
  const double t = std::clamp(t_m, 0.0, f.length_m);
  const Vec2 q = f.a + t * f.tangent;
  return {q.x(), q.y(), std::clamp(c.z(), 0.0, height_m)};
}

namespace {

// Nearest point of segment [a, b] to c.
Vec3 nearest_on_segment(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const double t = std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + t * ab;
}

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

Vec3 nearest_on_hopper(const HopperFacet& f, const Vec3& c, bool& on_face, bool& on_start_edge) {
  // The quad's corners in order; it is planar and convex (a trapezoid).
  const Vec3 q[4] = {f.bottom[0], f.bottom[1], f.top[1], f.top[0]};
  const Vec3& n = f.inward_normal;
  const Vec3 proj = c - (c - q[0]).dot(n) * n;
  // Inside the convex quad: on the same side of all four edges (either
  // orientation of the corner order).
  int pos = 0, neg = 0;
  for (int k = 0; k < 4; ++k) {
    const double side = n.cross(q[(k + 1) % 4] - q[k]).dot(proj - q[k]);
    pos += side >= 0.0;
    neg += side <= 0.0;
  }
  const bool inside = pos == 4 || neg == 4;
  on_face = inside;
  on_start_edge = false;
  if (inside) return proj;
  Vec3 best = q[0];
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec3 x = nearest_on_segment(q[k], q[(k + 1) % 4], c);
    const double d2 = (x - c).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = x;
      on_start_edge = k == 3;  // top[0] -> bottom[0]
    }
  }
  return best;
}

Vec3 Walls::outward_normal(std::size_t f) const {
  if (is_plane(f)) return -planes[f - first_plane()].inward_normal;
  if (is_floor(f)) return Vec3(0, 0, -1);
  if (is_hopper(f)) return -hopper[f - sides.size()].inward_normal;
  const Vec2& n = sides[f].outward_normal;
  return Vec3(n.x(), n.y(), 0.0);
}

WallPoint3 Walls::nearest(std::size_t f, const Vec3& c) const {
  WallPoint3 w;
  if (is_plane(f)) {
    const PlaneWall& pl = planes[f - first_plane()];
    w.distance_m = pl.inward_normal.dot(c) - pl.offset_m;
    w.point = c - w.distance_m * pl.inward_normal;
    w.counted = w.distance_m > 0.0;  // a grain that got behind it has left the box
    return w;
  }
  if (is_floor(f)) {
    const Vec2 p(c.x(), c.y());
    if (outlet_open && outlet.contains(p)) {
      const Vec2 r = rim_point(outlet, p);
      w.point = Vec3(r.x(), r.y(), floor_z_m);
      w.distance_m = (c - w.point).norm();
      w.counted = w.distance_m > 0.0;
      return w;
    }
    w.point = Vec3(c.x(), c.y(), floor_z_m);
    w.distance_m = c.z() - floor_z_m;
    w.counted = c.z() > floor_z_m;
    return w;
  }
  if (is_hopper(f)) {
    const HopperFacet& h = hopper[f - sides.size()];
    bool face = false, start = false;
    w.point = nearest_on_hopper(h, c, face, start);
    w.distance_m = (c - w.point).norm();
    // Only a grain on the inner side touches the facet.
    w.counted = (c - w.point).dot(h.inward_normal) > 0.0 && (face || (start && h.reflex_start));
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
  if (is_plane(f)) {
    const PlaneWall& pl = planes[f - first_plane()];
    return std::abs(pl.inward_normal.dot(c) - pl.offset_m);
  }
  if (is_floor(f)) {
    if (outlet_open && outlet.contains(Vec2(c.x(), c.y()))) return nearest(f, c).distance_m;
    return std::abs(c.z() - floor_z_m);
  }
  if (is_hopper(f)) {
    bool face = false, start = false;
    return (c - nearest_on_hopper(hopper[f - sides.size()], c, face, start)).norm();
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

Walls make_walls(const geometry::SiloGeometry& silo) {
  Walls w = make_walls(silo.section, silo.height_m);
  if (!silo.has_hopper()) return w;
  w.floor_z_m = -silo.hopper_height_m;
  const double s = silo.hopper_scale(silo.hopper_height_m);
  const Vec2 c = silo.outlet.centre;
  for (const SideFacet& side : w.sides) {
    const Vec2 a = side.a, b = side.a + side.length_m * side.tangent;
    const Vec2 a0 = c + s * (a - c), b0 = c + s * (b - c);
    HopperFacet h;
    h.bottom[0] = Vec3(a0.x(), a0.y(), w.floor_z_m);
    h.bottom[1] = Vec3(b0.x(), b0.y(), w.floor_z_m);
    h.top[0] = Vec3(a.x(), a.y(), 0.0);
    h.top[1] = Vec3(b.x(), b.y(), 0.0);
    // (up the slope) x (bottom edge) points into the silo for a CCW section
    const Vec3 nrm = (h.top[0] - h.bottom[0]).cross(h.bottom[1] - h.bottom[0]).normalized();
    h.inward_normal = nrm;
    h.reflex_start = side.reflex_start;
    w.hopper.push_back(h);
  }
  return w;
}

}  // namespace silo::dem
