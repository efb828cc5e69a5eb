#include "silo/deposit/split.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "silo/ca/split_rules.hpp"

namespace silo::deposit {

std::optional<std::array<double, 3>> split_normal(const Vec3& F, const Triple& n) {
  const Vec3 c12 = n[1].cross(n[2]);
  const double det = n[0].dot(c12);
  if (std::abs(det) < 1e-12) return std::nullopt;
  return std::array<double, 3>{F.dot(c12) / det, n[0].dot(F.cross(n[2])) / det,
                               n[0].dot(n[1].cross(F)) / det};
}

std::optional<Triple> split_friction(const Vec3& F, const Triple& n, const std::array<double, 3>& mu,
                                     bool no_lift) {
  // The no-lift contact set (split.hpp). ContactSet::add computes t_j from
  // the true normal; the reference direction n_j + ref t_j then replaces
  // n_j and the tau range is shifted by -ref (ref = 0 for a support below
  // the equator, so the set is the CA's own one there).
  ca::ContactSet set;
  std::array<std::size_t, 3> of{};  // contact k of `set` is support of[k]
  for (std::size_t j = 0; j < 3; ++j) {
    // t_j,z = sin alpha_j = |e_z - n_z n| (the CA's tangent); tau at which f_j turns horizontal:
    const double sin_a = (Vec3::UnitZ() - n[j].z() * n[j]).norm();
    const double inf = std::numeric_limits<double>::infinity();
    const double cot = sin_a > 1e-15 ? -n[j].z() / sin_a : (n[j].z() < 0.0 ? inf : -inf);
    const double lo = -mu[j], hi = mu[j] <= cot || !no_lift ? mu[j] : std::min(0.0, cot);
    if (hi < lo) continue;  // cannot be pressed down: carries nothing
    const double ref = std::clamp(0.0, lo, hi);
    const int k = set.count;
    set.add(n[j], mu[j]);
    set.n[k] = n[j] + ref * set.t[k];
    set.tau_lo[k] = lo - ref;
    set.tau_hi[k] = hi - ref;
    of[static_cast<std::size_t>(k)] = j;
  }
  const ca::SplitResult r = ca::split_friction(F, set);
  if (!r.ok) return std::nullopt;
  Triple f{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (int k = 0; k < set.count; ++k) f[of[static_cast<std::size_t>(k)]] = r.f[k];
  return f;
}

Triple split_proportional(const Vec3& F, const Triple& n) {
  std::array<double, 3> w{1.0, 1.0, 1.0};
  if (const auto c = split_normal(Vec3(0.0, 0.0, -1.0), n)) {
    for (std::size_t j = 0; j < 3; ++j) w[j] = std::max((*c)[j], 0.0);
    if (!(w[0] + w[1] + w[2] > 0.0)) w = {1.0, 1.0, 1.0};
  }
  const double sum = w[0] + w[1] + w[2];
  return Triple{F * (w[0] / sum), F * (w[1] / sum), F * (w[2] / sum)};
}

}  // namespace silo::deposit
