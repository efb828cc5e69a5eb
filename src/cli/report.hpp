#pragma once
// Pieces every command's summary shares: wall-clock timing, the JSON form of
// a Janssen fit and the summary's common header.

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "silo/io/references.hpp"
#include "silo/io/summary.hpp"
#include "silo/io/validity.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::cli {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A fit's numbers only when it is determined (janssen_fit.hpp); otherwise
// its status and why, and for a profile that has not saturated the lower
// bound of z0. R^2 and the depth range describe the attempt either way.
inline nlohmann::json fit_json(const reference::JanssenFit& f) {
  nlohmann::json j = {{"status", reference::to_string(f.status)},
                      {"valid", f.determined()},
                      {"r2", f.r2},
                      {"points", f.points},
                      {"z_from_m", f.z_from_m},
                      {"z_to_m", f.z_to_m},
                      {"criteria",
                       {{"min_points", reference::kFitMinPoints},
                        {"min_r2", reference::kFitMinR2},
                        {"z0", "within the fitted depths"}}}};
  if (f.determined()) {
    j.update({{"p_sat_Pa", f.p_sat_Pa}, {"z0_m", f.z0_m}, {"K_eff", f.K_eff}});
  } else {
    j["reason"] = f.reason;
    if (f.status == reference::FitStatus::not_saturated) j["z0_lower_bound_m"] = f.z_to_m;
  }
  return j;
}

// One stdout line for a fit: its numbers when it is determined, else why not.
inline void print_fit(const char* what, const reference::JanssenFit& f, double hydraulic_radius_m) {
  if (f.determined())
    std::printf("Janssen fit of %s: p_sat = %.6g Pa, z0 = %.4g m (A/U = %.4g m), K_eff = %.4g, R^2 = %.4f\n",
                what, f.p_sat_Pa, f.z0_m, hydraulic_radius_m, f.K_eff, f.r2);
  else
    std::printf("Janssen fit of %s: no result (%s)\n", what, f.reason.c_str());
}

// The part every <command>_summary.json opens with: the command, the inputs
// as given, the derived geometry, the material and the references.
inline nlohmann::json summary_header(const char* command, const io::Config& c,
                                     const io::ReferenceSetup& ref) {
  nlohmann::json s;
  s["command"] = command;
  s["inputs"] = io::inputs_json(c.raw);
  s["geometry"] = io::geometry_json(c);
  s["material"] = io::material_json(c);
  s["references"] = io::reference_summary(ref);
  return s;
}

// The exit status of a run that finished: 0, or kExitInvalidResult with a
// warning per reason (--allow-unsettled: the warnings, and 0).
inline int finish(const CommonOptions& opts, const io::Validity& v) {
  for (const auto& r : v.reasons)
    std::fprintf(stderr, "silo %s: warning: the result is not valid: %s\n", opts.command.c_str(), r.c_str());
  if (v.valid()) return 0;
  if (opts.allow_invalid) {
    std::fprintf(stderr, "silo %s: --allow-unsettled: exit status 0 for a result that is not valid\n",
                 opts.command.c_str());
    return 0;
  }
  return io::kExitInvalidResult;
}

}  // namespace silo::cli
