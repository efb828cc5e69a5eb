#pragma once
// The granular solid shared by every model (DESIGN §2).
//
// A named material (`material.name = wheat`) takes its friction angle (phi_im),
// angle of repose (phi_r) and wall friction (mu_m of the chosen wall class)
// from EN 1991-4 Table E.1; explicit keys override. Choices written down here:
//  * wall friction of a named material: phi_w = atan(mu_m) for `wall_class`
//    (default D2, "smooth": steel or concrete walls of most silos);
//  * solid density of a named material, when not given: the table's mean bulk
//    unit weight (gamma_l + gamma_u)/2 divided by g * 0.6, i.e. a solid that
//    packs at a random-loose solid fraction of 0.6 to the table's bulk weight;
//  * EN 1991-4 values of a custom (unnamed) material: K_m = 1.1 (1 - sin phi)
//    (eq. 4.7), mu_m = tan(phi_w), and the conversion factors of the table's
//    conservative "default" row, as the code asks for untested solids.

#include <optional>
#include <string>

#include "silo/material/en1991_table.hpp"
#include "silo/reference/en1991.hpp"

namespace silo::material {

enum class WallClass { D1, D2, D3 };

struct Material {
  std::string name{};                        // "" for a custom material
  double grain_diameter_m = 0.0;             // d
  double density_kg_m3 = 0.0;                // solid density rho_s
  double friction_angle_deg = 0.0;           // phi, grain-grain (internal)
  double wall_friction_angle_deg = 0.0;      // phi_w, grain-wall
  double repose_angle_deg = 0.0;             // phi_r, for heaps and EN 1991-4 squat silos
  std::optional<double> K{};                 // lateral pressure ratio override
  std::optional<double> unit_weight_N_m3{};  // bulk unit weight override for references
  WallClass wall_class = WallClass::D2;
  const En1991Row* en1991 = nullptr;  // the Table E.1 row of a named material

  double mu() const;             // tan(phi)
  double mu_w() const;           // tan(phi_w)
  double grain_mass_kg() const;  // rho_s pi d^3 / 6
};

// Throws InputError naming the key: sizes > 0, density > 0, angles in (0, 90).
void validate(const Material& m);

// EN 1991-4 property set (characteristic upper unit weight, mean values and
// conversion factors) for this material; see the header comment for custom
// materials. `gamma_fallback_N_m3` is used where neither the table nor
// `unit_weight` gives gamma_u.
reference::En1991Material to_en1991(const Material& m, double gamma_fallback_N_m3);

WallClass parse_wall_class(const std::string& word);  // throws InputError
const char* to_string(WallClass c);

}  // namespace silo::material
