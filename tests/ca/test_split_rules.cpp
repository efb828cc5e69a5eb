// The split rules as pure functions: equilibrium, no tension and the friction
// limit to round-off for every rule, and the closed-form cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "random_split.hpp"
#include "silo/ca/split_rules.hpp"
#include "split_fixtures.hpp"

using namespace silo;
using namespace silo::ca;
using namespace silo::ca::test;

TEST(SplitRules, TripodGeometryIsFcc) {
  const ContactSet c = tripod(mu30);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(c.n[j].norm(), 1.0, 1e-15);
    // alpha = acos(sqrt(2/3)) = 35.26 deg from the vertical
    EXPECT_NEAR(std::acos(-c.n[j].z()) * 180 / pi, 35.2643896828, 1e-8);
    EXPECT_NEAR(c.t[j].dot(c.n[j]), 0.0, 1e-15);
    EXPECT_GT(c.t[j].z(), 0.0);
  }
}

TEST(SplitRules, NormalSplitsAVerticalLoadEqually) {
  const ContactSet c = tripod(mu30);
  const Vec3 F(0, 0, -3.0);
  const SplitResult s = split_normal(F, c);
  expect_valid(F, c, s, "normal");
  // By symmetry c_j = W / (3 cos alpha) with cos alpha = sqrt(2/3).
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(s.f[j].norm(), 1.0 / std::sqrt(2.0 / 3.0), 1e-14);
}

TEST(SplitRules, NormalRefusesALoadOutsideTheNormalsCone) {
  const ContactSet c = tripod(mu30);
  EXPECT_FALSE(split_normal(Vec3(2.0, 0, -1.0), c).ok);
}

// A vertical load on the tripod: the three one-contact-at-full-friction
// candidates are rotations of each other and tie, so the rule returns their
// average: symmetric, exact, every contact mobilising the same friction.
TEST(SplitRules, FrictionRuleOnAVerticalLoadIsSymmetric) {
  const ContactSet c = tripod(mu30);
  const Vec3 F(0, 0, -1.0);
  const SplitResult s = split_friction(F, c);
  expect_valid(F, c, s, "friction");
  const double tau0 = s.f[0].dot(c.t[0]) / s.f[0].dot(c.n[0]);
  EXPECT_GT(std::abs(tau0), 0.1 * mu30);  // friction is mobilised
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(s.f[j].dot(c.t[j]) / s.f[j].dot(c.n[j]), tau0, 1e-12) << j;
    EXPECT_NEAR(s.f[j].norm(), s.f[0].norm(), 1e-14);
  }
}

// A load the frictionless split cannot carry: exactly one contact at the full
// friction angle and the two others frictionless (no tie here).
TEST(SplitRules, FrictionRulePutsOneContactAtFullFriction) {
  const ContactSet c = tripod(mu30);
  const Vec3 F(0.75, 0.1, -1.0);
  ASSERT_FALSE(split_normal(F, c).ok);
  const SplitResult s = split_friction(F, c);
  expect_valid(F, c, s, "friction");
  int at_full = 0, frictionless = 0;
  for (int j = 0; j < 3; ++j) {
    const double tau = s.f[j].dot(c.t[j]) / s.f[j].dot(c.n[j]);
    at_full += std::abs(std::abs(tau) - mu30) < 1e-9;
    frictionless += std::abs(tau) < 1e-9;
  }
  EXPECT_EQ(at_full, 1);
  EXPECT_EQ(frictionless, 2);
}

// Random loads in the friction cone of the tripod: every rule returns an
// exact, admissible split.
TEST(SplitRules, EveryRuleIsExactAndAdmissibleOnRandomLoads) {
  const ContactSet c = tripod(mu30);
  Rng load_rng(42), rule_rng(7);
  int random_fallbacks = 0;
  for (int i = 0; i < 20000; ++i) {
    const double az = load_rng.uniform(0, 2 * pi), tilt = load_rng.uniform(0, 0.8);
    const Vec3 F(tilt * std::cos(az), tilt * std::sin(az), -1.0);
    expect_valid(F, c, split_friction(F, c), "friction");
    bool fb = false;
    expect_valid(F, c, split_random(F, c, rule_rng, 16, fb), "random");
    random_fallbacks += fb;
    const SplitResult n = split_normal(F, c);
    if (n.ok) expect_valid(F, c, n, "normal");
  }
  // Tilts up to 0.8 lie well inside the cone: the sampler should almost never fail.
  EXPECT_LT(random_fallbacks, 200);
}

TEST(SplitRules, RandomRuleIsReproducibleFromTheSeed) {
  const ContactSet c = tripod(mu30);
  Rng a(123), b(123);
  bool fa, fb;
  for (int i = 0; i < 100; ++i) {
    const Vec3 F(0.1 * i / 100.0, 0.05, -1.0);
    const SplitResult x = split_random(F, c, a, 16, fa), y = split_random(F, c, b, 16, fb);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(x.f[j], y.f[j]);
  }
}

// The random rule must actually be random: the mobilised friction of contact 0
// spreads over its whole admissible range.
TEST(SplitRules, RandomRuleSpreadsTheMobilisedFriction) {
  const ContactSet c = tripod(mu30);
  Rng rng(9);
  double lo = 1, hi = -1;
  bool fb;
  for (int i = 0; i < 5000; ++i) {
    const SplitResult s = split_random(Vec3(0, 0, -1), c, rng, 16, fb);
    const double tau = s.f[0].dot(c.t[0]) / s.f[0].dot(c.n[0]);
    lo = std::min(lo, tau);
    hi = std::max(hi, tau);
  }
  EXPECT_LT(lo, -0.9 * mu30);
  EXPECT_GT(hi, 0.9 * mu30);
}

// A smooth-wall contact holds the grain up: the grain may push the wall down
// (tau <= 0), never drag it up.
TEST(SplitRules, SmoothWallFrictionIsOneSided) {
  ContactSet c;
  const ContactSet t = tripod(mu30);
  c.add(t.n[0], mu30);
  c.add(t.n[1], mu30);
  c.add_wall(Vec3(0, -1, 0), 0.3);  // the missing third support's side
  for (double fx : {-0.2, 0.0, 0.2}) {
    const Vec3 F(fx, -0.3, -1.0);
    const SplitResult s = split_friction(F, c);
    if (!s.ok) continue;
    expect_valid(F, c, s, "smooth wall");
    EXPECT_LE(s.f[2].z(), 1e-15);  // grain pushes the wall down (or not at all)
  }
}

// Where the one-sided wall friction admits no split (neither in the vertical
// plane nor with the full cones), the full limit |T| <= mu_w N may: the wall then holds the grain down. Such
// splits are exact and within the wall's friction limit; the scan over loads finds some (the test fails if it
// finds none or any invalid one).
TEST(SplitRules, ReversedWallFrictionStaysWithinTheLimit) {
  ContactSet c;
  const ContactSet t = tripod(mu30);
  c.add(t.n[0], mu30);
  c.add(t.n[1], mu30);
  c.add_wall(Vec3(0, -1, 0), 0.3);
  ContactSet two_sided = c;
  two_sided.tau_hi[2] = two_sided.mu[2];
  int reversed = 0;
  for (int a = 0; a < 72; ++a)
    for (int b = 1; b < 36; ++b) {
      const double az = a * pi / 36, el = b * pi / 36;  // all directions with F_z < 0 ... > 0
      const Vec3 F(std::sin(el) * std::cos(az), std::sin(el) * std::sin(az), -std::cos(el));
      const bool one_sided = split_friction(F, c).ok || split_cones(F, c).ok;  // the automaton's order
      const SplitResult s = split_wall_reversed(F, c);
      if (one_sided || !s.ok) continue;
      ++reversed;
      expect_valid(F, two_sided, s, "reversed wall friction");
      EXPECT_GT(s.f[2].z(), 0.0);  // the grain drags the wall up: why one-sided failed
    }
  EXPECT_GT(reversed, 0);
  // Without a smooth-wall contact there is nothing to widen.
  EXPECT_FALSE(split_wall_reversed(Vec3(0.9, 0.0, -1.0), tripod(0.05)).ok);
}

TEST(SplitRules, RelaxedSplitKeepsEquilibriumExact) {
  ContactSet c = tripod(0.05);  // nearly frictionless: a tilted load is infeasible
  const Vec3 F(0.9, 0.0, -1.0);
  ASSERT_FALSE(split_friction(F, c).ok);
  double factor = -1;
  const SplitResult s = split_relaxed(F, c, factor);
  EXPECT_LT(check_split(F, c, s).equilibrium, tol);
  // The factor is the smallest of 1.25, 1.5, 2, 3 whose wider limits admit
  // a friction split, the split lies within them; 0 if none does.
  const auto widened = [&](double k) {
    ContactSet w = c;
    for (int j = 0; j < c.count; ++j) w.tau_lo[j] *= k, w.tau_hi[j] *= k, w.mu[j] *= k;
    return w;
  };
  bool found = false;
  for (double k : {1.25, 1.5, 2.0, 3.0}) {
    const bool ok = split_friction(F, widened(k)).ok;
    if (ok && !found) {
      EXPECT_EQ(factor, k);
      expect_valid(F, widened(k), s, "relaxed split");
    }
    found = found || ok;
  }
  if (!found) {
    EXPECT_EQ(factor, 0.0);
  }
  // The least tilted load this tripod cannot carry: only wider cones do, so
  // a factor is found and the split obeys it.
  Vec3 G(0.0, 0.0, -1.0);
  for (double t = 0.0; t < 2.0 && split_friction(G, c).ok; t += 0.01) G = Vec3(t, 0.0, -1.0);
  ASSERT_FALSE(split_friction(G, c).ok);
  double g_factor = -1;
  const SplitResult g = split_relaxed(G, c, g_factor);
  EXPECT_GT(g_factor, 1.0);
  expect_valid(G, widened(g_factor), g, "relaxed split of a slightly tilted load");
}

// q-model fractions: uniform on the simplex (Dirichlet(1,1,1)); each marginal
// is Beta(1, 2) with mean 1/3 and variance 1/18. 1e5 samples: the standard
// errors are 7e-4 (mean) and 3e-4 (variance), so 5e-3 is a > 5 sigma margin.
TEST(SplitRules, QmodelFractionsAreUniformOnTheSimplex) {
  Rng rng(11);
  const int n = 100000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto q = qmodel_fractions(rng);
    EXPECT_NEAR(q[0] + q[1] + q[2], 1.0, 1e-15);
    for (double v : q) EXPECT_GE(v, 0.0);
    sum += q[1];
    sum2 += q[1] * q[1];
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0 / 3.0, 5e-3);
  EXPECT_NEAR(var, 1.0 / 18.0, 5e-3);
}

TEST(SplitRules, RuleTableParsesEveryWord) {
  for (const auto& r : rule_table()) EXPECT_EQ(parse_rule(r.word), r.value);
  EXPECT_THROW(parse_rule("magic"), std::exception);
}

// Six contacts (the ring around the hollow): every rule exact and admissible.
TEST(SplitRules, SixContactsAreExactAndAdmissible) {
  const double h = std::sqrt(2.0 / 3.0);
  const Vec2 c(0.5, 0.5 / std::sqrt(3.0)), a1(1, 0), a2(0.5, std::sqrt(3.0) / 2);
  const Vec2 r[6] = {c, c - a1, c - a2, c - a1 - a2, c + a1 - a2, c - a1 + a2};
  ContactSet cs;
  for (const auto& v : r) cs.add(Vec3(v.x(), v.y(), -h).normalized(), mu30);
  Rng load_rng(3), rule_rng(4);
  for (int i = 0; i < 2000; ++i) {
    const double az = load_rng.uniform(0, 2 * pi), tilt = load_rng.uniform(0, 0.5);
    const Vec3 F(tilt * std::cos(az), tilt * std::sin(az), -1.0);
    expect_valid(F, cs, split_friction(F, cs), "friction6");
    bool fb;
    expect_valid(F, cs, split_random(F, cs, rule_rng, 16, fb), "random6");
    const SplitResult n = split_normal(F, cs);
    if (n.ok) expect_valid(F, cs, n, "normal6");
  }
  double q[6];
  qmodel_fractions(rule_rng, 6, q);
  double sum = 0;
  for (double v : q) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

namespace {

// Two supports of the tripod and a smooth wall on the missing third's side:
// mirror symmetric about x = 0 (support 0 <-> support 1).
ContactSet two_supports_and_wall(double mu_w) {
  ContactSet c;
  const ContactSet t = tripod(mu30);
  c.add(t.n[0], mu30);
  c.add(t.n[1], mu30);
  c.add_wall(Vec3(0, -1, 0), mu_w);
  return c;
}

Vec3 mirror_x(const Vec3& v) { return Vec3(-v.x(), v.y(), v.z()); }

}  // namespace

// The full Coulomb cones contain the vertical-plane fans, so split_cones
// carries every load split_friction does, and more: loads that push the grain
// along its wall. Every split is exact and inside the true cones (check_split
// measures |f_t| against mu f_n, and the wall's one-sided vertical part).
TEST(SplitRules, ConesCarryWhatTheVerticalPlaneCannot) {
  const ContactSet c = two_supports_and_wall(0.3);
  int only_cones = 0;
  for (int a = 0; a < 72; ++a)
    for (int b = 1; b < 36; ++b) {
      const double az = a * pi / 36, el = b * pi / 36;
      const Vec3 F(std::sin(el) * std::cos(az), std::sin(el) * std::sin(az), -std::cos(el));
      const bool plane = split_friction(F, c).ok;
      const SplitResult s = split_cones(F, c);
      if (plane) {
        EXPECT_TRUE(s.ok) << "az " << a << " el " << b;
      }
      if (!s.ok) continue;
      expect_valid(F, c, s, "cones");
      only_cones += !plane;
    }
  EXPECT_GT(only_cones, 0);
}

// The least-squares choice is unique, so a mirror image of contacts and load
// gives the mirror image of the split, to round-off.
TEST(SplitRules, ConeSplitIsMirrorSymmetric) {
  const ContactSet c = two_supports_and_wall(0.3);
  for (const Vec3& F : {Vec3(0.0, 0.4, -1.0), Vec3(0.7, -0.2, -1.0), Vec3(0.9, 0.3, -0.8)}) {
    const SplitResult s = split_cones(F, c), m = split_cones(mirror_x(F), c);
    ASSERT_TRUE(s.ok && m.ok) << F.transpose();
    EXPECT_LT((mirror_x(s.f[0]) - m.f[1]).norm(), tol * F.norm());
    EXPECT_LT((mirror_x(s.f[1]) - m.f[0]).norm(), tol * F.norm());
    EXPECT_LT((mirror_x(s.f[2]) - m.f[2]).norm(), tol * F.norm());
  }
}

// A load no combination of cones can carry is refused, not approximated: an
// upward pull, and a load far outside a nearly frictionless tripod.
TEST(SplitRules, ConesRefuseALoadOutsideEveryCone) {
  EXPECT_FALSE(split_cones(Vec3(0.1, 0.0, 1.0), tripod(mu30)).ok);
  EXPECT_FALSE(split_cones(Vec3(3.0, 0.0, -1.0), tripod(0.05)).ok);
  EXPECT_TRUE(split_cones(Vec3(0.0, 0.0, 0.0), tripod(mu30)).ok);
}
