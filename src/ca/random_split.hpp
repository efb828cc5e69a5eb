#pragma once
// The sampler of the `random` split on a tripod (three contacts), written
// once: the rejection loop, the interval algebra and the order of the
// draws (draw_tripod), over an algebra of the no-tension conditions. The
// generic algebra for any contact set (Cramer's rule) is here;
// tripod_kernel.hpp has the cheaper algebra of the symmetric interior
// tripod, which the automaton's hot loop evaluates with the same sampler.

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

// The root -c0/c1 of c0 + c1 x, and whether the function is >= 0 below it
// (down) or above it. -0 is made +0 first, so that the sign of c1 and the
// root's agree and c1 = 0 needs no test of its own: the root is then -inf or
// +inf (all or nothing), or nan for c0 = 0 too.
[[gnu::always_inline]] inline void linear_root(double c0, double c1, double& x, bool& down) {
  const double c1p = c1 + 0.0;
  x = -c0 / c1p;
  down = c1p < 0.0;
}

// [lo, hi] intersected with {x : c0 + c1 x >= 0}; false if empty. A nan
// root leaves [lo, hi] as it is (std::max(lo, nan) is lo). Branch-free: the
// signs are unpredictable in the hot loop.
[[gnu::always_inline]] inline bool clip_linear(double c0, double c1, double& lo, double& hi) {
  double x;
  bool down;
  linear_root(c0, c1, x, down);
  lo = down ? lo : std::max(lo, x);
  hi = down ? std::min(hi, x) : hi;
  return lo <= hi;
}

// The part of [lo, hi] where c0 + c1 x < 0 is an interval at one of its
// ends, [lo, root) or (root, hi]: returned as (cl, ch), empty if ch <= cl.
[[gnu::always_inline]] inline void refused_end(double c0, double c1, double lo, double hi, double& cl,
                                               double& ch) {
  double x;
  bool down;
  linear_root(c0, c1, x, down);
  cl = down ? x : lo;
  ch = down ? hi : x;
}

// The points of [lo, hi] outside the gap [gl, gl + gap], the intersection
// of two refused ends: the set where either of two linear conditions holds,
// which may be two intervals, one at each end. Sampled as one interval of
// length len with the gap cut out, which costs fewer selects than a union
// of two. (A 0/0 root, possible only for a load exactly on a singular
// line, may leave its end out of the gap or not; either way every point
// drawn is admissible, as the draw's own checks make sure.)
struct OutsideGap {
  double lo, gl, gap, len, hi;
  OutsideGap() = default;
  [[gnu::always_inline]] OutsideGap(double lo_, double hi_, double cl1, double ch1, double cl2, double ch2)
      : lo(lo_), hi(hi_) {
    gl = std::max(std::max(cl1, cl2), lo);
    const double gh = std::min(std::min(ch1, ch2), hi);
    gap = gh > gl ? gh - gl : 0.0;
    len = (hi - lo) - gap;
  }
  // Uniform on it from r uniform in [0, 1) (clamped: the sum may round past hi).
  [[gnu::always_inline]] double uniform(double r) const {
    const double t = lo + len * r;
    return std::min(t >= gl ? t + gap : t, hi);
  }
};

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

// The sampler of the `random` split, for every tripod algebra (the generic
// one below, TripodKernel's for the interior tripod): one 64-bit draw per
// attempt gives the three uniforms, in this order: the mobilised friction
// of the contact after the binding one over its admissible set, then of the
// one after that, then of the binding contact. `draw(r0, r1, r2)` maps them
// to a split and returns true if it is admissible; at most max_tries.
template <class Draw>
[[gnu::always_inline]] inline bool draw_until_accepted(Rng& rng, int max_tries, Draw&& draw) {
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const std::uint64_t bits = rng.next();
    if (draw(unit21(bits, 0), unit21(bits, 1), unit21(bits, 2))) return true;
  }
  return false;
}

// c0 + c1 x: one no-tension condition as a line in the friction drawn next.
struct Line {
  double c0, c1;
};

// The `random` split's draw on three contacts, written once for every
// tripod algebra. The contacts are taken in the draw's order: 0 is the
// binding one (the smallest frictionless share), whose no-tension condition
// involves only tau_1 and tau_2; then 1, then 2 (cyclically after 0). An
// algebra `Al` gives, with a sign that makes >= 0 admissible:
//   lo(k), hi(k)        the friction limits of contact k;
//   binding_at(t2)      contact 0's condition as a line in tau_1, tau_2 = t2;
//   binding_given(t1)   the same as a line in tau_2, tau_1 = t1;
//   second(t2), third(t1)  contacts 1's and 2's as lines in tau_0;
//   finish(ok, t0, t1, t2, lines, out)  the split's forces and its last
//     checks (no tension up to round-off, the amplification cap).
// tau_1 is drawn uniformly over the values for which some tau_2 satisfies
// contact 0 (a line in tau_2, so its two limits are enough: first_set),
// tau_2 within what contact 0 then allows, tau_0 within what 1 and 2 allow.
// Branch-free, so that TripodKernel::first_draws vectorises it.
template <class Al>
[[gnu::always_inline]] inline OutsideGap first_set(const Al& al) {
  double cl1, ch1, cl2, ch2;
  const Line at_lo = al.binding_at(al.lo(2)), at_hi = al.binding_at(al.hi(2));
  refused_end(at_lo.c0, at_lo.c1, al.lo(1), al.hi(1), cl1, ch1);
  refused_end(at_hi.c0, at_hi.c1, al.lo(1), al.hi(1), cl2, ch2);
  return OutsideGap(al.lo(1), al.hi(1), cl1, ch1, cl2, ch2);
}
template <class Al, class Out>
[[gnu::always_inline]] inline bool draw_tripod(const Al& al, const OutsideGap& set1, double r0, double r1,
                                               double r2, Out& out) {
  const double t1 = set1.uniform(r0);
  const Line bind = al.binding_given(t1);
  double lo = al.lo(2), hi = al.hi(2);
  bool ok = (set1.len > 0.0) & clip_linear(bind.c0, bind.c1, lo, hi);
  const double t2 = uniform_in(r1, lo, hi);
  const Line second = al.second(t2), third = al.third(t1);
  lo = al.lo(0);
  hi = al.hi(0);
  clip_linear(second.c0, second.c1, lo, hi);
  ok &= clip_linear(third.c0, third.c1, lo, hi);  // empty if the first clip left it empty
  const double t0 = uniform_in(r2, lo, hi);
  return al.finish(ok, t0, t1, t2, bind, second, third, out);
}

// The generic algebra (Cramer's rule on any tripod): j is the binding
// contact, p = j+1 and q = j+2 the contacts drawn first and second;
// E_j = P_j + Q_j tau_p + R_j tau_q + S_j tau_p tau_q.
struct GenericTripod {
  const ContactSet& c;
  const TripodLoad& L;
  double sg, cap2;
  int j, p, q;
  double lo(int k) const { return c.tau_lo[k == 0 ? j : k == 1 ? p : q]; }
  double hi(int k) const { return c.tau_hi[k == 0 ? j : k == 1 ? p : q]; }
  Line binding_at(double tq) const { return {sg * (L.P[j] + L.R[j] * tq), sg * (L.Q[j] + L.S[j] * tq)}; }
  Line binding_given(double tp) const { return {sg * (L.P[j] + L.Q[j] * tp), sg * (L.R[j] + L.S[j] * tp)}; }
  // E_p = P_p + Q_p tau_q + R_p tau_j + ..., E_q = P_q + Q_q tau_j + R_q tau_p + ...
  Line second(double tq) const { return {sg * (L.P[p] + L.Q[p] * tq), sg * (L.R[p] + L.S[p] * tq)}; }
  Line third(double tp) const { return {sg * (L.P[q] + L.R[q] * tp), sg * (L.Q[q] + L.S[q] * tp)}; }
  bool finish(bool ok, double t0, double t1, double t2, const Line&, const Line&, const Line&,
              Vec3* f) const {
    if (!ok) return false;
    double tau[3];
    tau[j] = t0;
    tau[p] = t1;
    tau[q] = t2;
    const double e[3] = {L.E(0, tau[1], tau[2]) * sg, L.E(1, tau[2], tau[0]) * sg,
                         L.E(2, tau[0], tau[1]) * sg};
    return accept_tripod(c, tau, tripod_det(c, tau) * sg, e, cap2, f);
  }
};

// The `random` split's sampler on three contacts (split_rules.hpp), with
// the generic algebra. Every draw is admissible up to round-off and the
// cap; at most max_tries (draw_until_accepted).
inline bool random_tripod_draws(const Vec3& F, const ContactSet& c, Rng& rng, int max_tries, Vec3* f) {
  const TripodLoad L(F, c);
  const double sg = c.orientation;
  const double sP[3] = {sg * L.P[0], sg * L.P[1], sg * L.P[2]};
  const int j = sP[0] <= sP[1] ? (sP[0] <= sP[2] ? 0 : 2) : (sP[1] <= sP[2] ? 1 : 2);
  const GenericTripod al{c, L,           sg,         max_amplification * max_amplification * F.squaredNorm(),
                         j, (j + 1) % 3, (j + 2) % 3};
  const OutsideGap set1 = first_set(al);
  if (!(set1.len > 0.0)) return false;
  return draw_until_accepted(
      rng, max_tries, [&](double r0, double r1, double r2) { return draw_tripod(al, set1, r0, r1, r2, f); });
}

}  // namespace silo::ca
