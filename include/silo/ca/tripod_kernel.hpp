#pragma once
// The `random` split on the interior FCC tripod, written for the automaton's
// hot loop (most sites of a silo are interior): the algorithm of
// random_tripod_draws (random_split.hpp) in cheaper algebra; a test checks
// that both give the same split from the same random bits.
//
// For the symmetric tripod the upward tangents are t_j = (e_z + cos(a) n_j) /
// sin(a), so in the basis of the normals N^-1 t_j = g (1,1,1) + h e_j with
// scalars g, h. With c = N^-1 F (the frictionless split) the system
// sum_j a_j (n_j + tau_j t_j) = F becomes (diag(e) + g 1 tau^T) a = c with
// e_j = 1 + h tau_j, and Cramer's rule gives a_j = G_j / det with, for
// (j, k, l) a permutation,
//   G_j = c_j e_k e_l + g [(c_j - c_k) tau_k e_l + (c_j - c_l) tau_l e_k]
//   det = e_0 e_1 e_2 + g (tau_0 e_1 e_2 + tau_1 e_0 e_2 + tau_2 e_0 e_1).
// G_j does not depend on tau_j and is linear in each other tau: a draw costs
// some thirty multiplications and no division unless it is accepted.

#include <cstdint>

#include "silo/ca/random_split.hpp"

namespace silo::ca {

class TripodKernel {
 public:
  // `c`: three contacts with tau in [-mu, mu]; `n_inverse`: the inverse of the
  // matrix of their normals. Throws std::logic_error if the tripod is not
  // symmetric in the sense above.
  TripodKernel(const ContactSet& c, const Eigen::Matrix3d& n_inverse);

  // True with f[0..2] filled if a draw was accepted within max_tries.
  bool random(const Vec3& F, Rng& rng, int max_tries, Vec3* f) const {
    const Vec3 cv = n_inverse_ * F;
    // The tripod is symmetric under a cyclic relabelling, so the contact
    // with the smallest share is relabelled 0 (then p = 1, q = 2) and every
    // index below is a constant the compiler keeps in registers.
    const int j = cv.x() <= cv.y() ? (cv.x() <= cv.z() ? 0 : 2) : (cv.y() <= cv.z() ? 1 : 2);
    const double c0 = cv[j], c1 = cv[(j + 1) % 3], c2 = cv[(j + 2) % 3];
    const double d01 = c0 - c1, d02 = c0 - c2, d12 = c1 - c2;
    const double g = g_, h = h_, mu = mu_;
    const double cap2 = max_amplification * max_amplification * F.squaredNorm();
    // tau_1 such that G_0 >= 0 for tau_2 = -mu or +mu (G_0 = A + tau_1 B):
    // the same for every draw
    double lo1 = -mu, hi1 = mu, lo2 = -mu, hi2 = mu;
    const double em = 1.0 - h * mu, ep = 1.0 + h * mu;
    const double Am = c0 * em - g * d02 * mu, Ap = c0 * ep + g * d02 * mu;
    const bool ok1 = clip_linear(Am, h * Am + g * d01 * em, lo1, hi1);
    const bool ok2 = clip_linear(Ap, h * Ap + g * d01 * ep, lo2, hi2);
    if (!(ok1 || ok2)) return false;  // the load lies outside every admissible split
    for (int attempt = 0; attempt < max_tries; ++attempt) {
      const std::uint64_t bits = rng.next();
      double t1 = 0.0;
      uniform_on_union(bits, 0, ok1, lo1, hi1, ok2, lo2, hi2, t1);
      const double e1 = 1.0 + h * t1;
      // tau_2 within G_0 >= 0
      double lo = -mu, hi = mu;
      const double A0 = c0 * e1 + g * d01 * t1;
      if (!clip_linear(A0, h * A0 + g * d02 * e1, lo, hi)) continue;
      const double t2 = uniform21(bits, 1, lo, hi), e2 = 1.0 + h * t2;
      // tau_0 within G_1 >= 0 (tau_2 fixed) and G_2 >= 0 (tau_1 fixed)
      lo = -mu;
      hi = mu;
      const double A1 = c1 * e2 + g * d12 * t2, A2 = c2 * e1 - g * d12 * t1;
      if (!clip_linear(A1, h * A1 - g * d01 * e2, lo, hi) || !clip_linear(A2, h * A2 - g * d02 * e1, lo, hi))
        continue;
      const double t0 = uniform21(bits, 2, lo, hi), e0 = 1.0 + h * t0;
      const double e12 = e1 * e2, e02 = e0 * e2, e01 = e0 * e1;
      const double det = e0 * e12 + g * (t0 * e12 + t1 * e02 + t2 * e01);
      const double G0 = c0 * e12 + g * (d01 * t1 * e2 + d02 * t2 * e1);
      const double G1 = c1 * e02 + g * (d12 * t2 * e0 - d01 * t0 * e2);
      const double G2 = c2 * e01 - g * (d02 * t0 * e1 + d12 * t1 * e0);
      if (!(det > 0.0) || G0 < 0.0 || G1 < 0.0 || G2 < 0.0) continue;
      const double inv = 1.0 / det;
      const double a0 = G0 * inv, a1 = G1 * inv, a2 = G2 * inv;
      if (a0 * a0 * (1.0 + t0 * t0) > cap2 || a1 * a1 * (1.0 + t1 * t1) > cap2 ||
          a2 * a2 * (1.0 + t2 * t2) > cap2)
        continue;
      const int k = (j + 1) % 3, l = (j + 2) % 3;
      f[j] = a0 * (n_[j] + t0 * t_[j]);
      f[k] = a1 * (n_[k] + t1 * t_[k]);
      f[l] = a2 * (n_[l] + t2 * t_[l]);
      return true;
    }
    return false;
  }

 private:
  Eigen::Matrix3d n_inverse_;
  Vec3 n_[3], t_[3];
  double mu_ = 0.0, g_ = 0.0, h_ = 0.0;
};

}  // namespace silo::ca
