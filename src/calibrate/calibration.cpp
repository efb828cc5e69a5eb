#include "silo/calibrate/calibration.hpp"

#include <algorithm>
#include <cmath>

#include "silo/ca/ensemble.hpp"
#include "silo/common/vec.hpp"

namespace silo::calibrate {
namespace {

// Linear interpolation of (z, v) at z_at; z ascending. nan outside.
double interpolate(const std::vector<double>& z, const std::vector<double>& v, double z_at) {
  if (z.empty() || z_at < z.front() || z_at > z.back()) return std::nan("");
  const auto it = std::lower_bound(z.begin(), z.end(), z_at);
  const std::size_t j = static_cast<std::size_t>(it - z.begin());
  if (j == 0) return v[0];
  const double t = (z_at - z[j - 1]) / (z[j] - z[j - 1]);
  return v[j - 1] + t * (v[j] - v[j - 1]);
}

// A lateral-ratio step per degree step: the two scales of the compass.
constexpr double kLateralPerDeg = 1.0 / 50.0;

bool inside(const Knobs& k, const Bounds& b) {
  return k.friction_angle_deg >= b.friction_lo_deg && k.friction_angle_deg <= b.friction_hi_deg &&
         k.wall_friction_angle_deg >= b.wall_lo_deg && k.wall_friction_angle_deg <= b.wall_hi_deg &&
         k.wall_friction_angle_deg <= k.friction_angle_deg && k.lateral_ratio >= b.lateral_lo - 1e-12 &&
         k.lateral_ratio <= b.lateral_hi + 1e-12;
}

bool on_edge(const Knobs& k, const Bounds& b, double tol) {
  return k.friction_angle_deg - b.friction_lo_deg < tol || b.friction_hi_deg - k.friction_angle_deg < tol ||
         k.wall_friction_angle_deg - b.wall_lo_deg < tol || b.wall_hi_deg - k.wall_friction_angle_deg < tol ||
         b.lateral_hi - k.lateral_ratio < tol * kLateralPerDeg;
}

}  // namespace

Misfit misfit(const WallProfile& target, const WallProfile& model) {
  Misfit m;
  if (!model.physical) {
    m.p_h = m.p_w = m.combined = std::numeric_limits<double>::infinity();
    return m;
  }
  double max_h = 0.0, max_w = 0.0, sum_h = 0.0, sum_w = 0.0;
  for (std::size_t i = 0; i < target.z_m.size(); ++i) {
    const double h = interpolate(model.z_m, model.p_h_Pa, target.z_m[i]);
    const double w = interpolate(model.z_m, model.p_w_Pa, target.z_m[i]);
    if (!std::isfinite(h) || !std::isfinite(w)) continue;
    max_h = std::max(max_h, std::abs(target.p_h_Pa[i]));
    max_w = std::max(max_w, std::abs(target.p_w_Pa[i]));
    sum_h += (h - target.p_h_Pa[i]) * (h - target.p_h_Pa[i]);
    sum_w += (w - target.p_w_Pa[i]) * (w - target.p_w_Pa[i]);
    ++m.bands;
  }
  if (m.bands == 0 || !(max_h > 0.0) || !(max_w > 0.0)) {
    m.p_h = m.p_w = m.combined = std::numeric_limits<double>::infinity();
    return m;
  }
  m.p_h = std::sqrt(sum_h / m.bands) / max_h;
  m.p_w = std::sqrt(sum_w / m.bands) / max_w;
  m.combined = std::sqrt(0.5 * (m.p_h * m.p_h + m.p_w * m.p_w));
  return m;
}

WallProfile run_model(const CaModel& model, const Knobs& knobs) {
  ca::LatticeOptions lo = model.lattice;
  lo.wall = ca::WallMode::smooth;
  lo.mu = std::tan(deg_to_rad(knobs.friction_angle_deg));
  lo.mu_w = std::tan(deg_to_rad(knobs.wall_friction_angle_deg));
  lo.in_layer_contacts = knobs.lateral_ratio > 0.0;
  const ca::Lattice lattice(*model.section, lo);
  ca::CaParams p = model.params;
  p.rule = ca::Rule::random;
  p.lateral_ratio = knobs.lateral_ratio;
  ca::EnsembleOptions eo;
  eo.runs = model.runs;
  eo.seed0 = model.seed0;
  eo.threads = model.threads;
  const ca::EnsembleResult r = ca::run_ensemble(lattice, p, eo);
  WallProfile w;
  w.physical = r.counters.unphysical_layers == 0;
  for (const auto& row : r.profile.rows) {
    w.z_m.push_back(row.z_m);
    w.p_h_Pa.push_back(row.p_h_Pa);
    w.p_w_Pa.push_back(row.p_w_Pa);
  }
  return w;
}

Calibration calibrate(const CaModel& model, const WallProfile& target, const Bounds& bounds,
                      double resolution_deg) {
  return calibrate([&](const Knobs& k) { return misfit(target, run_model(model, k)); }, bounds,
                   resolution_deg);
}

// The misfit surface is smooth but, from a finite ensemble, slightly rough:
// a grid finds the basin, the compass search (the four axis steps, halved
// when none improves) settles in it without derivatives.
Calibration calibrate(const std::function<Misfit(const Knobs&)>& evaluate, const Bounds& b,
                      double resolution_deg) {
  Calibration c;
  auto eval = [&](const Knobs& k) {
    const Misfit m = evaluate(k);
    c.trace.push_back({k, m});
    if (c.trace.size() == 1 || m.combined < c.misfit.combined) {
      c.knobs = k;
      c.misfit = m;
    }
    return m.combined;
  };
  constexpr int n_friction = 8, n_wall = 9, n_lateral = 4;
  auto at = [](double lo, double hi, int i, int n) { return lo + (hi - lo) * i / (n - 1); };
  for (int l = 0; l < n_lateral; ++l)
    for (int i = 0; i < n_friction; ++i)
      for (int j = 0; j < n_wall; ++j) {
        const Knobs k{at(b.friction_lo_deg, b.friction_hi_deg, i, n_friction),
                      at(b.wall_lo_deg, b.wall_hi_deg, j, n_wall),
                      at(b.lateral_lo, b.lateral_hi, l, n_lateral)};
        if (inside(k, b)) eval(k);
      }
  // Friction and lateral ratio both raise K, so the misfit has a long
  // shallow valley whose floor the ensemble's noise makes rough: a compass
  // from the best grid point alone can stop in a dent of it. It starts
  // from the kStarts best grid points instead, and the best end wins.
  constexpr std::size_t kStarts = 3;
  std::vector<Evaluation> starts = c.trace;
  std::stable_sort(starts.begin(), starts.end(), [](const Evaluation& x, const Evaluation& y) {
    return x.misfit.combined < y.misfit.combined;
  });
  starts.resize(std::min(starts.size(), kStarts));
  const double step0 = 0.5 * std::max((b.friction_hi_deg - b.friction_lo_deg) / (n_friction - 1),
                                      (b.wall_hi_deg - b.wall_lo_deg) / (n_wall - 1));
  constexpr double kAxes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  double step = step0;
  for (const Evaluation& start : starts) {
    Knobs here = start.knobs;
    double best = start.misfit.combined;
    step = step0;
    while (step >= resolution_deg) {
      const Knobs from = here;
      for (const auto& a : kAxes) {
        const Knobs k{from.friction_angle_deg + a[0] * step, from.wall_friction_angle_deg + a[1] * step,
                      from.lateral_ratio + a[2] * step * kLateralPerDeg};
        if (!inside(k, b)) continue;
        const double m = eval(k);
        if (m < best) {
          best = m;
          here = k;
        }
      }
      if (!(here.friction_angle_deg != from.friction_angle_deg ||
            here.wall_friction_angle_deg != from.wall_friction_angle_deg ||
            here.lateral_ratio != from.lateral_ratio))
        step *= 0.5;
    }
  }
  c.step_deg = step * 2.0;
  c.at_bound = on_edge(c.knobs, b, 2.0 * c.step_deg);
  return c;
}

}  // namespace silo::calibrate
