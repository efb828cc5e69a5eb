#pragma once
// Janssen's (1895) solution for a prismatic silo of any cross-section.
//
// Slice equilibrium dp_v/dz = gamma - (U/A) mu_w K p_v with p_v(0) = 0 gives
//   z0   = A / (K mu_w U)                  (Janssen depth, m)
//   p_v  = gamma z0 (1 - exp(-z/z0))       (mean vertical stress, Pa)
//   p_h  = K p_v                           (wall normal pressure)
//   p_w  = mu_w p_h                        (wall frictional traction)
// Saturation: p_h -> gamma A / (mu_w U); 99 % of it is reached at z0 ln 100.

#include <optional>
#include <string>

namespace silo::reference {

// Lateral pressure ratio rules (DESIGN §3):
//   jaky   K = 1 - sin(phi)                      (Jaky 1944, at rest)
//   koenen K = (1 - sin phi) / (1 + sin phi)     (Koenen 1896 / Rankine active)
//   en1991 K = 1.1 (1 - sin phi)                 (EN 1991-4 eq. 4.7)
//   given  K from the config
enum class KRule { jaky, koenen, en1991, given };

// Throws InputError if rule == given and K is absent, or phi outside (0, 90).
double lateral_ratio(KRule rule, double friction_angle_deg, std::optional<double> K_given = {});
KRule parse_k_rule(const std::string& word);  // throws InputError listing the words
std::string k_rule_words();                   // "jaky|koenen|en1991|given"
const char* to_string(KRule rule);

struct JanssenParams {
  double unit_weight_N_m3 = 0.0;    // bulk unit weight gamma
  double K = 0.0;                   // lateral pressure ratio
  double mu_w = 0.0;                // wall friction coefficient tan(phi_w)
  double hydraulic_radius_m = 0.0;  // A / U
};

struct Pressures {
  double p_v_Pa = 0.0;
  double p_h_Pa = 0.0;
  double p_w_Pa = 0.0;
};

double janssen_depth_m(const JanssenParams& p);            // z0
double janssen_saturation_p_h_Pa(const JanssenParams& p);  // gamma A / (mu_w U)
Pressures janssen(const JanssenParams& p, double z_m);

}  // namespace silo::reference
