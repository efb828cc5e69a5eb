// The force stage of the engine (engine.hpp): pass 1 evaluates every pair of
// the half list once, in the row of its lower slot; pass 2 gathers per grain
// the entries naming it and its walls, in a fixed order.
//
// Written for speed, with the same bits as the plain Eigen version it
// replaced (the operation order of every expression is kept):
//  * raw restrict pointers into the arrays: through the vectors the compiler
//    reloads every data pointer after each store into an entry;
//  * scalar 3-vectors (v3.hpp) instead of Eigen's 2-lane packets;
//  * rolling resistance, global damping and the recording are chosen once
//    per step (template flags), so a switched-off stage costs nothing per
//    contact;
//  * an entry that does not touch holds force +0 and partner torque -0, so
//    the gather adds it without a test (f - (+0) and t + (-0) leave every
//    double as it was, signed zeros included). The pair pass rewrites those
//    sentinels only when the entry touched at the last force stage
//    (`touching`), so a bed of static non-contacts costs a flag load.

#include <algorithm>
#include <atomic>
#include <cmath>

#include "contact_kernel.hpp"
#include "pair_arrays.hpp"
#include "silo/dem/engine.hpp"

namespace silo::dem {
namespace {

constexpr std::uint32_t kChunk = 32;        // entries of a row tested at a time
constexpr V3 kMinusZero{-0.0, -0.0, -0.0};  // partner torque of an entry that does not touch

}  // namespace

void Engine::compute_forces(bool record, double kick_h) {
  if (record) {
    const std::size_t n = p_.size();
    rec_.moment.assign(n, {0, 0, 0, 0, 0, 0});
    rec_.elastic_J.assign(n, 0.0);
    rec_.contact_force_N.assign(n, 0.0);
    rec_.contacts.assign(n, 0);
  }
  std::visit(
      [&](const auto& law) {
        using Law = std::decay_t<decltype(law)>;
        const bool rolling = law.grain.mu_roll > 0.0 || law.wall.mu_roll > 0.0;
        const auto run = [&]<bool PerPair>() {
          if (record)
            forces<Law, true, true, PerPair>(law, kick_h);
          else if (rolling)
            forces<Law, false, true, PerPair>(law, kick_h);
          else
            forces<Law, false, false, PerPair>(law, kick_h);
        };
        if (s_.per_pair_constants)
          run.template operator()<true>();
        else
          run.template operator()<false>();
      },
      s_.law);
}

template <class Law>
PairArrays Engine::pair_arrays(const Law& law) {
  return PairArrays{p_.pos.data(),          p_.vel.data(),
                    p_.omega.data(),        p_.radius.data(),
                    p_.mass.data(),         p_.inv_inertia.data(),
                    p_.force.data(),        p_.torque.data(),
                    p_.diss_normal.data(),  p_.diss_tangential.data(),
                    p_.diss_damping.data(), lists_.offset.data(),
                    lists_.partner.data(),  lists_.xi.data(),
                    lists_.force.data(),    lists_.partner_torque.data(),
                    lists_.touching.data(), law.grain,
                    v3(s_.gravity),         s_.dt_s,
                    s_.damping_1_s};
}

template <class Law, bool Record, bool Rolling, bool PerPair>
void Engine::forces(const Law& law, double kick_h) {
  if constexpr (std::is_same_v<Law, HookeLaw> && !Record && !Rolling && !PerPair) {
    std::uint32_t longest = 0;
    for (std::size_t i = 0; i < p_.size(); ++i)
      longest = std::max(longest, lists_.offset[i + 1] - lists_.offset[i]);
    if (longest <= kMaxPairRow && !s_.scalar_pairs) {
      // Few contacts among the entries (grains falling apart): testing each
      // entry's flag is cheaper than adding its zeros, and well predicted.
      // Decided by the last step's count (skipping zeros changes no bit).
      last_touching_ = 8 * last_touching_ < lists_.partner.size() ? hooke_fused<true>(law, kick_h)
                                                                  : hooke_fused<false>(law, kick_h);
      return;
    }
  }
  pair_pass<Law, Record, Rolling, PerPair>(law);
  gather<Law, Record, Rolling, PerPair>(law, kick_h);
}

// Pass 1, per row grain i (parallel over rows; only i's own accumulators are
// written): gravity and global damping, then every pair of i's row once
// (partner j, n from j to i), the force on i summed in row order and stored in
// the entry for the partner's gather.
template <class Law, bool Record, bool Rolling, bool PerPair>
void Engine::pair_pass(const Law& law) {
  const PairArrays arrays = pair_arrays(law);
  const std::uint32_t* row_offset = lists_.offset.data();
  const PairConstants* entry_pc = entry_pc_.data();  // PerPair: each entry's own
  Vec3* const roll_entries = lists_.roll.data();     // epsd's rolling springs
  for_each_grain_balanced(
      p_.size(), [&](std::size_t i) { return row_offset[i] + 2 * i; },  // a row costs about two entries more
      [&](std::size_t i) {
        // A local copy: its fields stay in registers (the captured original
        // would be reloaded after every store into an array).
        const PairArrays a = arrays;
        const Vec3* __restrict pos = a.pos;
        const Vec3* __restrict vel = a.vel;
        const Vec3* __restrict omega = a.omega;
        const double* __restrict radius = a.radius;
        const double* __restrict mass = a.mass;
        const double* __restrict inv_inertia = a.inv_inertia;
        const std::uint32_t* __restrict partner = a.partner;
        Vec3* __restrict xi_e = a.xi;
        Vec3* __restrict force_e = a.force_e;
        Vec3* __restrict ptorque_e = a.ptorque_e;
        Touch* __restrict touching = a.touching;
        Vec3* __restrict roll_e = roll_entries;
        const PairConstants& pc_class = a.pc;
        const V3 g = a.g;
        const double dt = a.dt, c = a.c;
        const V3 xi_pos = v3(pos[i]), vi = v3(vel[i]), wi = v3(omega[i]);
        const double ri = radius[i];
        // Gravity and global viscous damping (dissipates c m v^2 + c I w^2 per
        // second). Without damping f = m g and t = -0 w exactly as with c = 0.
        V3 f = mass[i] * g;
        V3 t = -0.0 * wi;
        if (c != 0.0) {
          const double inertia = 1.0 / inv_inertia[i];
          f = mass[i] * g - c * mass[i] * vi;
          t = -c * inertia * wi;
          a.diss_c[i] += c * (mass[i] * squared_norm(vi) + inertia * squared_norm(wi)) * dt;
        }
        double d_n = 0.0, d_t = 0.0;
        // The row in chunks: first the distance test of every entry, which
        // collects the touching ones without a branch (whether a pair
        // touches is close to random along a row, and a mispredicted branch
        // per entry cost more than the test), then the contacts in row order.
        const std::uint32_t row_end = a.offset[i + 1];
        for (std::uint32_t e0 = a.offset[i]; e0 < row_end; e0 += kChunk) {
          const std::uint32_t e1 = std::min(row_end, e0 + kChunk);
          std::uint32_t hit[kChunk];
          double hit_r2[kChunk];
          std::uint32_t nh = 0;
          for (std::uint32_t e = e0; e < e1; ++e) {
            const std::size_t j = partner[e];
            const double rs = ri + radius[j];
            const double r2 = squared_norm(xi_pos - v3(pos[j]));
            const bool touch = r2 < rs * rs;
            hit[nh] = e;
            hit_r2[nh] = r2;
            nh += touch ? 1u : 0u;
            if (!touch & (touching[e] == Touch::yes)) {  // the contact opened (& : no branch on touch)
              touching[e] = Touch::no;
              xi_e[e].setZero();
              if constexpr (Rolling) roll_e[e].setZero();
              force_e[e].setZero();
              store(ptorque_e[e], kMinusZero);
            }
          }
          for (std::uint32_t k = 0; k < nh; ++k) {
            const std::uint32_t e = hit[k];
            const std::size_t j = partner[e];
            const V3 wj = v3(omega[j]);
            touching[e] = Touch::yes;
            const PairContact<double> kin = pair_contact(xi_pos - v3(pos[j]), std::sqrt(hit_r2[k]), ri,
                                                         radius[j], vi, v3(vel[j]), wi, wj);
            const V3& nrm = kin.n;
            const double arm_i = kin.arm_i, arm_j = kin.arm_j;
            V3 xi = v3(xi_e[e]);
            const PairConstants& pc = PerPair ? entry_pc[e] : pc_class;
            const ContactForceT<double> cf = contact_force<Law>(pc, kin.delta, nrm, kin.v_rel, dt, xi);
            store(xi_e[e], xi);
            const V3 nxt = cross(nrm, cf.f_tangential);
            V3 pt = -(arm_j * nxt);
            f += cf.force;
            t -= arm_i * nxt;
            d_n += cf.d_normal;
            d_t += cf.d_tangential;
            if constexpr (Rolling) {
              if (pc.mu_roll > 0.0) {
                const V3 w = wi - wj;
                const RollTorque r =
                    roll_torque(pc, kin.delta, cf, w, nrm, dt, inv_inertia[i] + inv_inertia[j], roll_e[e]);
                t += r.torque;
                pt -= r.torque;
                d_t += r.dissipated_J;
                if constexpr (Record) rec_.elastic_J[i] += r.elastic_J;
              }
            }
            store(force_e[e], cf.force);
            store(ptorque_e[e], pt);
            if constexpr (Record) {
              add_contact_moment(rec_.moment[i], to_vec3(cf.force), to_vec3(-arm_i * nrm));
              rec_.elastic_J[i] += cf.e_elastic;
              rec_.contact_force_N[i] += std::sqrt(squared_norm(cf.force));
              ++rec_.contacts[i];
            }
          }
        }
        a.diss_n[i] += d_n;
        a.diss_t[i] += d_t;
        store(a.force[i], f);
        store(a.torque[i], t);
      },
      s_.parallel_min);
}

// Pass 2, per grain in a fixed order (parallel over grains): the pairs that
// name it as partner (-force and the torque the pair pass left for it), then
// its wall contacts.
template <class Law, bool Record, bool Rolling, bool PerPair, bool Sparse>
auto Engine::gather_body(const Law& law, double kick_h) {
  const double dt = s_.dt_s;
  const double* __restrict inv_mass = p_.inv_mass.data();
  const PairConstants* grain_wall_pc = wall_pc_.data();  // PerPair: each grain's own
  const PairConstants pc_class = law.wall;
  const Vec3* __restrict pos = p_.pos.data();
  Vec3* __restrict vel = p_.vel.data();  // written by the closing half kick
  Vec3* __restrict omega = p_.omega.data();
  const double* __restrict radius = p_.radius.data();
  const double* __restrict inv_inertia = p_.inv_inertia.data();
  Vec3* __restrict force = p_.force.data();
  Vec3* __restrict torque = p_.torque.data();
  double* __restrict diss_n = p_.diss_normal.data();
  double* __restrict diss_t = p_.diss_tangential.data();
  const std::uint32_t* __restrict rev_offset = lists_.rev_offset.data();
  const std::uint32_t* __restrict rev_entry = lists_.rev_entry.data();
  const Vec3* __restrict force_e = lists_.force.data();
  const Vec3* __restrict ptorque_e = lists_.partner_torque.data();
  const Touch* __restrict touching = lists_.touching.data();
  const std::uint32_t* __restrict wall_offset = lists_.wall_offset.data();
  const std::uint32_t* __restrict wall_facet = lists_.wall_facet.data();
  Vec3* __restrict wall_xi = lists_.wall_xi.data();
  Vec3* __restrict wall_roll = lists_.wall_roll.data();
  Vec3* __restrict wall_force = lists_.wall_force.data();
  Vec3* __restrict wall_point = lists_.wall_point.data();
  const bool moving_walls = !s_.walls.planes.empty();
  return [=, this](std::size_t i) {
    V3 f = v3(force[i]);
    V3 t = v3(torque[i]);
    for (std::uint32_t r = rev_offset[i]; r < rev_offset[i + 1]; ++r) {
      const std::uint32_t e = rev_entry[r];
      if constexpr (Sparse)
        if (touching[e] == Touch::no) continue;  // skipping its zeros changes no bit
      f -= v3(force_e[e]);                       // +0 and -0 when the entry does not touch: no change
      t += v3(ptorque_e[e]);
      if constexpr (Record) {
        if (touching[e] == Touch::no) continue;
        // The row grain a of e; the contact point lies at distance arm towards it
        // (delta/2 recomputed exactly as the pair pass did).
        const auto a = static_cast<std::size_t>(
            std::upper_bound(lists_.offset.begin(), lists_.offset.end(), e) - lists_.offset.begin() - 1);
        const Vec3 d = p_.pos[a] - p_.pos[i];
        const double h = 0.5 * (p_.radius[a] + p_.radius[i] - std::sqrt(d.squaredNorm()));
        const double arm = p_.radius[i] - h;
        add_contact_moment(rec_.moment[i], -lists_.force[e], arm * d.normalized());
        rec_.contact_force_N[i] += lists_.force[e].norm();
        ++rec_.contacts[i];
      }
    }
    const V3 xi_pos = v3(pos[i]), vi = v3(vel[i]), wi = v3(omega[i]);
    const double ri = radius[i];
    for (std::uint32_t e = wall_offset[i]; e < wall_offset[i + 1]; ++e) {
      const WallPoint3 w = s_.walls.nearest(wall_facet[e], pos[i]);
      if (!w.counted || w.distance_m >= ri) {
        wall_xi[e].setZero();
        if constexpr (Rolling) wall_roll[e].setZero();
        wall_force[e].setZero();
        continue;
      }
      const V3 nrm = (xi_pos - v3(w.point)) / w.distance_m;  // from the wall to the grain
      const double delta = ri - w.distance_m;
      const double arm = ri - 0.5 * delta;
      V3 v_rel = vi - arm * cross(wi, nrm);
      if (moving_walls) v_rel = v_rel - v3(s_.walls.velocity(wall_facet[e]));  // static facets: as before
      V3 xi = v3(wall_xi[e]);
      const PairConstants& pc = PerPair ? grain_wall_pc[i] : pc_class;
      const ContactForceT<double> cf = contact_force<Law>(pc, delta, nrm, v_rel, dt, xi);
      store(wall_xi[e], xi);
      f += cf.force;
      t -= arm * cross(nrm, cf.f_tangential);
      diss_n[i] += cf.d_normal;
      diss_t[i] += cf.d_tangential;
      if constexpr (Rolling) {
        if (pc.mu_roll > 0.0) {
          const RollTorque r = roll_torque(pc, delta, cf, wi, nrm, dt, inv_inertia[i], wall_roll[e]);
          t += r.torque;
          diss_t[i] += r.dissipated_J;
          if constexpr (Record) rec_.elastic_J[i] += r.elastic_J;
        }
      }
      store(wall_force[e], cf.force);
      wall_point[e] = w.point;
      if constexpr (Record) {
        add_contact_moment(rec_.moment[i], to_vec3(cf.force), w.point - p_.pos[i]);
        rec_.elastic_J[i] += cf.e_elastic;
        rec_.contact_force_N[i] += std::sqrt(squared_norm(cf.force));
        ++rec_.contacts[i];
      }
    }
    store(force[i], f);
    store(torque[i], t);
    if (kick_h > 0.0) {  // the step's closing half kick (velocity Verlet)
      store(vel[i], vi + kick_h * inv_mass[i] * f);
      store(omega[i], wi + kick_h * inv_inertia[i] * t);
    }
  };
}

template <class Law, bool Record, bool Rolling, bool PerPair, bool Sparse>
void Engine::gather(const Law& law, double kick_h) {
  const std::uint32_t* rev_offset = lists_.rev_offset.data();
  const std::uint32_t* wall_offset = lists_.wall_offset.data();
  for_each_grain_balanced(
      p_.size(), [&](std::size_t i) { return rev_offset[i] + wall_offset[i] + 2 * i; },
      gather_body<Law, Record, Rolling, PerPair, Sparse>(law, kick_h), s_.parallel_min);
}

// The common case (Hooke, no rolling resistance, not recording) in one pass
// over the grains: the pair pass of a block of rows, then the gather of its
// grains. Rows hold partners j > i, so when rows [0, i] are done every entry
// naming grain i has its force: the entries are gathered while they are
// still in cache instead of in a second sweep through memory. On a team,
// each thread takes a contiguous share of rows; a grain of its share that a
// row of an earlier share names waits for the barrier. Each grain's sums
// run in the same order as in pair pass + gather, so the same bits.
template <bool Sparse>
std::size_t Engine::hooke_fused(const HookeLaw& law, double kick_h) {
  constexpr std::size_t rows_per_block = kBlockRows;
  const std::size_t n = p_.size();
  const std::size_t blocks = (n + rows_per_block - 1) / rows_per_block;
  const PairArrays arrays = pair_arrays(law);
  const auto body = gather_body<HookeLaw, false, false, false, Sparse>(law, kick_h);
  const std::uint32_t* offset = lists_.offset.data();
  const std::uint32_t* rev_offset = lists_.rev_offset.data();
  const std::uint32_t* rev_entry = lists_.rev_entry.data();
  std::atomic<std::size_t> touching{0};  // an integer sum: the same in any order
  for_each_thread_range(
      blocks,
      [&](std::size_t b) {
        const std::size_t i = std::min(n, b * rows_per_block);
        return offset[i] + rev_offset[i] + 3 * i;
      },
      [&](std::size_t b0, std::size_t b1) {
        const std::size_t r0 = std::min(n, b0 * rows_per_block), r1 = std::min(n, b1 * rows_per_block);
        // Named by a row before this share (entries are numbered by row).
        const auto waits = [&](std::size_t i) {
          return rev_offset[i] < rev_offset[i + 1] && rev_entry[rev_offset[i]] < offset[r0];
        };
        std::size_t hits = 0;
        for (std::size_t i0 = r0; i0 < r1; i0 += rows_per_block) {
          const std::size_t i1 = std::min(r1, i0 + rows_per_block);
          hits += hooke_rows(arrays, i0, i1);
          for (std::size_t i = i0; i < i1; ++i)
            if (!waits(i)) body(i);
        }
#pragma omp barrier
        for (std::size_t i = r0; i < r1; ++i)
          if (waits(i)) body(i);
        touching.fetch_add(hits, std::memory_order_relaxed);
      },
      std::max<std::ptrdiff_t>(1, s_.parallel_min / static_cast<std::ptrdiff_t>(rows_per_block)));
  return touching.load();
}

}  // namespace silo::dem
