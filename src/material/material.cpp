#include "silo/material/material.hpp"

#include <array>
#include <cmath>

#include "silo/common/error.hpp"
#include "silo/common/keywords.hpp"
#include "silo/common/require.hpp"
#include "silo/common/text.hpp"
#include "silo/common/vec.hpp"

namespace silo::material {
namespace {

// `at_zero`: why the angle cannot be 0 (the tangent of the angle is the
// friction coefficient; at 90 deg it is infinite).
void require_angle(double deg, const char* key, const char* at_zero) {
  if (!std::isfinite(deg) || deg <= 0.0 || deg >= 90.0)
    throw InputError(
        std::string(key) + " = " + number_text(deg) + " deg is outside the open interval (0, 90) deg (" +
        (deg >= 90.0 ? "its tangent, the friction coefficient, is infinite at 90 deg" : at_zero) + ")");
}

// EN 1991-4 Table 4.1's wall surface categories: D1 slippery, D2 smooth, D3 rough.
constexpr std::array<Keyword<WallClass>, 3> wall_class_table{{
    {"D1", WallClass::D1},
    {"D2", WallClass::D2},
    {"D3", WallClass::D3},
}};

}  // namespace

double Material::mu() const { return std::tan(deg_to_rad(friction_angle_deg)); }
double Material::mu_w() const { return std::tan(deg_to_rad(wall_friction_angle_deg)); }
double Material::grain_mass_kg() const {
  return density_kg_m3 * pi * grain_diameter_m * grain_diameter_m * grain_diameter_m / 6.0;
}

void validate(const Material& m) {
  require_positive(m.grain_diameter_m, "material.grain_diameter", "m");
  require_positive(m.density_kg_m3, "material.density", "kg/m^3");
  require_angle(
      m.friction_angle_deg, "material.friction_angle",
      "a solid without internal friction is a liquid: it has no angle of repose, and the CA and the "
      "deposition split their loads within its friction cone; a frictionless model: "
      "ca.friction_angle = 0, dem.friction = 0");
  require_angle(m.wall_friction_angle_deg, "material.wall_friction_angle",
                "mu_w = 0 makes Janssen's and EN 1991-4's z0 = A/(K mu_w U) infinite, the hydrostatic limit "
                "they do not represent; a frictionless wall in a model: ca.wall = smooth with "
                "ca.wall_friction_angle = 0, dem.wall_friction = 0");
  require_angle(m.repose_angle_deg, "material.repose_angle",
                "a heap at 0 deg is a flat surface: leave ca.surface = flat");
  if (m.K) require_positive(*m.K, "material.K");
  if (m.unit_weight_N_m3) require_positive(*m.unit_weight_N_m3, "material.unit_weight", "N/m^3");
}

reference::En1991Material to_en1991(const Material& m, double gamma_fallback_N_m3) {
  reference::En1991Material e;
  const En1991Row& conservative = *find_en1991_row("default");
  const En1991Row* row = m.en1991;
  e.phi_r_deg = m.repose_angle_deg;
  e.phi_im_deg = m.friction_angle_deg;
  e.mu_m = m.mu_w();
  if (row) {
    e.gamma_u_N_m3 = row->gamma_u_kN_m3 * 1e3;
    e.a_phi = row->a_phi;
    e.K_m = row->K_m;
    e.a_K = row->a_K;
    e.a_mu = row->a_mu;
    e.C_op = row->C_op;
  } else {
    e.gamma_u_N_m3 = gamma_fallback_N_m3;
    e.a_phi = conservative.a_phi;
    e.K_m = 1.1 * (1.0 - std::sin(deg_to_rad(m.friction_angle_deg)));  // EN 1991-4 eq. (4.7)
    e.a_K = conservative.a_K;
    e.a_mu = conservative.a_mu;
    e.C_op = conservative.C_op;
  }
  if (m.unit_weight_N_m3) e.gamma_u_N_m3 = *m.unit_weight_N_m3;
  if (m.K) e.K_m = *m.K;
  return e;
}

WallClass parse_wall_class(const std::string& word) {
  return from_word(wall_class_table, word, "material.wall_class", "class");
}

const char* to_string(WallClass c) { return word_of(wall_class_table, c); }

}  // namespace silo::material
