#include "silo/dem/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "v3.hpp"

namespace silo::dem {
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
  for (std::size_t i = 0; i < p_.size(); ++i) p_.work[i] = -work_end_term(i);
}

// The trapezoid work's end terms (engine.hpp) that the kicks' dt F_n . v_n
// leave out: dt/2 G . (v - dt/2 F/m) (and the rotation's), with G = F - m g
// the force but gravity and v - dt/2 F/m the half-step velocity beside the
// state. Booked negative when a grain's first force stage is done, added by
// energies() for the step just finished.
double Engine::work_end_term(std::size_t i) const {
  const double h = 0.5 * s_.dt_s;
  const Vec3 g_force = p_.force[i] - p_.mass[i] * s_.gravity;
  const Vec3 v_half = p_.vel[i] - h * p_.inv_mass[i] * p_.force[i];
  const Vec3 w_half = p_.omega[i] - h * p_.inv_inertia[i] * p_.torque[i];
  return h * (g_force.dot(v_half) + p_.torque[i].dot(w_half));
}

double Engine::mechanical_energy(std::size_t i) const {
  return 0.5 * (p_.mass[i] * p_.vel[i].squaredNorm() + p_.omega[i].squaredNorm() / p_.inv_inertia[i]) -
         p_.mass[i] * s_.gravity.dot(p_.pos[i]);
}

void Engine::add_grain(const Vec3& x, const Vec3& v, double r, double rho) {
  if (r > s_.max_radius_m) throw std::logic_error("Engine::add_grain: radius above the grid's max_radius_m");
  p_.add(x, v, r, rho);
  p_.force.back() = p_.mass.back() * s_.gravity;
  p_.work.back() = -work_end_term(p_.size() - 1);  // 0: gravity alone acts on it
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
    removed_dissipation_J_[3] += p_.work[i] + work_end_term(i);
  }
  rebuild(p_, lists_, grid_, s_.walls, s_.skin_m, s_.parallel_min, remove);
  make_pair_constants();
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
  for (PlaneWall& w : s_.walls.planes) w.offset_m += w.speed_m_s * s_.dt_s;
  update_neighbours();
  compute_forces(record, 0.5 * s_.dt_s);  // with the closing half kick
  time_s_ += s_.dt_s;
  ++steps_;
}

// Both half kicks and the drift on raw arrays (the vectors' data pointers
// would be reloaded after every store), the largest displacement since the
// last build tracked in the same pass (a max: exact in any order).
void Engine::kick_drift() {
  const double h = 0.5 * s_.dt_s;
  const double dt = s_.dt_s;
  const auto sn = static_cast<std::ptrdiff_t>(p_.size());
  const bool track = lists_.pos_at_build.size() == p_.size();
  Vec3* __restrict pos = p_.pos.data();
  Vec3* __restrict vel = p_.vel.data();
  Vec3* __restrict omega = p_.omega.data();
  const Vec3* __restrict force = p_.force.data();
  const Vec3* __restrict torque = p_.torque.data();
  const double* __restrict inv_mass = p_.inv_mass.data();
  const double* __restrict inv_inertia = p_.inv_inertia.data();
  const double* __restrict mass = p_.mass.data();
  double* __restrict work = p_.work.data();
  const V3 g = v3(s_.gravity);
  const Vec3* __restrict built = lists_.pos_at_build.data();
  double m2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : m2) if (sn >= s_.parallel_min)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    const auto i = static_cast<std::size_t>(si);
    const V3 f = v3(force[i]), t = v3(torque[i]), v_n = v3(vel[i]), w_n = v3(omega[i]);
    // The trapezoid work (engine.hpp) regrouped by force: F_n meets the half
    // steps before and after it, whose mean is the full-step v_n.
    work[i] += dt * (dot(f - mass[i] * g, v_n) + dot(t, w_n));
    const V3 v = v_n + h * inv_mass[i] * f;
    store(vel[i], v);
    store(omega[i], w_n + h * inv_inertia[i] * t);
    const V3 x = v3(pos[i]) + dt * v;
    store(pos[i], x);
    if (track) m2 = std::max(m2, squared_norm(x - v3(built[i])));
  }
  max_disp2_ = track ? m2 : 0.0;
}

void Engine::update_neighbours() {
  const double half_skin = 0.5 * s_.skin_m;
  // A grain and a plane may each close half the skin of their gap.
  bool planes_moved = plane_offset_at_build_.size() != s_.walls.planes.size();
  for (std::size_t k = 0; k < s_.walls.planes.size() && !planes_moved; ++k)
    planes_moved = std::abs(s_.walls.planes[k].offset_m - plane_offset_at_build_[k]) > half_skin;
  if (lists_.pos_at_build.size() == p_.size() && max_disp2_ <= half_skin * half_skin && !planes_moved) return;
  rebuild(p_, lists_, grid_, s_.walls, s_.skin_m, s_.parallel_min);
  make_pair_constants();
  max_disp2_ = 0.0;
  plane_offset_at_build_.clear();
  for (const PlaneWall& w : s_.walls.planes) plane_offset_at_build_.push_back(w.offset_m);
}

void Engine::set_friction(double mu_grain, double mu_wall) {
  std::visit(
      [&](auto& law) {
        law.grain.mu = mu_grain;
        law.wall.mu = mu_wall;
      },
      s_.law);
  make_pair_constants();
}

std::vector<Vec3> Engine::facet_forces() const {
  std::vector<Vec3> f(s_.walls.facet_count(), Vec3::Zero());
  for (std::size_t e = 0; e < lists_.wall_facet.size(); ++e) f[lists_.wall_facet[e]] += lists_.wall_force[e];
  return f;
}

void Engine::make_pair_constants() {
  if (!s_.per_pair_constants) return;
  entry_pc_.resize(lists_.partner.size());
  wall_pc_.resize(p_.size());
  std::visit(
      [&](const auto& law) {
        for_each_grain(
            p_.size(),
            [&](std::size_t i) {
              const double r = p_.radius[i], m = p_.mass[i];
              wall_pc_[i] = pair_with_wall(law, r, m);
              for (std::uint32_t e = lists_.offset[i]; e < lists_.offset[i + 1]; ++e) {
                const std::size_t j = lists_.partner[e];
                entry_pc_[e] = pair_of_grains(law, r, m, p_.radius[j], p_.mass[j]);
              }
            },
            s_.parallel_min);
      },
      s_.law);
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
    e.work_J += p_.work[i] + work_end_term(i);
    if (i < rec_.elastic_J.size()) e.elastic_J += rec_.elastic_J[i];
  }
  e.inserted_J = inserted_J_;
  e.removed_J = removed_J_;
  e.dissipated_normal_J += removed_dissipation_J_[0];
  e.dissipated_tangential_J += removed_dissipation_J_[1];
  e.dissipated_damping_J += removed_dissipation_J_[2];
  e.work_J += removed_dissipation_J_[3];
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
