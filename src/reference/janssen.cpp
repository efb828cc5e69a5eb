// Janssen's (1895) prismatic-silo solution and the lateral pressure ratio
// rules. See include/silo/reference/janssen.hpp for the equations.

#include "silo/reference/janssen.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "silo/common/error.hpp"
#include "silo/common/keywords.hpp"
#include "silo/common/require.hpp"
#include "silo/common/text.hpp"
#include "silo/common/vec.hpp"

namespace silo::reference {
namespace {

// The one table from config word to rule (STYLE §5): parse_k_rule, to_string
// and the error message all read it.
constexpr std::array<Keyword<KRule>, 4> k_rule_table{{
    {"jaky", KRule::jaky},
    {"koenen", KRule::koenen},
    {"en1991", KRule::en1991},
    {"given", KRule::given},
}};

// Precondition check for the Janssen parameters: every one is a physical
// magnitude that must be positive and finite (mu_w = 0 would make z0 infinite;
// that hydrostatic limit is not represented here).
void validate(const JanssenParams& p) {
  require_positive(p.unit_weight_N_m3, "janssen: unit_weight", "N/m^3");
  require_positive(p.K, "janssen: K");
  require_positive(p.mu_w, "janssen: mu_w");
  require_positive(p.hydraulic_radius_m, "janssen: hydraulic_radius", "m");
}

}  // namespace

// K from the friction angle phi (degrees, 0 < phi < 90):
//   jaky   K = 1 - sin phi                  Jaky (1944), earth pressure at rest
//   koenen K = (1 - sin phi)/(1 + sin phi)  Koenen (1896) = Rankine active ratio
//   en1991 K = 1.1 (1 - sin phi)            EN 1991-4:2006 §4.2.2 (5), eq. (4.7):
//                                           K_m from phi_im, the 1.1 allowing
//                                           for wall roughness
//   given  K as configured (> 0, finite); the angle is not used and not checked.
double lateral_ratio(KRule rule, double friction_angle_deg, std::optional<double> K_given) {
  if (rule == KRule::given) {
    if (!K_given) throw InputError("reference.K_rule = given needs material.K");
    require_positive(*K_given, "material.K");
    return *K_given;
  }
  if (!(std::isfinite(friction_angle_deg) && friction_angle_deg > 0.0 && friction_angle_deg < 90.0)) {
    throw InputError("material.friction_angle = " + number_text(friction_angle_deg) +
                     " deg must lie in (0, 90) for K_rule = " + to_string(rule));
  }
  const double s = std::sin(deg_to_rad(friction_angle_deg));
  switch (rule) {
    case KRule::jaky:
      return 1.0 - s;
    case KRule::koenen:
      return (1.0 - s) / (1.0 + s);
    case KRule::en1991:
      return 1.1 * (1.0 - s);
    case KRule::given:
      break;  // handled above
  }
  throw std::logic_error("lateral_ratio: unhandled KRule");
}

KRule parse_k_rule(const std::string& word) {
  return from_word(k_rule_table, word, "reference.K_rule", "rule");
}

const char* to_string(KRule rule) { return word_of(k_rule_table, rule); }

std::string k_rule_words() { return word_list(k_rule_table, "|"); }

// z0 = A / (K mu_w U) = R / (K mu_w), R = A/U the hydraulic radius (m).
double janssen_depth_m(const JanssenParams& p) {
  validate(p);
  return p.hydraulic_radius_m / (p.K * p.mu_w);
}

// Saturation p_h(inf) = K gamma z0 = gamma R / mu_w (Pa): at depth the whole
// weight of a slice is carried by wall friction, gamma A dz = mu_w p_h U dz.
double janssen_saturation_p_h_Pa(const JanssenParams& p) {
  validate(p);
  return p.unit_weight_N_m3 * p.hydraulic_radius_m / p.mu_w;
}

// p_v = gamma z0 (1 - exp(-z/z0)), p_h = K p_v, p_w = mu_w p_h.
// Precondition: z >= 0 and finite (depth below the free surface, m).
// -expm1(-x) keeps full relative precision of 1 - exp(-x) for small z, so the
// hydrostatic limit p_v -> gamma z is exact to round-off.
Pressures janssen(const JanssenParams& p, double z_m) {
  if (!(std::isfinite(z_m) && z_m >= 0.0)) {
    throw std::invalid_argument("janssen: depth z = " + number_text(z_m) + " m must be >= 0 and finite");
  }
  const double z0 = janssen_depth_m(p);
  Pressures out;
  out.p_v_Pa = p.unit_weight_N_m3 * z0 * -std::expm1(-z_m / z0);
  out.p_h_Pa = p.K * out.p_v_Pa;
  out.p_w_Pa = p.mu_w * out.p_h_Pa;
  return out;
}

}  // namespace silo::reference
