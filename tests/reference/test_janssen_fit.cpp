// Janssen fit: exact recovery, robustness to small noise, degenerate inputs.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "silo/reference/janssen.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::reference {
namespace {

constexpr double mu_w = 0.4, R = 1.5;  // hydraulic radius A/U, m

struct Profile {
  std::vector<double> z, p;
};

// p = p_sat (1 - exp(-z/z0)) on n points from 0.2 m to z_max, times
// (1 + noise_i), noise_i = amplitude * (2 frac(i * golden) - 1): a fixed,
// equidistributed sequence in [-amplitude, amplitude].
Profile janssen_profile(double p_sat, double z0, double z_max, int n, double amplitude = 0.0) {
  Profile prof;
  const double golden = 0.6180339887498949;
  for (int i = 0; i < n; ++i) {
    const double z = 0.2 + (z_max - 0.2) * i / (n - 1);
    const double frac = std::fmod(i * golden, 1.0);
    prof.z.push_back(z);
    prof.p.push_back(p_sat * -std::expm1(-z / z0) * (1.0 + amplitude * (2.0 * frac - 1.0)));
  }
  return prof;
}

TEST(JanssenFit, RecoversAnExactProfile) {
  // The SSE minimum is quadratic in ln z0, so round-off in SSE (~1e-16 of
  // sum p^2) limits z0 to ~1e-8 relative; 1e-6 is a safe bound. R^2 = 1 -
  // SSE/SST with SSE at round-off level: 1e-12.
  const double p_sat = 33750.0, z0 = 7.5;
  const Profile prof = janssen_profile(p_sat, z0, 30.0, 60);
  const JanssenFit fit = fit_janssen(prof.z, prof.p, mu_w, R);
  ASSERT_TRUE(fit.ok);
  EXPECT_EQ(fit.points, 60);
  EXPECT_NEAR(fit.z0_m, z0, 1e-6 * z0);
  EXPECT_NEAR(fit.p_sat_Pa, p_sat, 1e-6 * p_sat);
  EXPECT_NEAR(fit.r2, 1.0, 1e-12);
  // K_eff = R / (mu_w z0) = 1.5 / (0.4 * 7.5) = 0.5, to the z0 accuracy.
  EXPECT_NEAR(fit.K_eff, 0.5, 1e-6 * 0.5);
}

TEST(JanssenFit, RecoversTheJanssenModuleProfile) {
  // Round trip through janssen(): K_eff is the K that built the profile.
  const JanssenParams jp{8000.0, 0.45, 0.35, 2.0};
  Profile prof;
  for (int i = 1; i <= 40; ++i) {
    prof.z.push_back(0.5 * i);
    prof.p.push_back(janssen(jp, 0.5 * i).p_h_Pa);
  }
  const JanssenFit fit = fit_janssen(prof.z, prof.p, jp.mu_w, jp.hydraulic_radius_m);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.K_eff, jp.K, 1e-6 * jp.K);
  EXPECT_NEAR(fit.p_sat_Pa, janssen_saturation_p_h_Pa(jp), 1e-6 * janssen_saturation_p_h_Pa(jp));
}

TEST(JanssenFit, OnePercentNoise) {
  // 1 % multiplicative pseudo-noise on 80 points: the parameter errors scale
  // like noise / sqrt(n) times the conditioning of (p_sat, z0), well under
  // the 2 % allowed; the residual variance is ~(1 %)^2 / 3 of p^2 against a
  // profile variance ~10 % of p_sat^2, so R^2 > 0.99.
  const double p_sat = 33750.0, z0 = 7.5;
  const Profile prof = janssen_profile(p_sat, z0, 30.0, 80, 0.01);
  const JanssenFit fit = fit_janssen(prof.z, prof.p, mu_w, R);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.z0_m, z0, 0.02 * z0);
  EXPECT_NEAR(fit.p_sat_Pa, p_sat, 0.02 * p_sat);
  EXPECT_GT(fit.r2, 0.99);
  EXPECT_LT(fit.r2, 1.0);
}

TEST(JanssenFit, SkipsNonFinitePoints) {
  // NaN/inf points are dropped; the remaining exact points fit as before.
  Profile prof = janssen_profile(20000.0, 4.0, 20.0, 30);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  prof.z.push_back(nan);
  prof.p.push_back(1.0);
  prof.z.push_back(3.0);
  prof.p.push_back(std::numeric_limits<double>::infinity());
  const JanssenFit fit = fit_janssen(prof.z, prof.p, mu_w, R);
  ASSERT_TRUE(fit.ok);
  EXPECT_EQ(fit.points, 30);
  EXPECT_NEAR(fit.z0_m, 4.0, 1e-6 * 4.0);
}

TEST(JanssenFit, DegenerateInputsAreNotOk) {
  const Profile good = janssen_profile(20000.0, 4.0, 20.0, 30);
  EXPECT_FALSE(fit_janssen({1.0, 2.0}, {1.0, 2.0}, mu_w, R).ok);            // < 3 points
  EXPECT_FALSE(fit_janssen({}, {}, mu_w, R).ok);                            // empty
  EXPECT_FALSE(fit_janssen(good.z, good.p, 0.0, R).ok);                     // mu <= 0
  EXPECT_FALSE(fit_janssen(good.z, good.p, mu_w, -1.0).ok);                 // R <= 0
  EXPECT_FALSE(fit_janssen(good.z, {1.0, 2.0, 3.0}, mu_w, R).ok);           // lengths differ
  EXPECT_FALSE(fit_janssen({1.0, 2.0, 3.0}, {5.0, 5.0, 5.0}, mu_w, R).ok);  // flat: SST = 0
  EXPECT_FALSE(fit_janssen({1.0, 2.0, 3.0}, {0.0, 0.0, 0.0}, mu_w, R).ok);  // zero profile
  EXPECT_FALSE(fit_janssen({0.0, 0.0, 0.0}, {1.0, 2.0, 3.0}, mu_w, R).ok);  // z_max = 0
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fit_janssen({1.0, nan, 3.0, nan}, {1.0, 2.0, nan, 4.0}, mu_w, R).ok);  // 1 finite
}

// Issue 16: a least-squares minimum is not a result. Each of the header's
// criteria, on a profile that fails only it.
TEST(JanssenFit, SaysWhetherItIsDetermined) {
  const Profile good = janssen_profile(20000.0, 4.0, 20.0, 30);
  const JanssenFit ok = fit_janssen(good.z, good.p, mu_w, R);
  EXPECT_TRUE(ok.determined()) << ok.reason;
  EXPECT_TRUE(ok.reason.empty());
  EXPECT_DOUBLE_EQ(ok.z_from_m, 0.2);
  EXPECT_DOUBLE_EQ(ok.z_to_m, 20.0);

  // z0 = 14.8 m on a 2.5 m wall (the CA on sand_rectangle): the least-squares
  // z0 exists, but the profile has not saturated: a lower bound only.
  const Profile shallow = janssen_profile(34000.0, 14.8, 2.5, 30);
  const JanssenFit ns = fit_janssen(shallow.z, shallow.p, mu_w, R);
  EXPECT_EQ(ns.status, FitStatus::not_saturated);
  EXPECT_NE(ns.reason.find("not saturated within the fill"), std::string::npos) << ns.reason;
  EXPECT_FALSE(ns.determined());

  // Scatter with no trend (R^2 near 0, as deposit's 3,000 grains gave 0.016).
  Profile noise;
  for (int i = 0; i < 30; ++i) {
    noise.z.push_back(0.01 * (i + 1));
    noise.p.push_back(100.0 + 50.0 * std::sin(2.7 * i * i));
  }
  const JanssenFit un = fit_janssen(noise.z, noise.p, mu_w, R);
  EXPECT_EQ(un.status, FitStatus::undetermined);
  EXPECT_NE(un.reason.find("R^2"), std::string::npos) << un.reason;

  // Too few points, though they lie on the curve.
  const Profile few = janssen_profile(20000.0, 4.0, 20.0, kFitMinPoints - 1);
  EXPECT_EQ(fit_janssen(few.z, few.p, mu_w, R).status, FitStatus::undetermined);

  // A step: all of the rise before the first point.
  const Profile step = janssen_profile(20000.0, 0.02, 20.0, 30);
  const JanssenFit st = fit_janssen(step.z, step.p, mu_w, R);
  EXPECT_EQ(st.status, FitStatus::undetermined) << st.z0_m << " " << st.reason;
}

TEST(JanssenFit, IsDeterministic) {
  // Same input, bit-identical output (no randomness, fixed iteration count).
  const Profile prof = janssen_profile(33750.0, 7.5, 30.0, 50, 0.01);
  const JanssenFit a = fit_janssen(prof.z, prof.p, mu_w, R), b = fit_janssen(prof.z, prof.p, mu_w, R);
  EXPECT_EQ(a.z0_m, b.z0_m);
  EXPECT_EQ(a.p_sat_Pa, b.p_sat_Pa);
  EXPECT_EQ(a.r2, b.r2);
}

}  // namespace
}  // namespace silo::reference
