#pragma once
// Parameters of a DEM filling run (the [dem] section, DESIGN §8), SI units.
// Plain aggregate with defaults; io::read_dem_params fills it from a config,
// the set-up checks it (validate) and the time step against the contact time.

#include <cstdint>
#include <optional>
#include <string>

#include "silo/common/keywords.hpp"
#include "silo/common/radii.hpp"
#include "silo/common/vec.hpp"
#include "silo/dem/contact_law.hpp"

namespace silo::dem {

// Default time step: t_contact / 25 (LIGGGHTS' Goda & Ebert deck runs at
// t_contact / 26). On the 20,000-grain Goda & Ebert fill, p_h at t_c/25
// differs from t_c/50 by what two realisations at one step differ by, and
// the packing not at all (docs/dem.md, "Time step", t_c/50 to t_c/15). A
// step above t_contact / 15 is refused: at fewer steps per collision the
// restitution and the overlaps are no longer resolved.
inline constexpr double kDefaultStepsPerContact = 25.0;
inline constexpr double kMinStepsPerContact = 15.0;

// dem.rolling_model: the word, and whether mu_r acts as a spring
// (PairConstants::roll_spring).
inline constexpr Keyword<bool> kRollingModels[] = {{"cdt", false}, {"epsd", true}};

struct DemParams {
  std::string contact = "hooke";      // keyword of contact_laws()
  LawInputs law;                      // E (Pa), nu, e, v_c (m/s), cohesion (Pa)
  double friction = 0.5;              // grain-grain Coulomb coefficient
  double wall_friction = 0.5;         // grain-wall
  double rolling_friction = 0.0;      // rolling resistance mu_r (contact_law.hpp), grain-grain and grain-wall
  std::string rolling_model = "cdt";  // "cdt": constant torque; "epsd": elastic-plastic spring-dashpot
  double rolling_damping = 0.3;       // epsd's eta_r (Ai et al. 2011 recommend 0.3)
  double damping_1_s = 0.0;           // global viscous damping rate c (1/s)
  std::uint64_t grains = 2000;
  // Grain sizes (dem.r_min/r_max or dem.radii, common/radii.hpp); unset
  // (r_max_m = 0, no list): one size, half the material's grain diameter.
  // The material's diameter d stays the length unit of the d-relative keys
  // (lattice spacing, skin, bands, the inlet).
  RadiusDistribution sizes;
  std::uint64_t seed = 1;  // the lattice's radii (rain and point draw theirs from the inserter's stream)
  std::string insert = "lattice";   // lattice | rain (over the section) | point (an inlet: a heap)
  double lattice_spacing_d = 1.08;  // simple-cubic spacing in grain diameters
  double initial_speed_m_s = 0.1;   // amplitude of the pseudo-random initial velocity components
  // Rain and point insertion (insertion.hpp): a grain rate, given as such or as a mass rate.
  std::optional<double> rate_grains_s{};   // dem.rate
  std::optional<double> mass_rate_kg_s{};  // dem.mass_rate
  std::optional<double> fill_x_m{};        // dem.fill_x, fill_y: the inlet's centre; absent: the centroid
  std::optional<double> fill_y_m{};
  std::optional<double> inlet_diameter_m{};            // absent: 6 d
  std::optional<double> insert_height_m{};             // highest insertion centre; absent: silo height - d/2
  double insert_speed_m_s = 0.0;                       // downward speed of an inserted grain
  std::optional<double> dt_s{};                        // absent: t_contact / steps_per_contact
  double steps_per_contact = kDefaultStepsPerContact;  // dt = t_contact / this when dt_s is absent
  std::optional<double> skin_m{};                      // absent: d / 2
  double settle_time_s = 0.2;                          // the stop test starts after this time
  double max_time_s = 2.0;                             // time limit of filling + settling
  double settle_unbalanced = 0.01;                     // stop when the unbalanced-force ratio is below ...
  double settle_kinetic = 1e-5;                        // ... and E_kin < settle_kinetic * N m g d
  double average_time_s = 0.02;                        // final averaging window, run after the stop
  int sample_every = 100;                              // steps between samples in the window
  int output_every = 1000;                // steps between energy rows / progress lines / stop tests
  std::optional<double> band_height_m{};  // absent: 2 d (band_height_or_default)
  std::optional<double>
      discharge_at_s{};  // open the floor outlet then (not before the fill's window ends); absent: none
  double discharge_time_s = 1.0;       // length of the discharge (s)
  double window_time_s = 0.05;         // the discharge's load windows (s, discharge_loads.hpp)
  std::uint64_t checkpoint_every = 0;  // steps between checkpoints (0: none)
  std::uint64_t vtk_every = 0;  // steps between VTK frames (0: none, or 10 output_every with output.vtk)
};

// The measurement bands' height: dem.band_height, or two grain diameters d_m.
inline double band_height_or_default(const DemParams& p, double d_m) {
  return p.band_height_m.value_or(2.0 * d_m);
}

// Throws InputError naming the dem.* key, the value and the limit.
void validate(const DemParams& p);

// The grain sizes of a run: p.sizes, or one size d_m / 2 when unset.
RadiusDistribution grain_sizes(const DemParams& p, double d_m);

// The time step to use: dt_s, or t_contact / steps_per_contact. Throws InputError
//   "dem.dt = 2e-4 s exceeds t_contact/15 = 1.72e-5 s (t_contact = 2.57e-4 s)".
double resolve_time_step(const DemParams& p, double t_contact_s);

}  // namespace silo::dem
