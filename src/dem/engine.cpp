#include "silo/dem/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace silo::dem {
namespace {

void add_moment(std::array<double, 6>& m, const Vec3& f, const Vec3& arm) {
  // -(f arm^T), symmetrised: compressive contacts give positive diagonals.
  m[0] -= f.x() * arm.x();
  m[1] -= f.y() * arm.y();
  m[2] -= f.z() * arm.z();
  m[3] -= 0.5 * (f.x() * arm.y() + f.y() * arm.x());
  m[4] -= 0.5 * (f.x() * arm.z() + f.z() * arm.x());
  m[5] -= 0.5 * (f.y() * arm.z() + f.z() * arm.y());
}

}  // namespace

Engine::Engine(EngineSetup setup, Particles grains) : s_(std::move(setup)), p_(std::move(grains)) {
  double r_max = s_.max_radius_m;
  for (double r : p_.radius) r_max = std::max(r_max, r);
  s_.max_radius_m = r_max;
  // Cells at least 2 r_max + skin wide, and not many more cells than grains
  // (a large, sparsely filled box would otherwise cost more than the grains).
  const Vec3 ext = s_.domain_max - s_.domain_min;
  const double max_cells = 4.0 * double(std::max(p_.size(), s_.grid_grains)) + 64.0;
  const double cell = std::max(2.0 * r_max + s_.skin_m, std::cbrt(ext.x() * ext.y() * ext.z() / max_cells));
  grid_ = make_grid(s_.domain_min, s_.domain_max, cell);
  for (std::size_t i = 0; i < p_.size(); ++i) inserted_J_ += mechanical_energy(i);
  update_neighbours();
  compute_forces(false);
}

double Engine::mechanical_energy(std::size_t i) const {
  return 0.5 * (p_.mass[i] * p_.vel[i].squaredNorm() + p_.omega[i].squaredNorm() / p_.inv_inertia[i]) -
         p_.mass[i] * s_.gravity.dot(p_.pos[i]);
}

void Engine::add_grain(const Vec3& x, const Vec3& v, double r, double rho) {
  if (r > s_.max_radius_m) throw std::logic_error("Engine::add_grain: radius above the grid's max_radius_m");
  p_.add(x, v, r, rho);
  p_.force.back() = p_.mass.back() * s_.gravity;
  inserted_J_ += mechanical_energy(p_.size() - 1);
  invalidate();
}

std::size_t Engine::remove_below(double z_m) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) k += p_.pos[i].z() < z_m ? 1 : 0;
  if (k == 0) return 0;
  std::vector<std::uint8_t> remove(p_.size(), 0);
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.pos[i].z() >= z_m) continue;
    remove[i] = 1;
    removed_J_ += mechanical_energy(i);
    removed_kg_ += p_.mass[i];
    removed_dissipation_J_[0] += p_.diss_normal[i];
    removed_dissipation_J_[1] += p_.diss_tangential[i];
    removed_dissipation_J_[2] += p_.diss_damping[i];
  }
  rebuild(p_, lists_, grid_, s_.walls, s_.skin_m, s_.parallel_min, remove);
  max_disp2_ = 0.0;
  for_each_array(rec_, [](auto& v) { v.clear(); });  // per slot: stale until the next recording step
  return k;
}

void Engine::open_outlet() {
  s_.walls.outlet_open = true;
  invalidate();  // the floor's distances changed
}

void Engine::step(bool record) {
  kick_drift();
  update_neighbours();
  compute_forces(record);
  kick();
  time_s_ += s_.dt_s;
  ++steps_;
}

void Engine::kick_drift() {
  const double h = 0.5 * s_.dt_s;
  const double dt = s_.dt_s;
  for_each_grain(
      p_.size(),
      [&](std::size_t i) {
        p_.vel[i] += h * p_.inv_mass[i] * p_.force[i];
        p_.omega[i] += h * p_.inv_inertia[i] * p_.torque[i];
        p_.pos[i] += dt * p_.vel[i];
      },
      s_.parallel_min);
  // Largest displacement since the last build (a max: exact in any order).
  const std::size_t n = lists_.pos_at_build.size() == p_.size() ? p_.size() : 0;
  const auto sn = static_cast<std::ptrdiff_t>(n);
  double m2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : m2) if (sn >= s_.parallel_min)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    const auto i = static_cast<std::size_t>(si);
    m2 = std::max(m2, (p_.pos[i] - lists_.pos_at_build[i]).squaredNorm());
  }
  max_disp2_ = n == p_.size() ? m2 : 0.0;
}

void Engine::update_neighbours() {
  const double half_skin = 0.5 * s_.skin_m;
  if (lists_.pos_at_build.size() == p_.size() && max_disp2_ <= half_skin * half_skin) return;
  rebuild(p_, lists_, grid_, s_.walls, s_.skin_m, s_.parallel_min);
  max_disp2_ = 0.0;
}

void Engine::compute_forces(bool record) {
  if (record) {
    const std::size_t n = p_.size();
    rec_.moment.assign(n, {0, 0, 0, 0, 0, 0});
    rec_.elastic_J.assign(n, 0.0);
    rec_.contact_force_N.assign(n, 0.0);
    rec_.contacts.assign(n, 0);
  }
  std::visit(
      [&](const auto& law) {
        if (record)
          forces<std::decay_t<decltype(law)>, true>(law);
        else
          forces<std::decay_t<decltype(law)>, false>(law);
      },
      s_.law);
}

template <class Law, bool Record>
void Engine::forces(const Law& law) {
  pair_pass<Law, Record>(law);
  gather<Law, Record>(law);
}

// Pass 1, per row grain i (parallel over rows; only i's own accumulators are
// written): gravity and global damping, then every pair of i's row once
// (partner j, n from j to i), the force on i summed in row order and stored in
// the entry for the partner's gather.
template <class Law, bool Record>
void Engine::pair_pass(const Law& law) {
  const double dt = s_.dt_s;
  const double c = s_.damping_1_s;
  for_each_grain(
      p_.size(),
      [&](std::size_t i) {
        const double inertia = 1.0 / p_.inv_inertia[i];
        // Gravity and global viscous damping (dissipates c m v^2 + c I w^2 per second).
        Vec3 f = p_.mass[i] * s_.gravity - c * p_.mass[i] * p_.vel[i];
        Vec3 t = -c * inertia * p_.omega[i];
        p_.diss_damping[i] +=
            c * (p_.mass[i] * p_.vel[i].squaredNorm() + inertia * p_.omega[i].squaredNorm()) * dt;
        // Local sums (the compiler cannot keep the arrays in registers across the
        // entry stores), written once after the row.
        double d_n = 0.0, d_t = 0.0;
        for (std::uint32_t e = lists_.offset[i]; e < lists_.offset[i + 1]; ++e) {
          const std::size_t j = lists_.partner[e];
          const Vec3 d = p_.pos[i] - p_.pos[j];
          const double rs = p_.radius[i] + p_.radius[j];
          const double r2 = d.squaredNorm();
          if (r2 >= rs * rs) {
            lists_.xi[e].setZero();  // the contact opened (or never closed)
            lists_.half_overlap[e] = -1.0;
            continue;
          }
          const double dist = std::sqrt(r2);
          const Vec3 nrm = d / dist;
          const double delta = rs - dist;
          const double arm_i = p_.radius[i] - 0.5 * delta;  // LIGGGHTS torque arm r - delta/2
          const double arm_j = p_.radius[j] - 0.5 * delta;
          const Vec3 v_rel = p_.vel[i] - p_.vel[j] - (arm_i * p_.omega[i] + arm_j * p_.omega[j]).cross(nrm);
          const ContactForce cf = contact_force<Law>(law.grain, delta, nrm, v_rel, dt, lists_.xi[e]);
          const Vec3 nxt = nrm.cross(cf.f_tangential);
          lists_.force[e] = cf.force;
          lists_.partner_torque[e] = -(arm_j * nxt);
          lists_.half_overlap[e] = 0.5 * delta;
          f += cf.force;
          t -= arm_i * nxt;
          d_n += cf.d_normal;
          d_t += cf.d_tangential;
          if (law.grain.mu_roll > 0.0) {
            const Vec3 w = p_.omega[i] - p_.omega[j];
            const Vec3 t_r = rolling_torque(law.grain.mu_roll, cf.f_normal, law.grain.r_eff_m, w, nrm, dt,
                                            p_.inv_inertia[i] + p_.inv_inertia[j]);
            t += t_r;
            lists_.partner_torque[e] -= t_r;
            d_t -= t_r.dot(w) * dt;
          }
          if constexpr (Record) {
            add_moment(rec_.moment[i], cf.force, -arm_i * nrm);
            rec_.elastic_J[i] += cf.e_elastic;
            rec_.contact_force_N[i] += cf.force.norm();
            ++rec_.contacts[i];
          }
        }
        p_.diss_normal[i] += d_n;
        p_.diss_tangential[i] += d_t;
        p_.force[i] = f;
        p_.torque[i] = t;
      },
      s_.parallel_min);
}

// Pass 2, per grain in a fixed order (parallel over grains): the pairs that
// name it as partner (-force and the torque the pair pass left for it), then
// its wall contacts.
template <class Law, bool Record>
void Engine::gather(const Law& law) {
  const double dt = s_.dt_s;
  for_each_grain(
      p_.size(),
      [&](std::size_t i) {
        Vec3 f = p_.force[i];
        Vec3 t = p_.torque[i];
        for (std::uint32_t r = lists_.rev_offset[i]; r < lists_.rev_offset[i + 1]; ++r) {
          const std::uint32_t e = lists_.rev_entry[r];
          const double h = lists_.half_overlap[e];
          if (h < 0.0) continue;
          const double arm = p_.radius[i] - h;
          f -= lists_.force[e];
          t += lists_.partner_torque[e];
          if constexpr (Record) {
            // The row grain of e; the contact point lies at distance arm towards it.
            const auto a = static_cast<std::size_t>(
                std::upper_bound(lists_.offset.begin(), lists_.offset.end(), e) - lists_.offset.begin() - 1);
            add_moment(rec_.moment[i], -lists_.force[e], arm * (p_.pos[a] - p_.pos[i]).normalized());
            rec_.contact_force_N[i] += lists_.force[e].norm();
            ++rec_.contacts[i];
          }
        }
        for (std::uint32_t e = lists_.wall_offset[i]; e < lists_.wall_offset[i + 1]; ++e) {
          const WallPoint3 w = s_.walls.nearest(lists_.wall_facet[e], p_.pos[i]);
          if (!w.counted || w.distance_m >= p_.radius[i]) {
            lists_.wall_xi[e].setZero();
            lists_.wall_force[e].setZero();
            continue;
          }
          const Vec3 nrm = (p_.pos[i] - w.point) / w.distance_m;  // from the wall to the grain
          const double delta = p_.radius[i] - w.distance_m;
          const double arm = p_.radius[i] - 0.5 * delta;
          const Vec3 v_rel = p_.vel[i] - arm * p_.omega[i].cross(nrm);
          const ContactForce cf = contact_force<Law>(law.wall, delta, nrm, v_rel, dt, lists_.wall_xi[e]);
          f += cf.force;
          t -= arm * nrm.cross(cf.f_tangential);
          p_.diss_normal[i] += cf.d_normal;
          p_.diss_tangential[i] += cf.d_tangential;
          if (law.wall.mu_roll > 0.0) {
            const Vec3 t_r = rolling_torque(law.wall.mu_roll, cf.f_normal, law.wall.r_eff_m, p_.omega[i], nrm,
                                            dt, p_.inv_inertia[i]);
            t += t_r;
            p_.diss_tangential[i] -= t_r.dot(p_.omega[i]) * dt;
          }
          lists_.wall_force[e] = cf.force;
          lists_.wall_point[e] = w.point;
          if constexpr (Record) {
            add_moment(rec_.moment[i], cf.force, w.point - p_.pos[i]);
            rec_.elastic_J[i] += cf.e_elastic;
            rec_.contact_force_N[i] += cf.force.norm();
            ++rec_.contacts[i];
          }
        }
        p_.force[i] = f;
        p_.torque[i] = t;
      },
      s_.parallel_min);
}

void Engine::kick() {
  const double h = 0.5 * s_.dt_s;
  for_each_grain(
      p_.size(),
      [&](std::size_t i) {
        p_.vel[i] += h * p_.inv_mass[i] * p_.force[i];
        p_.omega[i] += h * p_.inv_inertia[i] * p_.torque[i];
      },
      s_.parallel_min);
}

Energies Engine::energies() const {
  Energies e;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double inertia = 1.0 / p_.inv_inertia[i];
    e.kinetic_J += 0.5 * (p_.mass[i] * p_.vel[i].squaredNorm() + inertia * p_.omega[i].squaredNorm());
    e.potential_J -= p_.mass[i] * s_.gravity.dot(p_.pos[i]);
    e.dissipated_normal_J += p_.diss_normal[i];
    e.dissipated_tangential_J += p_.diss_tangential[i];
    e.dissipated_damping_J += p_.diss_damping[i];
    if (i < rec_.elastic_J.size()) e.elastic_J += rec_.elastic_J[i];
  }
  e.inserted_J = inserted_J_;
  e.removed_J = removed_J_;
  e.dissipated_normal_J += removed_dissipation_J_[0];
  e.dissipated_tangential_J += removed_dissipation_J_[1];
  e.dissipated_damping_J += removed_dissipation_J_[2];
  return e;
}

double Engine::unbalanced_force_ratio() const {
  double net = 0.0, contact = 0.0;
  std::uint64_t nc = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    net += p_.force[i].norm();
    if (i < rec_.contacts.size()) {
      contact += rec_.contact_force_N[i];
      nc += rec_.contacts[i];
    }
  }
  if (nc == 0 || contact <= 0.0) return std::numeric_limits<double>::infinity();
  return (net / double(p_.size())) / (contact / double(nc));
}

}  // namespace silo::dem
