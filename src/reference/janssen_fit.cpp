// Least-squares fit of a pressure profile to p(z) = p_sat (1 - exp(-z/z0)).
//
// For fixed z0 the model is linear in p_sat, so with Y_i = 1 - exp(-z_i/z0)
//   p_sat(z0) = sum(p_i Y_i) / sum(Y_i^2)                (normal equation)
// and the fit reduces to minimising SSE(z0) = sum (p_i - p_sat(z0) Y_i)^2 over
// one variable, u = ln z0. The minimiser is bracketed by a coarse scan of
// n_scan points from z0 = 1e-3 z_max to 1e3 z_max, then refined by golden-
// section search on the bracketing interval until its width in u is below
// 1e-10 (i.e. z0 to 1e-10 relative). No starting guess, fixed work, same
// answer every run.
//
// A minimum at the end of the scan range means the profile is not Janssen-like
// within the range: z0 >= 1e3 z_max is a hydrostatic (linear) profile, z0 <=
// 1e-3 z_max a step. The numbers are kept (ok = true) and `status` says
// whether they are a result (header).

#include "silo/reference/janssen_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>

namespace silo::reference {
namespace {

struct Point {
  double z;
  double p;
};

struct Eval {
  double sse;
  double p_sat;
};

// SSE and the optimal p_sat for a given z0 (both in one pass over Y).
// The residuals are summed directly (not sum p^2 - (sum pY)^2/sum Y^2) so an
// exact profile gives SSE at round-off level, not at cancellation level.
Eval evaluate(const std::vector<Point>& pts, double z0) {
  double sum_pY = 0.0, sum_YY = 0.0;
  for (const Point& q : pts) {
    const double Y = -std::expm1(-q.z / z0);
    sum_pY += q.p * Y;
    sum_YY += Y * Y;
  }
  const double p_sat = sum_YY > 0.0 ? sum_pY / sum_YY : 0.0;
  double sse = 0.0;
  for (const Point& q : pts) {
    const double r = q.p - p_sat * -std::expm1(-q.z / z0);
    sse += r * r;
  }
  return {sse, p_sat};
}

constexpr int n_scan = 200;
constexpr double scan_lo = 1e-3, scan_hi = 1e3;  // z0 range as multiples of z_max
constexpr double u_tolerance = 1e-10;            // golden-section stop, in ln z0

std::string text(const char* format, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// The header's criteria, in order: the first that fails is the reason.
void assess(JanssenFit& f) {
  f.status = FitStatus::undetermined;
  if (f.points < kFitMinPoints) {
    f.reason = "only " + std::to_string(f.points) + " points (at least " + std::to_string(kFitMinPoints) +
               " needed)";
  } else if (!f.ok) {
    f.reason = "the profile is flat or zero";
  } else if (!(f.r2 >= kFitMinR2)) {
    f.reason = text("R^2 = %.3g is below %.2g: the profile does not have the Janssen shape", f.r2, kFitMinR2);
  } else if (f.z0_m < f.z_from_m) {
    f.reason = text("z0 = %.3g m is shallower than the first fitted depth %.3g m", f.z0_m, f.z_from_m);
  } else if (f.z0_m > f.z_to_m) {
    f.status = FitStatus::not_saturated;
    f.reason =
        text("not saturated within the fill: z0 > %.4g m (the deepest fitted depth; least squares %.3g m)",
             f.z_to_m, f.z0_m);
  } else {
    f.status = FitStatus::determined;
    f.reason.clear();
  }
}

}  // namespace

const char* to_string(FitStatus s) {
  switch (s) {
    case FitStatus::determined:
      return "determined";
    case FitStatus::not_saturated:
      return "not_saturated";
    case FitStatus::undetermined:
      break;
  }
  return "undetermined";
}

JanssenFit fit_janssen(const std::vector<double>& z_m, const std::vector<double>& p_Pa, double mu_w,
                       double hydraulic_radius_m) {
  JanssenFit fit;
  fit.reason = "no points";
  if (z_m.size() != p_Pa.size()) return fit;
  if (!(std::isfinite(mu_w) && mu_w > 0.0 && std::isfinite(hydraulic_radius_m) && hydraulic_radius_m > 0.0)) {
    fit.reason = "mu_w or A/U is not positive";
    return fit;
  }

  // The only allocation: a copy of the finite points.
  std::vector<Point> pts;
  pts.reserve(z_m.size());
  double z_max = 0.0, p_mean = 0.0;
  for (std::size_t i = 0; i < z_m.size(); ++i) {
    if (std::isfinite(z_m[i]) && std::isfinite(p_Pa[i])) {
      pts.push_back({z_m[i], p_Pa[i]});
      z_max = std::max(z_max, std::abs(z_m[i]));
      p_mean += p_Pa[i];
      fit.z_from_m = pts.size() == 1 ? z_m[i] : std::min(fit.z_from_m, z_m[i]);
      fit.z_to_m = pts.size() == 1 ? z_m[i] : std::max(fit.z_to_m, z_m[i]);
    }
  }
  fit.points = static_cast<int>(pts.size());
  if (pts.size() < 3 || !(z_max > 0.0)) {
    assess(fit);
    return fit;
  }
  p_mean /= static_cast<double>(pts.size());
  double sst = 0.0;  // total sum of squares about the mean
  for (const Point& q : pts) sst += (q.p - p_mean) * (q.p - p_mean);
  if (!(sst > 0.0)) {  // flat (or all-zero) profile: nothing to fit
    assess(fit);
    return fit;
  }

  // Coarse scan in u = ln z0.
  const double u_lo = std::log(scan_lo * z_max), u_hi = std::log(scan_hi * z_max);
  const double du = (u_hi - u_lo) / (n_scan - 1);
  int best = 0;
  double best_sse = evaluate(pts, std::exp(u_lo)).sse;
  for (int i = 1; i < n_scan; ++i) {
    const double sse = evaluate(pts, std::exp(u_lo + du * i)).sse;
    if (sse < best_sse) {
      best_sse = sse;
      best = i;
    }
  }

  // Golden-section refinement on the bracket [best-1, best+1] (clamped).
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;  // 0.618...
  double a = u_lo + du * std::max(best - 1, 0);
  double b = u_lo + du * std::min(best + 1, n_scan - 1);
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double fc = evaluate(pts, std::exp(c)).sse, fd = evaluate(pts, std::exp(d)).sse;
  while (b - a > u_tolerance) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - inv_phi * (b - a);
      fc = evaluate(pts, std::exp(c)).sse;
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + inv_phi * (b - a);
      fd = evaluate(pts, std::exp(d)).sse;
    }
  }

  // Keep the best of the refined point and the scan point (the refinement
  // cannot do worse in exact arithmetic; this guards round-off ties).
  double z0 = std::exp(0.5 * (a + b));
  Eval e = evaluate(pts, z0);
  const double z0_scan = std::exp(u_lo + du * best);
  if (best_sse < e.sse) {
    z0 = z0_scan;
    e = evaluate(pts, z0);
  }

  fit.ok = true;
  fit.z0_m = z0;
  fit.p_sat_Pa = e.p_sat;
  fit.K_eff = hydraulic_radius_m / (mu_w * z0);  // z0 = R / (K mu_w)
  fit.r2 = 1.0 - e.sse / sst;
  assess(fit);
  return fit;
}

}  // namespace silo::reference
