// The DEM engine's moving plane walls (dem::PlaneWall), which the element
// tests' box is made of: contact with a moving plane, the rebuild when a
// plane has moved half the skin, the facet forces, and a checkpoint.
#include <gtest/gtest.h>

#include "dem_fixtures.hpp"
#include "silo/common/bytes.hpp"
#include "silo/dem/engine.hpp"

namespace silo::dem {
namespace {

using test::kDensity;
using test::kRadius;

EngineSetup plane_setup(double speed_m_s) {
  EngineSetup s = test::free_space(test::law("hooke", 0.5, 0.5), 0.5, 50);
  PlaneWall w;
  w.inward_normal = Vec3(0, 0, 1);  // the floor of a box, rising
  w.offset_m = 0.0;
  w.speed_m_s = speed_m_s;
  s.walls.planes.push_back(w);
  s.domain_min = Vec3(-0.05, -0.05, -0.05);
  s.domain_max = Vec3(0.05, 0.05, 0.1);
  return s;
}

Particles one_grain(double z_m) {
  Particles p;
  p.add(Vec3(0, 0, z_m), Vec3::Zero(), kRadius, kDensity);
  return p;
}

// A plane that rises into a grain at rest pushes it off at about
// (1 + e) u, as a ball struck by an infinitely heavy bat: the contact sees
// the relative velocity. It starts ten skins below the grain, so the contact
// is only found if the lists are rebuilt as the plane moves.
TEST(PlaneWall, AMovingPlaneStrikesAGrainAtRestAndIsFoundOnItsWay) {
  const double u = 0.5;
  Engine e(plane_setup(u), one_grain(kRadius + 10 * 0.003));
  const double t_end = (10 * 0.003) / u + 0.01;
  bool touched = false;
  while (e.time_s() < t_end) {
    e.step();
    touched = touched || e.facet_forces()[0].z() > 0.0;
  }
  EXPECT_TRUE(touched);
  const double v = e.grains().vel[0].z();
  // e = 0.5 against the plane's frame: v = u + e u = 0.75 m/s (the Hooke
  // dashpot's restitution holds to within a per cent at 50 steps a contact).
  EXPECT_NEAR(v, 1.5 * u, 0.02 * u);
  EXPECT_GT(e.grains().pos[0].z() - e.setup().walls.planes[0].offset_m, kRadius);  // never got behind it
}

// A grain pressed on a resting plane by a steady force: the facet force
// the plane reports is the one that holds the grain, F = m g at rest.
TEST(PlaneWall, TheFacetForceHoldsAGrainAtRest) {
  EngineSetup s = plane_setup(0.0);
  s.gravity = Vec3(0, 0, -9.81);
  s.damping_1_s = 50.0;  // comes to rest quickly
  Engine e(s, one_grain(kRadius * 0.999));
  for (int i = 0; i < 20000; ++i) e.step();
  const double m = e.grains().mass[0];
  EXPECT_NEAR(e.facet_forces()[0].z(), m * 9.81, 1e-6 * m * 9.81);
  EXPECT_NEAR(e.facet_forces()[0].x(), 0.0, 1e-12);
}

// The planes' offsets and speeds are part of the engine's state: a run
// resumed from a checkpoint continues bit for bit.
TEST(PlaneWall, ACheckpointCarriesThePlanes) {
  Engine a(plane_setup(0.3), one_grain(kRadius + 0.002));
  for (int i = 0; i < 300; ++i) a.step();
  ByteWriter w;
  a.save_state(w);
  Engine b(plane_setup(0.3), one_grain(kRadius + 0.002));
  ByteReader r(w.bytes());
  b.load_state(r);
  for (int i = 0; i < 3000; ++i) a.step(), b.step();
  EXPECT_EQ(a.grains().pos[0], b.grains().pos[0]);
  EXPECT_EQ(a.setup().walls.planes[0].offset_m, b.setup().walls.planes[0].offset_m);
  EXPECT_GT(a.setup().walls.planes[0].offset_m, 0.3 * 3300 * a.setup().dt_s * 0.999);
}

}  // namespace
}  // namespace silo::dem
