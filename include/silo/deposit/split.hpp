#pragma once
// Split rules of the deposition's force back-propagation (DESIGN §4, §5):
// small pure functions of the load and the three contact directions
// (STYLE §3). Conventions: F is the load the grain passes on (own weight plus
// what newer grains push onto it), N; n_j are unit contact normals from the
// grain's centre towards support j; the result f_j is the force the grain
// exerts on support j, with sum_j f_j = F exactly (to round-off).

#include <array>
#include <optional>

#include "silo/common/vec.hpp"

namespace silo::deposit {

using Triple = std::array<Vec3, 3>;

// Frictionless: f_j = c_j n_j with N c = F (Cramer's rule); unique whenever
// the normals are independent. c_j >= 0 for all j iff F lies in the cone of
// the normals; for F = the grain's own weight that is exactly the stability
// criterion of its rest. Returns nullopt for (near-)coplanar normals
// (|n_0 . n_1 x n_2| < 1e-12).
std::optional<std::array<double, 3>> split_normal(const Vec3& F, const Triple& n);

// Friction: the CA's `friction` rule (ca::split_friction, the seed's rule:
// friction in the vertical plane through the two centres, f_j = a_j (n_j +
// tau_j t_j), one contact at the full friction angle and the others
// frictionless, the smallest largest |f_j| among the admissible candidates;
// basic solutions on three of the friction-limit generators where none is)
// on the contact set of one grain with the **no-lift** condition: a grain
// presses each support down, f_j,z <= 0. For contact j, at angle alpha_j from
// the downward vertical (t_j,z = sin alpha_j > 0), f_j,z <= 0 iff
// tau_j <= cot alpha_j = -n_j,z / t_j,z, so the CA's per-contact tau range
// becomes
//   [-mu_j, +mu_j]           if mu_j <= cot alpha_j (both senses press down);
//   [-mu_j, min(0, cot a_j)] otherwise: friction acts downward only, as the
//                            CA's smooth wall (ContactSet::add_wall, tau in
//                            [-mu_w, 0]), which this reproduces exactly for
//                            the horizontal normal of a wall plane;
//   empty                    if cot alpha_j < -mu_j (the support lies more
//                            than phi_j above the grain's equator: it cannot
//                            be pressed down); the contact carries nothing.
// A support above the equator has 0 outside its range; its reference
// direction (the CA's "frictionless" tau = 0) is moved to the admissible tau
// nearest to 0, tau = cot alpha_j, a horizontal push.
// Why: without the condition the backward sweep diverges in a disordered
// packing (docs/deposit.md: max contact 1e4 x the total weight at 50 d with
// the CA's rule, 1e24 without its 3|F| bound), because forces of opposite
// vertical sense let horizontal parts grow grain after grain. With it every
// contact force points down, so sum_j |f_j,z| = |F_z| at every grain and the
// vertical load through any grain is at most the total weight.
// mu_j: tan(phi) of the contact. nullopt if no admissible candidate exists
// (the load lies outside the no-lift friction cone of the three contacts, or
// only candidates with a contact above the CA's bound 3|F| exist).
// no_lift = false passes the plain CA contact set (tau in [-mu_j, mu_j]), to
// measure what the condition does.
std::optional<Triple> split_friction(const Vec3& F, const Triple& n, const std::array<double, 3>& mu,
                                     bool no_lift = true);

// The exact, bounded rule for a load that no admissible split carries:
// f_j = w_j F with the shares w_j of the grain's own weight on its normals
// (w = max(c_j, 0) / sum, c from split_normal(-e_z, n); thirds if singular).
// Exact equilibrium; every f_j is parallel to F, so sum_j |f_j| = |F| (no
// amplification) and the tilt of the load passes on unchanged (a downward F
// gives downward f_j). The forces need not lie in their friction cones (nor
// have f_j . n_j >= 0); the caller counts these grains.
Triple split_proportional(const Vec3& F, const Triple& n);

}  // namespace silo::deposit
