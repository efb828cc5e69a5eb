// The drained triaxial test: per confining stress a sample prepared at it,
// the side walls held there by their servos, the lid pressed at a constant
// axial strain rate (the floor fixed) to element.max_strain. The curve is
// sampled every max_strain / 200; the friction angles are read from it
// (element.hpp) and the Mohr-Coulomb envelope drawn through the runs.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "box.hpp"

namespace silo::element {
namespace {

constexpr int kSamples = 200;
constexpr int kSmooth = 5;  // points of the running mean the peak is read from

double deg(double sin_value) { return std::asin(std::clamp(sin_value, -1.0, 1.0)) * 180.0 / pi; }

// Peak, critical state and dilatancy of one run's curve.
void read_curve(TriaxialRun& r) {
  const auto& c = r.curve;
  const int n = static_cast<int>(c.size());
  if (n < 2 * kSmooth) return;
  int best = kSmooth / 2;
  double best_sin = -1.0;
  for (int i = kSmooth / 2; i + kSmooth / 2 < n; ++i) {
    double s = 0.0;
    for (int k = -kSmooth / 2; k <= kSmooth / 2; ++k) s += c[std::size_t(i + k)].sin_phi;
    s /= kSmooth;
    if (s > best_sin) best_sin = s, best = i;
  }
  r.phi_peak_deg = deg(best_sin);
  r.strain_at_peak = c[std::size_t(best)].axial_strain;
  // Dilatancy at the peak: the slope d e_v / d e_1 over the running mean's window.
  const auto& a = c[std::size_t(best - kSmooth / 2)];
  const auto& b = c[std::size_t(best + kSmooth / 2)];
  r.psi_deg = deg(dilatancy_sin(b.axial_strain - a.axial_strain, b.volumetric_strain - a.volumetric_strain));
  double sum = 0.0, sum2 = 0.0;
  int m = 0;
  const double from = 0.75 * c.back().axial_strain;
  for (const auto& p : c)
    if (p.axial_strain >= from) sum += p.sin_phi, sum2 += p.sin_phi * p.sin_phi, ++m;
  const double mean = sum / m;
  r.phi_cs_deg = deg(mean);
  const double sd = std::sqrt(std::max(0.0, sum2 / m - mean * mean));
  r.phi_cs_spread_deg = deg(std::min(1.0, mean + sd)) - r.phi_cs_deg;
}

}  // namespace

double dilatancy_sin(double d_axial, double d_volumetric) {
  return -d_volumetric / (2.0 * d_axial - d_volumetric);
}

Envelope mohr_coulomb_envelope(const std::vector<std::array<double, 2>>& s13) {
  Envelope env;
  if (s13.empty()) return env;
  std::vector<double> s, t;
  for (const auto& c : s13) s.push_back(0.5 * (c[0] + c[1])), t.push_back(0.5 * (c[0] - c[1]));
  const double n = double(s.size());
  const double ms = std::accumulate(s.begin(), s.end(), 0.0) / n,
               mt = std::accumulate(t.begin(), t.end(), 0.0) / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    sxx += (s[i] - ms) * (s[i] - ms), sxy += (s[i] - ms) * (t[i] - mt);
  if (s.size() >= 2 && sxx > 1e-12 * ms * ms) {
    const double slope = sxy / sxx;  // sin phi
    env.phi_deg = deg(slope);
    env.cohesion_Pa = (mt - slope * ms) / std::sqrt(std::max(1e-300, 1.0 - slope * slope));
    env.determined = std::abs(slope) < 1.0;
    return env;
  }
  env.phi_deg = deg(mt / ms);  // one circle: through the origin
  return env;
}

TriaxialResult run_triaxial(const dem::DemParams& p, double d_m, double rho_kg_m3, const ElementParams& e,
                            const ProgressFn& progress) {
  validate(e);
  TriaxialResult out;
  std::vector<std::array<double, 2>> peaks, criticals;
  for (double sc : e.confining_Pa) {
    TriaxialRun run;
    run.confining_Pa = sc;
    Box box = test_box(p, d_m, rho_kg_m3, e);
    out.dt_s = box.engine().setup().dt_s;
    out.t_contact_s = box.t_contact_s();
    run.prep = prepare(box, sc, p, e);
    if (progress)
      progress("triaxial: prepared at " + std::to_string(sc) + " Pa, packing " +
               std::to_string(run.prep.at_end.packing) + (run.prep.converged ? "" : " (not at rest)"));
    const double rate = strain_rate_at(e.inertial_number, d_m, rho_kg_m3, sc);
    Drives d;
    for (std::size_t f : {x_lo, x_hi, y_lo, y_hi}) d[f] = {Drive::stress, sc};
    d[z_hi] = {Drive::strain_rate, rate};
    const auto l0 = box.lengths_m();
    const double h0 = l0[2], v0 = l0[0] * l0[1] * l0[2];
    const double step_strain = e.max_strain / kSamples;
    double next = step_strain;
    // The side servos follow the sample's lateral strain, which dilation
    // can make faster than the axial one: their cap is a few times the rate.
    run.complete = box.run(
        d, 4.0 * rate, e.max_time_s,
        [&] {  // a recording step once the next sample's strain is reached
          if ((h0 - box.lengths_m()[2]) / h0 < next) return false;
          next += step_strain;
          return true;
        },
        [&](const BoxMeasure& m) {
          TriaxialPoint pt;
          pt.axial_strain = (h0 - m.length_m[2]) / h0;
          pt.volumetric_strain = (v0 - m.length_m[0] * m.length_m[1] * m.length_m[2]) / v0;
          pt.sigma_1_Pa = m.sigma_v_Pa();
          pt.sigma_3_Pa = m.sigma_h_Pa();
          pt.sin_phi = (pt.sigma_1_Pa - pt.sigma_3_Pa) / (pt.sigma_1_Pa + pt.sigma_3_Pa);
          pt.inertial = inertial_at(rate, d_m, rho_kg_m3, (pt.sigma_1_Pa + 2.0 * pt.sigma_3_Pa) / 3.0);
          pt.box = m;
          run.max_inertial = std::max(run.max_inertial, pt.inertial);
          run.curve.push_back(pt);
          return pt.axial_strain >= e.max_strain - 0.5 * step_strain;
        });
    read_curve(run);
    if (progress) {
      char line[200];
      std::snprintf(
          line, sizeof line,
          "triaxial: %.4g Pa: phi_peak %.2f deg at %.3f, phi_cs %.2f deg, psi %.2f deg, I <= %.2g%s", sc,
          run.phi_peak_deg, run.strain_at_peak, run.phi_cs_deg, run.psi_deg, run.max_inertial,
          run.complete ? "" : " (incomplete)");
      progress(line);
    }
    out.steps += box.engine().steps();
    if (!run.curve.empty()) {
      const double sp = std::sin(run.phi_peak_deg * pi / 180.0), scs = std::sin(run.phi_cs_deg * pi / 180.0);
      peaks.push_back({sc * (1 + sp) / (1 - sp), sc});
      criticals.push_back({sc * (1 + scs) / (1 - scs), sc});
    }
    out.runs.push_back(std::move(run));
  }
  out.peak = mohr_coulomb_envelope(peaks);
  out.critical = mohr_coulomb_envelope(criticals);
  return out;
}

}  // namespace silo::element
