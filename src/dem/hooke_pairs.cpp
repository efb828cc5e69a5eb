// The pair pass of the common case: Hooke law, no rolling resistance, not a
// recording step (pair_arrays.hpp). The force loop is bound by the number of
// instructions (about three per cycle on this machine), and a contact in
// scalar code needs some 300: here two contacts share each instruction, one
// per lane of a 2 x double SSE2 register (GCC vector extensions).
//
// Rows are taken in blocks: (0) the distance test of every entry of the
// block collects the touching ones (and resets the springs of contacts that
// opened), (1) the contacts are evaluated two at a time, whatever their rows,
// and their results stored, (2) every row sums its results in entry order.
// Each lane evaluates the contact kernel the scalar pass evaluates
// (contact_kernel.hpp, on D2 instead of double; IEEE operations are exact
// per lane) after the same kinematics, and the sums run in the same order,
// so the results are the same bits as the scalar pass — tested against it
// (test_engine.cpp).

#include <algorithm>
#include <cmath>
#include <cstring>

#include "contact_kernel.hpp"
#include "pair_arrays.hpp"
#include "silo/common/target_clones.hpp"
#include "silo/dem/particles.hpp"

namespace silo::dem {
namespace {

// One contact's results for its row's sum.
struct HitResult {
  double f[3], t[3];  // force on the row grain, arm_i n x F_t
  double d_n, d_t;    // dissipated this step
};

// Contacts k and k + 1 of the block (lane 1 repeats lane 0 when k + 1 == nh:
// computed, not stored).
[[gnu::always_inline]] inline void contact_pair(const PairArrays& a, const std::uint32_t* hit_e,
                                                const std::uint32_t* hit_row, std::uint32_t k,
                                                std::uint32_t nh, HitResult* res) {
  const bool two = k + 1 < nh;
  const std::uint32_t e0 = hit_e[k], e1 = two ? hit_e[k + 1] : e0;
  const std::size_t i0 = hit_row[k], i1 = two ? hit_row[k + 1] : i0;
  const std::size_t j0 = a.partner[e0], j1 = a.partner[e1];
  const D2 dt = splat<D2>(a.dt);

  const D3 d = load(a.pos[i0], a.pos[i1]) - load(a.pos[j0], a.pos[j1]);
  const D2 ri{a.radius[i0], a.radius[i1]}, rj{a.radius[j0], a.radius[j1]};
  const PairContact<D2> kin =
      pair_contact(d, lanes::sqrt(dot(d, d)), ri, rj, load(a.vel[i0], a.vel[i1]), load(a.vel[j0], a.vel[j1]),
                   load(a.omega[i0], a.omega[i1]), load(a.omega[j0], a.omega[j1]));
  D3 xi = load(a.xi[e0], a.xi[e1]);
  const ContactForceT<D2> cf = contact_force<HookeLaw>(a.pc, kin.delta, kin.n, kin.v_rel, dt, xi);
  const D3 nxt = cross(kin.n, cf.f_tangential);
  const D3 pt = -(kin.arm_j * nxt);
  const D3 ti = kin.arm_i * nxt;
  for (int lane = 0; lane < (two ? 2 : 1); ++lane) {
    const std::uint32_t e = lane ? e1 : e0;
    store_lane(a.xi[e], xi, lane);
    store_lane(a.force_e[e], cf.force, lane);
    store_lane(a.ptorque_e[e], pt, lane);
    HitResult& r = res[k + lane];
    r.f[0] = cf.force.x[lane], r.f[1] = cf.force.y[lane], r.f[2] = cf.force.z[lane];
    r.t[0] = ti.x[lane], r.t[1] = ti.y[lane], r.t[2] = ti.z[lane];
    r.d_n = cf.d_normal[lane];
    r.d_t = cf.d_tangential[lane];
  }
}

// Rows [i0, i1): the three phases of the header comment. Also compiled for
// AVX2 and chosen at run time where the CPU has it: the same 2-lane
// operations (no FMA: -ffp-contract=off, and no wider lanes), so the same
// bits, but with three-operand instructions (fewer register copies).
SILO_TARGET_CLONES("avx2", "default")
std::uint32_t block(const PairArrays& a, std::size_t i0, std::size_t i1) {
  std::uint32_t hit_e[kMaxPairRow], hit_row[kMaxPairRow], row_hits[kBlockRows + 1];
  HitResult res[kMaxPairRow];
  std::uint32_t nh = 0;
  row_hits[0] = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const V3 xi_pos = v3(a.pos[i]);
    const double ri = a.radius[i];
    for (std::uint32_t e = a.offset[i]; e < a.offset[i + 1]; ++e) {
      const std::size_t j = a.partner[e];
      const double rs = ri + a.radius[j];
      // Integer arithmetic on the test's outcome: with bools the compiler
      // branches on it (and mispredicts about a third of the time).
      const unsigned touch = squared_norm(xi_pos - v3(a.pos[j])) < rs * rs ? 1u : 0u;
      hit_e[nh] = e;
      hit_row[nh] = static_cast<std::uint32_t>(i);
      nh += touch;
      const unsigned was = static_cast<std::uint8_t>(a.touching[e]);
      a.touching[e] = static_cast<Touch>(was | touch);
      if (__builtin_expect(was & (touch ^ 1u), 0)) {  // the contact opened
        a.touching[e] = Touch::no;
        a.xi[e].setZero();
        a.force_e[e].setZero();
        a.ptorque_e[e] = Vec3(-0.0, -0.0, -0.0);
      }
    }
    row_hits[i - i0 + 1] = nh;
  }
  for (std::uint32_t k = 0; k < nh; k += 2) contact_pair(a, hit_e, hit_row, k, nh, res);
  for (std::size_t i = i0; i < i1; ++i) {
    // Gravity and global damping as in forces.cpp's scalar pass.
    const V3 vi = v3(a.vel[i]), wi = v3(a.omega[i]);
    const double m = a.mass[i];
    V3 f = m * a.g;
    V3 t = -0.0 * wi;
    if (a.c != 0.0) {
      const double inertia = 1.0 / a.inv_inertia[i];
      f = m * a.g - a.c * m * vi;
      t = -a.c * inertia * wi;
      a.diss_c[i] += a.c * (m * squared_norm(vi) + inertia * squared_norm(wi)) * a.dt;
    }
    double d_n = 0.0, d_t = 0.0;
    for (std::uint32_t k = row_hits[i - i0]; k < row_hits[i - i0 + 1]; ++k) {
      const HitResult& r = res[k];
      f = f + V3{r.f[0], r.f[1], r.f[2]};
      t = t - V3{r.t[0], r.t[1], r.t[2]};
      d_n += r.d_n;
      d_t += r.d_t;
    }
    a.diss_n[i] += d_n;
    a.diss_t[i] += d_t;
    store(a.force[i], f);
    store(a.torque[i], t);
  }
  return nh;
}

}  // namespace

std::size_t hooke_rows(const PairArrays& a, std::size_t begin, std::size_t end) {
  const PairArrays local = a;  // fields in registers, not reloaded after stores
  std::size_t touching = 0;
  // Blocks of kBlockRows, cut where the entries would overflow the hit
  // buffers (every row fits: the caller checks kMaxPairRow).
  for (std::size_t i0 = begin; i0 < end;) {
    const std::size_t block_end = std::min(end, i0 + kBlockRows);
    std::size_t i1 = i0 + 1;
    while (i1 < block_end && local.offset[i1 + 1] - local.offset[i0] <= kMaxPairRow) ++i1;
    touching += block(local, i0, i1);
    i0 = i1;
  }
  return touching;
}

}  // namespace silo::dem
