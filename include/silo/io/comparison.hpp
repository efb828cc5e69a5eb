#pragma once
// Every model's wall loads on one silo, side by side (issue 17, DESIGN §7).
// Models that ran on a geometrically similar silo (coarsened: the same
// section scaled by s, the same grains) are compared in the dimensionless
// form of Janssen's theory,
//   zeta = z / (A/U),   pi_X = p_X / (gamma A/U),
// exact for Janssen at any size, and measured for the CA (z0 proportional to
// A/U, README). Each model's gamma is its own packing's (rho_s g phi); its
// pressures at the real silo are pi_X gamma A/U with the real A/U.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "silo/common/layer_profile.hpp"

namespace silo::io {

struct ModelProfile {
  std::string name;                 // column stem: janssen, en1991, ca, ensemble, deposit, dem, ca_calibrated
  LayerProfile profile;             // its own rows (z below its surface, Pa)
  double scale = 1.0;               // its silo's size / the real silo's
  double hydraulic_radius_m = 0.0;  // of the silo it ran on
  double gamma_N_m3 = 0.0;          // its own unit weight
  // Extra columns of `profile` to carry over, each scaled like p_h (e.g. an
  // ensemble's quantiles): {column in profile, stem in the table}.
  std::vector<std::pair<std::string, std::string>> extra;
  // Dimensionless columns carried as they are (e.g. the DEM's stress
  // distribution factors D_wx_11 ...): {column in profile, name in the table}.
  std::vector<std::pair<std::string, std::string>> ratios;
};

struct ComparisonTable {
  LayerProfile table;  // rows: z_m (real) with p_v/p_h/p_w of the reference model; extra columns below
  double zeta_from = 0.0, zeta_to = 0.0;
};

// The table on `points` depths evenly spread over the range of zeta every
// model covers, each model interpolated linearly in zeta. Columns per model
// M: p_h_M_Pa, p_w_M_Pa, p_v_M_Pa (at the real silo, with M's own gamma),
// p_h_M_over_gammaR etc. (dimensionless), and z_over_R. The rows' own
// p_v/p_h/p_w are those of models[reference]. Throws std::invalid_argument
// if the models share no depth range.
ComparisonTable compare_profiles(const std::vector<ModelProfile>& models, double real_hydraulic_radius_m,
                                 std::size_t reference, int points = 40);

// Against the reference model's dimensionless profile on the table: per
// quantity the RMS difference relative to the reference's maximum, and the
// deep-band ratio (mean over the deepest quarter of the table's depths of
// model / reference).
nlohmann::json agreement_json(const ComparisonTable& t, const std::string& model,
                              const std::string& reference);

// p_w/p_h and K = p_h/p_v over the deepest quarter of a model's own rows.
double deep_ratio(const LayerProfile& p, bool wall_friction);

}  // namespace silo::io
