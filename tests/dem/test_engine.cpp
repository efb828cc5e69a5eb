// The DEM engine as a whole (STYLE §9): free fall exact under velocity
// Verlet, energy of an undamped bounce, wall contacts on faces, edges and
// corners, a settled column's load balance, and determinism.

#include <gtest/gtest.h>

#include <omp.h>
#include <cstdio>

#include <cmath>
#include <cstring>
#include <string>

#include "dem_fixtures.hpp"
#include "silo/common/error.hpp"
#include "silo/dem/filling.hpp"
#include "silo/dem/walls.hpp"
#include "silo/geometry/shapes.hpp"

namespace silo::dem {
namespace {

using test::kDensity;
using test::kRadius;

TEST(Engine, FreeFallIsExactUnderVelocityVerlet) {
  // Constant force: x_n = x_0 + v_0 t + g t^2 / 2 exactly; only round-off of
  // 10^4 additions remains (relative 1e-12 of the distance fallen).
  EngineSetup s = test::free_space(test::law("hooke", 0.5, 0.5), 0.5, 50);
  s.gravity = Vec3(0, 0, -gravity_m_s2);
  s.dt_s = 1e-5;
  s.domain_min = Vec3(-1, -1, -1);
  s.domain_max = Vec3(1, 1, 1);
  Particles p;
  const Vec3 v0(0.1, -0.05, 0.3);
  p.add(Vec3(0, 0, 0.5), v0, kRadius, kDensity);
  Engine e(s, std::move(p));
  const int n = 10000;
  for (int i = 0; i < n; ++i) e.step();
  const double t = n * s.dt_s;
  const Vec3 expect = Vec3(0, 0, 0.5) + v0 * t + 0.5 * s.gravity * t * t;
  EXPECT_NEAR((e.grains().pos[0] - expect).norm(), 0.0, 1e-12);
  EXPECT_NEAR((e.grains().vel[0] - (v0 + s.gravity * t)).norm(), 0.0, 1e-12);
}

// Energy error in flight after each of `bounces` bounces of a grain dropped
// on the floor (e = 1, mu = 0: a conservative system), relative to the start.
std::vector<double> bounce_energy_errors(double steps_per_contact, int bounces) {
  EngineSetup s = test::free_space(test::law("hooke", 1.0, 0.0), 1.0, steps_per_contact);
  s.walls.floor = true;
  s.gravity = Vec3(0, 0, -gravity_m_s2);
  Particles p;
  p.add(Vec3(0, 0, 0.02), Vec3::Zero(), kRadius, kDensity);
  Engine e(s, std::move(p));
  auto energy = [&] {
    const auto& g = e.grains();
    return 0.5 * g.mass[0] * g.vel[0].squaredNorm() + g.mass[0] * gravity_m_s2 * g.pos[0].z();
  };
  const double e0 = energy();
  std::vector<double> err;
  bool in_contact = false;
  while (int(err.size()) < bounces && e.steps() < 5000000) {
    e.step();
    const bool c = e.grains().pos[0].z() < kRadius;
    if (in_contact && !c) err.push_back((energy() - e0) / e0);
    in_contact = c;
  }
  return err;
}

TEST(Engine, UndampedBounceHasBoundedEnergyError) {
  // Velocity Verlet is symplectic: the energy error of an elastic bounce is
  // O((omega dt)^2) per contact, with a phase-dependent sign, and does not
  // accumulate. Measured over 20 bounces: |error| <= 1.5e-3 at 50 steps per
  // contact, <= 2.4e-5 at 100 (the contact ends at a different phase of the
  // last step). Bounded: every bounce below 2e-3 and 1e-4 respectively.
  const auto e50 = bounce_energy_errors(50, 20);
  const auto e100 = bounce_energy_errors(100, 20);
  ASSERT_EQ(e50.size(), 20u);
  ASSERT_EQ(e100.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_LT(std::abs(e50[i]), 2e-3) << "bounce " << i;
    EXPECT_LT(std::abs(e100[i]), 1e-4) << "bounce " << i;
  }
}

// A grain dropped obliquely, spinning, onto one resting on the floor (Hooke,
// e = 0.5, mu = 0.5: dashpots, sliding and rolling contacts with both the
// grain and the floor) for 0.06 s, every step recorded: the largest
// |balance error| and |channels' error| over the run, relative to the
// inserted energy.
std::pair<double, double> ledger_errors(double steps_per_contact) {
  EngineSetup s = test::free_space(test::law("hooke", 0.5, 0.5), 0.5, steps_per_contact);
  s.walls.floor = true;
  s.gravity = Vec3(0, 0, -gravity_m_s2);
  Particles p;
  p.add(Vec3(0, 0, kRadius), Vec3::Zero(), kRadius, kDensity);
  p.add(Vec3(0.4 * kRadius, 0.1 * kRadius, 4 * kRadius), Vec3(0.2, -0.1, -0.5), kRadius, kDensity);
  p.omega[1] = Vec3(30, -20, 10);
  Engine e(s, std::move(p));
  double balance = 0, channels = 0;
  while (e.time_s() < 0.06) {
    e.step(true);
    const Energies en = e.energies();
    balance = std::max(balance, std::abs(en.balance_error_J()) / en.inserted_J);
    channels = std::max(channels, std::abs(en.channels_error_J()) / en.inserted_J);
  }
  return {balance, channels};
}

TEST(Engine, EnergyLedgerIsSecondOrderInDt) {
  // The total dissipation from the trapezoid work of the forces: the ledger
  // closes to second order (halving dt divides its error by ~4; 3..5 allows
  // the contacts' onsets falling at other phases of a step) and within 1 % of
  // the inserted energy at the default step. The per-channel split (each
  // contact's dashpot and sliding at the mid-step velocity) is first order:
  // halving dt about halves its error.
  const double spc = kDefaultStepsPerContact;
  const auto [b1, c1] = ledger_errors(spc);
  const auto [b2, c2] = ledger_errors(2 * spc);
  EXPECT_LT(b1, 0.01);
  EXPECT_GT(b1 / b2, 3.0);
  EXPECT_LT(b1 / b2, 5.0);
  EXPECT_GT(c1 / c2, 1.5);
  EXPECT_LT(c1 / c2, 2.6);
  RecordProperty("balance_default", std::to_string(b1));
  RecordProperty("channels_default", std::to_string(c1));
  std::printf("ledger error max |balance| %.3g (t_c/%g) %.3g (t_c/%g); channels %.3g %.3g\n", b1, spc, b2,
              2 * spc, c1, c2);
}

TEST(Walls, FaceEdgeAndCornerContacts) {
  // An L-shaped section: (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), reflex at (1,1).
  const auto sec = geometry::SiloSection::from_vertices(
      {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)});
  const Walls w = make_walls(sec, 3.0);
  int reflex = 0;
  for (const auto& f : w.sides) reflex += f.reflex_start ? 1 : 0;
  EXPECT_EQ(reflex, 1);
  auto touching = [&](const Vec3& c, double r) {
    std::vector<WallPoint3> hits;
    for (std::size_t f = 0; f < w.facet_count(); ++f) {
      const WallPoint3 p = w.nearest(f, c);
      if (p.counted && p.distance_m < r) hits.push_back(p);
    }
    return hits;
  };
  // Face: a grain near the wall y = 0, mid-edge, above the floor.
  auto h = touching(Vec3(0.5, 0.1, 1.0), 0.2);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR((h[0].point - Vec3(0.5, 0, 1.0)).norm(), 0, 1e-15);
  EXPECT_NEAR(h[0].distance_m, 0.1, 1e-15);
  // Convex corner (0,0) with the floor: two faces and the floor, no vertex.
  h = touching(Vec3(0.1, 0.15, 0.12), 0.2);
  ASSERT_EQ(h.size(), 3u);
  for (const auto& p : h) EXPECT_TRUE(p.distance_m == 0.1 || p.distance_m == 0.15 || p.distance_m == 0.12);
  // Reflex vertical edge at (1,1): counted once, on the edge, at distance |c - v|.
  h = touching(Vec3(0.9, 0.9, 1.0), 0.2);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR((h[0].point - Vec3(1, 1, 1.0)).norm(), 0, 1e-15);
  EXPECT_NEAR(h[0].distance_m, std::sqrt(0.02), 1e-15);
  // Rim edge: a grain just above the top of the wall x = 2.
  h = touching(Vec3(1.95, 0.5, 3.1), 0.2);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR((h[0].point - Vec3(2, 0.5, 3.0)).norm(), 0, 1e-15);
  // Corner: above the rim at the reflex vertex (1,1,H).
  h = touching(Vec3(0.95, 0.95, 3.05), 0.2);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR((h[0].point - Vec3(1, 1, 3.0)).norm(), 0, 1e-15);
}

// A 2 x 2 square (centred at the origin) over a hopper 1 high down to an
// outlet of 0.5: facets from the edge at z = 0 to the edge scaled by 0.25 at
// z = -1. Every facet's inward normal has a positive z part and points into
// the section; a grain in front of a face touches it at the foot of the
// perpendicular, exactly; at the transition and on the floor edge (convex
// folds) only the faces count.
TEST(Walls, HopperFacetsFacesAndShadowedFolds) {
  geometry::SiloGeometry g{geometry::make_square(2.0), 3.0};
  g.hopper_height_m = 1.0;
  g.hopper_outlet_m = 0.5;
  g.outlet.centre = g.section.centroid();
  const Walls w = make_walls(g);
  ASSERT_EQ(w.hopper.size(), 4u);
  EXPECT_DOUBLE_EQ(w.floor_z_m, -1.0);
  // slope: the wall moves in by 0.75 over a height of 1
  for (const auto& h : w.hopper) {
    // (the outlet scale is outlet / d_c, d_c from the inscribed-circle search: 1e-11)
    EXPECT_NEAR(h.inward_normal.z(), 0.75 / std::hypot(0.75, 1.0), 1e-9);
    const Vec3 mid = 0.25 * (h.bottom[0] + h.bottom[1] + h.top[0] + h.top[1]);
    EXPECT_LT(Vec2(mid.x() + h.inward_normal.x(), mid.y() + h.inward_normal.y()).norm(),
              Vec2(mid.x(), mid.y()).norm());
  }
  auto touching = [&](const Vec3& c, double r) {
    std::vector<std::pair<std::size_t, WallPoint3>> hits;
    for (std::size_t f = 0; f < w.facet_count(); ++f) {
      const WallPoint3 p = w.nearest(f, c);
      if (p.counted && p.distance_m < r) hits.push_back({f, p});
    }
    return hits;
  };
  // In front of the facet under the edge y = -1 (half-way down the hopper,
  // where the wall is at y = -0.625): distance along the normal.
  const Vec3 c(0.0, -0.5, -0.5);
  auto h = touching(c, 0.2);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_TRUE(w.is_hopper(h[0].first));
  const double expected = 0.125 * 1.0 / std::hypot(0.75, 1.0);  // 0.125 horizontally from the slope
  EXPECT_NEAR(h[0].second.distance_m, expected, 1e-9);
  EXPECT_NEAR((c - h[0].second.point).cross(w.outward_normal(h[0].first)).norm(), 0.0, 1e-12);
  // At the transition below the wall x = 1: the vertical face and the hopper
  // face, not the fold between them.
  h = touching(Vec3(0.9, 0.0, 0.02), 0.2);
  ASSERT_EQ(h.size(), 2u);
  // On the floor next to the outlet edge: the floor and the hopper face.
  h = touching(Vec3(0.0, -0.25, -0.9), 0.2);
  ASSERT_EQ(h.size(), 2u);
  bool floor = false;
  for (const auto& [f, p] : h) floor = floor || w.is_floor(f);
  EXPECT_TRUE(floor);
  // A point behind a hopper face (outside the silo) does not touch it.
  h = touching(Vec3(0.0, -0.75, -0.5), 0.2);
  for (const auto& [f, p] : h) EXPECT_FALSE(w.is_hopper(f));
}

DemParams column_params(std::uint64_t grains) {
  DemParams p;
  p.grains = grains;
  p.damping_1_s = 20.0;  // settles a small column quickly; the balance does not depend on it
  p.settle_time_s = 0.05;
  p.max_time_s = 1.5;
  p.average_time_s = 0.0;
  p.output_every = 200;
  p.dt_s = 1e-5;  // t_contact / 26, as in the LIGGGHTS deck: keeps the sanitizer build fast

  return p;
}

TEST(Filling, SettledColumnCarriesItsWeight) {
  // A 4 d x 4 d column of 45 grains (5 lattice layers of 3 x 3): at rest the
  // floor and the walls carry the weight; 1 % allows the residual motion of
  // the settled state (measured 1e-4).
  geometry::SiloGeometry g{geometry::make_square(4 * 2 * kRadius), 0.04};
  const DemParams p = column_params(45);
  SiloEngine se = make_silo_engine(g, 2 * kRadius, kDensity, p);
  const FillResult r = run_filling(se.engine, p, 2 * kRadius, g.section.area_m2(), [](const Progress&) {});
  const double carried = r.sums.floor_N + r.sums.wall_vertical_N_total;
  EXPECT_EQ(r.stop, StopReason::settled);
  EXPECT_NEAR(carried / r.sums.weight_N, 1.0, 0.01);
}

// The same balance with a hopper: 60 grains rained from the lattice into a
// 4 d square over a 2 d deep hopper to a 2 d outlet. The hopper facets carry
// part of the weight through their normal force; floor + walls still carry
// it all (1 %, as above), and no grain ends outside the walls.
TEST(Filling, SettledHopperCarriesItsWeight) {
  const double d = 2 * kRadius;
  geometry::SiloGeometry g{geometry::make_square(4 * d), 0.05};
  g.hopper_height_m = 2 * d;
  g.hopper_outlet_m = 2 * d;
  g.outlet.centre = g.section.centroid();
  const DemParams p = column_params(60);
  SiloEngine se = make_silo_engine(g, d, kDensity, p);
  const FillResult r = run_filling(se.engine, p, d, g.section.area_m2(), [](const Progress&) {});
  EXPECT_EQ(r.stop, StopReason::settled);
  const double carried = r.sums.floor_N + r.sums.wall_vertical_N_total;
  EXPECT_NEAR(carried / r.sums.weight_N, 1.0, 0.01);
  EXPECT_LT(r.sums.floor_N / r.sums.weight_N, 0.9);  // the hopper takes a share
  const auto& gr = se.engine.grains();
  for (std::size_t i = 0; i < gr.size(); ++i) {
    EXPECT_GT(gr.pos[i].z(), -2 * d);
    for (std::size_t f = 0; f < se.engine.setup().walls.facet_count(); ++f) {
      if (se.engine.setup().walls.is_floor(f)) continue;
      const WallPoint3 wp = se.engine.setup().walls.nearest(f, gr.pos[i]);
      // inside: the centre is on the inner side of every facet's plane
      EXPECT_LT((gr.pos[i] - wp.point).dot(se.engine.setup().walls.outward_normal(f)), 1e-9);
    }
  }
}

std::vector<double> state_bytes(const Engine& e) {
  std::vector<double> out;
  const auto& g = e.grains();
  for (std::size_t i = 0; i < g.size(); ++i)
    for (const Vec3* v : {&g.pos[i], &g.vel[i], &g.omega[i]})
      for (int c = 0; c < 3; ++c) out.push_back((*v)[c]);
  return out;
}

std::vector<double> run_column(int threads, double mu_roll = 0.0, bool scalar_pairs = false,
                               const std::string& rolling_model = "cdt") {
  omp_set_num_threads(threads);
  // 150 grains in 6 layers of 5 x 5 with parallel_min = 1, so every loop runs
  // on the OpenMP team: within 1500 steps the lattice's random velocities
  // close grain-grain contacts (and the lists are rebuilt).
  geometry::SiloGeometry g{geometry::make_square(6 * 2 * kRadius), 0.045};
  DemParams p = column_params(150);
  p.rolling_friction = mu_roll;
  p.rolling_model = rolling_model;
  SiloEngine built = make_silo_engine(g, 2 * kRadius, kDensity, p);
  EngineSetup s = built.engine.setup();
  s.parallel_min = 1;
  s.scalar_pairs = scalar_pairs;
  SiloEngine se{Engine(s, built.engine.grains()), built.t_contact_s, built.dt_s, std::nullopt};
  for (int k = 0; k < 1500; ++k) se.engine.step(k % 500 == 0);
  se.engine.step(true);
  std::uint32_t contacts = 0;
  for (auto c : se.engine.record().contacts) contacts += c;
  EXPECT_GT(contacts, 4u);
  EXPECT_GT(se.engine.lists().builds, 1u);
  return state_bytes(se.engine);
}

TEST(Engine, DeterministicRunToRunAndAcrossThreadCounts) {
  // The per-grain gather sums every grain's contacts in list order, so the
  // state is bit-identical for any thread count (memcmp, no tolerance).
  const auto a = run_column(1);
  const auto b = run_column(1);
  const auto c = run_column(2);
  const auto d = run_column(3);  // more threads than this machine's two cores
  ASSERT_EQ(a.size(), c.size());
  ASSERT_EQ(a.size(), d.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.data(), d.data(), a.size() * sizeof(double)), 0);
  // The 2-lane Hooke pair pass (steps without recording or rolling) gives
  // the scalar pass's bits.
  const auto s1 = run_column(1, 0.0, true);
  EXPECT_EQ(std::memcmp(a.data(), s1.data(), a.size() * sizeof(double)), 0);
  // Rolling resistance adds a torque per pair, left for the partner in the
  // entry like the tangential one: still bit-identical, and it does act.
  const auto r1 = run_column(1, 0.2);
  const auto r2 = run_column(2, 0.2);
  const auto r3 = run_column(3, 0.2);
  EXPECT_EQ(std::memcmp(r1.data(), r2.data(), r1.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(r1.data(), r3.data(), r1.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(r1.data(), a.data(), a.size() * sizeof(double)), 0);
  // The rolling spring's torque is history kept per entry (and carried over
  // the rebuilds): bit-identical too, and not the constant torque's bits.
  const auto s_1 = run_column(1, 0.2, false, "epsd");
  const auto s_2 = run_column(2, 0.2, false, "epsd");
  const auto s_3 = run_column(3, 0.2, false, "epsd");
  EXPECT_EQ(std::memcmp(s_1.data(), s_2.data(), s_1.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(s_1.data(), s_3.data(), s_1.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(s_1.data(), r1.data(), r1.size() * sizeof(double)), 0);
}

// Two grains stacked on the floor, both nudged sideways slowly enough to stick:
// the tangential springs (grain-floor and grain-grain) carry the motion.
Engine sticking_stack() {
  EngineSetup s = test::free_space(test::law("hooke", 0.5, 0.5), 0.5, 50);
  s.walls.floor = true;
  s.gravity = Vec3(0, 0, -gravity_m_s2);
  Particles p;
  p.add(Vec3(0, 0, kRadius), Vec3(1e-3, 0, 0), kRadius, kDensity);
  p.add(Vec3(1e-4, 0, 3 * kRadius), Vec3(-2e-3, 1e-3, 0), kRadius, kDensity);
  return Engine(s, std::move(p));
}

TEST(Engine, TangentialHistorySurvivesNeighbourRebuilds) {
  // Rebuilding the lists every step (and re-sorting the grains) must carry
  // every spring over, keyed by (lower id, higher id) and (id, facet): the
  // trajectory equals the one without rebuilds to round-off (1e-15 m: the
  // pair may be evaluated in the other orientation after a re-sort).
  Engine a = sticking_stack();
  Engine b = sticking_stack();
  for (int s = 0; s < 400; ++s) {
    a.step();
    b.invalidate();
    b.step();
  }
  EXPECT_GT(b.lists().builds, 400u);
  double moved = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t ia = a.grains().id[0] == i ? 0 : 1, ib = b.grains().id[0] == i ? 0 : 1;
    EXPECT_NEAR((a.grains().pos[ia] - b.grains().pos[ib]).norm(), 0.0, 1e-15);
    EXPECT_NEAR((a.grains().vel[ia] - b.grains().vel[ib]).norm(), 0.0, 1e-12);
    moved = std::max(moved, a.lists().wall_xi.empty() ? 0.0 : a.lists().wall_xi[0].norm());
  }
  EXPECT_GT(moved, 0.0);  // the springs were stretched: the comparison tested them
}

TEST(Params, TimeStepAboveTheSafeFractionIsRefused) {
  DemParams p;
  p.dt_s = 2e-4;
  try {
    resolve_time_step(p, 2.575e-4);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "dem.dt = 0.0002 s exceeds t_contact/15 = 1.72e-05 s (t_contact = 0.000258 s)");
  }
  p.dt_s.reset();
  EXPECT_DOUBLE_EQ(resolve_time_step(p, 2.5e-4), 2.5e-4 / kDefaultStepsPerContact);
  EXPECT_DOUBLE_EQ(resolve_time_step(p, 2.5e-4), 1e-5);  // t_c / 25
}

}  // namespace
}  // namespace silo::dem
