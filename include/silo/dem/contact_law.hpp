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

namespace silo::dem {

// Material inputs of a law (SI).
struct LawInputs {
  double youngs_modulus_Pa = 5e7;
  double poisson_ratio = 0.3;
  double restitution = 0.5;                  // normal coefficient of restitution e, 0 < e <= 1
  double characteristic_velocity_m_s = 1.0;  // v_c of the Hooke stiffness (LIGGGHTS)
  double cohesion_Pa = 0.0;                  // cohesion energy density k_c (SJKR-like), >= 0
};

// What the constants of a pair need besides its r* and m*: the material's
// combinations, derived once from LawInputs (law_factors).
struct LawFactors {
  double y_star_Pa = 0.0;   // Y* = E / (2 (1 - nu^2))
  double g_star_Pa = 0.0;   // G* = E / (4 (2 - nu)(1 + nu))
  double v_c2 = 0.0;        // v_c^2, m^2/s^2
  bool elastic = false;     // e = 1: no damping
  double hooke_damp = 0.0;  // 1 + (pi / ln e)^2
  double hertz_damp = 0.0;  // -2 sqrt(5/6) beta, beta = ln e / sqrt(ln^2 e + pi^2)
  double cohesion_Pa = 0.0;
};
LawFactors law_factors(const LawInputs& in);

// Constants of one pair class (or, polydisperse, of one pair).
struct PairConstants {
  double r_eff_m = 0.0;       // r*
  double m_eff_kg = 0.0;      // m*
  double mu = 0.0;            // Coulomb friction coefficient of this pair class
  double k_n = 0.0;           // Hooke: N/m.   Hertz: coefficient of sqrt(delta), N/m^1.5
  double gamma_n = 0.0;       // Hooke: kg/s.  Hertz: coefficient of delta^(1/4), kg/(s m^0.25)
  double k_t = 0.0;           // Hooke: N/m.   Hertz: coefficient of sqrt(delta)
  double gamma_t = 0.0;       // Hooke: kg/s.  Hertz: coefficient of delta^(1/4)
  double k_cohesion = 0.0;    // cohesive force per overlap, N/m: 2 pi r* k_c
  double mu_roll = 0.0;       // rolling friction coefficient mu_r (0: spheres roll freely)
  bool roll_spring = false;   // mu_r as an elastic-plastic spring (epsd), not a constant torque (cdt)
  double roll_damping = 0.0;  // epsd: the rolling dashpot's ratio to critical, eta_r
};

// Stiffness and damping at a given overlap, returned by a law's normal slot,
// for a scalar S (double, or the lanes of src/dem/v3.hpp: the same bits per
// lane).
template <class S = double>
struct ContactCoefficients {
  S f_elastic{};  // elastic normal force, N (repulsive > 0)
  S e_elastic{};  // elastic normal energy, J
  S gamma_n{};    // normal damping, kg/s
  S k_t{};        // tangential stiffness, N/m
  S gamma_t{};    // tangential damping, kg/s
};

// v in every lane of S (v - 0 is v exactly, -0 included).
template <class S>
[[gnu::always_inline]] inline S splat(double v) {
  return v - S{};
}

// Linear spring-dashpot (LIGGGHTS `model hooke`, ktToKnUser on):
//   k_n = 16/15 sqrt(r*) Y* (15 m* v_c^2 / (16 sqrt(r*) Y*))^(1/5)
//   gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)),  k_t = 2/7 k_n,  gamma_t = gamma_n
// The damped oscillator then has restitution exactly e and contact time
//   t_c = pi / sqrt(k_n/m* - (gamma_n / (2 m*))^2).
struct HookeLaw {
  static constexpr const char* keyword = "hooke";
  PairConstants grain;  // grain-grain
  PairConstants wall;   // grain-wall (walls of the same material, r* = r, m* = m)
  template <class S>
  [[gnu::always_inline]] static ContactCoefficients<S> at(const PairConstants& p, S delta) {
    return {p.k_n * delta, 0.5 * p.k_n * delta * delta, splat<S>(p.gamma_n), splat<S>(p.k_t),
            splat<S>(p.gamma_t)};
  }
  LawFactors factors;  // for the constants of any pair (polydisperse runs)
  // The stiffness fields of a pair from its r*, m*, mu (contact_law.cpp).
  static PairConstants constants(const LawFactors& f, PairConstants p);
  static double contact_time_s(const PairConstants& p, const LawInputs& in);
};

// Hertz-Mindlin (LIGGGHTS `model hertz tangential history`):
//   k_n = 4/3 Y* sqrt(r* delta),  F_el = k_n delta,  E_el = 2/5 k_n delta^2
//   S_n = 2 Y* sqrt(r* delta),  S_t = 8 G* sqrt(r* delta),  k_t = S_t
//   gamma_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*),  beta = ln e / sqrt(ln^2 e + pi^2)
// Contact time at impact speed v_c: t_c = 2.87 (m*^2 / (r* E*^2 v_c))^(1/5),
// E* = Y* for two bodies of the same material (Johnson, Contact Mechanics,
// 1985, eq. 11.24).
struct HertzLaw {
  static constexpr const char* keyword = "hertz";
  PairConstants grain;
  PairConstants wall;
  template <class S>
  [[gnu::always_inline]] static ContactCoefficients<S> at(const PairConstants& p, S delta) {
    // Evaluated on double only (the 2-lane pass is Hooke's); a lane type
    // would bring its sqrt by argument-dependent lookup.
    using std::sqrt;
    const S s = sqrt(delta);
    const S q = sqrt(s);  // delta^(1/4)
    const S k_n = p.k_n * s;
    return {k_n * delta, 0.4 * k_n * delta * delta, p.gamma_n * q, p.k_t * s, p.gamma_t * q};
  }
  LawFactors factors;  // for the constants of any pair (polydisperse runs)
  // The stiffness fields of a pair from its r*, m*, mu (contact_law.cpp).
  static PairConstants constants(const LawFactors& f, PairConstants p);
  static double contact_time_s(const PairConstants& p, const LawInputs& in);
};

// Every law; the force loop is a template over the alternative, visited once
// per step. The contact kernel itself is private to the module
// (src/dem/contact_kernel.hpp).
using ContactLaw = std::variant<HookeLaw, HertzLaw>;

// One row per contact keyword (STYLE §5): `dem.contact = hooke|hertz`.
struct ContactLawInfo {
  const char* keyword;
  const char* description;
  ContactLaw (*make)(const LawInputs& in, const PairConstants& grain_geometry,
                     const PairConstants& wall_geometry);
};
const std::vector<ContactLawInfo>& contact_laws();
std::string contact_law_keywords();  // "hooke|hertz"

// The constants of the pair of grains (r_i, m_i) and (r_j, m_j), or of grain i
// and a wall (pair_with_wall: r* = r_i, m* = m_i): the class's mu and mu_roll,
// r* = r_i r_j / (r_i + r_j), m* likewise, through the law's own formulas.
// Polydisperse runs use them per pair, as LIGGGHTS does (the engine makes
// them at each list rebuild).
template <class Law>
PairConstants pair_of_grains(const Law& law, double r_i, double m_i, double r_j, double m_j) {
  PairConstants p = law.grain;
  p.r_eff_m = r_i * r_j / (r_i + r_j);
  p.m_eff_kg = m_i * m_j / (m_i + m_j);
  return Law::constants(law.factors, p);
}
template <class Law>
PairConstants pair_with_wall(const Law& law, double r_i, double m_i) {
  PairConstants p = law.wall;
  p.r_eff_m = r_i;
  p.m_eff_kg = m_i;
  return Law::constants(law.factors, p);
}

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
