#pragma once
// The sampler of the `random` split on a tripod (three contacts) for any
// contact set; tripod_kernel.hpp has the same algorithm for the symmetric
// interior tripod in cheaper algebra.

#include <algorithm>
#include <cstdint>

#include "silo/ca/split_rules.hpp"

namespace silo::ca {

// The load-dependent coefficients of a tripod split: for (j, k, l) cyclic,
// a_j det = E_j = P_j + Q_j tau_k + R_j tau_l + S_j tau_k tau_l
// (Cramer's rule with E_j = F . (d_k x d_l)).
struct TripodLoad {
  double P[3], Q[3], R[3], S[3];
  TripodLoad(const Vec3& F, const ContactSet& c) {
    for (int j = 0; j < 3; ++j) {
      P[j] = F.dot(c.pair_cross[4 * j]);
      Q[j] = F.dot(c.pair_cross[4 * j + 1]);
      R[j] = F.dot(c.pair_cross[4 * j + 2]);
      S[j] = F.dot(c.pair_cross[4 * j + 3]);
    }
  }
  double E(int j, double tau_k, double tau_l) const {
    return P[j] + Q[j] * tau_k + tau_l * (R[j] + S[j] * tau_k);
  }
};

inline double tripod_det(const ContactSet& c, const double tau[3]) {
  const auto& D = c.det_coef;
  return (D[0] + tau[1] * D[1] + tau[2] * (D[2] + tau[1] * D[3])) +
         tau[0] * (D[4] + tau[1] * D[5] + tau[2] * (D[6] + tau[1] * D[7]));
}

// 21 random bits as a uniform in [0, 1) (a resolution of 5e-7, far below
// any physical meaning): one 64-bit draw gives three.
[[gnu::always_inline]] inline double unit21(std::uint64_t bits, int field) {
  return static_cast<double>(static_cast<std::int32_t>((bits >> (21 * field)) & 0x1FFFFF)) * 0x1.0p-21;
}
// Uniform in [lo, hi) from r uniform in [0, 1).
[[gnu::always_inline]] inline double uniform_in(double r, double lo, double hi) { return lo + (hi - lo) * r; }
inline double uniform21(std::uint64_t bits, int field, double lo, double hi) {
  return uniform_in(unit21(bits, field), lo, hi);
}

// [lo, hi] intersected with {x : c0 + c1 x >= 0}; false if empty. Written
// without branches on the data: the signs are unpredictable in the hot loop.
[[gnu::always_inline]] inline bool clip_linear(double c0, double c1, double& lo, double& hi) {
  const double x = -c0 / c1;  // +-inf or nan for c1 = 0: not used then
  lo = c1 > 0.0 ? std::max(lo, x) : lo;
  hi = c1 < 0.0 ? std::min(hi, x) : hi;
  return (lo <= hi) & !(c1 == 0.0 && c0 < 0.0);
}

// The admissibility test of a drawn tau (sign-normalised E and det, so no
// division is needed unless accepted): no contact pulls, none carries more
// than max_amplification |F|. Fills f on success.
inline bool accept_tripod(const ContactSet& c, const double tau[3], double det, const double e[3],
                          double cap2, Vec3* f) {
  if (!(det > 0.0) || e[0] < 0.0 || e[1] < 0.0 || e[2] < 0.0) return false;
  const double lim = cap2 * det * det;
  for (int j = 0; j < 3; ++j)
    if (e[j] * e[j] * (1.0 + tau[j] * tau[j]) > lim) return false;
  const double inv = 1.0 / det;
  for (int j = 0; j < 3; ++j) f[j] = (e[j] * inv) * (c.n[j] + tau[j] * c.t[j]);
  return true;
}

// Uniform on the union of [lo1, hi1] (if ok1) and [lo2, hi2] (if ok2), from
// r uniform in [0, 1); at least one of them must be non-empty.
[[gnu::always_inline]] inline double uniform_on_union(double r, bool ok1, double lo1, double hi1, bool ok2,
                                                      double lo2, double hi2) {
  // An empty interval gets length 0; overlapping ones merge into one.
  const double len1 = ok1 ? hi1 - lo1 : 0.0, len2 = ok2 ? hi2 - lo2 : 0.0;
  const bool merge = ok1 & ok2 & (std::max(lo1, lo2) <= std::min(hi1, hi2));
  const double mlo = std::min(lo1, lo2), mhi = std::max(hi1, hi2);
  const double total = merge ? mhi - mlo : len1 + len2;
  const double u = total * r;
  return merge ? mlo + u : (u < len1 ? lo1 + u : lo2 + (u - len1));
}

// The `random` split's sampler on three contacts (split_rules.hpp): j is the
// contact with the smallest frictionless share; its no-tension condition
// E_j >= 0 is the binding one and involves only tau_p, tau_q (p = j+1,
// q = j+2). tau_p is drawn uniformly over the values for which some tau_q
// satisfies it (E_j is linear in tau_q, so it is enough to try its two
// limits), tau_q uniformly within what E_j then allows, tau_j within what
// E_p and E_q allow. Every draw is admissible up to round-off and the cap;
// at most max_tries.
inline bool random_tripod_draws(const Vec3& F, const ContactSet& c, Rng& rng, int max_tries, Vec3* f) {
  const TripodLoad L(F, c);
  const double cap2 = max_amplification * max_amplification * F.squaredNorm();
  const double sg = c.orientation;
  const double sP[3] = {sg * L.P[0], sg * L.P[1], sg * L.P[2]};
  const int j = sP[0] <= sP[1] ? (sP[0] <= sP[2] ? 0 : 2) : (sP[1] <= sP[2] ? 1 : 2);
  const int p = (j + 1) % 3, q = (j + 2) % 3;
  // E_j = P_j + Q_j tau_p + R_j tau_q + S_j tau_p tau_q
  const auto Ej_in_p = [&](double tq, double& lo, double& hi) {
    return clip_linear(sg * (L.P[j] + L.R[j] * tq), sg * (L.Q[j] + L.S[j] * tq), lo, hi);
  };
  // tau_p's admissible set does not depend on the draw
  double lo1 = c.tau_lo[p], hi1 = c.tau_hi[p], lo2 = lo1, hi2 = hi1;
  const bool ok1 = Ej_in_p(c.tau_lo[q], lo1, hi1), ok2 = Ej_in_p(c.tau_hi[q], lo2, hi2);
  if (!(ok1 || ok2)) return false;
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const std::uint64_t bits = rng.next();
    double tau[3];
    tau[p] = uniform_on_union(unit21(bits, 0), ok1, lo1, hi1, ok2, lo2, hi2);
    double lo = c.tau_lo[q], hi = c.tau_hi[q];
    if (!clip_linear(sg * (L.P[j] + L.Q[j] * tau[p]), sg * (L.R[j] + L.S[j] * tau[p]), lo, hi)) continue;
    tau[q] = uniform21(bits, 1, lo, hi);
    // E_p = P_p + Q_p tau_q + R_p tau_j + ..., E_q = P_q + Q_q tau_j + R_q tau_p + ...
    lo = c.tau_lo[j];
    hi = c.tau_hi[j];
    if (!clip_linear(sg * (L.P[p] + L.Q[p] * tau[q]), sg * (L.R[p] + L.S[p] * tau[q]), lo, hi) ||
        !clip_linear(sg * (L.P[q] + L.R[q] * tau[p]), sg * (L.Q[q] + L.S[q] * tau[p]), lo, hi))
      continue;
    tau[j] = uniform21(bits, 2, lo, hi);
    const double e[3] = {L.E(0, tau[1], tau[2]) * sg, L.E(1, tau[2], tau[0]) * sg,
                         L.E(2, tau[0], tau[1]) * sg};
    if (accept_tripod(c, tau, tripod_det(c, tau) * sg, e, cap2, f)) return true;
  }
  return false;
}

}  // namespace silo::ca
