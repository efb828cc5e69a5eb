#include "silo/calibrate/calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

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

// The four searched knobs as a point (the lateral ratio's three are solved
// at each point: fit_lateral), each axis with its box, its grid and its
// compass step per degree of the angles' step.
constexpr int kKnobs = 4;
using Point = std::array<double, kKnobs>;

Point point_of(const Knobs& k) {
  return {k.friction_angle_deg, k.wall_friction_angle_deg, k.wall_mobilisation_R,
          k.wall_mobilisation_surface};
}
Knobs knobs_of(const Point& x) {
  Knobs k;
  k.friction_angle_deg = x[0];
  k.wall_friction_angle_deg = x[1];
  k.wall_mobilisation_R = x[2];
  k.wall_mobilisation_surface = x[3];
  return k;
}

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
      // 0 (the full friction everywhere) is a physical bound, not an edge.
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

bool on_edge(const Knobs& k, const std::array<Axis, kKnobs>& ax, const Bounds& b, double tol_deg) {
  const Point x = point_of(k);
  for (int i = 0; i < kKnobs; ++i) {
    if (ax[i].grid == 1) continue;  // pinned
    const double tol = tol_deg * ax[i].per_deg;
    if ((ax[i].edge_at_high && ax[i].hi - x[i] < tol) || (ax[i].edge_at_low && x[i] - ax[i].lo < tol))
      return true;
  }
  // The lateral ratios' upper bound is an edge; 0 (no in-layer stress) is physical.
  const bool ramp = k.lateral_depth_R > 0.0;
  return b.lateral_hi > b.lateral_lo &&
         (b.lateral_hi - k.lateral_ratio < 1e-9 || (ramp && b.lateral_hi - k.lateral_ratio_surface < 1e-9));
}

// min over a, b in [lo, hi] of |a u + b v - y|^2: convex, so the minimum is
// the free one if it lies in the box, else the best of the four edges'
// (each a clamped one-variable minimum). Returns {a, b, value}.
std::array<double, 3> box_least_squares(const std::vector<double>& u, const std::vector<double>& v,
                                        const std::vector<double>& y, double lo, double hi) {
  double uu = 0, vv = 0, uv = 0, uy = 0, vy = 0, yy = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    uu += u[i] * u[i], vv += v[i] * v[i], uv += u[i] * v[i];
    uy += u[i] * y[i], vy += v[i] * y[i], yy += y[i] * y[i];
  }
  auto value = [&](double a, double b) {
    return a * a * uu + b * b * vv + 2 * a * b * uv - 2 * a * uy - 2 * b * vy + yy;
  };
  auto clamp = [&](double x) { return std::clamp(x, lo, hi); };
  std::array<double, 3> best{lo, lo, value(lo, lo)};
  auto consider = [&](double a, double b) {
    if (const double f = value(a, b); f < best[2]) best = {a, b, f};
  };
  const double det = uu * vv - uv * uv;
  if (det > 1e-12 * uu * vv) {
    const double a = (uy * vv - vy * uv) / det, b = (vy * uu - uy * uv) / det;
    if (a >= lo && a <= hi && b >= lo && b <= hi) consider(a, b);
  }
  for (const double edge : {lo, hi}) {
    consider(edge, vv > 0 ? clamp((vy - edge * uv) / vv) : lo);  // a at an edge
    consider(uu > 0 ? clamp((uy - edge * uv) / uu) : lo, edge);  // b at an edge
  }
  return best;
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
  // The targets bound each misfit, so the fit leans on the larger: the
  // 4-norm of the two, smooth (a compass search stalls on the kinks of a
  // max) and within 19 % of the larger.
  m.combined = std::sqrt(std::sqrt(0.5 * (std::pow(m.p_h, 4) + std::pow(m.p_w, 4))));
  return m;
}

namespace {

// The ensemble-mean profile of the knobs; with `unit` the lattice has its
// in-layer contacts whether or not the knobs use them, and *unit receives
// their push per unit lambda.
WallProfile ensemble_profile(const CaModel& model, const Knobs& knobs, std::vector<double>* unit = nullptr) {
  ca::CaParams p = model.params;
  p.rule = ca::parse_rule("random");
  p.lateral_ratio = knobs.lateral_ratio;
  p.lateral_depth_m = knobs.lateral_depth_R * model.section->hydraulic_radius_m();
  p.lateral_ratio_surface = knobs.lateral_ratio_surface;
  p.wall_mobilisation_m = knobs.wall_mobilisation_R * model.section->hydraulic_radius_m();
  // Without a mobilisation depth the automaton leaves the surface fraction unused.
  p.wall_mobilisation_surface = knobs.wall_mobilisation_surface;
  ca::LatticeOptions lo = model.lattice;
  lo.wall = ca::WallMode::smooth;
  lo.mu = std::tan(deg_to_rad(knobs.friction_angle_deg));
  lo.mu_w = std::tan(deg_to_rad(knobs.wall_friction_angle_deg));
  lo.in_layer_contacts = unit != nullptr || p.any_lateral();
  const ca::Lattice lattice(*model.section, lo);
  ca::EnsembleOptions eo;
  eo.runs = model.runs;
  eo.seed0 = model.seed0;
  eo.threads = model.threads;
  eo.lateral_unit = unit != nullptr;
  const ca::EnsembleResult r = ca::run_ensemble(lattice, p, eo);
  if (unit) *unit = r.lateral_unit_Pa;
  WallProfile w;
  w.physical = r.counters.unphysical_layers == 0;
  for (const auto& row : r.profile.rows) {
    w.z_m.push_back(row.z_m);
    w.p_h_Pa.push_back(row.p_h_Pa);
    w.p_w_Pa.push_back(row.p_w_Pa);
  }
  return w;
}

}  // namespace

WallProfile run_model(const CaModel& model, const Knobs& knobs) { return ensemble_profile(model, knobs); }

// The in-layer push adds to the walls' normal load only (ca::Sweep::bed_push:
// no grain's load, no split, no wall friction changes), in proportion to
// lambda. So p_h = p_h(0) + lambda(z) g(z) at every layer, g the push of
// lambda = 1, and one ensemble gives the profile of every lambda(z): the
// ratios are then a least-squares problem, solved exactly for each depth of
// the ramp in steps of kLateralStepR up to the deepest band.
Evaluation fit_lateral(const WallProfile& target, const WallProfile& without, const std::vector<double>& g,
                       const Knobs& at, const Bounds& b, double R_m) {
  constexpr double kLateralStepR = 0.5;
  Evaluation e{at, {}};
  // A row's p_h is its layer's (z = (k + 1) h) averaged with its
  // neighbours'; lambda is the CA's at the layer's middle (CaParams::lateral_at).
  const double half_h = without.z_m.empty() ? 0.0 : 0.5 * without.z_m.front();
  std::vector<std::size_t> bands;  // the target's bands the model reaches
  std::vector<double> y;
  for (std::size_t i = 0; i < target.z_m.size(); ++i) {
    const double h0 = interpolate(without.z_m, without.p_h_Pa, target.z_m[i]);
    if (!std::isfinite(h0)) continue;
    bands.push_back(i), y.push_back(target.p_h_Pa[i] - h0);
  }
  // lambda(z) = lambda_s r(z) + lambda (1 - r(z)), r = max(0, 1 - z / depth):
  // at the bands, the interpolated rows of r g and (1 - r) g are the basis.
  // A ramp replaces none only where it fits better by more than round-off
  // (of the target's own squares).
  double best = std::numeric_limits<double>::infinity(), scale = 0.0;
  for (const std::size_t j : bands) scale += target.p_h_Pa[j] * target.p_h_Pa[j];
  const double deepest_R =
      std::min(bands.empty() ? 0.0 : target.z_m[bands.back()] / R_m + kLateralStepR, b.lateral_depth_hi_R);
  std::vector<double> ru(g.size()), rv(g.size()), u(y.size()), v(y.size());
  for (int n = 0; n == 0 || n * kLateralStepR <= deepest_R; ++n) {
    // r is the CA's own ramp (CaParams::lateral_at) from 1 at the surface to 0.
    ca::CaParams ramp;
    ramp.lateral_ratio_surface = 1.0;
    ramp.lateral_depth_m = n * kLateralStepR * R_m;
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double r = ramp.lateral_at(without.z_m[i] - half_h);
      ru[i] = r * g[i], rv[i] = g[i] - ru[i];
    }
    for (std::size_t j = 0; j < bands.size(); ++j) {
      u[j] = interpolate(without.z_m, ru, target.z_m[bands[j]]);
      v[j] = interpolate(without.z_m, rv, target.z_m[bands[j]]);
    }
    const auto [surface, deep, f] = box_least_squares(u, v, y, b.lateral_lo, b.lateral_hi);
    if (f < best - 1e-12 * scale) {
      best = f;
      e.knobs.lateral_ratio = deep;
      e.knobs.lateral_depth_R = n > 0 ? n * kLateralStepR : 0.0;
      e.knobs.lateral_ratio_surface = e.knobs.lateral_depth_R > 0.0 ? surface : deep;
    }
  }
  ca::CaParams lateral;
  lateral.lateral_ratio = e.knobs.lateral_ratio;
  lateral.lateral_ratio_surface = e.knobs.lateral_ratio_surface;
  lateral.lateral_depth_m = e.knobs.lateral_depth_R * R_m;
  WallProfile model = without;
  for (std::size_t i = 0; i < model.z_m.size(); ++i)
    model.p_h_Pa[i] += lateral.lateral_at(model.z_m[i] - half_h) * g[i];
  model.physical = without.physical;
  e.misfit = misfit(target, model);
  return e;
}

Calibration calibrate(const CaModel& model, const WallProfile& target, const Bounds& bounds,
                      double resolution_deg) {
  const double R_m = model.section->hydraulic_radius_m();
  const auto evaluator = [&](const CaModel& m) {
    return [&, m](const Knobs& k) {
      std::vector<double> g;
      const WallProfile without = ensemble_profile(m, k, &g);
      return fit_lateral(target, without, g, k, bounds, R_m);
    };
  };
  CaModel screen = model;
  screen.runs = model.screen_runs;
  const bool screening = model.screen_runs > 0 && model.screen_runs < model.runs;
  Calibration c = calibrate(evaluator(model), bounds, resolution_deg,
                            screening ? Evaluator(evaluator(screen)) : Evaluator{});
  // The search's misfits are of the affine model (layers' lambda taken at
  // the rows' mid-depths); the fragment's own is of the automaton that runs it.
  if (!c.trace.empty()) c.misfit = misfit(target, run_model(model, c.knobs));
  return c;
}

// The misfit surface is smooth but, from a finite ensemble, slightly rough:
// a grid finds the basin, the compass search (the five axis steps, halved
// when none improves) settles in it without derivatives.
Calibration calibrate(const Evaluator& evaluate, const Bounds& b, double resolution_deg,
                      const Evaluator& screen) {
  Calibration c;
  const auto ax = axes_of(b);
  // The compass comes back to points it has been at, and the starts share
  // points; knobs a point does not use (the ramp without wall friction, the
  // surface fraction without a ramp) make more points one model. Each model
  // is evaluated once by each evaluator: they are deterministic.
  // A screening evaluator (a smaller ensemble) only ranks the grid's
  // points; the fit, its starts included, is made by the full one.
  std::map<Point, Misfit> seen, screened;
  bool any = false;
  auto eval = [&](const Point& x, bool screening = false) {
    Point key = x;
    if (key[1] == 0.0) key[2] = 0.0;
    if (key[2] == 0.0) key[3] = 0.0;
    auto& cache = screening ? screened : seen;
    if (const auto hit = cache.find(key); hit != cache.end()) return hit->second.combined;
    Evaluation e = screening ? screen(knobs_of(x)) : evaluate(knobs_of(x));
    e.screened = screening;
    cache[key] = e.misfit;
    c.trace.push_back(e);
    if (!screening && (!any || e.misfit.combined < c.misfit.combined)) {
      c.knobs = e.knobs;
      c.misfit = e.misfit;
      any = true;
    }
    return e.misfit.combined;
  };
  // The grid, every axis at once (odometer order, the last knob fastest).
  std::array<int, kKnobs> i{};
  for (bool more = true; more;) {
    Point x;
    for (int a = 0; a < kKnobs; ++a)
      x[a] = ax[a].grid == 1 ? ax[a].lo : ax[a].lo + (ax[a].hi - ax[a].lo) * i[a] / (ax[a].grid - 1);
    if (inside(x, ax)) eval(x, bool(screen));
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
    double best = start.screened ? eval(here) : start.misfit.combined;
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
  c.at_bound = on_edge(c.knobs, ax, b, 2.0 * c.step_deg);
  return c;
}

}  // namespace silo::calibrate
