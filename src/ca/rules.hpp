#pragma once
// The split rules of the automaton as one table (STYLE §4, §5): a rule is
// one struct holding its config word and summary (`info`), its pure split
// of one site and the sweep its interior runs take; RuleKernel lists them. The
// sweep picks the struct once per run and visits it once per layer, so a
// site's split is a direct call (no switch per site). rule_table() (the
// words of `ca.rule`) is made from the same list, and a Rule is the place of
// its struct in RuleKernel.
//
// Adding a rule: its struct here, its alternative in RuleKernel, and a test.

#include <algorithm>
#include <string_view>
#include <variant>

#include "silo/ca/automaton.hpp"
#include "silo/ca/split_rules.hpp"
#include "silo/common/rng.hpp"

namespace silo::ca::detail {

// The sweep of the interior runs (Sweep::layer): the frictionless split of
// a run at once (sweep_vector.cpp), site by site (automaton.cpp), or the
// random draws in blocks, the boundary sites on the interior tripod too.
enum class Interior { frictionless_runs, site_by_site, random_blocks };

// What a split draws from and counts into.
struct SplitState {
  Rng& rng;
  int random_max_tries;
  CaCounters& counters;
};

// Each split returns ok = false where the rule finds no admissible split;
// the sweep then takes Sweep::infeasible's fallbacks.
struct NormalRule {
  static constexpr RuleInfo info{
      "normal", "deterministic, frictionless (falls back to friction where tension would arise)", false,
      false};
  static constexpr Interior interior = Interior::frictionless_runs;
  static SplitResult split(const Vec3& F, const ContactSet& c, SplitState& s) {
    const SplitResult r = split_normal(F, c);
    if (r.ok) return r;
    ++s.counters.friction_fallbacks;
    return split_friction(F, c);
  }
};

struct FrictionRule {
  static constexpr RuleInfo info{
      "friction", "deterministic, the seed's rule: friction at the full angle, min-max force", false, false};
  static constexpr Interior interior = Interior::site_by_site;
  static SplitResult split(const Vec3& F, const ContactSet& c, SplitState&) { return split_friction(F, c); }
};

struct RandomRule {
  static constexpr RuleInfo info{"random", "stochastic: random mobilised friction, exact equilibrium", true,
                                 false};
  static constexpr Interior interior = Interior::random_blocks;
  static SplitResult split(const Vec3& F, const ContactSet& c, SplitState& s) {
    bool fell_back = false;
    const SplitResult r = split_random(F, c, s.rng, s.random_max_tries, fell_back);
    if (fell_back) ++s.counters.random_fallbacks;
    return r;
  }
};

// Scalar and without friction limits: every split is taken as it is.
struct QmodelRule {
  static constexpr RuleInfo info{"qmodel", "scalar q-model of Coppersmith et al. (1996), for validation",
                                 true, true};
  static constexpr Interior interior = Interior::site_by_site;
  static SplitResult split(const Vec3& F, const ContactSet& c, SplitState& s) {
    SplitResult r;
    double q[max_contacts];
    if (c.count == 3) {
      const auto q3 = qmodel_fractions(s.rng);
      std::copy(q3.begin(), q3.end(), q);
    } else {
      qmodel_fractions(s.rng, c.count, q);
    }
    for (int j = 0; j < c.count; ++j) r.f[j] = q[j] * F;
    r.ok = true;
    return r;
  }
};

using RuleKernel = std::variant<NormalRule, FrictionRule, RandomRule, QmodelRule>;

// f(R{}) for every rule R, in the order of RuleKernel.
template <class F>
void for_each_rule(F&& f) {
  [&]<class... R>(std::variant<R...>*) { (f(R{}), ...); }(static_cast<RuleKernel*>(nullptr));
}

// Rule{} is the first alternative (automaton.hpp's default).
static_assert(std::string_view(std::variant_alternative_t<0, RuleKernel>::info.word) == "normal");

// The alternative at `rule`'s place.
inline RuleKernel rule_kernel(Rule rule) {
  RuleKernel out;
  int index = 0;
  for_each_rule([&](auto r) {
    if (index++ == rule.index) out = r;
  });
  return out;
}

}  // namespace silo::ca::detail
