#pragma once
// Least-squares fit of a pressure profile to the Janssen form
//   p(z) = p_sat (1 - exp(-z / z0)).
// For fixed z0 the optimal p_sat is linear (closed form), so the fit is a
// bracketed one-dimensional minimisation over log z0: deterministic, no
// starting guess, no iteration that can diverge.

#include <string>
#include <vector>

namespace silo::reference {

// Whether the fitted numbers are a result (issue 16). A least-squares
// minimum always exists; it means something only when
//   - there are at least kFitMinPoints points,
//   - R^2 >= kFitMinR2 (the profile has the Janssen shape: a CA or DEM
//     profile that does measures 0.95-0.98; a scattered one far less),
//   - z0 lies within the fitted depths [z_from, z_to]: deeper, the profile
//     has not saturated and p_sat is an extrapolation (reported only as the
//     lower bound z0 > z_to, "not saturated within the fill"); shallower,
//     the rise is a step the points do not resolve.
enum class FitStatus { determined, not_saturated, undetermined };
const char* to_string(FitStatus s);
inline constexpr int kFitMinPoints = 6;
inline constexpr double kFitMinR2 = 0.9;

struct JanssenFit {
  bool ok = false;  // false if fewer than 3 points or a flat/zero profile
  double p_sat_Pa = 0.0;
  double z0_m = 0.0;
  double K_eff = 0.0;  // A / (mu_w U z0), from the given mu_w and A/U
  double r2 = 0.0;     // coefficient of determination of the fit
  int points = 0;
  double z_from_m = 0.0, z_to_m = 0.0;  // depth range of the fitted points
  FitStatus status = FitStatus::undetermined;
  std::string reason;  // why the fit is not determined; empty when it is
  bool determined() const { return status == FitStatus::determined; }
};

// z and p must have equal length; points with non-finite values are skipped.
JanssenFit fit_janssen(const std::vector<double>& z_m, const std::vector<double>& p_Pa, double mu_w,
                       double hydraulic_radius_m);

}  // namespace silo::reference
