#include "silo/calibrate/calibration.hpp"

#include <algorithm>
#include <array>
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
  // At a sample itself its value, exactly (v[j-1] + 1 (v[j] - v[j-1]) need not be).
  if (j == 0 || z[j] == z_at) return v[j];
  const double t = (z_at - z[j - 1]) / (z[j] - z[j - 1]);
  return v[j - 1] + t * (v[j] - v[j - 1]);
}

// The five knobs as a point, each axis with its box, its grid and its
// compass step per degree of the angles' step.
constexpr int kKnobs = 5;
using Point = std::array<double, kKnobs>;

Point point_of(const Knobs& k) {
  return {k.friction_angle_deg, k.wall_friction_angle_deg, k.lateral_ratio, k.wall_mobilisation_R,
          k.wall_mobilisation_surface};
}
Knobs knobs_of(const Point& x) { return Knobs{x[0], x[1], x[2], x[3], x[4]}; }

struct Axis {
  double lo, hi;
  int grid;          // grid points over [lo, hi]
  double per_deg;    // compass step per degree
  bool edge_at_low;  // an optimum at lo is an edge of the search (not a physical bound)
  bool edge_at_high = true;
};

std::array<Axis, kKnobs> axes_of(const Bounds& b) {
  // An axis pinned by its bounds (lo = hi) is one grid point, and no edge.
  auto grid = [](double lo, double hi, int n) { return hi > lo ? n : 1; };
  return {
      Axis{b.friction_lo_deg, b.friction_hi_deg, grid(b.friction_lo_deg, b.friction_hi_deg, 6), 1.0, true},
      Axis{b.wall_lo_deg, b.wall_hi_deg, grid(b.wall_lo_deg, b.wall_hi_deg, 7), 1.0, true},
      Axis{b.lateral_lo, b.lateral_hi, grid(b.lateral_lo, b.lateral_hi, 3), 1.0 / 50.0, false},
      Axis{b.mobilisation_lo_R, b.mobilisation_hi_R, grid(b.mobilisation_lo_R, b.mobilisation_hi_R, 3),
           1.0 / 5.0, false},
      // -1 (fully reversed) and 1 (fully mobilised) are physical bounds.
      Axis{b.surface_lo, b.surface_hi, grid(b.surface_lo, b.surface_hi, 3), 1.0 / 20.0, false, false}};
}

bool inside(const Point& x, const std::array<Axis, kKnobs>& ax) {
  for (int i = 0; i < kKnobs; ++i)
    if (!(x[i] >= ax[i].lo - 1e-12 && x[i] <= ax[i].hi + 1e-12)) return false;
  return x[1] <= x[0];  // a smooth wall no rougher than the solid
}

bool on_edge(const Point& x, const std::array<Axis, kKnobs>& ax, double tol_deg) {
  for (int i = 0; i < kKnobs; ++i) {
    if (ax[i].grid == 1) continue;  // pinned
    const double tol = tol_deg * ax[i].per_deg;
    if ((ax[i].edge_at_high && ax[i].hi - x[i] < tol) || (ax[i].edge_at_low && x[i] - ax[i].lo < tol))
      return true;
  }
  return false;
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
  p.rule = ca::parse_rule("random");
  p.lateral_ratio = knobs.lateral_ratio;
  p.wall_mobilisation_m = knobs.wall_mobilisation_R * model.section->hydraulic_radius_m();
  // Without a mobilisation depth the automaton leaves the surface fraction unused.
  p.wall_mobilisation_surface = knobs.wall_mobilisation_surface;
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
// a grid finds the basin, the compass search (the five axis steps, halved
// when none improves) settles in it without derivatives.
Calibration calibrate(const std::function<Misfit(const Knobs&)>& evaluate, const Bounds& b,
                      double resolution_deg) {
  Calibration c;
  const auto ax = axes_of(b);
  auto eval = [&](const Point& x) {
    const Misfit m = evaluate(knobs_of(x));
    c.trace.push_back({knobs_of(x), m});
    if (c.trace.size() == 1 || m.combined < c.misfit.combined) {
      c.knobs = knobs_of(x);
      c.misfit = m;
    }
    return m.combined;
  };
  // The grid, every axis at once (odometer order, the last knob fastest).
  std::array<int, kKnobs> i{};
  for (bool more = true; more;) {
    Point x;
    for (int a = 0; a < kKnobs; ++a)
      x[a] = ax[a].grid == 1 ? ax[a].lo : ax[a].lo + (ax[a].hi - ax[a].lo) * i[a] / (ax[a].grid - 1);
    // Without a mobilisation depth every surface fraction is the same model.
    const bool repeat = x[3] == 0.0 && i[4] > 0;
    if (inside(x, ax) && !repeat) eval(x);
    more = false;
    for (int a = kKnobs - 1; a >= 0 && !more; --a) {
      if (++i[a] < ax[a].grid)
        more = true;
      else
        i[a] = 0;
    }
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
  // The compass's first step: half the angles' grid spacing, or, with both
  // angles pinned, half the other axes' (in degrees of their per_deg).
  double step0 = 0.0;
  for (int pass = 0; pass < 2 && step0 == 0.0; ++pass)
    for (int a = pass == 0 ? 0 : 2; a < (pass == 0 ? 2 : kKnobs); ++a)
      if (ax[a].grid > 1)
        step0 = std::max(step0, 0.5 * (ax[a].hi - ax[a].lo) / (ax[a].grid - 1) / ax[a].per_deg);
  double step = step0;
  for (const Evaluation& start : starts) {
    Point here = point_of(start.knobs);
    double best = start.misfit.combined;
    step = step0;
    while (step >= resolution_deg) {
      const Point from = here;
      for (int a = 0; a < kKnobs; ++a)
        for (const double sign : {1.0, -1.0}) {
          Point x = from;
          x[a] += sign * step * ax[a].per_deg;
          if (!inside(x, ax)) continue;
          const double m = eval(x);
          if (m < best) {
            best = m;
            here = x;
          }
        }
      if (here == from) step *= 0.5;
    }
  }
  c.step_deg = step * 2.0;
  // Without a mobilisation depth the surface fraction is not used: report 0.
  if (!(c.knobs.wall_mobilisation_R > 0.0)) c.knobs.wall_mobilisation_surface = 0.0;
  c.at_bound = on_edge(point_of(c.knobs), ax, 2.0 * c.step_deg);
  return c;
}

}  // namespace silo::calibrate
