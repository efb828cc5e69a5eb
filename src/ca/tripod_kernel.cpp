#include "silo/ca/tripod_kernel.hpp"

#include <cmath>
#include <stdexcept>

namespace silo::ca {

TripodKernel::TripodKernel(const ContactSet& c, const Eigen::Matrix3d& n_inverse) : n_inverse_(n_inverse) {
  if (c.count != 3) throw std::logic_error("TripodKernel: three contacts expected");
  mu_ = c.tau_hi[0];
  const Vec3 m0 = n_inverse * c.t[0];
  g_ = m0.y();
  h_ = m0.x() - g_;
  for (int j = 0; j < 3; ++j) {
    n_[j] = c.n[j];
    t_[j] = c.t[j];
    Vec3 expected = Vec3::Constant(g_);
    expected[j] += h_;
    if (!((n_inverse * c.t[j] - expected).norm() <= 1e-12) || c.tau_lo[j] != -mu_ || c.tau_hi[j] != mu_)
      throw std::logic_error("TripodKernel: the tripod is not symmetric");
  }
}

namespace {

// The block loop, cloned per instruction set and chosen at load time. The
// module is compiled with -ffp-contract=off: no clone fuses a multiply and an
// add, so every clone and the scalar loop round alike.
__attribute__((target_clones("avx512f", "avx2", "default"))) void first_draws_block(
    const TripodKernel& kernel, TripodKernel::Block& b, int n) {
  const TripodKernel k = kernel;  // a local copy: no aliasing with the stores into b
  for (int i = 0; i < n; ++i) {
    const double fx = b.fx[i], fy = b.fy[i], fz = b.fz[i];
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
  }
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void frictionless_block(
    const TripodKernel& kernel, TripodKernel::Block& b, int n) {
  // local copies: no aliasing with the stores into b
  const Eigen::Matrix3d N = kernel.n_inverse();
  const Vec3 normal[3] = {kernel.normal(0), kernel.normal(1), kernel.normal(2)};
  for (int i = 0; i < n; ++i) {
    const double fx = b.fx[i], fy = b.fy[i], fz = b.fz[i];
    const double a0 = N(0, 0) * fx + N(0, 1) * fy + N(0, 2) * fz;
    const double a1 = N(1, 0) * fx + N(1, 1) * fy + N(1, 2) * fz;
    const double a2 = N(2, 0) * fx + N(2, 1) * fy + N(2, 2) * fz;
    const double tol = -negative_tolerance * std::sqrt(fx * fx + fy * fy + fz * fz);
    for (int x = 0; x < 3; ++x) {
      b.f[0][x][i] = a0 * normal[0][x];
      b.f[1][x][i] = a1 * normal[1][x];
      b.f[2][x][i] = a2 * normal[2][x];
    }
    b.accepted[i] = (a0 >= tol) & (a1 >= tol) & (a2 >= tol) ? 1.0 : 0.0;
  }
}

}  // namespace

void TripodKernel::first_draws(Block& b, int n) const { first_draws_block(*this, b, n); }
void TripodKernel::frictionless_shares(Block& b, int n) const { frictionless_block(*this, b, n); }

}  // namespace silo::ca
