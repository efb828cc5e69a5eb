#pragma once
// Split rules of the lattice automaton (DESIGN §4): how a grain's load F (the
// force it exerts on its supports, weight plus what the grains above pushed
// onto it; F_z < 0 points down) is shared among its contacts as contact
// forces f_j, with, to round-off,
//   sum_j f_j = F                                   (equilibrium)
//   f_j . n_j >= 0                                  (no tension)
//   |f_j - (f_j . n_j) n_j| <= mu_j (f_j . n_j)     (friction limit)
// n_j is the unit vector from the grain centre to the contact (down and out
// for a lattice support, horizontal for a smooth-wall contact); t_j is the
// unit tangent in the vertical plane through n_j, pointing up. As in the
// seed's static model, friction acts in that vertical plane only, so every
// contact force is f_j = a_j (n_j + tau_j t_j) with a_j >= 0, |tau_j| <= mu_j.
//
// The rules are pure functions of their inputs; automaton.cpp calls them and
// tests call them directly.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "silo/common/rng.hpp"
#include "silo/common/vec.hpp"

namespace silo::ca {

// A frictionless share this far below zero (relative to |F|) is round-off,
// not tension: it is accepted (as zero would be).
inline constexpr double negative_tolerance = 1e-13;

inline constexpr int max_contacts = 7;  // six lattice supports (ca.supports = 6) + one smooth-wall contact

struct ContactSet {
  int count = 0;
  std::array<Vec3, max_contacts> n;           // unit normal, grain -> contact
  std::array<Vec3, max_contacts> t;           // unit tangent in the vertical plane through n, t_z >= 0
  std::array<double, max_contacts> mu{};      // friction coefficient of the contact (tan phi or tan phi_w)
  std::array<double, max_contacts> tau_lo{};  // admissible tau_j range, within [-mu_j, mu_j]
  std::array<double, max_contacts> tau_hi{};
  // A grain-grain (or wall-grain) contact: tau in [-mu, mu]; t computed from n.
  void add(const Vec3& normal, double friction);
  // A smooth-wall contact (horizontal normal, t = e_z): the solid has settled
  // against the wall, so wall friction holds the grain up: the grain pushes
  // the wall down, tau in [-mu_w, 0].
  void add_wall(const Vec3& normal, double friction);
  bool is_smooth_wall(int j) const { return t[j].z() == 1.0; }  // add_wall's tangent is e_z
  // For three contacts, cached cross products of the pairs (k, l) =
  // (j+1, j+2): n_k x n_l, t_k x n_l, n_k x t_l, t_k x t_l at [4 j .. 4 j + 3],
  // the orientation sign of (n_0, n_1, n_2), and the coefficients of
  // det(d_0, d_1, d_2), d_j = n_j + tau_j t_j, a trilinear polynomial in tau:
  // n_0 . pair_cross[0..3] at det_coef[0..3], t_0 . pair_cross[0..3] at
  // det_coef[4..7]. Filled by add().
  std::array<Vec3, 12> pair_cross;
  std::array<double, 8> det_coef{};
  double orientation = 1.0;
};

struct SplitResult {
  std::array<Vec3, max_contacts> f{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                   Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // f[j] on contact j
  bool ok = false;  // false: no feasible decomposition (see split_friction)
};

// `normal`: frictionless, f_j = c_j n_j. Unique for three independent
// normals; ok = false if some c_j < 0 (the load leans outside the cone of the
// normals). For more than three contacts (six supports) the least-squares
// (minimum-norm) frictionless split, ok if it has no tension.
SplitResult split_normal(const Vec3& F, const ContactSet& c);

// `friction`: the seed's deterministic rule: friction in the vertical plane
// through the centres, one contact at the full friction angle, the other
// components following from equilibrium. With three contacts the candidates
// are: one contact at tau = +-mu, the other two frictionless (six 3x3 solves);
// the admissible candidate with the smallest largest contact force |f_j| wins.
// If none is admissible (a load leaning far outside the normals' cone), more
// friction is needed: every admissible force lies in the cone spanned by the
// 2K friction-limit generators n_j + tau_lo/hi t_j, and by Caratheodory's
// theorem a feasible load has a basic solution on three of them, in which at
// least one contact is at the full friction angle; the same criterion picks
// one (this is also the rule for K != 3 contacts). Ties (within 1e-9: mirror
// images in a symmetric situation) are averaged, so the rule respects every
// symmetry of the lattice; the average is still exact and admissible.
// ok = false if the load lies outside every friction cone combination.
SplitResult split_friction(const Vec3& F, const ContactSet& c);

// Where the vertical-plane rules find no split: DESIGN §4's friction limit
// itself, the full Coulomb cone |f_t| <= mu_j f_n of every contact, friction
// in any tangential direction (a smooth-wall grain may then also lean along
// its wall), with the component along t_j still within [tau_lo, tau_hi].
// Each cone is replaced by its inscribed cone over a regular polygon of
// cone_edges edges (the lateral limit is at least cos(pi / cone_edges) =
// 98 % of mu_j), so a split found here satisfies the true limit exactly.
// Among the splits it takes the one with the least sum of squared edge-ray
// weights: unique, so it keeps the lattice's symmetries. ok = false if no
// split exists (an LP feasibility test decides).
inline constexpr int cone_edges = 16;
SplitResult split_cones(const Vec3& F, const ContactSet& c);

// The same split with the smooth-wall contacts' one-sided range
// widened to the full limit, tau in [-mu_w, mu_w]: the wall may also hold
// the grain down (the grain drags the wall up), or, where the range was
// mirrored (CaParams::wall_mobilisation_surface < 0), hold it up.
// Statically admissible, only against the filling history; the automaton
// uses it where the one-sided range admits no split (first with
// vertical-plane friction, then with the cones of split_cones). ok = false
// if there is no smooth-wall contact or still no split.
SplitResult split_wall_reversed(const Vec3& F, const ContactSet& c);

// Where no split within the friction limits exists (a load tilted beyond the
// cone of its supports, e.g. toward a wall grain with phi_w < phi), the
// limits of all contacts are scaled by the smallest factor of 1.25, 1.5, 2, 3
// that admits a `friction` split; `factor` returns it. If none does (factor
// 0), a smooth-wall contact takes the whole load, else the minimum-norm
// frictionless split (with tension) keeps equilibrium exact. The caller
// counts these sites.
SplitResult split_relaxed(const Vec3& F, const ContactSet& c, double& factor);

// A split that puts more than this multiple of the load on one contact comes
// from a nearly singular set of directions (e.g. a smooth-wall normal almost
// in the plane of the two remaining supports). It is exact but amplifies loads
// layer after layer, so `normal` and `random` do not accept it; a load on the
// FCC tripod never needs more than |F| on one contact.
inline constexpr double max_amplification = 3.0;

// `random`: a random exact split (random_split.hpp has the sampler). With
// three contacts: the contact j with the smallest frictionless share has the
// binding no-tension condition, which does not involve tau_j; the mobilised
// friction of the next contact is drawn uniformly over the values for which
// that condition can still hold, then the next within what it allows, then
// tau_j within what the other two conditions allow; the magnitudes are solved
// exactly, and a draw that still fails (round-off, or a contact above
// max_amplification |F|) is redrawn, at most `max_tries` times, then the
// `friction` rule is used (`fell_back`). Randomness only ever chooses among
// exact solutions. With six supports: random tau_j and random weights w_j in
// (0, 1], then the weighted least-squares split a = W D^T (D W D^T)^-1 F
// among the exact solutions.
SplitResult split_random(const Vec3& F, const ContactSet& c, Rng& rng, int max_tries, bool& fell_back);

// `qmodel` (Coppersmith et al. 1996): scalar; the vertical load W >= 0 is split
// into fractions q_j uniform on the simplex (the spacings of two sorted
// uniforms), the transmitted forces are vertical: f_j = q_j F_z e_z.
// Friction limits do not apply to this scalar validation model.
std::array<double, 3> qmodel_fractions(Rng& rng);
void qmodel_fractions(Rng& rng, int n, double* q);  // n contacts (six-support stencil)

// A split rule: its place in the rules' table. A rule is one entry of that
// table (src/ca/rules.hpp: its word, its properties, its split and its
// sweep); other modules name it by its word (parse_rule("random")) and ask
// its properties (info), never by a list of their own. Rule{} is the
// table's first rule, `normal`.
struct Rule {
  int index = 0;
  friend bool operator==(Rule, Rule) = default;
};
struct RuleInfo {  // a row for common/keywords.hpp: word <-> rule
  const char* word;
  const char* summary;
  bool stochastic;  // draws random numbers: an ensemble's runs differ
  bool scalar;      // vertical loads only, no friction limits: no smooth wall, no in-layer stress
  Rule value{};     // its own place (filled in by rule_table)
};
const std::vector<RuleInfo>& rule_table();  // in the order of Rule::index
Rule parse_rule(const std::string& word);   // throws InputError naming ca.rule and the words
const RuleInfo& info(Rule r);
const char* to_string(Rule r);

// Residuals a test (and the automaton's debug checks) can assert on.
struct SplitCheck {
  double equilibrium = 0.0;  // |sum f - F| / |F|
  double tension = 0.0;      // max_j max(0, -f_j.n_j) / |F|
  double friction = 0.0;     // max_j max(0, |f_t| - mu f_n) / |F|
};
SplitCheck check_split(const Vec3& F, const ContactSet& c, const SplitResult& s);

}  // namespace silo::ca
