#pragma once
// Rain and point insertion (DESIGN §6, issue 5): grains enter from the top at
// a given rate, at random non-overlapping places, from one seeded RNG.
//
// Region in plan: `rain` the whole section, `point` a disc of diameter D_in
// around (fill_x, fill_y), both less a band of one radius along the walls.
// Grains are inserted in batches every k steps into a slab of centre heights
// [z_top - h, z_top], at rest or with a downward speed v0; k is the smallest
// number of steps for which
//   h = v0 T + g T^2 / 2 >= d           (T = k dt: a batch falls clear of the
//                                         slab before the next one comes)
//   R T v_grain <= phi_slab A_region h   (the batch fits at phi_slab = 0.15)
// so the slab is the stream's own extent over one period. A set-up whose
// slab would reach below z = 2 d is refused (the rate is too high for the
// region). The batch holds the grains due by then, round(R t) - inserted;
// each is drawn up to 200 times (uniform in the region and the slab) until it
// overlaps neither a grain already there nor one of its batch; one that does
// not fit stays due for the next batch (counted in `deferred`). No grain is
// ever placed overlapping another, so no grain starts with an overlap force.

#include <array>
#include <cstdint>

#include "silo/common/bytes.hpp"
#include "silo/common/rng.hpp"
#include "silo/dem/engine.hpp"
#include "silo/dem/params.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::dem {

// What changes while grains are inserted (part of FillState, checkpointed).
struct InsertState {
  std::array<std::uint64_t, 4> rng{};  // Rng::state()
  std::uint64_t inserted = 0;
  std::uint64_t deferred = 0;  // grains that did not fit into their batch and waited for the next
  double last_insert_s = 0.0;  // time of the batch that completed the insertion (or the last batch)

  void save(ByteWriter& out) const;
  void load(ByteReader& in);
};

class Inserter {
 public:
  // Throws InputError naming the dem.* key for a fill point outside the
  // section, an insert height out of range or a rate the region cannot take.
  Inserter(const geometry::SiloSection& section, double height_m, double d_m, double rho_kg_m3, double dt_s,
           const DemParams& p);

  InsertState start(std::uint64_t seed) const;
  bool done(const InsertState& s) const { return s.inserted >= total_; }
  // Call before every step: on batch steps inserts the grains due.
  void before_step(Engine& e, InsertState& s) const;

  double rate_grains_s() const { return rate_; }
  std::uint64_t batch_steps() const { return batch_steps_; }
  double slab_m() const { return slab_m_; }
  // The pressure with which the stream lands on a surface at height
  // surface_z_m: the mass flux over the insertion region times the speed of
  // a grain falling from the slab's middle. Beside the bed's own gamma A/U
  // it says whether the fill was quasi-static (docs/dem.md).
  double impact_pressure_Pa(double surface_z_m) const;
  Vec2 centre() const { return centre_; }
  bool point() const { return point_; }

 private:
  bool allowed(const Vec2& xy) const;  // inside the region, a radius off the walls
  Vec2 draw_plan(Rng& rng) const;

  geometry::SiloSection section_;
  bool point_ = false;
  RadiusDistribution sizes_;
  Vec2 centre_{0, 0};
  double inlet_r_m_ = 0.0;
  double r_m_ = 0.0, rho_ = 0.0;           // the largest radius (clearances), the density
  double rate_ = 0.0;                      // grains/s
  double area_m2_ = 0.0, grain_kg_ = 0.0;  // insertion region's area, one grain's mass
  std::uint64_t total_ = 0;
  double z_top_m_ = 0.0, slab_m_ = 0.0, v0_ = 0.0;
  std::uint64_t batch_steps_ = 1;
};

}  // namespace silo::dem
