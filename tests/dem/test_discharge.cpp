// Discharge through a floor outlet (issue 5): the opening's rim as a wall,
// removal that keeps the others' contact history, and a discharge that
// conserves mass, flows steadily at Beverloo's rate and balances its energy.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dem_fixtures.hpp"
#include "silo/dem/discharge.hpp"
#include "silo/dem/filling.hpp"
#include "silo/geometry/shapes.hpp"

namespace silo::dem {
namespace {

using test::kDensity;
using test::kRadius;

constexpr double kD = 2 * kRadius;

TEST(Outlet, RimOfAnOpenOutletIsAWallAndAClosedOneIsFloor) {
  Walls w = make_walls(geometry::make_square(0.1), 0.2);
  w.outlet.shape = geometry::OutletShape::circle;
  w.outlet.size_m = 0.02;
  w.outlet.centre = Vec2(0.01, 0.0);
  const std::size_t floor = w.sides.size();
  // Over the opening, a radius above it: closed -> the floor below.
  const Vec3 c(0.018, 0.0, 0.001);
  WallPoint3 p = w.nearest(floor, c);
  EXPECT_TRUE(p.counted);
  EXPECT_EQ(p.point, Vec3(0.018, 0.0, 0.0));
  // Open: the nearest rim point, (0.02, 0, 0), at sqrt(0.002^2 + 0.001^2).
  w.outlet_open = true;
  p = w.nearest(floor, c);
  EXPECT_TRUE(p.counted);
  EXPECT_NEAR((p.point - Vec3(0.02, 0.0, 0.0)).norm(), 0.0, 1e-17);
  EXPECT_NEAR(p.distance_m, std::hypot(0.002, 0.001), 1e-17);
  EXPECT_DOUBLE_EQ(w.distance(floor, c), p.distance_m);
  // Below the plate, in the opening near the rim: the rim still holds it.
  p = w.nearest(floor, Vec3(0.019, 0.0, -0.001));
  EXPECT_TRUE(p.counted);
  EXPECT_NEAR(p.distance_m, std::hypot(0.001, 0.001), 1e-17);
  // Beside the opening: the plain floor; under the plate: nothing.
  p = w.nearest(floor, Vec3(0.03, 0.0, 0.002));
  EXPECT_TRUE(p.counted);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.002);
  EXPECT_FALSE(w.nearest(floor, Vec3(0.03, 0.0, -0.002)).counted);
  // A rectangle: the nearest side.
  w.outlet.shape = geometry::OutletShape::rectangle;
  w.outlet.size_m = 0.04;   // x: -0.01 .. 0.03
  w.outlet.depth_m = 0.01;  // y: -0.005 .. 0.005
  p = w.nearest(floor, Vec3(0.0, 0.004, 0.0));
  EXPECT_NEAR((p.point - Vec3(0.0, 0.005, 0.0)).norm(), 0.0, 1e-17);
}

// Two grains stacked on the floor, nudged sideways so that their springs
// stick (as in test_engine), and a far grain that touches nothing.
Engine stack_and_loner(bool loner) {
  EngineSetup s = test::free_space(test::law("hooke", 0.5, 0.5), 0.5, 50);
  s.walls.floor = true;
  s.gravity = Vec3(0, 0, -gravity_m_s2);
  Particles p;
  if (loner) p.add(Vec3(0.04, 0.04, -0.01), Vec3::Zero(), kRadius, kDensity);  // id 0: below the floor
  p.add(Vec3(0, 0, kRadius), Vec3(1e-3, 0, 0), kRadius, kDensity);
  p.add(Vec3(1e-4, 0, 3 * kRadius), Vec3(-2e-3, 1e-3, 0), kRadius, kDensity);
  return Engine(s, std::move(p));
}

TEST(Outlet, RemovalKeepsTheOthersHistory) {
  // The loner (id 0) leaves after 100 steps; the stack's ids drop from 1, 2
  // to 0, 1 and its springs must carry over: the trajectory equals the one
  // without a loner (to round-off of the re-sorted pair, as in test_engine).
  Engine a = stack_and_loner(false), b = stack_and_loner(true);
  for (int s = 0; s < 300; ++s) {
    if (s == 100) {
      EXPECT_EQ(b.remove_below(-0.005), 1u);
    }
    a.step();
    b.step();
  }
  ASSERT_EQ(b.grains().size(), 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    const std::size_t ia = a.grains().id[0] == g ? 0 : 1, ib = b.grains().id[0] == g ? 0 : 1;
    EXPECT_NEAR((a.grains().pos[ia] - b.grains().pos[ib]).norm(), 0.0, 1e-15);
    EXPECT_NEAR((a.grains().omega[ia] - b.grains().omega[ib]).norm(), 0.0, 1e-10);
  }
  double springs = 0.0;  // the floor spring was stretched: the comparison tested it
  for (const Vec3& xi : b.lists().wall_xi) springs += xi.norm();
  EXPECT_GT(springs, 0.0);
  EXPECT_NEAR(b.removed_kg(), test::grain_mass(), 1e-18);
}

DemParams discharge_params() {
  DemParams p;
  p.grains = 600;
  p.law.youngs_modulus_Pa = 5e6;  // dt = 13.5 us; Beverloo's rate does not depend on stiffness
  p.law.restitution = 0.3;
  // The fill stops on the time limit at 0.35 s, nearly at rest (E_kin ~
  // 1e-4 N m g d): enough for the flow, and a third cheaper under ASan than
  // waiting for the 1e-5 of "settled".
  p.settle_time_s = 0.2;
  p.max_time_s = 0.35;
  p.average_time_s = 0.005;
  p.output_every = 200;
  p.discharge_at_s = 0.0;  // as soon as the fill is measured
  p.discharge_time_s = 0.2;
  return p;
}

TEST(Discharge, ConservesMassFlowsSteadilyAtBeverloosRate) {
  // 600 grains settled in a 10 d square silo, a 6 d circular outlet opened.
  // Measured: 0.131 kg/s against Beverloo's 0.137 (rho_b = rho_s phi_bulk),
  // fit R^2 0.996. Beverloo's C = 0.58 and k = 1.5 are a fit to experiments
  // (C = 0.5-0.65 in the literature) and a 10 d silo is narrow for a 6 d
  // outlet: 0.7-1.3 x Beverloo is the tolerance.
  // One thread: the result does not depend on it (Engine.Deterministic...),
  // and libgomp's spinning barriers make 2 threads 10x slower when the
  // machine is shared (ctest -j2 on 2 cores).
  omp_set_num_threads(1);
  geometry::SiloGeometry g{geometry::make_square(10 * kD), 0.1};
  g.outlet.shape = geometry::OutletShape::circle;
  g.outlet.size_m = 6 * kD;
  const DemParams p = discharge_params();
  SiloEngine se = make_silo_engine(g, kD, kDensity, p);
  const double total_kg = 600 * test::grain_mass();
  FillState st;
  run_filling(se.engine, st, p, kD, g.section.area_m2(), FillHooks{});
  ASSERT_EQ(st.phase, FillPhase::done);
  ASSERT_LT(st.at_stop.kinetic_ratio, 1e-3);
  const Particles& left = se.engine.grains();
  // Mass: what left plus what is left is what was there.
  const double in_silo = std::accumulate(left.mass.begin(), left.mass.end(), 0.0);
  EXPECT_NEAR(se.engine.removed_kg() + in_silo, total_kg, 1e-12 * total_kg);
  EXPECT_GT(se.engine.removed_kg(), 0.2 * total_kg);
  // Ids stay dense: 0 .. N-1.
  std::vector<std::uint32_t> ids(left.id.begin(), left.id.end());
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 0; i < ids.size(); ++i) ASSERT_EQ(ids[i], i);
  const FlowRate w = steady_flow_rate(st.discharge_t_s, st.discharge_kg);
  ASSERT_TRUE(w.ok);
  EXPECT_GT(w.r2, 0.98);
  const double w_b = beverloo_kg_s(kDensity * st.layout.packing_bulk, 6 * kD, kD);
  EXPECT_GT(w.kg_s, 0.7 * w_b);
  EXPECT_LT(w.kg_s, 1.3 * w_b);
  // Energy: the removed grains' energy and dissipation stay in the books
  // (first-order bookkeeping, see Measured: a few per cent of the input).
  const Energies e = se.engine.energies();
  EXPECT_GT(e.removed_J, 0.0);
  EXPECT_LT(std::abs(e.balance_error_J()), 0.05 * e.inserted_J);
}

TEST(Discharge, FlowRateFitTakesTheMiddleOfTheLog) {
  // 1 kg/s from t = 1 s, after a start-up at half the rate, and a stop at 8 kg.
  std::vector<double> t, m;
  for (int i = 0; i <= 100; ++i) {
    const double ti = 0.1 * i;
    t.push_back(ti);
    m.push_back(std::min(8.0, ti < 1 ? 0.5 * ti : 0.5 + (ti - 1)));
  }
  const FlowRate w = steady_flow_rate(t, m);
  ASSERT_TRUE(w.ok);
  EXPECT_NEAR(w.kg_s, 1.0, 1e-12);
  EXPECT_NEAR(w.r2, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(beverloo_kg_s(1000, 0.009, 0.006), 0.0);  // D <= 1.5 d: jammed
}

}  // namespace
}  // namespace silo::dem
