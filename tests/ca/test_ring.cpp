// The ring of base grains: a site's last resort, before a friction limit is
// relaxed, where no split over its own contacts keeps every limit.
#include <gtest/gtest.h>

#include <cmath>

#include "ca_fixtures.hpp"
#include "silo/ca/automaton.hpp"
#include "silo/geometry/shapes.hpp"

using namespace silo;
using namespace silo::ca;

using namespace silo::ca::test;

// Every ring cell lies where its stencil normal points: horizontal offset
// h |n_xy| / |n_z| (= 2 d / sqrt 3) from the site, in the next phase. An
// interior site has all three; a site at the wall only those inside.
TEST(Ring, CellsLieAlongTheStencilsFarCorners) {
  const double d = 0.01;
  const Lattice lat(geometry::make_circle(0.3, 64), options(d, WallMode::smooth));
  int full = 0, partial = 0;
  for (int p = 0; p < 3; ++p) {
    const Phase& ph = lat.phase(p);
    const Phase& below = lat.phase((p + 1) % 3);
    for (std::int32_t c = 0; c < ph.cells; ++c) {
      if (!ph.material[c]) continue;
      const Ring ring = lat.ring_of(p, c);
      (ring.count == 3 ? full : partial) += 1;
      for (int r = 0; r < ring.count; ++r) {
        const Vec3& n = lat.six_normals()[ring.stencil[r]];
        const Vec2 expected = Vec2(n.x(), n.y()) * (lat.h() / -n.z());
        EXPECT_NEAR(expected.norm(), 2.0 * d / std::sqrt(3.0), 1e-12);
        const Vec2 offset = below.position[ring.target[r]] - ph.position[c];
        EXPECT_LT((offset - expected).norm(), 1e-9 * d) << "phase " << p << " cell " << c;
      }
    }
  }
  EXPECT_GT(full, 1000);
  EXPECT_GT(partial, 50);  // sites near the wall
}

// A load tilted toward the gap between two supports beyond what the tripod
// carries even with full Coulomb cones (52 deg it still carries), but within
// the friction cone of the ring's far corner there (54.7 deg from the
// vertical): the site splits onto its ring, exactly, without relaxing a
// limit. One layer, weightless, so that the floor shows the site's split
// alone.
TEST(Ring, CarriesALoadTheTripodCannot) {
  const Lattice lat(geometry::make_circle(0.3, 64), options(0.01, WallMode::grains));
  const std::int32_t centre = centre_cell(lat.phase(0));
  const Vec3 gap = lat.support_normals()[0] + lat.support_normals()[1];
  const Vec2 h = Vec2(gap.x(), gap.y()).normalized();
  const Vec2 site = lat.phase(0).position[centre];
  for (const double tilt_deg : {60.0, 75.0}) {
    for (const Rule rule : {parse_rule("normal"), parse_rule("friction"), parse_rule("random")}) {
      CaParams p;
      p.rule = rule;
      p.layers = 1;
      p.grain_weight_N = 0.0;
      CaRunOptions ro;
      const double t = std::tan(tilt_deg * pi / 180.0);
      const Vec3 point(t * h.x(), t * h.y(), -1.0);
      ro.top_loads = {{centre, point}};
      const CaResult r = run_ca(lat, p, ro);
      const std::string what = "tilt " + std::to_string(tilt_deg) + " rule " + to_string(rule);
      EXPECT_EQ(r.counters.ring_supports, 1) << what;
      EXPECT_EQ(r.counters.relaxed, 0) << what;
      Vec3 sum = Vec3::Zero();
      int on_ring = 0;
      for (const auto& f : r.floor) {
        sum += f.force_N;
        EXPECT_LE(f.force_N.z(), 1e-15) << what;  // every support pushed down on
        if (std::abs((f.position - site).norm() - 2.0 * 0.01 / std::sqrt(3.0)) < 1e-9) ++on_ring;
      }
      EXPECT_GT(on_ring, 0) << what;
      EXPECT_LT((sum - point).norm(), 1e-13) << what;
    }
  }
}

// Beyond every cone of the tripod and the ring (a load 88 deg from the
// vertical, nearly horizontal): the ring cannot help, and the site is
// relaxed as before (counted), never split with a violated limit silently.
TEST(Ring, ALoadBeyondEveryConeIsStillRelaxedAndCounted) {
  const Lattice lat(geometry::make_circle(0.3, 64), options(0.01, WallMode::grains));
  const std::int32_t centre = centre_cell(lat.phase(0));
  const Vec3 gap = lat.support_normals()[0] + lat.support_normals()[1];
  const Vec2 h = Vec2(gap.x(), gap.y()).normalized();
  CaParams p;
  p.rule = parse_rule("friction");
  p.layers = 1;
  p.grain_weight_N = 0.0;
  CaRunOptions ro;
  const double t = std::tan(88.0 * pi / 180.0);
  ro.top_loads = {{centre, Vec3(t * h.x(), t * h.y(), -1.0)}};
  const CaResult r = run_ca(lat, p, ro);
  EXPECT_EQ(r.counters.ring_supports, 0);
  EXPECT_EQ(r.counters.relaxed, 1);
}

// The shipped glass-bead silo (configs/glass_beads_hexagon.ini: a 0.3 m
// hexagon, 6 mm beads, phi = 25 deg, phi_w = 15 deg) with the smooth wall and
// the random rule, to the wall's full height (245 layers): before the ring,
// 11 wall sites with one support left, pushed along the wall, had no split
// within the limits and were relaxed (seed 1). Now every site keeps every
// limit, the ring carrying what the tripod could not, with exact balance.
TEST(Ring, NoRelaxedSiteInTheShippedGlassBeadSilo) {
  LatticeOptions o;
  o.grain_diameter_m = 0.006;
  o.wall = WallMode::smooth;
  o.mu = std::tan(25.0 * pi / 180.0);
  o.mu_w = std::tan(15.0 * pi / 180.0);
  const Lattice lat(geometry::make_hexagon(0.3), o);
  CaParams p;
  p.rule = parse_rule("random");
  p.layers = static_cast<int>(1.2 / lat.h());
  p.grain_weight_N = 1.0;
  CaRunOptions ro;
  ro.seed = 1;
  ro.keep_floor = false;
  const CaResult r = run_ca(lat, p, ro);
  EXPECT_EQ(r.counters.relaxed, 0);
  EXPECT_GT(r.counters.ring_supports, 0);
  EXPECT_LT(std::abs(r.balance_residual()), 1e-12);
}
