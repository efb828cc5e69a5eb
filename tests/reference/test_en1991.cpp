// EN 1991-4:2006 wall pressures: classification, characteristic values,
// discharge factors, a hand-computed slender example, and the equilibrium
// identities of the squat/intermediate (Y_R) expressions.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"
#include "silo/reference/en1991.hpp"
#include "silo/reference/janssen.hpp"

namespace silo::reference {
namespace {

// Wheat, Table E.1 (wall class D2), unit weights in N/m^3.
En1991Material wheat() {
  return {.gamma_u_N_m3 = 9000.0,
          .phi_r_deg = 34.0,
          .phi_im_deg = 30.0,
          .a_phi = 1.12,
          .K_m = 0.54,
          .a_K = 1.11,
          .mu_m = 0.38,
          .a_mu = 1.16,
          .C_op = 0.5};
}

En1991Silo circular(double D, double h_c) { return {pi * D * D / 4.0, pi * D, D, h_c, true}; }

TEST(En1991, SlendernessClassesAtTheirBoundaries) {
  // Boundaries of §5.1: <= 0.4 retaining, (0.4, 1] squat, (1, 2) intermediate, >= 2 slender.
  const double eps = 1e-12;
  EXPECT_EQ(classify_slenderness(0.4), Slenderness::retaining);
  EXPECT_EQ(classify_slenderness(0.4 + eps), Slenderness::squat);
  EXPECT_EQ(classify_slenderness(1.0), Slenderness::squat);
  EXPECT_EQ(classify_slenderness(1.0 + eps), Slenderness::intermediate);
  EXPECT_EQ(classify_slenderness(2.0 - eps), Slenderness::intermediate);
  EXPECT_EQ(classify_slenderness(2.0), Slenderness::slender);
  EXPECT_EQ(classify_slenderness(0.1), Slenderness::retaining);
  EXPECT_STREQ(to_string(classify_slenderness(5.0)), "slender");
  EXPECT_THROW(classify_slenderness(0.0), InputError);
}

TEST(En1991, DischargeFactorsAreContinuous) {
  // At h_c/d_c = 2: slender 1.15/1.10; intermediate 1 + 0.15*1, 1 + 0.1*1 -> same
  // values from below; the 1e-9 step moves C_h by 1.5e-10, hence 1e-9.
  const double eps = 1e-9;
  const DischargeFactors above = discharge_factors(2.0), below = discharge_factors(2.0 - eps);
  EXPECT_DOUBLE_EQ(above.C_h, 1.15);
  EXPECT_DOUBLE_EQ(above.C_w, 1.10);
  EXPECT_NEAR(below.C_h, 1.15, 1e-9);
  EXPECT_NEAR(below.C_w, 1.10, 1e-9);
  // Intermediate midpoint: C_S = 0.5 -> 1.075, 1.05 (exact decimal arithmetic to round-off).
  EXPECT_NEAR(discharge_factors(1.5).C_h, 1.075, 1e-15);
  EXPECT_NEAR(discharge_factors(1.5).C_w, 1.05, 1e-15);
  // Squat and retaining: C_S clipped to 0 -> exactly 1; continuous at 1 from above.
  for (double r : {0.3, 0.4, 0.7, 1.0}) {
    EXPECT_EQ(discharge_factors(r).C_h, 1.0) << r;
    EXPECT_EQ(discharge_factors(r).C_w, 1.0) << r;
  }
  EXPECT_NEAR(discharge_factors(1.0 + eps).C_h, 1.0, 1e-9);
}

TEST(En1991, CharacteristicValuesPerLoadCase) {
  // Table 3.1 with upper = mean * a, lower = mean / a: one operation each, 1e-15.
  const En1991Material m = wheat();
  const CharacteristicValues h = characteristic_values(m, LoadCase::max_p_h);
  EXPECT_NEAR(h.K, 0.54 * 1.11, 1e-15);
  EXPECT_NEAR(h.mu, 0.38 / 1.16, 1e-15);
  EXPECT_NEAR(h.phi_i_deg, 30.0 / 1.12, 1e-13);
  const CharacteristicValues w = characteristic_values(m, LoadCase::max_p_w);
  EXPECT_NEAR(w.K, 0.54 * 1.11, 1e-15);
  EXPECT_NEAR(w.mu, 0.38 * 1.16, 1e-15);
  EXPECT_NEAR(w.phi_i_deg, 30.0 / 1.12, 1e-13);
  const CharacteristicValues v = characteristic_values(m, LoadCase::max_p_v);
  EXPECT_NEAR(v.K, 0.54 / 1.11, 1e-15);
  EXPECT_NEAR(v.mu, 0.38 / 1.16, 1e-15);
  EXPECT_NEAR(v.phi_i_deg, 30.0 * 1.12, 1e-13);
  // The hopper rows: filling mu, K, phi_i all lower; discharge mu lower, K and phi_i upper.
  const CharacteristicValues hf = characteristic_values(m, LoadCase::max_hopper_filling);
  EXPECT_NEAR(hf.K, 0.54 / 1.11, 1e-15);
  EXPECT_NEAR(hf.mu, 0.38 / 1.16, 1e-15);
  EXPECT_NEAR(hf.phi_i_deg, 30.0 / 1.12, 1e-13);
  const CharacteristicValues he = characteristic_values(m, LoadCase::max_hopper_discharge);
  EXPECT_NEAR(he.K, 0.54 * 1.11, 1e-15);
  EXPECT_NEAR(he.mu, 0.38 / 1.16, 1e-15);
  EXPECT_NEAR(he.phi_i_deg, 30.0 * 1.12, 1e-13);
  EXPECT_STREQ(to_string(LoadCase::max_hopper_discharge), "max_hopper_discharge");
}

// Worked example, by hand. Wheat (gamma_u = 9.0 kN/m^3, K_m = 0.54, a_K = 1.11,
// mu_m(D2) = 0.38, a_mu = 1.16) in a circular silo D = 6 m, h_c = 20 m:
//   h_c/d_c = 20/6 = 3.33 >= 2  -> slender, eqs. (5.1)-(5.6).
//   load case max_p_h (Table 3.1): K = K_u = 0.54 * 1.11 = 0.5994,
//                                  mu = mu_l = 0.38 / 1.16 = 0.327586206897
//   A/U = (pi D^2/4)/(pi D) = D/4 = 1.5 m
//   z_o  = (A/U)/(K mu) = 1.5 / (0.5994 * 0.327586206897) = 1.5 / 0.196355172414
//        = 7.63921816553 m
//   p_ho = gamma K z_o = gamma (A/U)/mu = 9000 * 1.5 * 1.16 / 0.38 = 41210.5263158 Pa
//   at z = 10 m: z/z_o = 1.30903448276, exp(-1.30903448276) = 0.270080698108,
//   Y_J = 0.729919301892
//   p_hf = 41210.5263158 * 0.729919301892 = 30080.3585990 Pa
//   p_wf = mu p_hf = 0.327586206897 * 30080.3585990 = 9853.91057554 Pa
//   p_vf = p_hf / K = 30080.3585990 / 0.5994 = 50184.1151135 Pa
//   p_he = 1.15 p_hf = 34592.4123889 Pa,  p_we = 1.10 p_wf = 10839.3016331 Pa
// Compared to 1e-9 relative: the hand values carry 12 significant digits.
TEST(En1991, WorkedExampleWheatSlender) {
  const En1991Pressures p = en1991_pressures(wheat(), circular(6.0, 20.0), LoadCase::max_p_h, 10.0);
  EXPECT_NEAR(p.p_hf_Pa, 30080.3585990, 1e-9 * 30080.36);
  EXPECT_NEAR(p.p_wf_Pa, 9853.91057554, 1e-9 * 9853.91);
  EXPECT_NEAR(p.p_vf_Pa, 50184.1151135, 1e-9 * 50184.12);
  EXPECT_NEAR(p.p_he_Pa, 34592.4123889, 1e-9 * 34592.41);
  EXPECT_NEAR(p.p_we_Pa, 10839.3016331, 1e-9 * 10839.30);
}

TEST(En1991, SlenderIsJanssenWithCharacteristicValues) {
  // Same closed form, different code paths: agreement to round-off (1e-13).
  const En1991Material m = wheat();
  const En1991Silo s = circular(6.0, 20.0);
  for (LoadCase c : {LoadCase::max_p_h, LoadCase::max_p_w, LoadCase::max_p_v}) {
    const CharacteristicValues v = characteristic_values(m, c);
    const JanssenParams jp{m.gamma_u_N_m3, v.K, v.mu, s.area_m2 / s.perimeter_m};
    for (double z : {0.5, 5.0, 19.0}) {
      const En1991Pressures e = en1991_pressures(m, s, c, z);
      const Pressures j = janssen(jp, z);
      EXPECT_NEAR(e.p_hf_Pa, j.p_h_Pa, 1e-13 * j.p_h_Pa) << to_string(c) << " z=" << z;
      EXPECT_NEAR(e.p_wf_Pa, j.p_w_Pa, 1e-13 * j.p_w_Pa) << to_string(c) << " z=" << z;
      EXPECT_NEAR(e.p_vf_Pa, j.p_v_Pa, 1e-13 * j.p_v_Pa) << to_string(c) << " z=" << z;
    }
  }
}

// Intermediate silo: wheat, D = 6 m, h_c = 9 m (h_c/d_c = 1.5).
// h_o = (r/3) tan(phi_r) = tan(34 deg) = 0.6745 m; z_o = 7.639 m (max_p_h).
struct Squat : ::testing::Test {
  En1991Material m = wheat();
  En1991Silo s = circular(6.0, 9.0);
  LoadCase c = LoadCase::max_p_h;
  double h_o = 1.0 * std::tan(deg_to_rad(34.0));
  double R = 1.5;
  double mu = 0.38 / 1.16;
  double p_ho = 9000.0 * 1.5 / mu;  // gamma K z_o = gamma R / mu
  En1991Pressures at(double z) const { return en1991_pressures(m, s, c, z); }
};

TEST_F(Squat, ClassifiedIntermediateWithItsDischargeFactors) {
  EXPECT_EQ(classify_slenderness(s.h_c_m / s.d_c_m), Slenderness::intermediate);
  const En1991Pressures p = at(5.0);
  EXPECT_NEAR(p.p_he_Pa, 1.075 * p.p_hf_Pa, 1e-15 * p.p_he_Pa);
  EXPECT_NEAR(p.p_we_Pa, 1.05 * p.p_wf_Pa, 1e-15 * p.p_we_Pa);
  EXPECT_NEAR(p.p_wf_Pa, mu * p.p_hf_Pa, 1e-15 * p.p_wf_Pa);
}

TEST_F(Squat, YRVanishesAtAndAbovePileBase) {
  // Y_R(h_o) = 1 - 1^n = 0; above h_o the wall is not in contact (exactly 0).
  // This h_o = 1.0 tan(phi_r) may differ by an ulp from the code's (r/3) tan(phi_r),
  // which moves Y_R by ~|n| eps h_o/(z_o - h_o) ~ 1e-16: tolerance 1e-14 p_ho.
  EXPECT_NEAR(at(h_o).p_hf_Pa, 0.0, 1e-14 * p_ho);
  EXPECT_GE(at(h_o).p_hf_Pa, 0.0);
  EXPECT_EQ(at(0.5 * h_o).p_hf_Pa, 0.0);
  EXPECT_EQ(at(0.0).p_hf_Pa, 0.0);
  EXPECT_GT(at(h_o * (1.0 + 1e-6)).p_hf_Pa, 0.0);
}

TEST_F(Squat, YRTendsToOneAtDepth) {
  // 1 - Y_R = b^n with b ~ z/(z_o - h_o) ~ 1.4e7 at z = 1e8 m and n ~ -1.53:
  // remainder ~ 1e-11, so 1e-9 relative.
  EXPECT_NEAR(at(1e8).p_hf_Pa / p_ho, 1.0, 1e-9);
  EXPECT_LT(at(50.0).p_hf_Pa, p_ho);
}

TEST_F(Squat, VerticalStressIsContinuousAndIncreasing) {
  // z_V(h_o) = h_o, and p_vf = gamma z above it: continuous to round-off.
  const double gamma = m.gamma_u_N_m3;
  EXPECT_NEAR(at(h_o).p_vf_Pa, gamma * h_o, 1e-12 * gamma * h_o);
  EXPECT_NEAR(at(h_o * (1.0 - 1e-9)).p_vf_Pa, at(h_o * (1.0 + 1e-9)).p_vf_Pa, 1e-6 * gamma * h_o);
  double prev = -1.0;
  for (double z = 0.0; z <= 30.0; z += 0.25) {
    const double pv = at(z).p_vf_Pa;
    EXPECT_GT(pv, prev) << "z = " << z;
    prev = pv;
  }
}

TEST_F(Squat, ZVDerivativeIsOneMinusYR) {
  // d z_V/dz = b^n = 1 - Y_R, i.e. dp_vf/dz = gamma - (U/A) p_wf: the vertical
  // equilibrium of a slice (since (U/A) mu K z_o = 1). Central difference,
  // h = 1e-4 m: truncation ~h^2 |z_V'''| ~ 1e-9, round-off ~eps z_V/h ~ 1e-11;
  // tolerance 1e-7 on the dimensionless slope.
  const double gamma = m.gamma_u_N_m3, h = 1e-4;
  for (double z : {1.0, 2.0, 4.0, 8.0, 9.0, 20.0}) {
    const double slope = (at(z + h).p_vf_Pa - at(z - h).p_vf_Pa) / (2.0 * h * gamma);
    const double one_minus_YR = 1.0 - at(z).p_hf_Pa / p_ho;
    EXPECT_NEAR(slope, one_minus_YR, 1e-7) << "z = " << z;
    const double equilibrium = gamma - at(z).p_wf_Pa / R;
    EXPECT_NEAR(slope * gamma, equilibrium, 1e-7 * gamma) << "z = " << z;
    EXPECT_GT(slope, 0.0);
  }
}

TEST_F(Squat, RetainingComputedAsSquat) {
  // h_c does not enter the squat expressions, and C_h = C_w = 1 in both
  // classes: a retaining silo (h_c/d_c = 0.3) gives the squat (0.8) values.
  const En1991Silo retaining = circular(6.0, 1.8), squat = circular(6.0, 4.8);
  EXPECT_EQ(classify_slenderness(0.3), Slenderness::retaining);
  for (double z : {0.5, 1.0, 1.7}) {
    const En1991Pressures a = en1991_pressures(m, retaining, c, z), b = en1991_pressures(m, squat, c, z);
    EXPECT_EQ(a.p_hf_Pa, b.p_hf_Pa);
    EXPECT_EQ(a.p_vf_Pa, b.p_vf_Pa);
    EXPECT_EQ(a.p_he_Pa, a.p_hf_Pa);
  }
}

TEST(En1991, RectangularPileBaseDepth) {
  // Square 6 m x 6 m, rectangular rule: h_o = (d_c/4) tan(phi_r) = 1.5 tan 34 deg.
  const En1991Silo sq{36.0, 24.0, 6.0, 6.0, false};
  const double h_o = 1.5 * std::tan(deg_to_rad(34.0));
  // Y_R(h_o) = 0 up to the ulp-level difference in h_o (see Squat test): 1e-14 p_ho.
  const double p_ho = 9000.0 * 1.5 / (0.38 / 1.16);
  EXPECT_NEAR(en1991_pressures(wheat(), sq, LoadCase::max_p_h, h_o).p_hf_Pa, 0.0, 1e-14 * p_ho);
  EXPECT_GT(en1991_pressures(wheat(), sq, LoadCase::max_p_h, h_o * (1.0 + 1e-6)).p_hf_Pa, 0.0);
}

TEST(En1991, ZVSmoothThroughNPlusOneEqualsZero) {
  // Square section (A/U = d_c/4, h_o/z_o = K mu tan phi_r) with K mu = 0.5 and
  // phi_r = 45 deg gives n + 1 = 1 - (1 + 1)(1 - 0.5) = 0 up to round-off,
  // where (5.78) is 0/0 as written. The expm1 form must be smooth there: the
  // value at 45 deg lies between its neighbours at 45 -/+ 1e-4 deg, and equals
  // their mean to O(step^2) ~ 1e-9 relative (tolerance 1e-7).
  En1991Material m = wheat();
  m.K_m = 1.0;
  m.a_K = 1.0;
  m.mu_m = 0.5;
  m.a_mu = 1.0;
  const En1991Silo sq{36.0, 24.0, 6.0, 6.0, false};
  auto pv = [&](double phi_r) {
    m.phi_r_deg = phi_r;
    return en1991_pressures(m, sq, LoadCase::max_p_h, 5.0).p_vf_Pa;
  };
  const double mid = pv(45.0), lo = pv(45.0 - 1e-4), hi = pv(45.0 + 1e-4);
  EXPECT_TRUE(std::isfinite(mid));
  EXPECT_NEAR(mid, 0.5 * (lo + hi), 1e-7 * mid);
}

TEST(En1991, InvalidInputsThrowNamingTheField) {
  En1991Material m = wheat();
  m.mu_m = 0.0;
  try {
    en1991_pressures(m, circular(6.0, 20.0), LoadCase::max_p_h, 1.0);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mu_m"), std::string::npos) << e.what();
  }
  m = wheat();
  m.phi_r_deg = 0.0;  // needed for squat/intermediate only
  EXPECT_NO_THROW(en1991_pressures(m, circular(6.0, 20.0), LoadCase::max_p_h, 1.0));
  EXPECT_THROW(en1991_pressures(m, circular(6.0, 6.0), LoadCase::max_p_h, 1.0), InputError);
  En1991Silo s = circular(6.0, 20.0);
  s.perimeter_m = -1.0;
  EXPECT_THROW(en1991_pressures(wheat(), s, LoadCase::max_p_h, 1.0), InputError);
  EXPECT_THROW(en1991_pressures(wheat(), circular(6.0, 20.0), LoadCase::max_p_h, -1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace silo::reference
