#include "tripod_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include "silo/common/target_clones.hpp"

namespace silo::ca {

TripodKernel::TripodKernel(const ContactSet& c) {
  if (c.count != 3) throw std::logic_error("TripodKernel: three contacts expected");
  Eigen::Matrix3d N;
  for (int j = 0; j < 3; ++j) N.col(j) = c.n[j];
  n_inverse_ = N.inverse();
  mu_ = c.tau_hi[0];
  const Vec3 m0 = n_inverse_ * c.t[0];
  g_ = m0.y();
  h_ = m0.x() - g_;
  for (int j = 0; j < 3; ++j) {
    n_[j] = c.n[j];
    t_[j] = c.t[j];
    Vec3 expected = Vec3::Constant(g_);
    expected[j] += h_;
    if (!((n_inverse_ * c.t[j] - expected).norm() <= 1e-12) || c.tau_lo[j] != -mu_ || c.tau_hi[j] != mu_)
      throw std::logic_error("TripodKernel: the tripod is not symmetric");
  }
}

namespace {

// The block loop, cloned per instruction set and chosen at load time. The
// module is compiled with -ffp-contract=off: no clone fuses a multiply and an
// add, so every clone and the scalar loop round alike.
//
// The rejection count is a 32-bit integer on purpose: the loop's narrowest
// type sets how many sites one vector iteration takes, so 32-bit lanes make
// it eight sites with AVX2, every double operation issued as two
// independent halves. A draw is one long dependent chain that a four-site
// iteration cannot hide (Zen 1's reorder window holds a fraction of an
// iteration); two interleaved chains took 30 instead of 36 ns a site there.
// 16-bit lanes (four chains) were no faster.
SILO_TARGET_CLONES("avx512f", "avx2", "default")
int first_draws_block(const TripodKernel& kernel, const TripodKernel::Loads& in, TripodKernel::Block& b,
                      int n, int counted) {
  const TripodKernel k = kernel;  // a local copy: no aliasing with the stores into b
  const double* __restrict load_x = in.x;
  const double* __restrict load_y = in.y;
  const double* __restrict load_z = in.z;
  const double w = in.w;
  std::int32_t rejected = 0;  // 32 bits: see above
  for (int i = 0; i < n; ++i) {
    const double fx = load_x[i], fy = load_y[i], fz = load_z[i] - w;
    const TripodKernel::Relabel rl = k.shares(fx, fy, fz);
    const TripodKernel::Prep pr = k.prepare(rl);
    double a[3], tau[3];
    const bool ok =
        k.draw(pr, b.r[0][i], b.r[1][i], b.r[2][i], TripodKernel::amplification_cap2(fx, fy, fz), a, tau);
    for (int m = 0; m < 3; ++m) {
      const double am = rl.back(m, a), tm = rl.back(m, tau);
      for (int x = 0; x < 3; ++x) b.f[m][x][i] = k.force(m, x, am, tm);
    }
    b.accepted[i] = ok ? 1.0 : 0.0;
    rejected += (ok | (i >= counted)) ? 0 : 1;
  }
  return static_cast<int>(rejected);
}

// Inlined into each clone of frictionless_run_block, so it is compiled per
// instruction set. Mode: dense (every site weighs w_full > 0, so every site
// is loaded), heap (a site weighs from its layer on), weightless (w = 0).
enum class RunMode { dense, heap, weightless };
template <RunMode mode>
[[gnu::always_inline]] inline TripodKernel::RunCounts frictionless_loop(
    const TripodKernel& kernel, const double* x, const double* y, const double* z, const std::int32_t* appear,
    int layer, double w_full, int n, double* __restrict s0, double* __restrict s1, double* __restrict s2) {
  const TripodKernel k = kernel;                       // a local copy: no aliasing with the stores
  std::int64_t pulling = 0, loaded = 0, weighted = 0;  // integer sums: they vectorise
  for (int i = 0; i < n; ++i) {
    const double w =
        mode == RunMode::weightless || (mode == RunMode::heap && layer < appear[i]) ? 0.0 : w_full;
    const double fx = x[i], fy = y[i], fz = z[i] - w;
    double a[3];
    const bool ok = k.frictionless(fx, fy, fz, a);
    s0[i + 1] = ok ? a[0] : 0.0;
    s1[i] = ok ? a[1] : 0.0;
    s2[i] = ok ? a[2] : 0.0;
    pulling += ok ? 0 : 1;
    if constexpr (mode != RunMode::dense) {
      loaded += ((w != 0.0) | (fx != 0.0) | (fy != 0.0) | (fz != 0.0)) ? 1 : 0;
      weighted += w != 0.0 ? 1 : 0;
    }
  }
  if constexpr (mode == RunMode::dense) loaded = weighted = n;
  return {pulling, loaded, weighted};
}

SILO_TARGET_CLONES("avx512f", "avx2", "default")
TripodKernel::RunCounts frictionless_run_block(const TripodKernel& k, const double* x, const double* y,
                                               const double* z, const std::int32_t* appear, int layer,
                                               double w_full, int n, double* s0, double* s1, double* s2) {
  if (appear != nullptr)
    return frictionless_loop<RunMode::heap>(k, x, y, z, appear, layer, w_full, n, s0, s1, s2);
  if (w_full == 0.0)
    return frictionless_loop<RunMode::weightless>(k, x, y, z, appear, layer, w_full, n, s0, s1, s2);
  return frictionless_loop<RunMode::dense>(k, x, y, z, appear, layer, w_full, n, s0, s1, s2);
}

}  // namespace

int TripodKernel::first_draws(const Loads& in, Block& b, int n) const {
  return first_draws_block(*this, in, b, padded(n), n);
}
TripodKernel::RunCounts TripodKernel::frictionless_run(const double* x, const double* y, const double* z,
                                                       const std::int32_t* appear, int layer, double w_full,
                                                       int n, double* s0, double* s1, double* s2) const {
  return frictionless_run_block(*this, x, y, z, appear, layer, w_full, n, s0, s1, s2);
}

}  // namespace silo::ca
