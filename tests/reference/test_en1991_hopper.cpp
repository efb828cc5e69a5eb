// EN 1991-4:2006 §6 hopper loads: the steep/shallow/flat classes and their
// boundary, the shape factor, the Dlubal worked example (a cement silo over a
// shallow conical hopper), a steep and a shallow case by hand, the limits of
// (6.7) at the transition and the apex, and the slice equilibrium (6.7)
// solves.

#include <gtest/gtest.h>

#include <cmath>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"
#include "silo/reference/en1991.hpp"
#include "silo/reference/en1991_hopper.hpp"
#include "silo/reference/janssen.hpp"

namespace silo::reference {
namespace {

// Wheat, Table E.1 (wall class D2): lower K = 0.54/1.11, lower mu = 0.38/1.16,
// upper phi_i = 30 * 1.12 = 33.6 deg; gamma_u = 9 kN/m^3.
const HopperSolid kWheatFilling{9000.0, 0.54 / 1.11, 0.38 / 1.16, 30.0 / 1.12};
const HopperSolid kWheatDischarge{9000.0, 0.54 * 1.11, 0.38 / 1.16, 30.0 * 1.12};

// A cone over a 6 m circle (r = 3 m) to its apex: h_h = 3 / tan(beta).
HopperGeometry cone(double beta_deg) { return {beta_deg, 3.0 / std::tan(deg_to_rad(beta_deg)), 2.0}; }

// The pressures half-way down the hopper against hand values, 1e-10
// relative (the hand values carry 12 digits).
void expect_mid_pressures(const HopperLoad& l, const HopperGeometry& g, double p_v, double p_n, double p_t) {
  const HopperPressures p = hopper_pressures(l, g.h_h_m / 2);
  EXPECT_NEAR(p.p_v_Pa, p_v, 1e-10 * p_v);
  EXPECT_NEAR(p.p_n_Pa, p_n, 1e-10 * p_n);
  EXPECT_NEAR(p.p_t_Pa, p_t, 1e-10 * p_t);
}

// Wheat in a cone of half-angle beta_deg, filled at p_vft = 50 kPa and
// discharged at p_vft_e: the class, the filling's factors (12 digits: 1e-12
// on mu_heff and F, near 1; n_tol on n) and mid-height pressures checked
// against the hand values; the geometry and both loads returned.
struct ByHand {
  double mu_heff, F, n, n_tol, p_v, p_n, p_t;
};
struct WheatCone {
  HopperGeometry g;
  HopperLoad filling, discharge;
};
WheatCone wheat_cone_by_hand(double beta_deg, HopperClass expected, const ByHand& h, double p_vft_e) {
  const HopperGeometry g = cone(beta_deg);
  EXPECT_EQ(classify_hopper(g.beta_deg, kWheatFilling.K, kWheatFilling.mu_h), expected);
  const HopperLoad f = hopper_filling(expected, kWheatFilling, g, 50000.0);
  EXPECT_NEAR(f.mu_heff, h.mu_heff, 1e-12);
  EXPECT_NEAR(f.F, h.F, 1e-12);
  EXPECT_NEAR(f.n, h.n, h.n_tol);
  expect_mid_pressures(f, g, h.p_v, h.p_n, h.p_t);
  return {g, f, hopper_discharge(expected, kWheatDischarge, g, p_vft_e, f)};
}

TEST(En1991Hopper, ClassesAtTheirBoundaries) {
  // (6.1): steep iff tan(beta) < (1 - K)/(2 mu_h); 6.1.1(2): flat if the wall
  // is less than 5 deg from the horizontal. Wheat: limit = 0.5135/0.6552 =
  // 0.783784, i.e. beta = 38.0873 deg.
  const double K = kWheatFilling.K, mu = kWheatFilling.mu_h;
  const double limit = steep_limit_tan_beta(K, mu);
  EXPECT_NEAR(limit, 0.783783783784, 1e-12);  // 29/37 exactly; 12 digits by hand
  const double beta_c = rad_to_deg(std::atan(limit));
  EXPECT_EQ(classify_hopper(beta_c - 1e-9, K, mu), HopperClass::steep);
  EXPECT_EQ(classify_hopper(beta_c + 1e-9, K, mu), HopperClass::shallow);
  EXPECT_EQ(classify_hopper(20.0, K, mu), HopperClass::steep);
  EXPECT_EQ(classify_hopper(84.9, K, mu), HopperClass::shallow);
  EXPECT_EQ(classify_hopper(85.1, K, mu), HopperClass::flat);
  EXPECT_STREQ(to_string(HopperClass::shallow), "shallow");
}

TEST(En1991Hopper, ShapeFactors) {
  // (6.9)-(6.11); the rectangular pyramid's 1 + b/a is 2 for a square, -> 1 (wedge) for a long one.
  EXPECT_EQ(hopper_shape_factor(HopperPlanform::conical), 2.0);
  EXPECT_EQ(hopper_shape_factor(HopperPlanform::square_pyramid), 2.0);
  EXPECT_EQ(hopper_shape_factor(HopperPlanform::wedge), 1.0);
  EXPECT_EQ(hopper_shape_factor(HopperPlanform::rectangular_pyramid, 0.5), 1.5);
  EXPECT_EQ(hopper_shape_factor(HopperPlanform::rectangular_pyramid, 1.0), 2.0);
  EXPECT_THROW(hopper_shape_factor(HopperPlanform::rectangular_pyramid, 2.0), InputError);
}

// Dlubal knowledge base 001450 ("Loads on Silo Hopper According to EN
// 1991-4"): cement, circular silo d_c = 5.00 m, h_c = 8.00 m (h_c/d_c = 1.6,
// intermediate), conical hopper beta = 39.8 deg, values for the maximum hopper
// pressures in the full condition K = 0.450, mu = 0.458 (the lower values),
// phi_r = 36 deg. Printed: tan 39.8 = 0.83 > (1 - 0.450)/(2 0.458) = 0.60 ->
// shallow; z_o = 6.07 m; h_o = 0.61 m; p_vf(z = h_c) = 69.27 kN/m^2;
// C_b = 1.0 (6.3); p_vft = 1.0 * 69.27 = 69.27 kN/m^2. The unit weight is not
// in the stored text; gamma_u = 16 kN/m^3 (Table E.1, cement) reproduces it.
// The example carries its rounded z_o = 6.07 m into (5.76)-(5.78): exactly,
// z_o = 6.0650 m and p_vf = 69.243 kPa; with mu = 1.25/(0.45 * 6.07) =
// 0.45763 (0.458 to the printed digits), z_o = 6.07 m exactly and p_vf =
// 69.265 kPa, printed 69.27. Tolerances: half a unit of the last printed digit.
TEST(En1991Hopper, WorkedExampleDlubalCementShallowHopper) {
  En1991Material cement;
  cement.gamma_u_N_m3 = 16000.0;
  cement.phi_r_deg = 36.0;
  cement.phi_im_deg = 30.0;
  cement.K_m = 0.450;  // a = 1: the characteristic values are the example's
  cement.mu_m = 0.458;
  const En1991Silo silo{pi * 2.5 * 2.5, pi * 5.0, 5.0, 8.0, true};
  const LoadCase c = LoadCase::max_hopper_filling;
  const CharacteristicValues v = characteristic_values(cement, c);

  EXPECT_NEAR(std::tan(deg_to_rad(39.8)), 0.83, 0.005);
  EXPECT_NEAR(steep_limit_tan_beta(v.K, v.mu), 0.60, 0.005);
  EXPECT_EQ(classify_hopper(39.8, v.K, v.mu), HopperClass::shallow);
  EXPECT_EQ(classify_slenderness(silo.h_c_m / silo.d_c_m), Slenderness::intermediate);
  EXPECT_NEAR(janssen_depth_m({16000.0, v.K, v.mu, silo.area_m2 / silo.perimeter_m}), 6.07, 0.005);

  const double p_vf = en1991_pressures(cement, silo, c, 8.0).p_vf_Pa;
  EXPECT_NEAR(p_vf, 69242.7557, 1e-3);  // the exact value, by hand (Python, doubles): 69242.75574
  En1991Material carried = cement;
  carried.mu_m = 1.25 / (0.45 * 6.07);
  const double p_vf_printed = en1991_pressures(carried, silo, c, 8.0).p_vf_Pa;
  EXPECT_NEAR(p_vf_printed, 69270.0, 5.0);

  // (6.2) with C_b = 1.0 (6.3); the hopper's own loads follow (6.26)-(6.28):
  // mu_heff = 0.55/(2 tan 39.8) = 0.330065, n = 2 0.8 mu_heff cot 39.8 = 0.633851,
  // F_f = 1 - 0.2/(1 + tan 39.8/mu_heff) = 0.943250 (by hand; the stored example
  // stops before printing them). 1e-6: the hand values' 6 digits.
  const HopperGeometry g{39.8, 2.5 / std::tan(deg_to_rad(39.8)), 2.0};
  const HopperLoad l = hopper_filling(HopperClass::shallow, {16000.0, v.K, v.mu, v.phi_i_deg}, g, 1.0 * p_vf);
  EXPECT_EQ(l.p_vft_Pa, p_vf);
  EXPECT_NEAR(l.mu_heff, 0.330065, 1e-6);
  EXPECT_NEAR(l.n, 0.633851, 1e-6);
  EXPECT_NEAR(l.F, 0.943250, 1e-6);
  EXPECT_NEAR(hopper_pressures(l, g.h_h_m).p_n_Pa, l.F * p_vf, 1e-9 * p_vf);
}

// Steep: wheat in a cone, beta = 20 deg (tan = 0.36397 < 0.78378), h_h =
// 3/tan 20 = 8.242432 m, p_vft = 50 kPa for filling, 60 kPa for discharge.
// By hand (mpmath, 30 digits):
//   filling: mu_heff = mu_h = 0.327586206897, F_f = 1 - 0.2/(1 + 0.363970/0.327586)
//            = 0.905261179739, n = 2 0.8 0.327586 cot 20 = 1.44005713020;
//            x = h_h/2: p_v = 40586.1413128, p_nf = 36741.0581659, p_tf = 12035.8638819
//   discharge (phi_i = 33.6 deg): phi_wh = atan(0.327586) = 18.1380821556 deg,
//            epsilon = 52.3701271733 deg, F_e = 1.30794494278,
//            n = 2 (F_e mu_h cot 20 + F_e) - 2 = 2.97028418649;
//            x = h_h/2: p_v = 21677.0213449, p_ne = 28352.3504426, p_te = 9287.83893808
// 1e-10 relative: the hand values carry 12 digits.
TEST(En1991Hopper, SteepHopperByHand) {
  const auto [g, f, e] = wheat_cone_by_hand(
      20.0, HopperClass::steep,
      {0.327586206897, 0.905261179739, 1.44005713020, 1e-11, 40586.1413128, 36741.0581659, 12035.8638819},
      60000.0);
  EXPECT_NEAR(e.epsilon_deg, 52.3701271733, 1e-9);
  EXPECT_NEAR(e.F, 1.30794494278, 1e-11);
  EXPECT_NEAR(e.n, 2.97028418649, 1e-10);
  expect_mid_pressures(e, g, 21677.0213449, 28352.3504426, 9287.83893808);
  const HopperPressures pf = hopper_pressures(f, g.h_h_m / 2), pe = hopper_pressures(e, g.h_h_m / 2);
  EXPECT_GT(pe.p_n_Pa / pe.p_v_Pa, pf.p_n_Pa / pf.p_v_Pa);  // F_e > F_f
}

// Shallow: wheat in a cone, beta = 50 deg (tan = 1.19175 > 0.78378), h_h =
// 2.517299 m, p_vft = 50 kPa. By hand (mpmath):
//   mu_heff = (1 - 0.486486)/(2 1.191754) = 0.215444499897,
//   F_f = 0.969379648673, n = 2 0.8 mu_heff cot 50 = 0.289247040644;
//   x = h_h/2: p_v = 51063.3871865, p_nf = 49499.8083309, p_tf = 10664.4614508
// (n < 1: p_v first grows below the transition, then falls to 0 at the apex).
// Discharge = filling (6.4.3), whatever the discharge values given.
TEST(En1991Hopper, ShallowHopperByHandDischargesAsItFills) {
  const auto [g, f, e] = wheat_cone_by_hand(
      50.0, HopperClass::shallow,
      {0.215444499897, 0.969379648673, 0.289247040644, 1e-12, 51063.3871865, 49499.8083309, 10664.4614508},
      70000.0);
  EXPECT_EQ(e.F, f.F);
  EXPECT_EQ(e.n, f.n);
  EXPECT_EQ(e.p_vft_Pa, f.p_vft_Pa);
  EXPECT_EQ(hopper_pressures(e, 1.0).p_n_Pa, hopper_pressures(f, 1.0).p_n_Pa);
}

TEST(En1991Hopper, VerticalStressAtTheTransitionAndTheApex) {
  const double gamma = 9000.0, h = 5.0, p_vft = 40000.0;
  // x = h_h: u = 1, ln u = 0 -> p_v = p_vft exactly, for any n.
  for (double n : {0.3, 1.0, 1.44, 3.0}) EXPECT_EQ(hopper_p_v(gamma, h, n, p_vft, h), p_vft) << n;
  // n > 1: p_v ~ gamma x/(n - 1) at the apex (the u^n terms vanish faster):
  // p_v/x = gamma/(n-1) [1 - u^(n-1) (1 - p_vft (n-1)/(gamma h))], whose
  // remainder at u = 1e-9, n = 1.44 is 1.1e-4 * 0.61: tolerance 1e-3.
  const double n = 1.44, x = 1e-9 * h;
  EXPECT_NEAR(hopper_p_v(gamma, h, n, p_vft, x) / x, gamma / (n - 1.0), 1e-3 * gamma / (n - 1.0));
  EXPECT_EQ(hopper_p_v(gamma, h, n, p_vft, 0.0), 0.0);
  // n < 1: p_v ~ (p_vft - gamma h/(n-1)) u^n -> 0, slower than x.
  // At u = 1e-18: (p_vft + gamma h/0.7) u^0.3 = 104286 * 4.0e-6 = 0.415 Pa, the
  // rest (gamma h/0.7) u is u^0.7 = 3e-13 of it: 1e-9 relative.
  const double u = 1e-18, lead = (p_vft + gamma * h / 0.7) * std::pow(u, 0.3);
  EXPECT_NEAR(hopper_p_v(gamma, h, 0.3, p_vft, u * h), lead, 1e-9 * lead);
  // n = 1: the limit -gamma x ln u + p_vft u, and smooth through it: the value
  // at 1 lies at the mean of its neighbours at 1 -/+ 1e-6 to O(1e-12) (1e-9 relative).
  const double xm = 0.4 * h;
  const double at1 = hopper_p_v(gamma, h, 1.0, p_vft, xm);
  EXPECT_NEAR(at1, -gamma * xm * std::log(0.4) + p_vft * 0.4, 1e-12 * at1);
  const double lo = hopper_p_v(gamma, h, 1.0 - 1e-6, p_vft, xm),
               hi = hopper_p_v(gamma, h, 1.0 + 1e-6, p_vft, xm);
  EXPECT_NEAR(at1, 0.5 * (lo + hi), 1e-9 * at1);
  EXPECT_THROW(hopper_p_v(gamma, h, -0.5, p_vft, 0.0), std::invalid_argument);
}

TEST(En1991Hopper, VerticalStressSolvesTheConeSliceEquilibrium) {
  // A slice of a cone (S = 2) at height x, radius x tan(beta), with p_n = F p_v
  // and p_t = mu_heff F p_v on its wall: vertical equilibrium is
  //   dp_v/dx = (2/x) (F mu_heff cot(beta) + F - 1) p_v - gamma,
  // whatever F, so (6.7)'s n must be 2 (F mu cot + F - 1) for filling
  // ((6.18), (6.28)) and discharge ((6.8)) alike. Central difference, h = 1e-5 x:
  // truncation ~(h/x)^2 ~ 1e-10, round-off ~eps p_v/h ~ 1e-9 relative; 1e-7
  // of gamma + |n p_v/x|.
  for (double beta : {20.0, 50.0}) {
    const HopperGeometry g = cone(beta);
    const HopperClass c = classify_hopper(beta, kWheatFilling.K, kWheatFilling.mu_h);
    const HopperLoad f = hopper_filling(c, kWheatFilling, g, 50000.0);
    const HopperLoad e = hopper_discharge(c, kWheatDischarge, g, 60000.0, f);
    const double cot = 1.0 / std::tan(deg_to_rad(beta));
    for (const HopperLoad* l : {&f, &e}) {
      for (double u : {0.1, 0.35, 0.7, 0.95}) {
        const double x = u * g.h_h_m, dx = 1e-5 * x;
        const double slope =
            (hopper_pressures(*l, x + dx).p_v_Pa - hopper_pressures(*l, x - dx).p_v_Pa) / (2 * dx);
        const double p_v = hopper_pressures(*l, x).p_v_Pa;
        const double rhs = 2.0 / x * (l->F * l->mu_heff * cot + l->F - 1.0) * p_v - 9000.0;
        EXPECT_NEAR(slope, rhs, 1e-7 * (9000.0 + std::abs(l->n * p_v / x))) << "beta " << beta << " u " << u;
      }
    }
  }
}

TEST(En1991Hopper, FillingIsContinuousAcrossTheSteepShallowBoundary) {
  // At tan(beta) = (1 - K)/(2 mu_h), (6.26) gives mu_heff = mu_h: the shallow
  // filling loads meet the steep ones. 1e-7 deg either side moves tan(beta) by
  // ~2e-9 and the loads by as much: 1e-7 relative. Discharge jumps there:
  // Walker's F_e = 0.9948 (steep) against the shallow hopper's F_f = 0.9410.
  const double beta_c = rad_to_deg(std::atan(steep_limit_tan_beta(kWheatFilling.K, kWheatFilling.mu_h)));
  const HopperGeometry below = cone(beta_c - 1e-7), above = cone(beta_c + 1e-7);
  const HopperClass cb = classify_hopper(below.beta_deg, kWheatFilling.K, kWheatFilling.mu_h);
  const HopperClass ca = classify_hopper(above.beta_deg, kWheatFilling.K, kWheatFilling.mu_h);
  ASSERT_EQ(cb, HopperClass::steep);
  ASSERT_EQ(ca, HopperClass::shallow);
  const HopperLoad fb = hopper_filling(cb, kWheatFilling, below, 50000.0);
  const HopperLoad fa = hopper_filling(ca, kWheatFilling, above, 50000.0);
  EXPECT_NEAR(fa.mu_heff, fb.mu_heff, 1e-7 * fb.mu_heff);
  EXPECT_NEAR(fa.F, fb.F, 1e-7);
  EXPECT_NEAR(fa.n, fb.n, 1e-7 * fb.n);
  const double xb = 0.5 * below.h_h_m, xa = 0.5 * above.h_h_m;
  EXPECT_NEAR(hopper_pressures(fa, xa).p_n_Pa, hopper_pressures(fb, xb).p_n_Pa,
              1e-7 * hopper_pressures(fb, xb).p_n_Pa);
  const HopperLoad eb = hopper_discharge(cb, kWheatDischarge, below, 50000.0, fb);
  const HopperLoad ea = hopper_discharge(ca, kWheatDischarge, above, 50000.0, fa);
  EXPECT_NEAR(eb.F, 0.994812195, 1e-8);  // by hand, 9 digits
  EXPECT_NEAR(ea.F, 0.941048218, 1e-8);
}

TEST(En1991Hopper, WalkerCapsTheWallFrictionAtTheSolids) {
  // atan(mu_h) > phi_i: phi_wh = phi_i, asin(1) = 90 deg, epsilon = phi_i + 90 deg
  // (1e-9 deg: round-off of the degree conversions).
  const HopperSolid rough{9000.0, 0.5, std::tan(deg_to_rad(40.0)), 30.0};
  const HopperGeometry g = cone(15.0);
  const HopperLoad f = hopper_filling(HopperClass::steep, rough, g, 1000.0);
  const HopperLoad e = hopper_discharge(HopperClass::steep, rough, g, 1000.0, f);
  EXPECT_NEAR(e.epsilon_deg, 120.0, 1e-9);
  EXPECT_TRUE(std::isfinite(e.F));
  EXPECT_GT(e.F, 0.0);
}

TEST(En1991Hopper, InvalidInputsThrowNamingTheField) {
  HopperSolid s = kWheatFilling;
  s.gamma_N_m3 = 0.0;
  try {
    hopper_filling(HopperClass::steep, s, cone(20.0), 1.0);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gamma_N_m3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(hopper_filling(HopperClass::steep, kWheatFilling, {90.0, 1.0, 2.0}, 1.0), InputError);
  EXPECT_THROW(hopper_filling(HopperClass::steep, kWheatFilling, {20.0, 0.0, 2.0}, 1.0), InputError);
  s = kWheatDischarge;
  s.phi_i_deg = 0.0;
  const HopperLoad f = hopper_filling(HopperClass::steep, kWheatFilling, cone(20.0), 1.0);
  EXPECT_THROW(hopper_discharge(HopperClass::steep, s, cone(20.0), 1.0, f), InputError);
}

}  // namespace
}  // namespace silo::reference
