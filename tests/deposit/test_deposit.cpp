// Sequential deposition: the geometry of every rest, the packing and the
// band profile (issue 4, "Validation"); the forces are in test_deposit_forces.cpp.

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "deposited.hpp"
#include "silo/deposit/analysis.hpp"
#include "silo/deposit/depositor.hpp"
#include "silo/deposit/forces.hpp"
#include "silo/geometry/shapes.hpp"

using namespace silo;
using namespace silo::deposit;
using namespace silo::deposit::test;

namespace {

// Contact point (sphere: its centre; plane: the foot point) used for the
// support triangle of grain i.
Vec3 support_point(const Deposited& r, std::size_t i, std::int32_t s) {
  if (s >= 0) return r.pk.centre(static_cast<std::size_t>(s));
  return r.pk.centre(i) + r.pk.r[i] * contact_normal(r.pk, r.section, i, s);
}

void expect_valid_rests(const Deposited& r) {
  const double tol = 1e-9 * kD;  // issue 4: contacts and overlaps exact to 1e-9 d
  int floor_grains = 0;
  for (std::size_t i = 0; i < r.pk.size(); ++i) {
    if (!r.pk.is_grain(i)) continue;
    const auto& sup = r.pk.support[i];
    if (r.pk.n_support[i] == 1) {  // resting on the floor alone
      ASSERT_EQ(sup[0], kFloor);
      EXPECT_NEAR(r.pk.z[i], r.pk.r[i], tol);
      ++floor_grains;
      continue;
    }
    ASSERT_EQ(r.pk.n_support[i], 3) << "grain " << i;
    Vec2 q[3];
    for (std::size_t j = 0; j < 3; ++j) {
      const std::int32_t s = sup[j];
      ASSERT_NE(s, kFloor);
      if (s >= 0) {
        const auto k = static_cast<std::size_t>(s);
        EXPECT_LT(k, i) << "a support must be older";
        EXPECT_NEAR((r.pk.centre(k) - r.pk.centre(i)).norm(), r.pk.r[i] + r.pk.r[k], tol) << "grain " << i;
      } else {
        EXPECT_NEAR(r.section.distance_to_wall_m(Vec2(r.pk.x[i], r.pk.y[i])), r.pk.r[i], tol);
      }
      const Vec3 c = support_point(r, i, s);
      q[j] = Vec2(c.x(), c.y());
    }
    // Projection inside the support triangle: barycentric coordinates >= 0
    // (1e-9: round-off of the rest criterion, which accepts c_j >= -1e-12).
    const Vec2 p(r.pk.x[i], r.pk.y[i]);
    auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
    const double area = cross(q[1] - q[0], q[2] - q[0]);
    ASSERT_GT(std::abs(area), 0.0);
    const double b0 = cross(q[1] - p, q[2] - p) / area, b1 = cross(q[2] - p, q[0] - p) / area;
    EXPECT_GE(b0, -1e-9) << "grain " << i;
    EXPECT_GE(b1, -1e-9) << "grain " << i;
    EXPECT_GE(1.0 - b0 - b1, -1e-9) << "grain " << i;
  }
  EXPECT_GT(floor_grains, 0);
}

void expect_no_overlap(const Deposited& r) {
  const double tol = 1e-9 * kD;  // issue 4
  const std::size_t n = r.pk.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!r.pk.is_grain(i)) continue;
    EXPECT_GE(r.pk.z[i], r.pk.r[i] - tol);
    EXPECT_TRUE(r.section.contains(Vec2(r.pk.x[i], r.pk.y[i])));
    for (std::size_t k = 0; k < n; ++k) {
      if (k == i || (k < i && r.pk.is_grain(k))) continue;  // each grain pair once, grain-wall always
      const double d = (r.pk.centre(i) - r.pk.centre(k)).norm();
      ASSERT_GE(d, r.pk.r[i] + r.pk.r[k] - tol) << "grains " << i << " and " << k;
    }
  }
}

}  // namespace

TEST(Deposit, EveryGrainRestsOnThreeSupportsWallSpheres) {
  const Deposited r = run(geometry::make_square(20 * kD), poly(3000, WallModel::spheres), 7);
  EXPECT_EQ(r.stats.failed(), 0);
  expect_valid_rests(r);
  expect_no_overlap(r);
}

TEST(Deposit, EveryGrainRestsOnThreeSupportsWallPlanes) {
  const Deposited r = run(geometry::make_hexagon(24 * kD), poly(3000, WallModel::planes), 8);
  EXPECT_EQ(r.stats.failed(), 0);
  expect_valid_rests(r);
  expect_no_overlap(r);
  for (std::size_t i = 0; i < r.pk.size(); ++i)
    EXPECT_GE(r.section.distance_to_wall_m(Vec2(r.pk.x[i], r.pk.y[i])), r.pk.r[i] - 1e-9 * kD);
}

TEST(Deposit, GrainDroppedOnAnApexRollsOff) {
  const auto sec = geometry::make_square(20 * kD);
  DepositParams p = poly(2, WallModel::spheres);
  p.r_min_m = p.r_max_m = 0.5 * kD;
  Depositor dep(sec, p, 3);
  const Vec2 c = sec.centroid();
  ASSERT_TRUE(dep.drop(c, 0.5 * kD));
  const auto i = dep.drop(c, 0.5 * kD);  // exactly over the first grain's apex
  ASSERT_TRUE(i);
  const auto& pk = dep.packing();
  EXPECT_EQ(dep.stats().disturbances, 1);
  EXPECT_NEAR(pk.z[*i], 0.5 * kD, 1e-12 * kD);  // rolled down to the floor beside it (round-off)
  EXPECT_NEAR(Vec2(pk.x[*i] - c.x(), pk.y[*i] - c.y()).norm(), kD, 1e-9 * kD);
}

TEST(Deposit, SameSeedSameBytesOtherSeedOtherPacking) {
  const Deposited a = run(geometry::make_square(12 * kD), poly(800, WallModel::spheres), 5);
  const Deposited b = run(geometry::make_square(12 * kD), poly(800, WallModel::spheres), 5);
  const Deposited c = run(geometry::make_square(12 * kD), poly(800, WallModel::spheres), 6);
  EXPECT_EQ(a.pk.x, b.pk.x);
  EXPECT_EQ(a.pk.z, b.pk.z);
  EXPECT_EQ(a.pk.r, b.pk.r);
  EXPECT_NE(a.pk.x, c.pk.x);
}

TEST(DepositBulk, MonodisperseWideBoxPackingAndCoordination) {
  DepositParams p = poly(8000, WallModel::spheres);
  p.r_min_m = p.r_max_m = 0.5 * kD;
  const Deposited r = run(geometry::make_square(20 * kD), p, 21);
  EXPECT_EQ(r.stats.failed(), 0);
  const ForceResult f = back_propagate(r.pk, r.section, force_params(false));
  const BulkStats b = bulk_stats(r.pk, f, r.section, 3.0 * kD);  // 3 d from walls, floor and surface
  std::printf("[ measured ] bulk packing fraction %.4f, coordination %.3f over %lld grains\n",
              b.packing_fraction, b.coordination, static_cast<long long>(b.grains));
  // Visscher & Bolsterli (1972) and later drop-and-roll work: ~0.58-0.60;
  // the band is wide enough for the statistics of ~3000 bulk grains and the
  // small differences between rolling rules.
  EXPECT_GT(b.packing_fraction, 0.55);
  EXPECT_LT(b.packing_fraction, 0.62);
  // 3 supports + 3 carried per grain on average in the bulk (each support
  // relation counted at both ends); 0.3 for the grains near the region's edges.
  EXPECT_NEAR(b.coordination, 6.0, 0.3);
  EXPECT_GT(b.grains, 2000);
}

TEST(DepositBulk, ProfileBandsAndBalance) {
  const Deposited r = run(geometry::make_square(16 * kD), poly(4000, WallModel::spheres), 4);
  const ForceParams fp = force_params(false);
  const ForceResult f = back_propagate(r.pk, r.section, fp);
  const double z_s = equivalent_surface_m(r.pk, r.section, 0.58);
  const LayerProfile prof = band_profile(r.pk, f, r.section, kD, z_s, fp.density_kg_m3, fp.gravity_m_s2);
  ASSERT_EQ(prof.rows.size(), static_cast<std::size_t>(std::ceil(z_s / kD)));
  const auto& phi = prof.extra_columns.at("packing_fraction");
  const auto& coord = prof.extra_columns.at("coordination");
  // Mid-depth bands: a loose random packing (0.45..0.65 per band of one
  // diameter, walls included) and about six contacts per grain.
  const std::size_t mid = prof.rows.size() / 2;
  EXPECT_GT(phi[mid], 0.45);
  EXPECT_LT(phi[mid], 0.65);
  EXPECT_NEAR(coord[mid], 6.0, 1.0);
  // The solid in all bands is the grain volume below the equivalent surface
  // (exact sphere-slab volumes; the top band ends at z_s, issue 16: the caps
  // above it are no band's): 1e-12 relative round-off.
  double above = 0.0;
  for (std::size_t i = 0; i < r.pk.size(); ++i) {
    if (!r.pk.is_grain(i)) continue;
    const double rad = r.pk.r[i], h = std::clamp(r.pk.z[i] + rad - z_s, 0.0, 2.0 * rad);
    above += pi * h * h * (3.0 * rad - h) / 3.0;
  }
  EXPECT_GT(above, 0.0);
  for (double p : phi) EXPECT_LE(p, 0.75);
  double solid = 0.0;
  for (std::size_t k = 0; k < prof.rows.size(); ++k) {
    const double top = k == 0 ? z_s : z_s - static_cast<double>(k) * kD;
    const double thick = top - std::max(0.0, z_s - static_cast<double>(k + 1) * kD);
    solid += phi[k] * r.section.area_m2() * thick;
  }
  EXPECT_LT(std::abs(solid + above - grain_volume_m3(r.pk)), 1e-12 * grain_volume_m3(r.pk));
  // p_v just below the surface is the weight above it (no wall load yet) and
  // positive; the global balance is exact.
  EXPECT_GT(prof.rows.front().p_v_Pa, 0.0);
  EXPECT_NEAR(f.wall_vertical_N + f.floor_N, f.weight_N, 1e-10 * f.weight_N);
}
