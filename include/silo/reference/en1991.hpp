#pragma once
// EN 1991-4:2006 symmetrical filling and discharge pressures on the vertical
// walls of a silo (sections 3.3, 5.2, 5.3; Table 3.1; Annex E for material
// values). Equation numbers in comments refer to EN 1991-4:2006.

#include <string>

namespace silo::reference {

// §1.5.x / 5.1: slenderness by h_c/d_c:
//   slender      h_c/d_c >= 2.0
//   intermediate 1.0 < h_c/d_c < 2.0
//   squat        0.4 < h_c/d_c <= 1.0
//   retaining    h_c/d_c <= 0.4 (pressures computed as for squat silos here; say so)
enum class Slenderness { slender, intermediate, squat, retaining };
Slenderness classify_slenderness(double hc_over_dc);
const char* to_string(Slenderness s);

// Table 3.1: which extreme of each property gives the extreme of a load: on
// the vertical wall (max_p_h, max_p_w), on the hopper or bottom (max_p_v), on
// the hopper wall during filling and during discharge (§6; the hopper wall's
// mu_h is the wall's mu here: one wall class for barrel and hopper).
enum class LoadCase { max_p_h, max_p_w, max_p_v, max_hopper_filling, max_hopper_discharge };
const char* to_string(LoadCase c);

// Mean values and conversion factors of one material (Annex E, Table E.1),
// with the wall friction coefficient already chosen for the wall class.
struct En1991Material {
  double gamma_u_N_m3 = 0.0;  // upper characteristic unit weight (used for all loads, §4.2.2)
  double phi_r_deg = 0.0;     // angle of repose
  double phi_im_deg = 0.0;    // mean angle of internal friction
  double a_phi = 1.0;         // conversion factor for phi_i
  double K_m = 0.0;           // mean lateral pressure ratio
  double a_K = 1.0;
  double mu_m = 0.0;  // mean wall friction coefficient for the wall class
  double a_mu = 1.0;
  double C_op = 0.0;  // patch load reference factor (reported, not used here)
};

struct CharacteristicValues {
  double K = 0.0;
  double mu = 0.0;
  double phi_i_deg = 0.0;
};
// Upper value = mean x a, lower = mean / a (§4.2.3 (4)); Table 3.1 picks:
//   max_p_h: mu lower, K upper, phi_i lower
//   max_p_w: mu upper, K upper, phi_i lower
//   max_p_v: mu lower, K lower, phi_i upper
//   max_hopper_filling:   mu lower, K lower, phi_i lower
//   max_hopper_discharge: mu lower, K upper, phi_i upper
CharacteristicValues characteristic_values(const En1991Material& m, LoadCase c);

struct En1991Silo {
  double area_m2 = 0.0;
  double perimeter_m = 0.0;
  double d_c_m = 0.0;    // characteristic inner dimension (inscribed diameter)
  double h_c_m = 0.0;    // height of the vertical walls from transition to equivalent surface
  bool circular = true;  // picks the h_o formula: r/3 tan(phi_r) (circular) or d_c/4 tan(phi_r)
};

struct En1991Pressures {
  double p_hf_Pa = 0.0;  // filling, normal to the wall
  double p_wf_Pa = 0.0;  // filling, wall friction traction
  double p_vf_Pa = 0.0;  // filling, vertical stress in the solid
  double p_he_Pa = 0.0;  // discharge = C_h p_hf
  double p_we_Pa = 0.0;  // discharge = C_w p_wf
};

struct DischargeFactors {
  double C_h = 1.0;
  double C_w = 1.0;
};
// §5.2.2.2 (slender: C_h = 1.15, C_w = 1.10) and §5.3.2.2 (intermediate and
// squat: C_h = 1 + 0.15 C_S, C_w = 1 + 0.1 C_S with C_S = h_c/d_c - 1, >= 0).
DischargeFactors discharge_factors(double hc_over_dc);

// Filling pressures at depth z below the equivalent surface for load case c:
// slender silos by eqs. 5.1-5.6 (Janssen form Y_J); intermediate and squat by
// eqs. 5.71-5.80 (Y_R with h_o from phi_r).
En1991Pressures en1991_pressures(const En1991Material& m, const En1991Silo& s, LoadCase c, double z_m);

}  // namespace silo::reference
