// The oedometer (K0) test: rigid side walls and floor, the lid driven by its
// servo to each vertical stress of element.stresses in turn, then back down
// through them; at each, once the lid's stress is within tolerance and the
// sample at rest, K0 = sigma_h / sigma_v.

#include <algorithm>
#include <cstdio>

#include "box.hpp"

namespace silo::element {

OedometerResult run_oedometer(const dem::DemParams& p, double d_m, double rho_kg_m3, const ElementParams& e,
                              const ProgressFn& progress) {
  validate(e);
  OedometerResult out;
  Box box = test_box(p, d_m, rho_kg_m3, e);
  out.dt_s = box.engine().setup().dt_s;
  out.t_contact_s = box.t_contact_s();
  // The sample is compressed to a quarter of the first level: the first
  // loading then runs from an isotropic state into the uniaxial one.
  const double s0 = 0.25 * e.stresses_Pa.front();
  out.prep = prepare(box, s0, p, e);
  if (progress)
    progress("oedometer: prepared at " + std::to_string(s0) + " Pa, packing " +
             std::to_string(out.prep.at_end.packing) + (out.prep.converged ? "" : " (not at rest)"));
  std::vector<std::pair<bool, double>> targets;
  for (double s : e.stresses_Pa) targets.emplace_back(true, s);
  for (std::size_t k = e.stresses_Pa.size() - 1; k-- > 0;) targets.emplace_back(false, e.stresses_Pa[k]);
  targets.emplace_back(false, s0);
  const double h0 = box.lengths_m()[2];
  for (const auto& [loading, target] : targets) {
    Drives d;  // all fixed but the lid
    d[z_hi] = {Drive::stress, target};
    const double cap =
        strain_rate_at(e.inertial_number, d_m, rho_kg_m3,
                       std::min(target, out.levels.empty() ? s0 : out.levels.back().target_Pa));
    OedometerLevel level;
    level.loading = loading;
    level.target_Pa = target;
    double h_prev = box.lengths_m()[2];
    double t_prev = box.engine().time_s();
    level.converged = box.run(d, cap, e.max_time_s, box.every(100), [&](const BoxMeasure& m) {
      // I from the lid's rate over the last check and the mean stress now.
      const double rate = (h_prev - m.length_m[2]) / m.length_m[2] / std::max(1e-30, m.time_s - t_prev);
      level.max_inertial = std::max(level.max_inertial, inertial_at(rate, d_m, rho_kg_m3, m.mean_Pa()));
      h_prev = m.length_m[2], t_prev = m.time_s;
      return Box::at_rest(d, m, e.tolerance, p.settle_unbalanced);
    });
    level.at_rest = box.measure();
    level.axial_strain = (h0 - level.at_rest.length_m[2]) / h0;
    out.levels.push_back(level);
    if (progress) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "oedometer: %s %.4g Pa: sigma_v %.4g Pa, sigma_h %.4g Pa, K0 %.4f, strain %.4f%s",
                    loading ? "load" : "unload", target, level.at_rest.sigma_v_Pa(),
                    level.at_rest.sigma_h_Pa(), level.K0(), level.axial_strain,
                    level.converged ? "" : " (not at rest)");
      progress(line);
    }
  }
  out.steps = box.engine().steps();
  return out;
}

}  // namespace silo::element
