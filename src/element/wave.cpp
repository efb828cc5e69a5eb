// The wave test: per contact law one sample, prepared isotropically at the
// first pressure and loaded through the others; at each, a P-wave sent
// along x by a piston (the x- face moving in at a constant small speed u,
// every other face held). The incident
// stress step is A = Z u (Z = rho_b c); at the rigid x+ face the front
// rises to between A and 2A (2A without attenuation). The speed is the
// box's length over the time between each face's stress reaching A/2: the
// front's leading edge at both ends.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "box.hpp"

namespace silo::element {

WaveFit power_law(const std::vector<std::array<double, 2>>& p_c) {
  WaveFit f;
  const std::size_t n = p_c.size();
  if (n < 2) return f;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [p, c] : p_c) {
    const double x = std::log(p), y = std::log(c);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double dn = double(n), den = dn * sxx - sx * sx;
  if (!(den > 1e-12 * dn * sxx)) return f;
  f.exponent = (dn * sxy - sx * sy) / den;
  const double b = (sy - f.exponent * sx) / dn;
  if (n > 2) {
    double ss = 0.0;
    for (const auto& [p, c] : p_c) {
      const double r = std::log(c) - (f.exponent * std::log(p) + b);
      ss += r * r;
    }
    f.exponent_se = std::sqrt(ss / (dn - 2.0) * dn / den);
  }
  f.determined = true;
  return f;
}

double fabric_factor(const std::string& law, double coordination, double packing) {
  if (law == "hertz") return std::cbrt(packing * coordination) / std::sqrt(packing);
  return std::sqrt(coordination);
}

namespace {

// The sample at rest under `pressure_Pa` on every face: the first level
// prepares it, each later one loads the same sample on (one fabric through
// the series, as a resonant column test does; a sample made anew at each
// pressure packs differently, and that, not the contacts' law, then sets
// the speed's trend).
Preparation load_to(Box& box, bool first, double pressure_Pa, const dem::DemParams& q,
                    const ElementParams& e) {
  if (first) return prepare(box, pressure_Pa, q, e);
  Preparation out;
  out.stress_Pa = pressure_Pa;
  out.friction = q.friction;
  const std::uint64_t start = box.engine().steps();
  // The loading's cap at the lower stress of the step, as the oedometer's.
  const double from_Pa = box.measure().mean_Pa();
  const double cap =
      strain_rate_at(e.inertial_number, box.d_m(), box.rho_kg_m3(), std::min(from_Pa, pressure_Pa));
  out.converged = rest_isotropic(box, pressure_Pa, cap, e, q.settle_unbalanced);
  out.steps = box.engine().steps() - start;
  out.at_end = box.measure();
  return out;
}

WaveRun one_wave(Box& box, bool fresh, const dem::DemParams& q, double rho, const ElementParams& e,
                 double pressure_Pa) {
  WaveRun w;
  w.law = q.contact;
  w.pressure_Pa = pressure_Pa;
  w.prep = load_to(box, fresh, pressure_Pa, q, e);
  const BoxMeasure base = box.measure();
  w.length_m = base.length_m[0];
  w.piston_m_s = e.wave_speed * std::sqrt(pressure_Pa / rho);
  Drives piston;  // every face held but x-, which moves in at u
  piston[x_lo] = {Drive::strain_rate, w.piston_m_s / w.length_m};
  const double t0 = box.engine().time_s();
  std::vector<double> t, lo, hi;  // every step: time since the push, each face's stress rise
  // The piston stops at a strain of 1e-3 at most: a front slower than that
  // is no wave of this sample (and the sample would be compressed instead).
  const double window_s = std::min(e.max_time_s, 1e-3 * w.length_m / w.piston_m_s);
  box.run(
      piston, 0.0, window_s, [] { return true; },
      [&](const BoxMeasure& m) {
        t.push_back(m.time_s - t0);
        lo.push_back(m.face_Pa[x_lo] - base.face_Pa[x_lo]);
        hi.push_back(m.face_Pa[x_hi] - base.face_Pa[x_hi]);
        // Stop once x+ has risen to the x- step built up meanwhile, past the
        // noise at rest (a tenth of the servos' tolerance); the reflection has
        // not come back to x- yet.
        return lo.back() > 0.0 && hi.back() >= lo.back() && hi.back() > 0.1 * e.tolerance * pressure_Pa;
      });
  if (t.empty() || !(hi.back() >= lo.back() && lo.back() > 0.0)) return w;
  // A: the x- face's step before the front reaches x+ (the last time x+
  // was at or below a quarter of it: its noise at rest may cross that
  // early on), its mean over the second half of that time, when the first
  // layers' own spring-back at the piston has passed.
  std::size_t before = t.size();
  while (before > 0 && hi[before - 1] > 0.25 * lo[before - 1]) --before;
  if (before < 2) return w;
  double sum = 0.0;
  for (std::size_t k = before / 2; k < before; ++k) sum += lo[k];
  w.step_Pa = sum / double(before - before / 2);
  const auto first = [&](const std::vector<double>& s, double level) {
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i] >= level) {
        if (i == 0) return t[0];
        const double f = (level - s[i - 1]) / (s[i] - s[i - 1]);  // between the two steps
        return t[i - 1] + f * (t[i] - t[i - 1]);
      }
    return -1.0;
  };
  w.t_depart_s = first(lo, 0.5 * w.step_Pa);
  w.t_arrive_s = first(hi, 0.5 * w.step_Pa);
  w.arrived = w.t_depart_s >= 0.0 && w.t_arrive_s > w.t_depart_s;
  if (w.arrived) {
    w.speed_m_s = w.length_m / (w.t_arrive_s - w.t_depart_s);
    w.strain_amplitude = w.piston_m_s / w.speed_m_s;
  }
  return w;
}

}  // namespace

WaveResult run_wave(const dem::DemParams& p, double d_m, double rho_kg_m3, const ElementParams& e,
                    const ProgressFn& progress) {
  validate(e);
  WaveResult out;
  // The effective medium is a theory of well-connected packings: its
  // exponents fail near the isostatic coordination of a loose frictional
  // sample (docs/elements.md), so the wave's sample is made dense unless
  // element.prep_friction says otherwise.
  ElementParams dense = e;
  if (!dense.prep_friction) dense.prep_friction = 0.0;
  for (const std::string& law : e.wave_laws) {
    dem::DemParams q = p;
    q.contact = law;
    std::vector<std::array<double, 2>> points, fabric_points;
    Box box = test_box(q, d_m, rho_kg_m3, dense);
    for (std::size_t k = 0; k < e.wave_pressures_Pa.size(); ++k) {
      const double pressure = e.wave_pressures_Pa[k];
      WaveRun w = one_wave(box, k == 0, q, rho_kg_m3, dense, pressure);
      if (w.arrived) {
        points.push_back({pressure, w.speed_m_s});
        const BoxMeasure& m = w.prep.at_end;
        fabric_points.push_back({pressure, w.speed_m_s / fabric_factor(law, m.coordination, m.packing)});
      }
      if (progress) {
        char line[200];
        std::snprintf(line, sizeof line, "wave: %s at %.4g Pa: packing %.4f, c = %.4g m/s (A = %.3g Pa)%s",
                      law.c_str(), pressure, w.prep.at_end.packing, w.speed_m_s, w.step_Pa,
                      w.arrived ? "" : " (no arrival)");
        progress(line);
      }
      out.runs.push_back(std::move(w));
    }
    out.steps += box.engine().steps();
    WaveFit f = power_law(points);
    const WaveFit at_fabric = power_law(fabric_points);
    f.fabric_exponent = at_fabric.exponent;
    f.fabric_exponent_se = at_fabric.exponent_se;
    f.law = law;
    out.fits.push_back(f);
  }
  return out;
}

}  // namespace silo::element
