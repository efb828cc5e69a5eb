#pragma once
// The DEM engine: grains, walls, a contact law and the velocity-Verlet step.
//
// One step (STYLE §1), with v_half the mid-step velocity:
//   kick_drift   v += dt/2 F/m, omega += dt/2 T/I, x += dt v   (track max displacement)
//   neighbours   rebuild the lists when a grain moved more than skin/2
//   forces       gravity, grain-grain and grain-wall contacts, global damping
//   kick         v += dt/2 F/m, omega += dt/2 T/I   (in the force stage's
//                gather, per grain once its force is final: one pass less)
// (LIGGGHTS nve/sphere; the contact forces see the mid-step velocities.)
// Spheres rotate freely (I = 2/5 m r^2, torque-free rotation of a sphere
// needs no orientation). The force stage has two passes: every pair is
// evaluated once into its half-list entry (parallel over rows), then every
// grain gathers its entries and walls in a fixed order (parallel over
// grains). So F_ij = -F_ji bit for bit, and the result does not depend on the
// thread count (no atomics, no per-thread buffers, no reduction order).

#include <array>
#include <cstdint>
#include <vector>

#include "silo/common/bytes.hpp"
#include "silo/common/vec.hpp"
#include "silo/dem/contact_law.hpp"
#include "silo/dem/neighbours.hpp"
#include "silo/dem/particles.hpp"
#include "silo/dem/walls.hpp"

namespace silo::dem {

struct PairArrays;  // src/dem/pair_arrays.hpp

struct EngineSetup {
  ContactLaw law = HookeLaw{};
  Walls walls;                            // no sides and floor = false: free space
  Vec3 gravity{0.0, 0.0, -gravity_m_s2};  // m/s^2
  double dt_s = 1e-5;
  double skin_m = 0.003;     // Verlet skin
  double damping_1_s = 0.0;  // global viscous damping c: F -= c m v, T -= c I omega
  Vec3 domain_min{0, 0, 0};  // box of the cell grid, m
  Vec3 domain_max{1, 1, 1};
  // The grid is sized once, for grains up to this radius (0: the largest
  // grain given to the engine) and about this many grains (0: as many as
  // given); grains inserted later must not be larger.
  double max_radius_m = 0.0;
  std::size_t grid_grains = 0;
  std::ptrdiff_t parallel_min = kParallelMin;  // loops over fewer grains run serially (tests lower it)
  // Polydisperse grains: every contact's constants from its own r* and m*
  // (pair_of_grains, pair_with_wall), not the law's two pair classes.
  bool per_pair_constants = false;
  // Tests: the scalar pair pass at every step, to check the 2-lane Hooke
  // pass (hooke_pairs.cpp) against it bit for bit.
  bool scalar_pairs = false;
};

// What a recording step leaves per grain (compressive stress positive):
//   s_p = -sum_c f_c (x_c - x_p)^T, symmetrised, N m  (xx, yy, zz, xy, xz, yz)
// so that sigma = (1/V) sum_p (s_p + m_p v_p v_p^T) over the grains in V.
struct GrainRecord {
  std::vector<std::array<double, 6>> moment;
  std::vector<double> elastic_J;        // spring energy of contacts booked on this grain
  std::vector<double> contact_force_N;  // sum of |f_c| over the grain's contacts
  std::vector<std::uint32_t> contacts;  // number of touching contacts
};

// Adds -(f arm^T), symmetrised, to a grain's moment: f the force on the
// grain at the contact, arm the contact point less the grain's centre.
// Compressive contacts give positive diagonals.
inline void add_contact_moment(std::array<double, 6>& m, const Vec3& f, const Vec3& arm) {
  m[0] -= f.x() * arm.x();
  m[1] -= f.y() * arm.y();
  m[2] -= f.z() * arm.z();
  m[3] -= 0.5 * (f.x() * arm.y() + f.y() * arm.x());
  m[4] -= 0.5 * (f.x() * arm.z() + f.z() * arm.x());
  m[5] -= 0.5 * (f.y() * arm.z() + f.z() * arm.y());
}

template <class R, class F>
requires std::same_as<std::remove_const_t<R>, GrainRecord>
void for_each_array(R& r, F&& f) { f(r.moment), f(r.elastic_J), f(r.contact_force_N), f(r.contacts); }

// The energy ledger. Velocity Verlet changes a grain's kinetic energy over a
// step by exactly the trapezoid work (F_n + F_n+1)/2 . dx of its forces, up to
// dt^2/8 (|F_n+1|^2 - |F_n|^2)/m, a term that telescopes over the run. So the
// work of every force but gravity, booked that way per grain (`work_J`),
// gives the total dissipation -work_J - elastic_J to second order in dt.
// Regrouped by force, the sum is dt (F_n - m g) . v_n per step at the
// full-step velocity (one product per grain in the first kick) and two end
// terms (Engine::work_end_term). The per-channel split (each contact's dashpot and sliding at the mid-step
// velocity) is first order, and the channels' sum differs from the total by
// O(dt) (`channels_error_J`).
struct Energies {
  double kinetic_J = 0.0;    // translational + rotational
  double potential_J = 0.0;  // -m g . x (z = 0 at the floor)
  double elastic_J = 0.0;    // contact springs (at the last recording step)
  double dissipated_normal_J = 0.0;
  double dissipated_tangential_J = 0.0;
  double dissipated_damping_J = 0.0;
  double work_J = 0.0;  // of every force but gravity, removed grains included
  // Kinetic + potential energy the grains brought with them when they were
  // created (at t = 0, or when rain inserted them): what the rest must add up to.
  double inserted_J = 0.0;
  // Kinetic + potential energy of the grains removed (discharged) when they left.
  double removed_J = 0.0;
  double dissipated_J() const { return -work_J - elastic_J; }
  double channels_error_J() const {
    return dissipated_normal_J + dissipated_tangential_J + dissipated_damping_J - dissipated_J();
  }
  double total() const { return kinetic_J + potential_J + elastic_J + dissipated_J(); }
  double balance_error_J() const { return total() + removed_J - inserted_J; }
};

class Engine {
 public:
  Engine(EngineSetup setup, Particles grains);

  // One velocity-Verlet step; with `record` the force stage also fills record().
  void step(bool record = false);

  // Appends a solid sphere between steps (rain insertion): its id is size(),
  // the lists are rebuilt at the next step (keeping the others' history), and
  // its first half kick sees gravity (it has no contacts yet). r must not
  // exceed the grid's max_radius_m (logic_error).
  void add_grain(const Vec3& x, const Vec3& v, double r, double rho);
  // Removes the grains with centre below z_m between steps (discharge): the
  // lists are rebuilt at once, the others keep their history, ids are
  // renumbered densely in their old order; the energy and the dissipation
  // they carried are booked (Energies::removed_J). Returns how many left.
  std::size_t remove_below(double z_m);
  // Opens the floor outlet (Walls::outlet) for the rest of the run.
  void open_outlet();
  // A plane wall's speed along its inward normal from the next step on
  // (Walls::planes, index k); the engine moves it by speed dt each step.
  void set_plane_speed(std::size_t k, double speed_m_s) { s_.walls.planes.at(k).speed_m_s = speed_m_s; }
  // Coulomb coefficients of grain-grain and grain-wall contacts from the
  // next step on (element tests compress a sample at one friction and test
  // it at another); an open contact's spring is capped at the new limit.
  void set_friction(double mu_grain, double mu_wall);
  // The force of every facet on the grains, summed over its contacts at the
  // last force stage (in slot order), N; index as Walls' facets.
  std::vector<Vec3> facet_forces() const;
  double removed_kg() const { return removed_kg_; }

  // Everything the next steps read, bit for bit: grains, lists and their
  // tangential history, records, grid, time, step and energy accumulators.
  // load_state on an engine built from the same setup continues exactly as
  // the saved one would have (checkpoints). Throws InputError on bad data.
  void save_state(ByteWriter& out) const;
  void load_state(ByteReader& in);

  const Particles& grains() const { return p_; }
  Particles& grains() { return p_; }  // tests set up states; call invalidate() after moving grains
  void invalidate() { lists_.pos_at_build.clear(); }
  const NeighbourLists& lists() const { return lists_; }
  const GrainRecord& record() const { return rec_; }
  const EngineSetup& setup() const { return s_; }
  double time_s() const { return time_s_; }
  std::uint64_t steps() const { return steps_; }

  // Sums in slot order (deterministic); elastic energy from the last recording step.
  Energies energies() const;
  // YADE's unbalanced force: mean |F_net| over grains / mean |f_c| over contacts
  // (from the last recording step; +inf without contacts).
  double unbalanced_force_ratio() const;
  // Bytes held by the grain arrays, the lists and the records (capacities).
  std::size_t memory_bytes() const;

 private:
  void kick_drift();
  void update_neighbours();
  // kick_h > 0: the step's closing half kick (v += kick_h F/m) is done in the
  // gather, grain by grain, as soon as its force is final (one pass over the
  // grains less; the operations of a separate kick pass, so the same bits).
  void compute_forces(bool record, double kick_h = 0.0);
  // The force stage (forces.cpp); Rolling: rolling resistance on (either
  // class); PerPair: EngineSetup::per_pair_constants.
  template <class Law, bool Record, bool Rolling, bool PerPair>
  void forces(const Law& law, double kick_h);
  template <class Law>
  PairArrays pair_arrays(const Law& law);
  template <class Law, bool Record, bool Rolling, bool PerPair>
  void pair_pass(const Law& law);
  // Sparse: skip the entries that do not touch by a test (few contacts).
  template <class Law, bool Record, bool Rolling, bool PerPair, bool Sparse = false>
  void gather(const Law& law, double kick_h);
  template <class Law, bool Record, bool Rolling, bool PerPair, bool Sparse>
  auto gather_body(const Law& law, double kick_h);  // the gather of one grain (forces.cpp)
  template <bool Sparse>
  std::size_t hooke_fused(const HookeLaw& law, double kick_h);
  double mechanical_energy(std::size_t i) const;  // kinetic + potential of grain i, J
  double work_end_term(std::size_t i) const;      // engine.cpp
  // Polydisperse: the constants of every list entry and of every grain with
  // a wall, from their r* and m* (pair_of_grains, pair_with_wall), made at
  // each rebuild, so the force stage does not evaluate the law's powers.
  void make_pair_constants();

  EngineSetup s_;
  Particles p_;
  CellGrid grid_;
  NeighbourLists lists_;
  std::vector<PairConstants> entry_pc_, wall_pc_;  // make_pair_constants; empty for one size
  std::size_t last_touching_ = 0;  // touching pairs at the last fused force stage (picks its gather)
  GrainRecord rec_;
  double max_disp2_ = 0.0;                     // m^2, since the last build
  std::vector<double> plane_offset_at_build_;  // Walls::planes' offsets at the last build
  double time_s_ = 0.0;
  std::uint64_t steps_ = 0;
  double inserted_J_ = 0.0;  // see Energies::inserted_J
  double removed_J_ = 0.0;   // see Energies::removed_J
  double removed_kg_ = 0.0;
  // Of the removed grains: dissipated normal, tangential, damping; work.
  std::array<double, 4> removed_dissipation_J_{0, 0, 0, 0};
};

}  // namespace silo::dem
