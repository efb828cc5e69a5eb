// Back-propagated static forces of a deposited packing (issue 4, DESIGN §5):
// equilibrium of every grain, the frictionless split's sign for the weight,
// the contact laws of the friction rule (the CA's split with the no-lift
// condition), and what that condition does to the backward sweep.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "deposited.hpp"
#include "silo/ca/split_rules.hpp"
#include "silo/deposit/forces.hpp"
#include "silo/deposit/split.hpp"
#include "silo/geometry/shapes.hpp"

using namespace silo;
using namespace silo::deposit;
using namespace silo::deposit::test;

namespace {

struct GrainContacts {
  Triple n;
  std::array<double, 3> mu{};
};

GrainContacts contacts_of(const Deposited& r, std::size_t i, const ForceParams& fp) {
  GrainContacts c;
  for (std::size_t j = 0; j < 3; ++j) {
    const std::int32_t s = r.pk.support[i][j];
    c.n[j] = contact_normal(r.pk, r.section, i, s);
    c.mu[j] = s >= 0 && r.pk.is_grain(static_cast<std::size_t>(s)) ? fp.mu : fp.mu_w;
  }
  return c;
}

double weight_of(const Deposited& r, std::size_t i, const ForceParams& fp) {
  return fp.density_kg_m3 * 4.0 / 3.0 * pi * std::pow(r.pk.r[i], 3) * fp.gravity_m_s2;
}

// Equilibrium of every grain from the stored contact forces alone:
// own weight + forces of the grains resting on it = sum of its contact forces.
void expect_equilibrium(const Deposited& r, const ForceResult& f, const ForceParams& fp) {
  const std::size_t n = r.pk.size();
  std::vector<Vec3> from_above(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i)
    if (r.pk.is_grain(i) && r.pk.n_support[i] == 3)
      for (std::size_t j = 0; j < 3; ++j)
        if (r.pk.support[i][j] >= 0)
          from_above[static_cast<std::size_t>(r.pk.support[i][j])] += f.contact[i][j];
  for (std::size_t i = 0; i < n; ++i) {
    if (!r.pk.is_grain(i)) continue;
    const Vec3 load = from_above[i] + Vec3(0, 0, -weight_of(r, i, fp));
    const Vec3 out = f.contact[i][0] + f.contact[i][1] + f.contact[i][2];
    // 1e-12 of the load: the 3x3 solve is exact up to a few ulps times the condition number
    EXPECT_LE((load - out).norm(), 1e-12 * load.norm()) << "grain " << i;
  }
  // global balance: weight = wall vertical + floor, to round-off of the sums
  EXPECT_LE(std::abs(f.balance_residual()), 1e-10);
}

// The friction rule on a deposited packing (forces.hpp): every grain that
// the rule splits satisfies the contact laws of DESIGN §4 and the no-lift
// condition; the others (counted) got the proportional split. The vertical
// load through any grain is at most the total weight.
void expect_friction_invariants(const Deposited& r, const char* name) {
  const ForceParams fp = force_params(true);
  const ForceResult f = back_propagate(r.pk, r.section, fp);
  expect_equilibrium(r, f, fp);
  std::int64_t infeasible = 0, grains = 0;
  for (std::size_t i = 0; i < r.pk.size(); ++i) {
    if (!r.pk.is_grain(i)) continue;
    ++grains;
    // no-lift: all vertical components point down, so |F_z| is a share of the total weight
    EXPECT_LE(-f.load[i].z(), f.weight_N * (1.0 + 1e-12)) << "grain " << i;
    if (r.pk.n_support[i] != 3) continue;
    const Vec3 F = f.load[i];
    const GrainContacts c = contacts_of(r, i, fp);
    const auto& fc = f.contact[i];
    const double tol = 1e-12 * F.norm();  // round-off of the 3x3 solves
    const auto rule = split_friction(F, c.n, c.mu);
    EXPECT_EQ(f.infeasible_at[i], rule ? 0 : 1) << "grain " << i;
    if (!rule) {
      ++infeasible;
      const Triple q = split_proportional(F, c.n);
      for (std::size_t j = 0; j < 3; ++j) {
        EXPECT_EQ(fc[j], q[j]) << "grain " << i;
        EXPECT_LE(fc[j].z(), 0.0) << "grain " << i;  // parallel to a downward load
      }
      continue;
    }
    ca::ContactSet plain;  // the true contacts, tau in [-mu, mu], for the CA's residuals
    ca::SplitResult s;
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_EQ(fc[j], (*rule)[j]) << "grain " << i;
      plain.add(c.n[j], c.mu[j]);
      s.f[j] = fc[j];
      EXPECT_LE(fc[j].z(), tol) << "grain " << i << " lifts support " << j;
      const Vec3 tangential = fc[j] - fc[j].dot(c.n[j]) * c.n[j];
      EXPECT_LE(tangential.cross(plain.t[static_cast<int>(j)]).norm(), tol)  // vertical plane
          << "grain " << i;
    }
    const ca::SplitCheck chk = ca::check_split(F, plain, s);
    EXPECT_LE(chk.equilibrium, 1e-12) << "grain " << i;
    EXPECT_LE(chk.tension, 1e-12) << "grain " << i;
    EXPECT_LE(chk.friction, 1e-12) << "grain " << i;
  }
  EXPECT_EQ(infeasible, f.infeasible);
  EXPECT_EQ(f.lifting, 0);
  // Not a theorem (horizontal parts are not bounded by the vertical load), a
  // guard against amplification chains: without the no-lift condition single
  // contacts exceed the whole weight (NoLiftConditionBoundsTheSweep).
  EXPECT_LT(f.max_contact_N, f.weight_N);
  std::printf(
      "[ measured ] %s: %lld of %lld grains infeasible (proportional); their contacts: %lld tensile, %lld "
      "over the friction limit; wall %.3f, floor %.3f of the weight; max contact %.3g W\n",
      name, static_cast<long long>(f.infeasible), static_cast<long long>(grains),
      static_cast<long long>(f.tensile), static_cast<long long>(f.over_friction),
      f.wall_vertical_N / f.weight_N, f.floor_N / f.weight_N, f.max_contact_N / f.weight_N);
}

}  // namespace

TEST(DepositForces, FrictionlessExactAndNonNegativeForTheWeight) {
  const Deposited r = run(geometry::make_square(20 * kD), poly(3000, WallModel::spheres), 11);
  const ForceParams fp = force_params(false);
  const ForceResult f = back_propagate(r.pk, r.section, fp);
  expect_equilibrium(r, f, fp);
  // The weight alone decomposes with c_j >= 0 on every stable rest (the
  // criterion of the rest, accepted at c_j >= -1e-12).
  for (std::size_t i = 0; i < r.pk.size(); ++i) {
    if (!r.pk.is_grain(i) || r.pk.n_support[i] != 3) continue;
    const auto c = split_normal(Vec3(0, 0, -1), contacts_of(r, i, fp).n);
    ASSERT_TRUE(c);
    for (double cj : *c) EXPECT_GE(cj, -1e-12) << "grain " << i;
  }
  EXPECT_EQ(f.singular, 0);
  std::printf(
      "[ measured ] frictionless: %lld of %lld grains, %lld of %lld contacts tensile, %lld lifting under the "
      "full load; max contact %.3g W\n",
      static_cast<long long>(f.infeasible), static_cast<long long>(r.stats.placed),
      static_cast<long long>(f.tensile), static_cast<long long>(f.contacts),
      static_cast<long long>(f.lifting), f.max_contact_N / f.weight_N);
}

TEST(DepositForces, FrictionRuleInvariantsWallSpheres) {
  // ~30 d deep: below ~10 d a third of the loads lie outside the no-lift cone
  expect_friction_invariants(run(geometry::make_square(20 * kD), poly(12000, WallModel::spheres), 11),
                             "square, wall spheres");
}

TEST(DepositForces, FrictionRuleInvariantsWallPlanes) {
  expect_friction_invariants(run(geometry::make_hexagon(24 * kD), poly(3000, WallModel::planes), 12),
                             "hexagon, wall planes");
}

// Why the no-lift condition: the same packing, ~50 d deep, with the CA's
// friction rule on the plain contact sets (friction in both senses
// everywhere) and frictionless. Forces of opposite vertical sense let
// horizontal parts grow from grain to grain; with the condition the
// vertical load through a grain is bounded by the weight.
TEST(DepositForces, NoLiftConditionBoundsTheSweep) {
  const Deposited r = run(geometry::make_square(20 * kD), poly(20000, WallModel::spheres), 13);
  ForceParams fp = force_params(true);
  const ForceResult with = back_propagate(r.pk, r.section, fp);
  fp.no_lift = false;
  const ForceResult without = back_propagate(r.pk, r.section, fp);
  const ForceResult frictionless = back_propagate(r.pk, r.section, force_params(false));
  std::printf(
      "[ measured ] max contact / weight: no-lift %.3g, plain CA contact sets %.3g (%lld lifting contacts), "
      "frictionless %.3g (%lld lifting)\n",
      with.max_contact_N / with.weight_N, without.max_contact_N / without.weight_N,
      static_cast<long long>(without.lifting), frictionless.max_contact_N / frictionless.weight_N,
      static_cast<long long>(frictionless.lifting));
  EXPECT_EQ(with.lifting, 0);
  EXPECT_LT(with.max_contact_N, with.weight_N);
  EXPECT_GT(without.lifting, 0);
  EXPECT_GT(without.max_contact_N, without.weight_N);
  EXPECT_GT(frictionless.max_contact_N, frictionless.weight_N);
}

namespace {

// Three supports 120 deg apart at acos(sqrt(2/3)) = 35.26 deg from the
// downward vertical (the FCC hollow of the CA).
Triple tripod() {
  Triple n;
  const double a = std::acos(std::sqrt(2.0 / 3.0));
  for (std::size_t j = 0; j < 3; ++j) {
    const double az = 2.0 * pi * static_cast<double>(j) / 3.0;
    n[j] = Vec3(std::sin(a) * std::cos(az), std::sin(a) * std::sin(az), -std::cos(a));
  }
  return n;
}

ca::SplitCheck check(const Vec3& F, const Triple& n, const std::array<double, 3>& mu, const Triple& f) {
  ca::ContactSet c;
  ca::SplitResult s;
  for (std::size_t j = 0; j < 3; ++j) {
    c.add(n[j], mu[j]);
    s.f[j] = f[j];
  }
  return ca::check_split(F, c, s);
}

}  // namespace

TEST(DepositSplit, TripodIsTheCaRuleExactly) {
  // Every normal 35 deg below the horizontal: both friction senses press
  // down (mu <= cot 35.26 deg = 1.41), so the no-lift set is the CA's own.
  const Triple n = tripod();
  const Vec3 F(0.3, -0.1, -1.0);
  const std::array<double, 3> mu{0.5, 0.5, 0.3};
  const auto f = split_friction(F, n, mu);
  ASSERT_TRUE(f);
  ca::ContactSet c;
  for (std::size_t j = 0; j < 3; ++j) c.add(n[j], mu[j]);
  const ca::SplitResult ref = ca::split_friction(F, c);
  ASSERT_TRUE(ref.ok);
  int at_angle = 0;
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ((*f)[j], ref.f[static_cast<int>(j)]);
    const double fn = (*f)[j].dot(n[j]), ft = ((*f)[j] - fn * n[j]).norm();
    if (std::abs(ft - mu[j] * fn) < 1e-12) ++at_angle;
  }
  EXPECT_GE(at_angle, 1);  // the seed's rule: one contact at the full friction angle
  const ca::SplitCheck chk = check(F, n, mu, *f);
  EXPECT_LE(chk.equilibrium, 1e-14);
  EXPECT_LE(chk.tension, 1e-14);
  EXPECT_LE(chk.friction, 1e-14);
}

TEST(DepositSplit, WallPlaneIsTheCaSmoothWall) {
  // Two grain supports and a wall plane (horizontal normal +x): friction on
  // the wall acts downward only, tau in [-mu_w, 0], as ContactSet::add_wall.
  const double a = deg_to_rad(40.0);
  const Triple n{Vec3(1, 0, 0), Vec3(-std::sin(a) * 0.5, std::sin(a) * std::sqrt(0.75), -std::cos(a)),
                 Vec3(-std::sin(a) * 0.5, -std::sin(a) * std::sqrt(0.75), -std::cos(a))};
  const std::array<double, 3> mu{0.36, 0.58, 0.58};
  for (const Vec3& F : {Vec3(0.0, 0.0, -1.0), Vec3(0.4, 0.1, -1.0), Vec3(-0.2, 0.0, -1.0)}) {
    ca::ContactSet c;
    c.add_wall(n[0], mu[0]);
    c.add(n[1], mu[1]);
    c.add(n[2], mu[2]);
    const ca::SplitResult ref = ca::split_friction(F, c);
    const auto f = split_friction(F, n, mu);
    ASSERT_EQ(f.has_value(), ref.ok);
    if (!f) continue;
    for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ((*f)[j], ref.f[static_cast<int>(j)]);
    EXPECT_LE((*f)[0].z(), 0.0);  // the grain pushes the wall down, never up
  }
}

TEST(DepositSplit, SupportAboveTheEquatorIsPressedDownOrLeftOut) {
  // A grain wedged under an overhang: two supports 20 deg from the downward
  // vertical, one whose normal is `up` degrees above the horizontal. Within
  // phi = 30 deg friction turns that force down (or horizontal); beyond phi
  // it cannot be pressed down and carries nothing (the two others, leaning
  // up to 10 deg inward with friction, carry the weight alone).
  const double a = deg_to_rad(20.0);
  const std::array<double, 3> mu{0.577, 0.577, 0.577};
  const Vec3 F(0.0, 0.0, -1.0);
  for (double up : {10.0, 25.0, 40.0}) {
    const double u = deg_to_rad(up);
    const Triple n{Vec3(std::cos(u), 0, std::sin(u)),
                   Vec3(-std::sin(a) * 0.5, std::sin(a) * std::sqrt(0.75), -std::cos(a)),
                   Vec3(-std::sin(a) * 0.5, -std::sin(a) * std::sqrt(0.75), -std::cos(a))};
    const auto f = split_friction(F, n, mu);
    ASSERT_TRUE(f) << up;
    const ca::SplitCheck chk = check(F, n, mu, *f);
    EXPECT_LE(chk.equilibrium, 1e-14) << up;
    EXPECT_LE(chk.tension, 1e-14) << up;
    EXPECT_LE(chk.friction, 1e-14) << up;
    for (const Vec3& fj : *f) EXPECT_LE(fj.z(), 1e-15) << up;
    if (up > 30.0) {
      EXPECT_EQ((*f)[0], Vec3::Zero()) << up;
    }
  }
  // The frictionless split of the weight lifts that support (c_0 n_0,z > 0 with c_0 > 0).
  const Triple n{Vec3(std::cos(0.2), 0, std::sin(0.2)),
                 Vec3(-std::sin(a) * 0.5, std::sin(a) * std::sqrt(0.75), -std::cos(a)),
                 Vec3(-std::sin(a) * 0.5, -std::sin(a) * std::sqrt(0.75), -std::cos(a))};
  const auto c = split_normal(F, n);
  ASSERT_TRUE(c);
  EXPECT_GT((*c)[0] * n[0].z(), 0.0);
}

TEST(DepositSplit, LoadOutsideTheConeGoesProportional) {
  // Nearly horizontal load on the tripod: a contact force can lean at most
  // 35 + 30 deg from the vertical in its own vertical plane, so no
  // admissible split exists.
  const Triple n = tripod();
  const std::array<double, 3> mu{0.577, 0.577, 0.577};
  const Vec3 F(1.0, 0.2, -0.05);
  EXPECT_FALSE(split_friction(F, n, mu));
  const Triple q = split_proportional(F, n);
  EXPECT_LE((q[0] + q[1] + q[2] - F).norm(), 1e-15);
  double sum = 0.0;
  for (const Vec3& fj : q) {
    EXPECT_LE(fj.cross(F).norm(), 1e-15);  // parallel to the load
    sum += fj.norm();
  }
  EXPECT_NEAR(sum, F.norm(), 1e-15);  // no amplification: sum |f_j| = |F|
  const auto c = split_normal(F, n);  // the frictionless split has tension here
  ASSERT_TRUE(c);
  EXPECT_LT(std::min({(*c)[0], (*c)[1], (*c)[2]}), 0.0);
}
