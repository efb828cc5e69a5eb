#pragma once
// The `random` split on the interior FCC tripod, written for the automaton's
// hot loop (most sites of a silo are interior): the one sampler of
// random_split.hpp (draw_tripod) over a cheaper algebra; a test checks that
// both algebras give the same split from the same random bits.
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
// some thirty multiplications and one division.
//
// A draw is a chain of four dependent divisions, so one site at a time is
// latency-bound. The automaton therefore makes every site's first draw for a
// block of sites at once (first_draws: branch-free, vectorised, with an AVX2
// or AVX-512 clone chosen at run time) and runs the scalar loop only for the
// rare rejected draw. Both use the same inline draw, with no FMA contraction,
// so the numbers do not depend on the instruction set.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "random_split.hpp"

namespace silo::ca {

class TripodKernel {
 public:
  // `c`: three contacts with tau in [-mu, mu]. Throws std::logic_error if
  // the tripod is not symmetric in the sense above.
  explicit TripodKernel(const ContactSet& c);

  // Loads and random numbers in, one split per load out; SoA so that the
  // block loops vectorise. f is per contact (not relabelled).
  static constexpr int block_size = 96;  // entries a block holds (a multiple of 8)
  struct Block {
    alignas(64) double fx[block_size], fy[block_size], fz[block_size];
    alignas(64) double r[3][block_size];
    alignas(64) double accepted[block_size];  // 1 or 0
    alignas(64) double f[3][3][block_size];   // contact force m, component x, of an accepted entry
    std::int32_t cell[block_size];
  };

  // Where a block's loads are read: site i's load is (x[i], y[i], z[i] - w),
  // so that a run whose sites all weigh w is read in place, not copied.
  struct Loads {
    const double *x, *y, *z;
    double w;
  };
  // A block's own loads (fx, fy, fz), for sites copied into it.
  static Loads own_loads(const Block& b) { return Loads{b.fx, b.fy, b.fz, 0.0}; }

  // The vector loop takes eight entries an iteration (AVX2); a few left over
  // would go through its scalar tail at some three times the cost, so a
  // block is drawn in whole eights: entries n .. padded(n) - 1 are read and
  // drawn too (their loads and uniforms must be readable) and their results
  // ignored.
  static constexpr int padded(int n) { return (n + 7) / 8 * 8; }

  // One draw for each of the first n loads (r: three uniforms in [0, 1) per
  // load); accepted[i] = 1 with f filled if it is admissible. Returns the
  // number of entries not accepted. The second form reads b's own loads.
  int first_draws(const Loads& in, Block& b, int n) const;
  int first_draws(Block& b, int n) const { return first_draws(own_loads(b), b, n); }

  // The frictionless split c = N^-1 F of a run of n consecutive sites, for
  // the `normal` rule's sweep: site i's load is F = (x[i], y[i], z[i] - w)
  // with w = 0 if appear != nullptr and layer < appear[i], else w_full. Its
  // shares go to s0[i + 1], s1[i], s2[i] (so that s0[i] and s1[i] are the
  // two forces that meet in one cell); a site whose shares pull
  // (frictionless() false) gets zero shares, to be split alone.
  struct RunCounts {
    std::int64_t pulling = 0;   // sites whose shares pull
    std::int64_t loaded = 0;    // sites with a load or a weight
    std::int64_t weighted = 0;  // sites with w = w_full
  };
  RunCounts frictionless_run(const double* x, const double* y, const double* z, const std::int32_t* appear,
                             int layer, double w_full, int n, double* s0, double* s1, double* s2) const;

  // The frictionless shares a = N^-1 F; true if none pulls: a_j >= -tol
  // max_x |F_x| (tol = negative_tolerance), which implies split_normal's
  // a_j >= -tol |F| and costs fewer multiplications; a load between the two
  // is left to split_normal.
  [[gnu::always_inline]] bool frictionless(double fx, double fy, double fz, double* a) const {
    for (int j = 0; j < 3; ++j) a[j] = share(j, fx, fy, fz);
    const double lim = -negative_tolerance * std::max(std::max(std::abs(fx), std::abs(fy)), std::abs(fz));
    return (a[0] >= lim) & (a[1] >= lim) & (a[2] >= lim);
  }

  // The contact force of contact m from its magnitude and mobilised friction.
  [[gnu::always_inline]] double force(int m, int x, double a, double tau) const {
    return a * (n_[m][x] + tau * t_[m][x]);
  }

  // True with f[0..2] filled if a draw was accepted within max_tries.
  bool random(const Vec3& F, Rng& rng, int max_tries, Vec3* f) const {
    const Relabel rl = shares(F.x(), F.y(), F.z());
    const Prep pr = prepare(rl);
    if (!(pr.set1.len > 0.0)) return false;  // the load lies outside every admissible split
    const double cap2 = amplification_cap2(F.x(), F.y(), F.z());
    return draw_until_accepted(rng, max_tries, [&](double r0, double r1, double r2) {
      double a[3], tau[3];
      if (!draw(pr, r0, r1, r2, cap2, a, tau)) return false;
      for (int m = 0; m < 3; ++m) {
        const double am = rl.back(m, a), tm = rl.back(m, tau);
        f[m] = Vec3(force(m, 0, am, tm), force(m, 1, am, tm), force(m, 2, am, tm));
      }
      return true;
    });
  }

  // The parts of a draw, inline and branch-free so that first_draws can
  // vectorise them (public for the clone in tripod_kernel.cpp).

  // The tripod is symmetric under a cyclic relabelling, so the contact with
  // the smallest share is relabelled 0 (then 1 and 2 follow cyclically):
  // written as selects, not an index, to vectorise.
  struct Relabel {
    bool is0, is1;  // the smallest share is contact 0 / 1 (else 2)
    double c0, c1, c2;
    [[gnu::always_inline]] Relabel(double cx, double cy, double cz) {
      const bool b01 = cx <= cy, b02 = cx <= cz, b12 = cy <= cz;
      is0 = b01 & b02;
      is1 = !b01 & b12;
      c0 = is0 ? cx : (is1 ? cy : cz);
      c1 = is0 ? cy : (is1 ? cz : cx);
      c2 = is0 ? cz : (is1 ? cx : cy);
    }
    // The value of contact m from relabelled values v.
    [[gnu::always_inline]] double back(int m, const double* v) const {
      const int s0 = m, s1 = (m + 2) % 3, s2 = (m + 1) % 3;  // relabelled index if j = 0, 1, 2
      return is0 ? v[s0] : (is1 ? v[s1] : v[s2]);
    }
  };

  // The frictionless split c = N^-1 F, relabelled; and the cap on |f_j|^2.
  [[gnu::always_inline]] Relabel shares(double fx, double fy, double fz) const {
    return Relabel(share(0, fx, fy, fz), share(1, fx, fy, fz), share(2, fx, fy, fz));
  }
  [[gnu::always_inline]] static double amplification_cap2(double fx, double fy, double fz) {
    return max_amplification * max_amplification * (fx * fx + fy * fy + fz * fz);
  }

  // The interior tripod's algebra for draw_tripod (random_split.hpp), on
  // the relabelled shares c (contact 0 binding): each G_j and det are linear
  // in the tau drawn last, G_0 = A0 + tau_2 B0 once tau_1 is known,
  // G_1 = A1 + tau_0 B1, G_2 = A2 + tau_0 B2 and det = D0 + tau_0 D1 once
  // tau_2 is too; the clips use the same lines. Its output: relabelled
  // magnitudes a and mobilised frictions tau.
  struct Algebra {
    double g, h, mu, c0, c1, c2, d01, d02, d12;
    struct Out {
      double cap2;
      double *a, *tau;
    };
    [[gnu::always_inline]] double lo(int) const { return -mu; }
    [[gnu::always_inline]] double hi(int) const { return mu; }
    // G_0 = A + tau_1 (h A + g d01 e_2) for tau_2 = t2
    [[gnu::always_inline]] Line binding_at(double t2) const {
      const double e2 = 1.0 + h * t2, A = c0 * e2 + g * d02 * t2;
      return {A, h * A + g * d01 * e2};
    }
    [[gnu::always_inline]] Line binding_given(double t1) const {
      const double e1 = 1.0 + h * t1, A0 = c0 * e1 + g * d01 * t1;
      return {A0, h * A0 + g * d02 * e1};
    }
    [[gnu::always_inline]] Line second(double t2) const {
      const double e2 = 1.0 + h * t2, A1 = c1 * e2 + g * d12 * t2;
      return {A1, h * A1 - g * d01 * e2};
    }
    [[gnu::always_inline]] Line third(double t1) const {
      const double e1 = 1.0 + h * t1, A2 = c2 * e1 - g * d12 * t1;
      return {A2, h * A2 - g * d02 * e1};
    }
    // One test for the three G_j and one for the three caps (every tau is
    // finite, so are the G_j: min and max lose no nan that matters).
    [[gnu::always_inline]] bool finish(bool ok, double t0, double t1, double t2, const Line& bind,
                                       const Line& second, const Line& third, const Out& out) const {
      const double e1 = 1.0 + h * t1, e2 = 1.0 + h * t2, e12 = e1 * e2;
      const double D0 = e12 + g * (t1 * e2 + t2 * e1), D1 = h * D0 + g * e12;
      const double det = D0 + t0 * D1;
      const double G0 = bind.c0 + t2 * bind.c1, G1 = second.c0 + t0 * second.c1,
                   G2 = third.c0 + t0 * third.c1;
      ok &= (det > 0.0) & (std::min(std::min(G0, G1), G2) >= 0.0);
      const double inv = 1.0 / det;
      double* a = out.a;
      a[0] = G0 * inv;
      a[1] = G1 * inv;
      a[2] = G2 * inv;
      out.tau[0] = t0;
      out.tau[1] = t1;
      out.tau[2] = t2;
      const double f2_0 = a[0] * a[0] * (1.0 + t0 * t0), f2_1 = a[1] * a[1] * (1.0 + t1 * t1),
                   f2_2 = a[2] * a[2] * (1.0 + t2 * t2);
      ok &= std::max(std::max(f2_0, f2_1), f2_2) <= out.cap2;
      return ok;
    }
  };

  // What does not depend on the draw: the algebra and the admissible set of
  // tau_1 (first_set).
  struct Prep {
    Algebra al;
    OutsideGap set1;
  };
  [[gnu::always_inline]] Prep prepare(const Relabel& rl) const {
    Prep p;
    p.al = Algebra{g_, h_, mu_, rl.c0, rl.c1, rl.c2, rl.c0 - rl.c1, rl.c0 - rl.c2, rl.c1 - rl.c2};
    p.set1 = first_set(p.al);
    return p;
  }

  // One draw from three uniforms in [0, 1) (draw_tripod): relabelled
  // magnitudes a and mobilised frictions tau; true if admissible (no
  // tension, within the cap).
  [[gnu::always_inline]] bool draw(const Prep& p, double r0, double r1, double r2, double cap2, double* a,
                                   double* tau) const {
    const Algebra::Out out{cap2, a, tau};
    return draw_tripod(p.al, p.set1, r0, r1, r2, out);
  }

 private:
  // Row j of N^-1 F: contact j's frictionless share, spelled out so that
  // the scalar and the vector code round alike.
  [[gnu::always_inline]] double share(int j, double fx, double fy, double fz) const {
    return n_inverse_(j, 0) * fx + n_inverse_(j, 1) * fy + n_inverse_(j, 2) * fz;
  }

  Eigen::Matrix3d n_inverse_;
  Vec3 n_[3], t_[3];
  double mu_ = 0.0, g_ = 0.0, h_ = 0.0;
};

}  // namespace silo::ca
