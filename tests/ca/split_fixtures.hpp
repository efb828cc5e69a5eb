#pragma once
// Shared by the split rules' and the tripod kernel's tests: the FCC tripod
// and the validity check of a split.
#include <gtest/gtest.h>

#include <cmath>

#include "ca_fixtures.hpp"
#include "silo/ca/split_rules.hpp"

namespace silo::ca::test {

// The FCC tripod of unit spacing (as the lattice builds it).
inline ContactSet tripod(double mu) {
  const double h = std::sqrt(2.0 / 3.0);
  const Vec2 c(0.5, 0.5 / std::sqrt(3.0)), a1(1, 0), a2(0.5, std::sqrt(3.0) / 2);
  const Vec2 r[3] = {c, c - a1, c - a2};
  ContactSet cs;
  for (const auto& v : r) cs.add(Vec3(v.x(), v.y(), -h), mu);
  return cs;
}

// Round-off: every quantity is a handful of flops on O(1) numbers.
constexpr double tol = 1e-12;

inline void expect_valid(const Vec3& F, const ContactSet& c, const SplitResult& s, const char* what) {
  ASSERT_TRUE(s.ok) << what;
  const SplitCheck k = check_split(F, c, s);
  EXPECT_LT(k.equilibrium, tol) << what;
  EXPECT_LT(k.tension, tol) << what;
  EXPECT_LT(k.friction, tol) << what;
}

}  // namespace silo::ca::test
