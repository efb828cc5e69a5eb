// The angle of repose (issue 5): the surface fit on made-up surfaces of known
// slope, the rolling resistance that heaps of spheres need (against the
// analytic deceleration of a rolling sphere), and heaps poured from a point:
// frictional grains stand at a plausible angle, frictionless ones do not
// stand at all.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "dem_fixtures.hpp"
#include "silo/dem/filling.hpp"
#include "silo/dem/repose.hpp"
#include "silo/geometry/shapes.hpp"

namespace silo::dem {
namespace {

using test::kDensity;
using test::kRadius;

constexpr double kD = 2 * kRadius;

// One grain per point of a d-spaced grid within radius `extent`, its top on
// the surface h(rho) = h0 - tan(alpha) rho (at least one grain high).
Particles cone(double alpha_deg, double h0, double extent) {
  Particles p;
  const int n = static_cast<int>(extent / kD);
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const double x = i * kD, y = j * kD, rho = std::hypot(x, y);
      if (rho > extent) continue;
      const double top = std::max(kD, h0 - std::tan(deg_to_rad(alpha_deg)) * rho);
      p.add(Vec3(x, y, top - kRadius), Vec3::Zero(), kRadius, kDensity);
    }
  return p;
}

TEST(Repose, FitRecoversTheSlopeOfAKnownSurface) {
  // A 30 degree cone 8 d high, its toe (one grain high) at rho = 12 d inside
  // a 40 d silo, and a flat layer. The sector maximum biases the height by a
  // constant (the innermost grain of a sector stands highest), not the slope:
  // 1 degree of tolerance covers the d-spaced sampling of the surface.
  const auto sec = geometry::make_square(40 * kD);
  const ReposeFit c = measure_repose(cone(30, 8 * kD, 12 * kD), sec, Vec2(0, 0), kD);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.angle_deg, 30.0, 1.0);
  EXPECT_GT(c.r2, 0.98);
  EXPECT_NEAR(c.from_m, 1.5 * kD, 1e-12);
  EXPECT_GT(c.to_m, 11 * kD);  // the fit reaches down the slope, not onto the flat foot
  const ReposeFit f = measure_repose(cone(0, kD, 18 * kD), sec, Vec2(0, 0), kD);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.angle_deg, 0.0, 1e-9);
  // Off-centre axis: the wall band limits the fit (2 d off the nearest wall).
  const ReposeFit o = measure_repose(cone(30, 8 * kD, 12 * kD), sec, Vec2(10 * kD, 0), kD);
  EXPECT_LE(o.to_m, 8 * kD);
}

// A sphere rolling without slip on the floor at v0, under gravity.
EngineSetup rolling_setup(double mu_r, bool spring) {
  EngineSetup s = test::free_space(test::law("hooke", 0.5, 0.5), 0.5, 50);
  s.walls.floor = true;
  s.gravity = Vec3(0, 0, -gravity_m_s2);
  std::visit(
      [&](auto& l) {
        l.grain.mu_roll = l.wall.mu_roll = mu_r;
        l.grain.roll_spring = l.wall.roll_spring = spring;
        l.grain.roll_damping = l.wall.roll_damping = 0.3;
      },
      s.law);
  return s;
}

double rolling_speed_after(double mu_r, double t_end, bool spring = false) {
  const EngineSetup s = rolling_setup(mu_r, spring);
  Particles p;
  const double v0 = 0.1;
  // Resting overlap m g / k_n, so that the grain starts in equilibrium.
  const double k_n = std::visit([](const auto& l) { return l.wall.k_n; }, s.law);
  p.add(Vec3(0, 0, kRadius - test::grain_mass() * gravity_m_s2 / k_n), Vec3(v0, 0, 0), kRadius, kDensity);
  p.omega[0] = Vec3(0, v0 / kRadius, 0);  // rolling: v = omega x (r e_z)
  Engine e(s, std::move(p));
  while (e.time_s() < t_end) e.step();
  return e.grains().vel[0].x();
}

TEST(Repose, RollingResistanceDeceleratesARollingSphereAsTheory) {
  // Torque mu_r m g r against rolling, static friction keeping v = omega r:
  // (m + I / r^2) a = mu_r m g, a = 5/7 mu_r g (Zhou et al. 1999). After
  // 0.05 s at mu_r = 0.1 the speed is 0.1 - 0.035 m/s; 1 % covers the
  // contact's elastic start-up. Without resistance a rolling sphere keeps
  // its speed (to 1e-6 m/s).
  const double a = 5.0 / 7.0 * 0.1 * gravity_m_s2;
  EXPECT_NEAR(rolling_speed_after(0.1, 0.05), 0.1 - a * 0.05, 0.01 * a * 0.05);
  EXPECT_NEAR(rolling_speed_after(0.0, 0.05), 0.1, 1e-6);
  // The torque stops the rolling and does not reverse it (the cap): after
  // 0.2 s (stopping time 0.14 s) the sphere is at rest.
  EXPECT_NEAR(rolling_speed_after(0.1, 0.2), 0.0, 1e-4);
  // The rolling spring (epsd) winds up within a fraction of a degree and
  // then rolls at its limit, the same torque: the same deceleration, and
  // at rest once stopped (its wind-up's spring-back is a few um/s).
  EXPECT_NEAR(rolling_speed_after(0.1, 0.05, true), 0.1 - a * 0.05, 0.01 * a * 0.05);
  EXPECT_NEAR(rolling_speed_after(0.1, 0.2, true), 0.0, 1e-4);
}

// A sphere on a plane tilted by theta (gravity turned, mu = 0.5 so that it
// cannot slide): rolling needs a torque m g sin(theta) r, which rolling
// resistance holds while tan(theta) <= mu_r. At tan(theta) = mu_r / 2 the
// rolling spring holds the sphere still; the constant torque (cdt), which
// is zero at rest, lets it creep by w dt every step. Returns the distance
// rolled between t = 0.1 s and 0.3 s, and the ledger's largest error
// relative to the potential energy released.
std::pair<double, double> creep_on_slope(bool spring, double tan_theta) {
  EngineSetup s = rolling_setup(0.2, spring);
  const double th = std::atan(tan_theta);
  s.gravity = gravity_m_s2 * Vec3(std::sin(th), 0, -std::cos(th));
  const double k_n = std::visit([](const auto& l) { return l.wall.k_n; }, s.law);
  Particles p;
  p.add(Vec3(0, 0, kRadius - test::grain_mass() * gravity_m_s2 * std::cos(th) / k_n), Vec3::Zero(), kRadius,
        kDensity);
  Engine e(s, std::move(p));
  double x0 = 0.0, worst = 0.0;
  while (e.time_s() < 0.3) {
    e.step(true);
    if (e.time_s() < 0.1) x0 = e.grains().pos[0].x();
    const Energies en = e.energies();
    worst = std::max(worst, std::abs(en.balance_error_J()));
  }
  const double released = test::grain_mass() * gravity_m_s2 * std::sin(th) * std::abs(e.grains().pos[0].x());
  return {e.grains().pos[0].x() - x0, worst / std::max(released, 1e-30)};
}

TEST(Repose, TheRollingSpringHoldsASphereOnASlopeTheConstantTorqueLetsItCreep) {
  const auto [held, held_err] = creep_on_slope(true, 0.1);
  const auto [crept, crept_err] = creep_on_slope(false, 0.1);
  std::printf("rolled in 0.2 s at tan(theta) = mu_r / 2: epsd %.3g m, cdt %.3g m\n", held, crept);
  EXPECT_LT(std::abs(held), 1e-8);  // still: the wind-up settles by 0.1 s
  EXPECT_GT(crept, 100.0 * std::abs(held));
  // Above the limit both roll down: (m + I / r^2) a = m g (sin - mu_r cos).
  const auto [rolled, rolled_err] = creep_on_slope(true, 0.4);
  const double th = std::atan(0.4);
  const double a = 5.0 / 7.0 * gravity_m_s2 * (std::sin(th) - 0.2 * std::cos(th));
  const double t1 = 0.1, t2 = 0.3;
  EXPECT_NEAR(rolled, 0.5 * a * (t2 * t2 - t1 * t1), 0.02 * 0.5 * a * (t2 * t2 - t1 * t1));
  // The spring's energy is booked: the ledger closes to 1 % of the energy released.
  EXPECT_LT(rolled_err, 0.01);
}

DemParams heap_params(double mu, double mu_roll) {
  DemParams p;
  p.insert = "point";
  p.grains = 300;
  p.rate_grains_s = 600;
  p.insert_speed_m_s = 1.0;
  p.inlet_diameter_m = 4 * kD;
  p.insert_height_m = 0.07;
  p.law.youngs_modulus_Pa = 5e6;  // soft grains: dt = 13.5 us (the angle depends on friction, not stiffness)
  p.law.restitution = 0.3;
  p.friction = p.wall_friction = mu;
  p.rolling_friction = mu_roll;
  p.settle_time_s = 0.6;
  p.max_time_s = 0.9;  // pouring ends at 0.5 s; the heap is at rest by 0.9 s
  p.average_time_s = 0.002;
  p.output_every = 500;
  return p;
}

ReposeFit pour_heap(double mu, double mu_roll) {
  const geometry::SiloGeometry g{geometry::make_square(20 * kD), 0.08};
  const DemParams p = heap_params(mu, mu_roll);
  SiloEngine se = make_silo_engine(g, kD, kDensity, p);
  FillState st;
  st.insert = se.inserter->start(1);
  run_filling(se.engine, st, p, kD, g.section.area_m2(), FillHooks{}, &*se.inserter);
  EXPECT_EQ(st.insert.inserted, 300u);
  return measure_repose(se.engine.grains(), g.section, se.inserter->centre(), kD);
}

TEST(Repose, FrictionalHeapStandsFrictionlessGrainsSpread) {
  // 300 grains poured from a 4 d inlet onto the floor of a 20 d box.
  // mu = 0.5, mu_r = 0.3: measured 21.6 degrees (R^2 0.97). Monodisperse
  // spheres with rolling resistance stand at 20-35 degrees in the
  // literature (Zhou et al., Powder Technol. 125 (2002) 45); the tolerance
  // 15-30 also covers the small heap's rounded cap and toe. Without friction
  // (mu = mu_r = 0) nothing holds a slope: the grains slide apart into a
  // layer one grain high, with a crater where the stream lands (measured
  // -9.7 degrees); any angle below 5 degrees says "no heap".
  const ReposeFit rough = pour_heap(0.5, 0.3);
  ASSERT_TRUE(rough.ok);
  EXPECT_GT(rough.angle_deg, 15.0);
  EXPECT_LT(rough.angle_deg, 30.0);
  EXPECT_GT(rough.r2, 0.9);
  const ReposeFit smooth = pour_heap(0.0, 0.0);
  ASSERT_TRUE(smooth.ok);
  EXPECT_LT(smooth.angle_deg, 5.0);
  EXPECT_GT(rough.angle_deg - smooth.angle_deg, 15.0);
}

}  // namespace
}  // namespace silo::dem
