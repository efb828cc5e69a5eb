#pragma once
// The contact kernel of the DEM (STYLE §3): the law's normal slot
// (Law::at, contact_law.hpp), the Cundall-Strack tangential spring, cohesion
// and rolling resistance, written once over the scalar type S of v3.hpp.
// The force loops evaluate it on double, one contact at a time, and the
// common case's pair pass (hooke_pairs.cpp) on D2, two contacts at a time:
// the same function, so the same bits per contact. The caller computes the
// contact kinematics once (overlap delta, unit normal n pointing from the
// partner to the grain, relative velocity of the contact point).

#include <algorithm>

#include "silo/dem/contact_law.hpp"
#include "v3.hpp"

namespace silo::dem {

// Result of one contact evaluation: the force on the grain (n points from the
// partner to the grain) and the energy bookkeeping of this step.
template <class S>
struct ContactForceT {
  V3T<S> force;         // total force on the grain, N
  V3T<S> f_tangential;  // its tangential part, N (for the torque)
  S f_normal{};         // signed normal force, N (> 0 repulsive; not clipped)
  S f_elastic{};        // its elastic part F_el(delta), N (the rolling spring's stiffness)
  S e_elastic{};        // normal + tangential spring energy after the step, J
  S d_normal{};         // energy dissipated by the normal dashpot this step, J
  S d_tangential{};     // by tangential damping and Coulomb sliding this step, J
};

// Cundall-Strack tangential spring with history, as LIGGGHTS 3.8 codes it:
//   xi += v_t dt, then xi is projected onto the tangent plane of n;
//   F_t = -k_t xi - gamma_t v_t;
//   if |k_t xi| > mu |F_n|:  F_t = -mu |F_n| xi/|xi| (no damping), xi = -F_t / k_t.
// `xi` is the contact's history (m), updated in place. Returns F_t (N). The
// Coulomb branch is a per-lane select, taken only if some lane slides.
template <class S>
[[gnu::always_inline]] inline V3T<S> cundall_strack(S k_t, S gamma_t, double mu, S f_normal,
                                                    const V3T<S>& v_t, const V3T<S>& n, S dt, V3T<S>& xi) {
  xi += dt * v_t;
  xi -= dot(xi, n) * n;
  const S f_cap = mu * lanes::abs(f_normal);
  const S spring2 = k_t * k_t * squared_norm(xi);
  V3T<S> f_t = (-k_t) * xi - gamma_t * v_t;
  const auto slide = spring2 > f_cap * f_cap;
  if (lanes::any(slide)) {
    // Sliding: Coulomb cap; the spring is reset to carry exactly the cap.
    const V3T<S> f_s = (-(f_cap / lanes::sqrt(spring2)) * k_t) * xi;
    xi = lanes::select(slide, (-f_s) / k_t, xi);
    f_t = lanes::select(slide, f_s, f_t);
  }
  return f_t;
}

// One contact: overlap delta > 0 (m), unit normal n from the partner to the
// grain, v_rel = velocity of the grain's contact point relative to the
// partner's (m/s), time step dt (s), history xi (m, in/out).
//   F_n = F_el(delta) - gamma_n v_n - k_coh delta   (not clipped: LIGGGHTS)
// Cohesion (optional, SJKR-like): attraction k_c A with the contact area
// A = 2 pi r* delta (small-overlap lens), so k_coh = 2 pi r* k_c.
// (With k_coh = 0 its terms subtract +0: the same bits as without them.)
template <class Law, class S>
[[gnu::always_inline]] inline ContactForceT<S> contact_force(const PairConstants& p, S delta, const V3T<S>& n,
                                                             const V3T<S>& v_rel, S dt, V3T<S>& xi) {
  const ContactCoefficients<S> c = Law::at(p, delta);
  const S v_n = dot(v_rel, n);
  const V3T<S> v_t = v_rel - v_n * n;
  const S e_t_before = 0.5 * c.k_t * squared_norm(xi);
  ContactForceT<S> out;
  out.f_normal = c.f_elastic - c.gamma_n * v_n - p.k_cohesion * delta;
  out.f_elastic = c.f_elastic;
  out.f_tangential = cundall_strack(c.k_t, c.gamma_t, p.mu, out.f_normal, v_t, n, dt, xi);
  out.force = out.f_normal * n + out.f_tangential;
  const S e_t_after = 0.5 * c.k_t * squared_norm(xi);
  out.e_elastic = c.e_elastic - 0.5 * p.k_cohesion * delta * delta + e_t_after;
  out.d_normal = c.gamma_n * v_n * v_n * dt;
  // Work absorbed by the tangential force minus the change of spring energy.
  out.d_tangential = -dot(out.f_tangential, v_t) * dt - (e_t_after - e_t_before);
  return out;
}

// The kinematics of a grain-grain contact: d = x_i - x_j, dist = |d| < r_i + r_j.
// The torque arms are LIGGGHTS' r - delta/2; v_rel is the velocity of i's
// contact point relative to j's.
template <class S>
struct PairContact {
  V3T<S> n;  // unit normal from j to i
  S delta, arm_i, arm_j;
  V3T<S> v_rel;
};
template <class S>
[[gnu::always_inline]] inline PairContact<S> pair_contact(const V3T<S>& d, S dist, S r_i, S r_j,
                                                          const V3T<S>& v_i, const V3T<S>& v_j,
                                                          const V3T<S>& w_i, const V3T<S>& w_j) {
  PairContact<S> c;
  c.n = d / dist;
  c.delta = (r_i + r_j) - dist;
  c.arm_i = r_i - 0.5 * c.delta;
  c.arm_j = r_j - 0.5 * c.delta;
  c.v_rel = v_i - v_j - cross(c.arm_i * w_i + c.arm_j * w_j, c.n);
  return c;
}

// Rolling resistance, constant directional torque (Zhou et al., Physica A
// 269 (1999) 536, model A; LIGGGHTS `rolling_friction cdt`):
//   T_r = -mu_r |F_n| r* w_r / |w_r|,  w_r = (w_i - w_j) less its component along n
// (rolling, not twisting), the torque on the grain; the partner gets -T_r.
// |T_r| is capped at |w_r| / (dt (1/I_i + 1/I_j)), which stops w_r within a
// step but cannot reverse it: without the cap the constant torque flips sign
// every step once the pair has stopped rolling. Without it, spheres on a
// flat floor roll away and form no heap (issue 5's angle of repose).
// `inv_inertia_sum` = 1/I_i + 1/I_j (1/I_i for a wall). Dissipates
// -T_r . w_r dt >= 0 per step.
[[gnu::always_inline]] inline V3 rolling_torque(double mu_r, double f_normal, double r_eff, const V3& w,
                                                const V3& n, double dt, double inv_inertia_sum) {
  const V3 w_r = w - dot(w, n) * n;
  const double speed = std::sqrt(squared_norm(w_r));
  if (speed == 0.0) return {};
  const double cap = speed / (dt * inv_inertia_sum);
  return (-(std::min(mu_r * std::abs(f_normal) * r_eff, cap) / speed)) * w_r;
}

// Rolling resistance as an elastic-plastic spring-dashpot (Ai et al.,
// Powder Technol. 206 (2011) 269, model C; LIGGGHTS `rolling_friction epsd`):
//   M_k += -k_r w_r dt, kept in the tangent plane of n,  |M_k| <= mu_r |F_n| r*,
//   k_r = 2.25 k_n mu_r^2 r*^2,  k_n = F_el / delta (the law's secant stiffness),
//   M = M_k - C_r w_r while M_k is below its limit (M = M_k at it),
//   C_r = 2 eta_r sqrt(I_r k_r),  I_r = 1 / inv_inertia_sum.
// The spring M_k is the contact's history `m_roll` (N m, in/out); the
// torque M on the grain is returned (the partner gets -M). Unlike the
// constant torque above it holds a grain still under a torque below its
// limit: with the constant torque a grain on a slope creeps by w dt every
// step (w ~ T dt / I), and a large heap keeps avalanching off its creeping
// surface. The dashpot damps the spring's own oscillation (without it a
// stopped sphere rocks on). `e_before`, `e_after`: the spring's energy
// |M_k|^2 / (2 k_r) around the step, J.
[[gnu::always_inline]] inline V3 rolling_spring(double mu_r, double eta_r, double f_normal, double k_n,
                                                double r_eff, const V3& w, const V3& n, double dt,
                                                double inv_inertia_sum, V3& m_roll, double& e_before,
                                                double& e_after) {
  const double k_r = 2.25 * k_n * mu_r * mu_r * r_eff * r_eff;
  if (!(k_r > 0.0)) {
    m_roll = {};
    e_before = e_after = 0.0;
    return {};
  }
  const V3 w_r = w - dot(w, n) * n;
  V3 m = m_roll - dot(m_roll, n) * n;  // the contact turned since the last step
  e_before = 0.5 * squared_norm(m) / k_r;
  m = m - (k_r * dt) * w_r;
  const double cap = mu_r * std::abs(f_normal) * r_eff, size2 = squared_norm(m);
  const bool at_limit = size2 > cap * cap;
  if (at_limit) m = (cap / std::sqrt(size2)) * m;  // rolling: the spring at its limit
  e_after = 0.5 * squared_norm(m) / k_r;
  m_roll = m;
  if (at_limit) return m;
  return m - (2.0 * eta_r * std::sqrt(k_r / inv_inertia_sum)) * w_r;
}

// The rolling resistance of one contact, as the pair's constants choose
// (cdt or epsd), with its energy: `dissipated_J` the work the torque takes
// this step less the change of the spring's energy, `elastic_J` the
// spring's energy after it. `m_roll`: epsd's history (untouched by cdt).
struct RollTorque {
  V3 torque;
  double dissipated_J = 0.0, elastic_J = 0.0;
};
// `cf`: the contact's force this step (F_n, and F_el / delta as k_n).
[[gnu::always_inline]] inline RollTorque roll_torque(const PairConstants& pc, double delta,
                                                     const ContactForceT<double>& cf, const V3& w,
                                                     const V3& n, double dt, double inv_inertia_sum,
                                                     Vec3& m_roll) {
  RollTorque r;
  if (!pc.roll_spring) {
    r.torque = rolling_torque(pc.mu_roll, cf.f_normal, pc.r_eff_m, w, n, dt, inv_inertia_sum);
    r.dissipated_J = -dot(r.torque, w) * dt;
    return r;
  }
  const double k_n = cf.f_elastic / delta;
  V3 m = v3(m_roll);
  double e_before = 0.0;
  r.torque = rolling_spring(pc.mu_roll, pc.roll_damping, cf.f_normal, k_n, pc.r_eff_m, w, n, dt,
                            inv_inertia_sum, m, e_before, r.elastic_J);
  store(m_roll, m);
  r.dissipated_J = -dot(r.torque, w) * dt - (r.elastic_J - e_before);
  return r;
}

}  // namespace silo::dem
