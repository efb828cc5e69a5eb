#pragma once
// Contact laws of the DEM core as small pure functions (STYLE §3, §4).
//
// A law is composed of slots {normal elastic, normal damping, tangential}:
// the normal slot (Hooke or Hertz) gives the stiffnesses at an overlap; the
// tangential slot (Cundall-Strack spring with history and Coulomb cap) and the
// optional cohesion are shared. The caller computes the contact kinematics
// once (overlap delta, unit normal n pointing from the partner to the grain,
// relative velocity of the contact point); nothing here touches global state.
// Pair constants are derived once per pair class (grain-grain, grain-wall)
// when the law is built; the law is chosen once into a std::variant and the
// force loop is a template over it (no virtual call or string per contact).
//
// Constants follow LIGGGHTS-PUBLIC 3.8 (`model hooke|hertz tangential
// history`, ktToKnUser on for Hooke), as written out in
// shared/peers/liggghts/README.md:
//   Y* = E / (2 (1 - nu^2)),  G* = E / (4 (2 - nu)(1 + nu))   (same material)
//   r* = r_i r_j / (r_i + r_j) (r_i for a wall), m* likewise (m_i for a wall)

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Geometry>  // cross products

#include "silo/common/vec.hpp"
#include "silo/dem/v3.hpp"

namespace silo::dem {

// Material inputs of a law (SI).
struct LawInputs {
  double youngs_modulus_Pa = 5e7;
  double poisson_ratio = 0.3;
  double restitution = 0.5;                  // normal coefficient of restitution e, 0 < e <= 1
  double characteristic_velocity_m_s = 1.0;  // v_c of the Hooke stiffness (LIGGGHTS)
  double cohesion_Pa = 0.0;                  // cohesion energy density k_c (SJKR-like), >= 0
};

// Constants of one pair class, derived once.
struct PairConstants {
  double r_eff_m = 0.0;     // r*
  double m_eff_kg = 0.0;    // m*
  double mu = 0.0;          // Coulomb friction coefficient of this pair class
  double k_n = 0.0;         // Hooke: N/m.   Hertz: coefficient of sqrt(delta), N/m^1.5
  double gamma_n = 0.0;     // Hooke: kg/s.  Hertz: coefficient of delta^(1/4), kg/(s m^0.25)
  double k_t = 0.0;         // Hooke: N/m.   Hertz: coefficient of sqrt(delta)
  double gamma_t = 0.0;     // Hooke: kg/s.  Hertz: coefficient of delta^(1/4)
  double k_cohesion = 0.0;  // cohesive force per overlap, N/m: 2 pi r* k_c
  double mu_roll = 0.0;     // rolling friction coefficient mu_r (0: spheres roll freely)
};

// Stiffness and damping at a given overlap, returned by a law's normal slot.
struct ContactCoefficients {
  double f_elastic = 0.0;  // elastic normal force, N (repulsive > 0)
  double e_elastic = 0.0;  // elastic normal energy, J
  double gamma_n = 0.0;    // normal damping, kg/s
  double k_t = 0.0;        // tangential stiffness, N/m
  double gamma_t = 0.0;    // tangential damping, kg/s
};

// Linear spring-dashpot (LIGGGHTS `model hooke`, ktToKnUser on):
//   k_n = 16/15 sqrt(r*) Y* (15 m* v_c^2 / (16 sqrt(r*) Y*))^(1/5)
//   gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)),  k_t = 2/7 k_n,  gamma_t = gamma_n
// The damped oscillator then has restitution exactly e and contact time
//   t_c = pi / sqrt(k_n/m* - (gamma_n / (2 m*))^2).
struct HookeLaw {
  PairConstants grain;  // grain-grain
  PairConstants wall;   // grain-wall (walls of the same material, r* = r, m* = m)
  static ContactCoefficients at(const PairConstants& p, double delta) {
    return {p.k_n * delta, 0.5 * p.k_n * delta * delta, p.gamma_n, p.k_t, p.gamma_t};
  }
};

// Hertz-Mindlin (LIGGGHTS `model hertz tangential history`):
//   k_n = 4/3 Y* sqrt(r* delta),  F_el = k_n delta,  E_el = 2/5 k_n delta^2
//   S_n = 2 Y* sqrt(r* delta),  S_t = 8 G* sqrt(r* delta),  k_t = S_t
//   gamma_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*),  beta = ln e / sqrt(ln^2 e + pi^2)
// Contact time at impact speed v_c: t_c = 2.87 (m*^2 / (r* E*^2 v_c))^(1/5),
// E* = Y* for two bodies of the same material (Johnson, Contact Mechanics,
// 1985, eq. 11.24).
struct HertzLaw {
  PairConstants grain;
  PairConstants wall;
  static ContactCoefficients at(const PairConstants& p, double delta) {
    const double s = std::sqrt(delta);
    const double q = std::sqrt(s);  // delta^(1/4)
    const double k_n = p.k_n * s;
    return {k_n * delta, 0.4 * k_n * delta * delta, p.gamma_n * q, p.k_t * s, p.gamma_t * q};
  }
};

using ContactLaw = std::variant<HookeLaw, HertzLaw>;

// Result of one contact evaluation: the force on the grain (n points from the
// partner to the grain) and the energy bookkeeping of this step.
struct ContactForce {
  Vec3 force{0, 0, 0};         // total force on the grain, N
  Vec3 f_tangential{0, 0, 0};  // its tangential part, N (for the torque)
  double f_normal = 0.0;       // signed normal force, N (> 0 repulsive; not clipped)
  double e_elastic = 0.0;      // normal + tangential spring energy after the step, J
  double d_normal = 0.0;       // energy dissipated by the normal dashpot this step, J
  double d_tangential = 0.0;   // by tangential damping and Coulomb sliding this step, J
};

// The same on scalar 3-vectors (v3.hpp), what the force loop uses.
struct ContactForceV3 {
  V3 force, f_tangential;
  double f_normal = 0.0, e_elastic = 0.0, d_normal = 0.0, d_tangential = 0.0;
};

// The laws below are written on V3 (the force loop's type; see v3.hpp for
// why) with thin Vec3 wrappers for callers outside the loop (tests).

// Cundall-Strack tangential spring with history, as LIGGGHTS 3.8 codes it:
//   xi += v_t dt, then xi is projected onto the tangent plane of n;
//   F_t = -k_t xi - gamma_t v_t;
//   if |k_t xi| > mu |F_n|:  F_t = -mu |F_n| xi/|xi| (no damping), xi = -F_t / k_t.
// `xi` is the contact's history (m), updated in place. Returns F_t (N).
[[gnu::always_inline]] inline V3 cundall_strack(double k_t, double gamma_t, double mu, double f_normal,
                                                const V3& v_t, const V3& n, double dt, V3& xi) {
  xi += dt * v_t;
  xi -= dot(xi, n) * n;
  const double f_cap = mu * std::abs(f_normal);
  const double spring2 = k_t * k_t * squared_norm(xi);
  if (spring2 > f_cap * f_cap) {
    // Sliding: Coulomb cap; the spring is reset to carry exactly the cap.
    const V3 f_t = (-(f_cap / std::sqrt(spring2)) * k_t) * xi;
    xi = (-f_t) / k_t;
    return f_t;
  }
  return (-k_t) * xi - gamma_t * v_t;
}
inline Vec3 cundall_strack(double k_t, double gamma_t, double mu, double f_normal, const Vec3& v_t,
                           const Vec3& n, double dt, Vec3& xi) {
  V3 h = v3(xi);
  const V3 f = cundall_strack(k_t, gamma_t, mu, f_normal, v3(v_t), v3(n), dt, h);
  store(xi, h);
  return to_vec3(f);
}

// One contact: overlap delta > 0 (m), unit normal n from the partner to the
// grain, v_rel = velocity of the grain's contact point relative to the
// partner's (m/s), time step dt (s), history xi (m, in/out).
//   F_n = F_el(delta) - gamma_n v_n - k_coh delta   (not clipped: LIGGGHTS)
// Cohesion (optional, SJKR-like): attraction k_c A with the contact area
// A = 2 pi r* delta (small-overlap lens), so k_coh = 2 pi r* k_c.
// (With k_coh = 0 its terms subtract +0: the same bits as without them.)
template <class Law>
[[gnu::always_inline]] inline ContactForceV3 contact_force(const PairConstants& p, double delta, const V3& n,
                                                           const V3& v_rel, double dt, V3& xi) {
  const ContactCoefficients c = Law::at(p, delta);
  const double v_n = dot(v_rel, n);
  const V3 v_t = v_rel - v_n * n;
  const double e_t_before = 0.5 * c.k_t * squared_norm(xi);
  ContactForceV3 out;
  out.f_normal = c.f_elastic - c.gamma_n * v_n - p.k_cohesion * delta;
  out.f_tangential = cundall_strack(c.k_t, c.gamma_t, p.mu, out.f_normal, v_t, n, dt, xi);
  out.force = out.f_normal * n + out.f_tangential;
  const double e_t_after = 0.5 * c.k_t * squared_norm(xi);
  out.e_elastic = c.e_elastic - 0.5 * p.k_cohesion * delta * delta + e_t_after;
  out.d_normal = c.gamma_n * v_n * v_n * dt;
  // Work absorbed by the tangential force minus the change of spring energy.
  out.d_tangential = -dot(out.f_tangential, v_t) * dt - (e_t_after - e_t_before);
  return out;
}
template <class Law>
ContactForce contact_force(const PairConstants& p, double delta, const Vec3& n, const Vec3& v_rel, double dt,
                           Vec3& xi) {
  V3 h = v3(xi);
  const ContactForceV3 c = contact_force<Law>(p, delta, v3(n), v3(v_rel), dt, h);
  store(xi, h);
  return {to_vec3(c.force), to_vec3(c.f_tangential), c.f_normal, c.e_elastic, c.d_normal, c.d_tangential};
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

// One row per contact keyword (STYLE §5): `dem.contact = hooke|hertz`.
struct ContactLawInfo {
  const char* keyword;
  const char* description;
  ContactLaw (*make)(const LawInputs& in, const PairConstants& grain_geometry,
                     const PairConstants& wall_geometry);
};
const std::vector<ContactLawInfo>& contact_laws();
std::string contact_law_keywords();  // "hooke|hertz"

// Builds a law by keyword; `grain` / `wall` carry r*, m*, mu of each pair
// class (the stiffness fields are filled in). Throws InputError naming
// dem.contact and the keywords on an unknown word.
ContactLaw make_contact_law(const std::string& keyword, const LawInputs& in, const PairConstants& grain,
                            const PairConstants& wall);
const char* keyword_of(const ContactLaw& law);

// Duration of a binary collision of the pair class (s): the Hooke formula
// above, or Hertz at the impact speed v_c. The time step is checked against
// the smaller of grain-grain and grain-wall.
double contact_time_s(const ContactLaw& law, const LawInputs& in);

}  // namespace silo::dem
