// Rain and point insertion: grains enter at the given rate, never overlapping
// anything, reproducibly from the seed, with their energy booked; set-ups the
// region cannot take are refused naming the key.

#include <gtest/gtest.h>

#include <cmath>

#include "dem_fixtures.hpp"
#include "silo/common/error.hpp"
#include "silo/dem/filling.hpp"
#include "silo/geometry/shapes.hpp"

namespace silo::dem {
namespace {

using test::kDensity;
using test::kRadius;

DemParams rain_params(const std::string& mode, double rate) {
  DemParams p;
  p.insert = mode;
  p.grains = 120;
  p.rate_grains_s = rate;
  p.insert_speed_m_s = 0.5;
  p.dt_s = 1e-5;
  return p;
}

const geometry::SiloGeometry kBox{geometry::make_square(0.06), 0.1};

// Smallest gap between two grain surfaces (m); negative = overlap.
double min_gap(const Particles& p) {
  double g = 1.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      g = std::min(g, (p.pos[i] - p.pos[j]).norm() - p.radius[i] - p.radius[j]);
  return g;
}

TEST(Insertion, RainComesAtItsRateWithoutOverlaps) {
  // 1000 grains/s for 0.1 s: 100 grains. Right after every batch no pair
  // overlaps (the check runs before the step moves anything), the count is
  // round(R t), and the booked energy grows by exactly the new grains'
  // kinetic + potential energy.
  const DemParams p = rain_params("rain", 1000);
  SiloEngine se = make_silo_engine(kBox, 2 * kRadius, kDensity, p);
  ASSERT_TRUE(se.inserter);
  const Inserter& ins = *se.inserter;
  InsertState st = ins.start(1);
  Engine& e = se.engine;
  int batches = 0;
  while (e.time_s() < 0.1) {
    const std::size_t before = e.grains().size();
    const double booked = e.energies().inserted_J;
    ins.before_step(e, st);
    if (e.grains().size() != before) {
      ++batches;
      EXPECT_GE(min_gap(e.grains()), 0.0) << "t = " << e.time_s();
      EXPECT_EQ(st.inserted, std::llround(1000 * e.time_s()));
      const Particles& g = e.grains();
      double added = 0.0;
      for (std::size_t i = before; i < g.size(); ++i) {
        EXPECT_EQ(g.vel[i], Vec3(0, 0, -0.5));
        added += 0.5 * g.mass[i] * g.vel[i].squaredNorm() + g.mass[i] * gravity_m_s2 * g.pos[i].z();
      }
      EXPECT_NEAR(e.energies().inserted_J - booked, added, 1e-15);
    }
    e.step();
  }
  EXPECT_GT(batches, 5);
  EXPECT_EQ(st.deferred, 0u);
  EXPECT_EQ(e.grains().size(), st.inserted);
  EXPECT_NEAR(double(st.inserted), 100.0, 1000 * double(ins.batch_steps()) * 1e-5);  // within one batch
}

TEST(Insertion, PointInletKeepsToItsDiscAndTheSeedFixesTheDraws) {
  DemParams p = rain_params("point", 200);
  p.fill_x_m = 0.01;
  p.fill_y_m = -0.005;
  p.inlet_diameter_m = 0.02;
  auto run = [&](std::uint64_t seed) {
    SiloEngine se = make_silo_engine(kBox, 2 * kRadius, kDensity, p);
    InsertState st = se.inserter->start(seed);
    while (se.engine.time_s() < 0.1) {
      se.inserter->before_step(se.engine, st);
      se.engine.step();
    }
    return se.engine.grains();
  };
  const Particles a = run(1), b = run(1), c = run(2);
  ASSERT_EQ(a.size(), 20u);  // 200 grains/s for 0.1 s
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.pos[i], b.pos[i]);
  EXPECT_NE(a.pos[0], c.pos[0]);
  // Every grain enters within the inlet disc. The grains in the slab are
  // those of the latest batch (the earlier ones have fallen out of it by
  // design), all with the same velocity, so they have not collided yet.
  SiloEngine se = make_silo_engine(kBox, 2 * kRadius, kDensity, p);
  InsertState st = se.inserter->start(1);
  int checked = 0;
  for (int k = 0; k < 3000; ++k) {
    se.inserter->before_step(se.engine, st);
    se.engine.step();
    const Particles& g = se.engine.grains();
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g.pos[i].z() > 0.1 - kRadius - se.inserter->slab_m()) {
        EXPECT_LE(std::hypot(g.pos[i].x() - 0.01, g.pos[i].y() + 0.005), 0.01 + 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Insertion, SetUpsTheRegionCannotTakeAreRefused) {
  auto message = [](const DemParams& p) {
    try {
      make_silo_engine(kBox, 2 * kRadius, kDensity, p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  DemParams p = rain_params("point", 1e5);
  EXPECT_NE(message(p).find("dem.rate = 1e+05 grains/s: more than the inlet"), std::string::npos)
      << message(p);
  p = rain_params("point", 100);
  p.fill_x_m = 0.2;
  p.fill_y_m = 0.0;
  EXPECT_NE(message(p).find("dem.fill_x = 0.2, dem.fill_y = 0: the inlet centre must lie inside"),
            std::string::npos)
      << message(p);
  p = rain_params("rain", 100);
  p.mass_rate_kg_s = 0.1;
  EXPECT_NE(message(p).find("give one of dem.rate (grains/s) or dem.mass_rate (kg/s)"), std::string::npos);
  p = rain_params("rain", 100);
  p.insert_height_m = 0.01;
  EXPECT_NE(message(p).find("dem.insert_height = 0.01 m: must be in"), std::string::npos) << message(p);
}

}  // namespace
}  // namespace silo::dem
