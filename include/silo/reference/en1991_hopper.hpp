#pragma once
// EN 1991-4:2006 §6: symmetrical filling and discharge loads on the walls of a
// hopper. x is the height above the hopper's (virtual) apex, h_h the height
// of the apex below the transition; p_v is the mean vertical stress in the
// solid, p_n the pressure normal to the hopper wall, p_t the frictional
// traction along it (down the slope on the wall). SI units.
//
// Where the equations come from (the text of the standard could not be read;
// see src/reference/en1991_hopper.cpp for what each stored source gives):
// (6.1), (6.2), (6.3) and (6.28) with their numbers from the Dlubal worked
// example (knowledge base 001450); the others from public implementations
// that agree on every formula and, where they number them, on the numbers.

namespace silo::reference {

// §6.1: a hopper is steep if tan(beta) < (1 - K) / (2 mu_h)   (6.1),
// flat if its wall is inclined less than 5 degrees to the horizontal
// (beta > 85 deg), shallow otherwise. K and mu_h are the lower characteristic
// values (the Dlubal example classifies with K = K_m/a_K, mu_h = mu_m/a_mu).
enum class HopperClass { steep, shallow, flat };
const char* to_string(HopperClass c);
// (1 - K) / (2 mu_h): the largest tan(beta) of a steep hopper.
double steep_limit_tan_beta(double K, double mu_h);
HopperClass classify_hopper(double beta_deg, double K, double mu_h);

// Shape coefficient S (6.9)-(6.11): 2 for a conical or square pyramidal
// hopper, 1 for a wedge, 1 + b/a for a pyramid over a rectangle of sides
// a >= b.
enum class HopperPlanform { conical, square_pyramid, rectangular_pyramid, wedge };
double hopper_shape_factor(HopperPlanform p, double b_over_a = 1.0);

struct HopperGeometry {
  double beta_deg = 0.0;  // apex half-angle: the wall's inclination from the vertical
  double h_h_m = 0.0;     // height of the transition above the (virtual) apex
  double S = 2.0;         // shape coefficient (6.9)-(6.11)
};

// The solid's values for one load case (Table 3.1), characteristic or mean.
struct HopperSolid {
  double gamma_N_m3 = 0.0;
  double K = 0.0;          // lateral pressure ratio (shallow hoppers' mu_heff, (6.26))
  double mu_h = 0.0;       // hopper wall friction coefficient
  double phi_i_deg = 0.0;  // angle of internal friction (steep discharge, (6.22))
};

inline constexpr double kHopperB = 0.2;  // b, the empirical coefficient of (6.17) and (6.27)

// One hopper load (filling or discharge) reduced to its parameters: with them
// the pressures at any height follow from (6.7) alone.
struct HopperLoad {
  HopperClass hopper_class = HopperClass::steep;
  double mu_heff = 0.0;      // wall friction mobilised: mu_h (steep), (6.26) (shallow)
  double F = 0.0;            // p_n / p_v: F_f (6.17), (6.27) or F_e (6.21)
  double n = 0.0;            // exponent of (6.7): (6.18), (6.28) or (6.8)
  double epsilon_deg = 0.0;  // Walker's epsilon (6.22), steep discharge only (else 0)
  double gamma_N_m3 = 0.0;
  double h_h_m = 0.0;     // height above the apex where p_v = p_vft (the transition)
  double p_vft_Pa = 0.0;  // mean vertical stress there, (6.2)
};

// (6.7): p_v(x) = gamma h_h/(n - 1) [(x/h_h) - (x/h_h)^n] + p_vft (x/h_h)^n,
// with its limit -gamma x ln(x/h_h) + p_vft (x/h_h) at n = 1. p_v(h_h) = p_vft;
// p_v -> 0 at the apex if n > 0 (0 is returned for x <= 0; for n <= 0 there is
// no finite apex value and x <= 0 throws std::invalid_argument).
// Preconditions: h_h > 0, n finite; x > h_h is taken as h_h.
double hopper_p_v(double gamma_N_m3, double h_h_m, double n, double p_vft_Pa, double x_m);

// Filling (§6.3.2 steep, §6.4.2 shallow; a flat bottom is computed as
// shallow, the flat-bottom rules of §6.2 are not implemented):
//   steep:   mu_heff = mu_h, F_f = 1 - b/(1 + tan beta/mu_h) (6.17), n = S (1-b) mu_h cot beta (6.18)
//   shallow: mu_heff = (1 - K)/(2 tan beta) (6.26), F_f = 1 - b/(1 + tan beta/mu_heff) (6.27),
//            n = S (1 - b) mu_heff cot beta (6.28)
// `c` is the class (6.1) of the lower characteristic values; `p_vft_Pa` from (6.2).
HopperLoad hopper_filling(HopperClass c, const HopperSolid& s, const HopperGeometry& g, double p_vft_Pa);

// Discharge: steep (§6.3.3) by Walker's F_e with mu_heff = mu_h,
//   phi_wh = atan(mu_h) (6.23), epsilon = phi_wh + asin(sin phi_wh / sin phi_i) (6.22),
//   F_e = (1 + sin phi_i cos epsilon)/(1 - sin phi_i cos(2 beta + epsilon)) (6.21),
//   n = S (F_e mu_h cot beta + F_e) - 2 (the general form (6.8));
// shallow and flat (§6.4.3): the filling loads, i.e. the `filling` given.
HopperLoad hopper_discharge(HopperClass c, const HopperSolid& s, const HopperGeometry& g, double p_vft_Pa,
                            const HopperLoad& filling);

struct HopperPressures {
  double p_v_Pa = 0.0;  // mean vertical stress (6.7)
  double p_n_Pa = 0.0;  // normal to the hopper wall: F p_v
  double p_t_Pa = 0.0;  // frictional traction: mu_heff F p_v
};
// At height x above the apex (0 <= x <= load.h_h_m).
HopperPressures hopper_pressures(const HopperLoad& load, double x_m);

}  // namespace silo::reference
