#include "silo/dem/contact_law.hpp"

#include <algorithm>
#include <cmath>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"  // pi

namespace silo::dem {
LawFactors law_factors(const LawInputs& in) {
  LawFactors f;
  f.y_star_Pa = in.youngs_modulus_Pa / (2.0 * (1.0 - in.poisson_ratio * in.poisson_ratio));
  f.g_star_Pa = in.youngs_modulus_Pa / (4.0 * (2.0 - in.poisson_ratio) * (1.0 + in.poisson_ratio));
  f.v_c2 = in.characteristic_velocity_m_s * in.characteristic_velocity_m_s;
  f.elastic = in.restitution >= 1.0;
  const double le = std::log(in.restitution);
  f.hooke_damp = 1.0 + (pi / le) * (pi / le);
  f.hertz_damp = -2.0 * std::sqrt(5.0 / 6.0) * (le / std::sqrt(le * le + pi * pi));
  f.cohesion_Pa = in.cohesion_Pa;
  return f;
}

// Hooke constants of one pair (formulas in contact_law.hpp).
PairConstants HookeLaw::constants(const LawFactors& f, PairConstants p) {
  const double ys = f.y_star_Pa;
  const double sr = std::sqrt(p.r_eff_m);
  p.k_n = 16.0 / 15.0 * sr * ys * std::pow(15.0 * p.m_eff_kg * f.v_c2 / (16.0 * sr * ys), 0.2);
  // e = 1: no damping (the limit of the formula as ln e -> 0).
  p.gamma_n = f.elastic ? 0.0 : std::sqrt(4.0 * p.m_eff_kg * p.k_n / f.hooke_damp);
  p.k_t = 2.0 / 7.0 * p.k_n;
  p.gamma_t = p.gamma_n;
  p.k_cohesion = 2.0 * pi * p.r_eff_m * f.cohesion_Pa;
  return p;
}

// Hertz-Mindlin coefficients of one pair (formulas in contact_law.hpp).
PairConstants HertzLaw::constants(const LawFactors& f, PairConstants p) {
  const double ys = f.y_star_Pa;
  const double sr = std::sqrt(p.r_eff_m);
  const double c = f.hertz_damp;
  p.k_n = 4.0 / 3.0 * ys * sr;
  p.gamma_n = c * std::sqrt(2.0 * ys * sr * p.m_eff_kg);
  p.k_t = 8.0 * f.g_star_Pa * sr;
  p.gamma_t = c * std::sqrt(p.k_t * p.m_eff_kg);
  p.k_cohesion = 2.0 * pi * p.r_eff_m * f.cohesion_Pa;
  return p;
}

double HookeLaw::contact_time_s(const PairConstants& p, const LawInputs&) {
  const double w0 = p.k_n / p.m_eff_kg;
  const double h = p.gamma_n / (2.0 * p.m_eff_kg);
  return pi / std::sqrt(w0 - h * h);
}

double HertzLaw::contact_time_s(const PairConstants& p, const LawInputs& in) {
  const double e_star = law_factors(in).y_star_Pa;
  return 2.87 *
         std::pow(p.m_eff_kg * p.m_eff_kg / (p.r_eff_m * e_star * e_star * in.characteristic_velocity_m_s),
                  0.2);
}

namespace {

// A table row: the law's keyword and its constants for both pair classes.
template <class Law>
ContactLawInfo row(const char* description) {
  return {Law::keyword, description, [](const LawInputs& in, const PairConstants& g, const PairConstants& w) {
            const LawFactors f = law_factors(in);
            return ContactLaw{Law{Law::constants(f, g), Law::constants(f, w), f}};
          }};
}

}  // namespace

const std::vector<ContactLawInfo>& contact_laws() {
  static const std::vector<ContactLawInfo> table{
      row<HookeLaw>("linear spring-dashpot, k_n from v_c (LIGGGHTS hooke), k_t = 2/7 k_n"),
      row<HertzLaw>("Hertz-Mindlin, damping from e (LIGGGHTS hertz)"),
  };
  return table;
}

std::string contact_law_keywords() {
  std::string s;
  for (const auto& l : contact_laws()) s += (s.empty() ? "" : "|") + std::string(l.keyword);
  return s;
}

ContactLaw make_contact_law(const std::string& keyword, const LawInputs& in, const PairConstants& grain,
                            const PairConstants& wall) {
  const auto& t = contact_laws();
  const auto it =
      std::find_if(t.begin(), t.end(), [&](const ContactLawInfo& l) { return keyword == l.keyword; });
  if (it == t.end())
    throw InputError("dem.contact = " + keyword + ": expected one of " + contact_law_keywords());
  return it->make(in, grain, wall);
}

const char* keyword_of(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::keyword; }, law);
}

double contact_time_s(const ContactLaw& law, const LawInputs& in) {
  return std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        return std::min(Law::contact_time_s(l.grain, in), Law::contact_time_s(l.wall, in));
      },
      law);
}

}  // namespace silo::dem
