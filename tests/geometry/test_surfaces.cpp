// The silo's surfaces as triangles: areas against the section's closed
// forms, every normal into the silo, and the mesh closed but for the open
// top and the outlet (every inner edge shared by exactly two triangles).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "silo/geometry/shapes.hpp"
#include "silo/geometry/surfaces.hpp"

namespace silo::geometry {
namespace {

double area(const std::vector<Triangle>& t) {
  double a = 0.0;
  for (const Triangle& x : t) a += x.area_m2();
  return a;
}

// Polygon area by the shoelace formula (counter-clockwise: positive).
double shoelace(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % v.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

// Edges used by one triangle only, with their length summed: in a mesh that
// is closed but for some rims, the rims' total length. An edge is keyed by
// its two end points in order, so coincident vertices must agree to the bit
// (they are made from the same numbers).
double open_rim_length(const std::vector<const std::vector<Triangle>*>& parts) {
  using P = std::tuple<double, double, double>;
  std::map<std::pair<P, P>, int> uses;
  const auto key = [](const Vec3& v) { return P{v.x(), v.y(), v.z()}; };
  for (const auto* part : parts)
    for (const Triangle& t : *part)
      for (const auto& [a, b] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}}) {
        const P ka = key(a), kb = key(b);
        ++uses[ka < kb ? std::pair{ka, kb} : std::pair{kb, ka}];
      }
  double length = 0.0;
  for (const auto& [edge, n] : uses) {
    EXPECT_LE(n, 2) << "an edge shared by " << n << " triangles";
    if (n != 1) continue;
    const auto& [a, b] = edge;
    length += std::hypot(std::get<0>(a) - std::get<0>(b), std::get<1>(a) - std::get<1>(b),
                         std::get<2>(a) - std::get<2>(b));
  }
  return length;
}

double perimeter(const std::vector<Vec2>& v) {
  double u = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) u += (v[(i + 1) % v.size()] - v[i]).norm();
  return u;
}

// 1e-12 relative: sums of a few hundred triangle areas from exact vertices.
constexpr double tol = 1e-12;

TEST(SiloSurfaces, FlatFloorWithAnOutletInAnLShape) {
  SiloGeometry g{SiloSection::from_vertices({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), 3.0};
  g.outlet = {OutletShape::circle, 0.4, 0.0, {0.5, 0.5}};
  validate(g);
  const SiloSurfaces s = silo_surfaces(g, 32);
  const std::vector<Vec2> hole = outlet_outline(g.outlet, 32);
  EXPECT_NEAR(area(s.walls), g.section.perimeter_m() * 3.0, tol * 18);
  EXPECT_NEAR(area(s.floor), g.section.area_m2() - shoelace(hole), tol * 3);
  EXPECT_NEAR(shoelace(hole), pi * 0.04, 1e-15);  // the circle's area, as circle_mode = area
  EXPECT_TRUE(s.hopper.empty());
  for (const Triangle& t : s.floor) EXPECT_NEAR(t.normal().z(), 1.0, 1e-12);
  // Each wall triangle faces into the section: against its edge's outward normal.
  for (const Triangle& t : s.walls) {
    const Vec3 n = t.normal();
    EXPECT_NEAR(n.z(), 0.0, 1e-12);
    const Vec2 mid((t.a.x() + t.b.x() + t.c.x()) / 3, (t.a.y() + t.b.y() + t.c.y()) / 3);
    const WallPoint w = g.section.nearest_wall(mid);
    const Vec2& out = g.section.edges()[w.edge].outward_normal;
    EXPECT_NEAR(n.x() * out.x() + n.y() * out.y(), -1.0, 1e-12);
  }
  // Open only at the top rim and around the outlet.
  EXPECT_NEAR(open_rim_length({&s.walls, &s.floor}), g.section.perimeter_m() + perimeter(hole), 1e-12);
  // The plug fills the hole exactly: with it the silo is closed but for its top.
  EXPECT_NEAR(area(s.outlet), shoelace(hole), tol);
  EXPECT_NEAR(open_rim_length({&s.walls, &s.floor, &s.outlet}), g.section.perimeter_m(), 1e-12);
}

TEST(SiloSurfaces, HopperUnderASquareWithARectangularOutlet) {
  SiloGeometry g{make_square(1.0), 2.0};
  g.hopper_height_m = 0.8;
  g.hopper_outlet_m = 0.3;
  g.outlet = {OutletShape::rectangle, 0.2, 0.1, {0.0, 0.0}};
  validate(g);
  const SiloSurfaces s = silo_surfaces(g);
  // The hopper's four faces are trapezoids between side 1 and side 0.3,
  // slant height sqrt(0.8^2 + 0.35^2). 1e-9 relative: the bottom's scale
  // 0.3 / d_c takes d_c from the inscribed-circle search, good to ~1e-10.
  const double slant = std::hypot(0.8, 0.35);
  EXPECT_NEAR(area(s.hopper), 4 * 0.5 * (1.0 + 0.3) * slant, 1e-9 * 2.3);
  EXPECT_NEAR(area(s.floor), 0.3 * 0.3 - 0.2 * 0.1, 1e-9 * 0.07);
  for (const Triangle& t : s.floor) EXPECT_NEAR(t.a.z(), -0.8, 0.0);
  for (const Triangle& t : s.hopper) {
    const Vec3 n = t.normal();
    EXPECT_NEAR(n.z(), 0.35 / slant, 1e-9);  // up and inward, at the hopper's half-angle
    const Vec3 mid = (t.a + t.b + t.c) / 3;
    EXPECT_LT(n.x() * mid.x() + n.y() * mid.y(), 0.0);
  }
  EXPECT_NEAR(open_rim_length({&s.walls, &s.hopper, &s.floor}), 4.0 + 2 * (0.2 + 0.1), 1e-9);
  EXPECT_NEAR(area(s.outlet), 0.2 * 0.1, 1e-12);
  for (const Triangle& t : s.outlet) EXPECT_NEAR(t.normal().z(), 1.0, 1e-12);
  EXPECT_NEAR(open_rim_length({&s.walls, &s.hopper, &s.floor, &s.outlet}), 4.0, 1e-9);
}

TEST(SiloSurfaces, NoOutletClosesTheFloor) {
  SiloGeometry g{make_circle(1.0, 64), 1.0};
  validate(g);
  const SiloSurfaces s = silo_surfaces(g);
  EXPECT_NEAR(area(s.floor), g.section.area_m2(), tol);
  EXPECT_TRUE(outlet_outline(g.outlet).empty());
  EXPECT_TRUE(s.outlet.empty());
  EXPECT_NEAR(open_rim_length({&s.walls, &s.floor}), g.section.perimeter_m(), 1e-12);
}

}  // namespace
}  // namespace silo::geometry
