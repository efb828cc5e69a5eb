#pragma once
// Static forces in a sequential packing (DESIGN §5): in reverse filling
// order, each grain's load F_i = m_i g (-e_z) + (forces of the newer grains
// resting on it) is split onto its supports (split.hpp), and each share is
// added to that support's load, or recorded as a wall / floor load. Older
// grains never depend on newer ones, so one backward sweep is exact.
//  * Frictionless: split_normal, unique. It is non-negative for each grain's
//    own weight (the rest criterion), not for the full load: contacts with
//    c_j < 0 are kept (the unique solution) and counted as `tensile`. A
//    frictionless sequential packing is isostatic and cannot carry its own
//    weight without tension; the counts are a result (docs/deposit.md).
//  * Friction: split_friction (the CA's rule with the no-lift condition);
//    a load outside the no-lift friction cone is `infeasible` and passed on
//    by split_proportional. The other grains satisfy equilibrium, no
//    tension, |f_t| <= mu f_n and f_z <= 0 to round-off.
//  * Coplanar support normals (no 3x3 split): split_proportional, counted.
//  * Floor grains (one support, the floor): the floor takes the whole load
//    vector (a rough, glued base; its horizontal part is floor shear).
//  * Contacts with wall spheres or wall planes are wall loads: normal part
//    f . m along the outward normal m of the section edge nearest the contact
//    point, vertical (frictional) part -f_z, at the contact point's height.
// Balance: sum of weights = sum of wall vertical loads + sum of floor loads,
// exactly up to round-off, because every split is exact.

#include <array>
#include <cstdint>
#include <vector>

#include "silo/deposit/packing.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::deposit {

struct ForceParams {
  double density_kg_m3 = 2500.0;  // solid density rho_s; m = rho_s 4/3 pi r^3
  double gravity_m_s2 = 9.81;
  bool friction = false;  // the friction rule (split_friction) instead of frictionless
  double mu = 0.0;        // grain-grain friction coefficient tan(phi)
  double mu_w = 0.0;      // grain-wall friction coefficient tan(phi_w)
  bool no_lift = true;    // friction: the no-lift condition (split.hpp); false only to measure its effect
};

struct WallLoad {
  double z_m = 0.0;    // contact point height, m
  double f_n_N = 0.0;  // along the nearest edge's outward normal, N
  double f_v_N = 0.0;  // downward, N
  std::uint32_t edge = 0;
};

struct FloorLoad {
  double x_m = 0.0, y_m = 0.0;
  double f_z_N = 0.0;  // downward, N
};

struct ForceResult {
  std::vector<Vec3> load;                    // per sphere: F_i passed on (grains); received (wall spheres), N
  std::vector<std::array<Vec3, 3>> contact;  // per sphere: force on each support, N
  std::vector<std::uint8_t> carried;         // per sphere: number of grains resting on it
  std::vector<std::uint8_t> infeasible_at;   // per sphere: 1 if its load lies outside the rule's cone
  std::vector<WallLoad> wall;
  std::vector<FloorLoad> floor;
  double weight_N = 0.0, wall_vertical_N = 0.0, floor_N = 0.0;
  std::int64_t contacts = 0;
  // Contacts and grains that break a contact law (tolerance 1e-12 |F_i|):
  std::int64_t tensile = 0;        // contacts with f . n < 0
  std::int64_t over_friction = 0;  // contacts with |f_t| > mu f_n (friction rule only)
  std::int64_t lifting = 0;        // contacts with f_z > 0: the grain pushes its support up
  // Grains whose load lies outside the admissible cone of the rule: friction,
  // no admissible split (proportional split used); frictionless, some c_j < 0.
  std::int64_t infeasible = 0;
  std::int64_t singular = 0;   // grains with coplanar support normals (proportional)
  std::int64_t upward = 0;     // supports above the grain's centre (n_z > 0: wedged under an overhang)
  double max_contact_N = 0.0;  // largest |f| of any contact
  double balance_residual() const { return (weight_N - wall_vertical_N - floor_N) / weight_N; }
  std::size_t bytes() const;
};

ForceResult back_propagate(const Packing& pk, const geometry::SiloSection& section, const ForceParams& p);

// Unit normal from grain i's centre towards support s (sphere, plane or floor).
Vec3 contact_normal(const Packing& pk, const geometry::SiloSection& section, std::size_t i, std::int32_t s);

}  // namespace silo::deposit
