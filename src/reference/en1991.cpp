// EN 1991-4:2006 symmetrical filling and discharge pressures on vertical silo
// walls. Notation and clause numbers follow EN 1991-4:2006; z is the depth
// below the equivalent surface (m), pressures in Pa.
//
// Sources checked: the formulas below agree with two independent public
// implementations of the 2006 edition (sthanhe/engMan @Silo/Silo.m for the
// squat/intermediate expressions and the discharge factors; arturopala/encalmo
// silos/*.scala for Table E.1 values, Table 3.1 and the slender expressions).
// The text of the standard itself could not be retrieved, so the equation
// numbers quoted are those of the 2006 edition as recalled, not re-read.

#include "silo/reference/en1991.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "silo/common/error.hpp"
#include "silo/common/require.hpp"
#include "silo/common/text.hpp"
#include "silo/common/vec.hpp"

namespace silo::reference {
namespace {

// Conversion factors a >= 1 (Table E.1: upper = mean a, lower = mean / a).
void require_factor(double value, const char* name) {
  if (!(std::isfinite(value) && value >= 1.0)) {
    throw InputError(std::string("en1991: ") + name + " = " + number_text(value) +
                     " must be >= 1 and finite");
  }
}

void validate(const En1991Material& m) {
  require_positive(m.gamma_u_N_m3, "en1991: material.gamma_u_N_m3");
  require_positive(m.K_m, "en1991: material.K_m");
  require_positive(m.mu_m, "en1991: material.mu_m");
  require_positive(m.phi_im_deg, "en1991: material.phi_im_deg");
  require_factor(m.a_phi, "material.a_phi");
  require_factor(m.a_K, "material.a_K");
  require_factor(m.a_mu, "material.a_mu");
}

void validate(const En1991Silo& s) {
  require_positive(s.area_m2, "en1991: silo.area_m2");
  require_positive(s.perimeter_m, "en1991: silo.perimeter_m");
  require_positive(s.d_c_m, "en1991: silo.d_c_m");
  require_positive(s.h_c_m, "en1991: silo.h_c_m");
}

// Slender silos, §5.2.1.1 eqs. (5.1)-(5.6): the Janssen form
//   p_hf = p_ho Y_J(z)            (5.1)
//   p_wf = mu p_ho Y_J(z)         (5.2)
//   p_vf = p_ho Y_J(z) / K        (5.3)
//   p_ho = gamma K z_o            (5.4)   (= gamma (A/U) / mu)
//   z_o  = A / (K mu U)           (5.5)
//   Y_J  = 1 - exp(-z / z_o)      (5.6)
En1991Pressures slender_filling(double gamma, double K, double mu, double A_over_U, double z) {
  const double z_o = A_over_U / (K * mu);
  const double p_ho = gamma * K * z_o;
  const double Y_J = -std::expm1(-z / z_o);
  En1991Pressures p;
  p.p_hf_Pa = p_ho * Y_J;
  p.p_wf_Pa = mu * p_ho * Y_J;
  p.p_vf_Pa = p_ho * Y_J / K;
  return p;
}

// Intermediate and squat silos, §5.3.1.1 eqs. (5.71)-(5.78):
//   p_hf = p_ho Y_R(z)                                          (5.71)
//   p_wf = mu p_hf                                              (5.72)
//   p_ho = gamma K z_o,  z_o = A / (K mu U)                     (5.73), (5.74)
//   Y_R  = 1 - ( (z - h_o)/(z_o - h_o) + 1 )^n   for z >= h_o   (5.75)
//   n    = -(1 + tan phi_r)(1 - h_o/z_o)                        (5.76)
//   p_vf = gamma z_V                                            (5.77)
//   z_V  = h_o - 1/(n+1) ( z_o - h_o - (z + z_o - 2 h_o)^(n+1) / (z_o - h_o)^n )   (5.78)
// h_o is the depth of the wall contact of the top pile below the equivalent
// surface: the pile of height h_tp = r tan phi_r (cone, circular) has its
// equivalent surface h_tp/3 above its base, so h_o = (r/3) tan phi_r; for a
// planar (ridge) pile across a rectangular section h_tp = (d_c/2) tan phi_r
// and the equivalent surface is h_tp/2 above the base: h_o = (d_c/4) tan phi_r.
//
// Written with b = (z + z_o - 2 h_o)/(z_o - h_o) and m = n + 1, (5.78) is
//   z_V = h_o + (z_o - h_o) (b^m - 1)/m,
// evaluated as expm1(m ln b)/m, which is exact as m -> 0 (limit ln b).
// Then d z_V/dz = b^n = 1 - Y_R, i.e. dp_vf/dz = gamma - (U/A) p_wf: vertical
// equilibrium of a slice, since (U/A) mu K z_o = 1.
//
// Above the pile base (0 <= z < h_o) the standard gives Y_R = 0 (no wall
// contact); we take p_vf = gamma z there, the same slice equilibrium with zero
// wall friction, which is continuous with z_V(h_o) = h_o.
// Requires h_o < z_o (so n < 0 and Y_R rises from 0 to 1); otherwise throws.
En1991Pressures squat_filling(double gamma, double K, double mu, double A_over_U, double h_o,
                              double tan_phi_r, double z) {
  const double z_o = A_over_U / (K * mu);
  if (!(h_o < z_o)) {
    throw InputError("en1991: the top pile's wall contact h_o = " + number_text(h_o) +
                     " m is not above z_o = A/(K mu U) = " + number_text(z_o) +
                     " m; the squat/intermediate expressions (5.75)-(5.78) need h_o < z_o (their exponent "
                     "n = -(1 + tan phi_r)(1 - h_o/z_o) must be negative): a wall this rough, a repose angle "
                     "this steep or a section this wide lies outside EN 1991-4");
  }
  En1991Pressures p;
  if (z < h_o) {
    p.p_vf_Pa = gamma * z;
    return p;
  }
  const double p_ho = gamma * K * z_o;
  const double n = -(1.0 + tan_phi_r) * (1.0 - h_o / z_o);
  const double m = n + 1.0;
  // ln b = ln(1 + (z - h_o)/(z_o - h_o)) via log1p: exactly 0 at z = h_o and
  // > 0 deeper, so Y_R lies in [0, 1) without clipping.
  const double ln_b = std::log1p((z - h_o) / (z_o - h_o));
  const double Y_R = -std::expm1(n * ln_b);
  const double growth = (std::abs(m) * ln_b < 1e-12) ? ln_b : std::expm1(m * ln_b) / m;
  const double z_V = h_o + (z_o - h_o) * growth;
  p.p_hf_Pa = p_ho * Y_R;
  p.p_wf_Pa = mu * p.p_hf_Pa;
  p.p_vf_Pa = gamma * z_V;
  return p;
}

}  // namespace

// §1.5 definitions / §5.1 (2)-(3): slender h_c/d_c >= 2; intermediate
// 1 < h_c/d_c < 2; squat 0.4 < h_c/d_c <= 1; retaining h_c/d_c <= 0.4.
Slenderness classify_slenderness(double hc_over_dc) {
  require_positive(hc_over_dc, "en1991: h_c/d_c");
  if (hc_over_dc >= 2.0) return Slenderness::slender;
  if (hc_over_dc > 1.0) return Slenderness::intermediate;
  if (hc_over_dc > 0.4) return Slenderness::squat;
  return Slenderness::retaining;
}

const char* to_string(Slenderness s) {
  switch (s) {
    case Slenderness::slender:
      return "slender";
    case Slenderness::intermediate:
      return "intermediate";
    case Slenderness::squat:
      return "squat";
    case Slenderness::retaining:
      return "retaining";
  }
  return "unknown";
}

const char* to_string(LoadCase c) {
  switch (c) {
    case LoadCase::max_p_h:
      return "max_p_h";
    case LoadCase::max_p_w:
      return "max_p_w";
    case LoadCase::max_p_v:
      return "max_p_v";
    case LoadCase::max_hopper_filling:
      return "max_hopper_filling";
    case LoadCase::max_hopper_discharge:
      return "max_hopper_discharge";
  }
  return "unknown";
}

// §4.2.3 (4): upper characteristic = mean x a, lower = mean / a (Table E.1
// conversion factors a_K, a_mu, a_phi). Table 3.1 picks, per load case:
//   max normal pressure on the vertical wall   (max_p_h): mu lower, K upper, phi_i lower
//   max frictional traction on the wall        (max_p_w): mu upper, K upper, phi_i lower
//   max vertical load on hopper or bottom      (max_p_v): mu lower, K lower, phi_i upper
//   max hopper pressure on filling  (max_hopper_filling):   mu_h lower, K lower, phi_i lower
//   max hopper pressure on discharge (max_hopper_discharge): mu_h lower, K upper, phi_i upper
// The two hopper rows are not read in the standard: they are those of two
// public implementations (a written specification's "T1"/"T2" and a Python
// SiloCalcs class's max_hopper_filling/max_hopper_discharge), and the Dlubal
// hopper example (knowledge base 001450) classifies and fills with K and mu
// lower. With one wall class mu_h = mu.
CharacteristicValues characteristic_values(const En1991Material& m, LoadCase c) {
  validate(m);
  const double K_u = m.K_m * m.a_K, K_l = m.K_m / m.a_K;
  const double mu_u = m.mu_m * m.a_mu, mu_l = m.mu_m / m.a_mu;
  const double phi_u = m.phi_im_deg * m.a_phi, phi_l = m.phi_im_deg / m.a_phi;
  switch (c) {
    case LoadCase::max_p_h:
      return {K_u, mu_l, phi_l};
    case LoadCase::max_p_w:
      return {K_u, mu_u, phi_l};
    case LoadCase::max_p_v:
      return {K_l, mu_l, phi_u};
    case LoadCase::max_hopper_filling:
      return {K_l, mu_l, phi_l};
    case LoadCase::max_hopper_discharge:
      return {K_u, mu_l, phi_u};
  }
  throw std::logic_error("characteristic_values: unhandled LoadCase");
}

// Symmetrical discharge factors, p_he = C_h p_hf, p_we = C_w p_wf:
//   slender      §5.2.2.2 (5.18), (5.19): C_h = 1.15, C_w = 1.10
//   intermediate §5.3.2.2 (5.79)-(5.81):  C_h = 1 + 0.15 C_S, C_w = 1 + 0.1 C_S,
//                                         C_S = h_c/d_c - 1
//   squat        C_S clipped to 0:        C_h = C_w = 1
// Continuous at h_c/d_c = 2 (1.15, 1.10 from both sides) and at 1.
// (Top-discharged silos with no flow would have C_h = C_w = 1: not modelled.)
DischargeFactors discharge_factors(double hc_over_dc) {
  if (classify_slenderness(hc_over_dc) == Slenderness::slender) return {1.15, 1.10};
  const double C_S = std::max(hc_over_dc - 1.0, 0.0);
  return {1.0 + 0.15 * C_S, 1.0 + 0.1 * C_S};
}

// Retaining silos (h_c/d_c <= 0.4) are computed with the squat expressions:
// the retaining-silo rules of §5.4 (Rankine-type pressures on walls that do
// not reach the pile apex) are NOT implemented.
// Precondition: z >= 0 and finite; throws InputError on invalid material or
// geometry (names the field), std::invalid_argument on a bad z.
En1991Pressures en1991_pressures(const En1991Material& m, const En1991Silo& s, LoadCase c, double z_m) {
  if (!(std::isfinite(z_m) && z_m >= 0.0)) {
    throw std::invalid_argument("en1991_pressures: depth z = " + number_text(z_m) +
                                " m must be >= 0 and finite");
  }
  validate(s);
  const CharacteristicValues v = characteristic_values(m, c);  // validates m
  const double hc_over_dc = s.h_c_m / s.d_c_m;
  const double A_over_U = s.area_m2 / s.perimeter_m;
  const double gamma = m.gamma_u_N_m3;

  En1991Pressures p;
  if (classify_slenderness(hc_over_dc) == Slenderness::slender) {
    p = slender_filling(gamma, v.K, v.mu, A_over_U, z_m);
  } else {
    if (!(std::isfinite(m.phi_r_deg) && m.phi_r_deg > 0.0 && m.phi_r_deg < 90.0)) {
      throw InputError("en1991: material.phi_r_deg = " + number_text(m.phi_r_deg) +
                       " deg must lie in (0, 90) for squat and intermediate silos");
    }
    const double tan_phi_r = std::tan(deg_to_rad(m.phi_r_deg));
    const double h_o = s.circular ? (s.d_c_m / 2.0) / 3.0 * tan_phi_r : s.d_c_m / 4.0 * tan_phi_r;
    p = squat_filling(gamma, v.K, v.mu, A_over_U, h_o, tan_phi_r, z_m);
  }
  const DischargeFactors f = discharge_factors(hc_over_dc);
  p.p_he_Pa = f.C_h * p.p_hf_Pa;
  p.p_we_Pa = f.C_w * p.p_wf_Pa;
  return p;
}

}  // namespace silo::reference
