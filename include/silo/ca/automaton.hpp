#pragma once
// The layer-by-layer force-transmission automaton (DESIGN §4).
//
// A sweep goes from the top layer down. Each material site's load F (its
// weight m g plus what the grains above put on it) is split by the rule into
// contact forces on its supports in the layer below; forces on material
// sites are added to their loads, forces on wall grains (or the smooth wall)
// are recorded as wall load and not passed on; below the last layer a layer
// of fixed floor grains takes the rest. Only two layers of loads are in
// memory ("after transmission of forces to the next layer, the upper layer is
// forgotten").

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "silo/ca/lattice.hpp"
#include "silo/ca/split_rules.hpp"

namespace silo::ca {

enum class Surface { flat, heap };

struct CaParams {
  Rule rule{};  // normal
  Surface surface = Surface::flat;
  int layers = 0;                  // number of grain layers (> 0)
  double grain_weight_N = 0.0;     // m g of one grain (0: weightless, for tests)
  Vec2 heap_apex{0, 0};            // plan position of the heap's apex (surface = heap)
  double repose_angle_deg = 30.0;  // heap slope
  int random_max_tries = 16;       // draws of the `random` rule before it falls back
  // ca.lateral_ratio lambda: the in-layer contacts' horizontal stress over
  // the vertical (automaton.cpp, Sweep::lateral); 0 leaves them out, as
  // the seed's automaton does. Needs LatticeOptions::in_layer_contacts.
  double lateral_ratio = 0.0;
  // ca.lateral_depth (x A/U) and ca.lateral_ratio_surface: lambda runs
  // linearly from lateral_ratio_surface at the surface to lateral_ratio at
  // this depth (m), and is lateral_ratio below it. A rain's impact compacts
  // the top of a bed, which then pushes out harder than the bed below
  // (docs/calibration.md). 0: lateral_ratio at every depth.
  double lateral_depth_m = 0.0;
  double lateral_ratio_surface = 0.0;
  // lambda of layer k, whose contact plane is at (k + 1) h, taken mid-layer
  double lateral_at(double z_m) const {
    if (!(lateral_depth_m > 0.0) || z_m >= lateral_depth_m) return lateral_ratio;
    return lateral_ratio_surface + (lateral_ratio - lateral_ratio_surface) * (z_m / lateral_depth_m);
  }
  bool any_lateral() const {
    return lateral_ratio > 0.0 || (lateral_depth_m > 0.0 && lateral_ratio_surface > 0.0);
  }
  // ca.wall_mobilisation (x A/U): the smooth wall's friction limit grows
  // linearly from 0 at the surface to tan(phi_w) at this depth (m), as the
  // settlement that mobilises it grows with the load above; 0: the full
  // limit at every depth (automaton.cpp, Sweep::sweep_boundary).
  double wall_mobilisation_m = 0.0;
  // ca.wall_mobilisation_surface: the fraction of that limit mobilised at
  // the surface, in [-1, 1], from which it grows linearly to 1 at
  // wall_mobilisation_m. Below 0 the wall's friction is reversed: it holds
  // the top of the bed down, as after a fill whose impact compressed the
  // bed and which then sprang back up along the wall. 0: from nothing.
  double wall_mobilisation_surface = 0.0;
};

struct CaLayerResult {
  double z_m = 0.0;              // depth of the contact plane below the layer, m
  double vertical_load_N = 0.0;  // sum of -F_z over the layer's sites (its weight included)
  double wall_normal_N = 0.0;    // sum over wall contacts of f_h . n_wall (outward)
  double wall_vertical_N = 0.0;  // sum over wall contacts of -f_z
  double weight_N = 0.0;         // weight of the layer's grains
  std::int64_t sites = 0;        // grains present in the layer
  // The in-layer contacts' push on the walls per unit lambda (Sweep::lateral),
  // part of wall_normal_N times lambda; 0 on a lattice without them.
  double lateral_unit_N = 0.0;
};

struct FloorLoad {
  Vec2 position;
  Vec3 force_N;  // force the bottom layer exerts on this floor grain (F_z < 0 down)
};

struct CaCounters {
  std::int64_t site_updates = 0;
  std::int64_t friction_fallbacks = 0;  // `normal` loads that needed friction
  std::int64_t random_fallbacks = 0;    // `random` draws exhausted -> `friction`
  std::int64_t lateral_friction = 0;    // no vertical-plane split: full Coulomb cones used (split_cones)
  std::int64_t wall_reversed = 0;       // smooth-wall grain held down by the wall (|T| <= mu_w N still holds)
  std::int64_t ring_supports = 0;       // grain settled onto its ring of base grains (Lattice::ring_of)
  std::int64_t relaxed = 0;             // no split within the friction limits: limits scaled (split_relaxed)
  double max_relax_factor = 0.0;        // the largest scale used
  std::int64_t infeasible = 0;          // not even relaxed: frictionless split with tension used
  // Layers whose vertical load left [0, 2 x the weight above]: self-stress
  // that steep contacts amplified (automaton.cpp, Sweep::finish): no result.
  std::int64_t unphysical_layers = 0;
};

struct CaResult {
  std::vector<CaLayerResult> layers;
  std::vector<FloorLoad> floor;
  CaCounters counters;
  double weight_N = 0.0;
  double wall_vertical_N = 0.0;
  double floor_N = 0.0;
  double surface_offset_m = 0.0;  // depth of the equivalent flat surface below the top layer (heap)
  // (weight - wall vertical - floor) / weight
  double balance_residual() const;
};

// One layer's loads (the force each cell receives from above, N), stored as
// three arrays: x of every cell, then y, then z, `stride` apart (so that the
// sweeps' loops over consecutive cells vectorise).
struct LayerLoads {
  const double* data = nullptr;
  std::ptrdiff_t stride = 0;
  Vec3 operator()(std::int32_t cell) const {
    return Vec3(data[cell], data[stride + cell], data[2 * stride + cell]);
  }
};

// Called once per layer after its loads are complete and before they are
// split: (layer index, phase, loads). For tests and diagnostics; costs
// nothing when empty.
using LayerObserver = std::function<void(int layer, const Phase& phase, const LayerLoads& loads)>;

// How the `normal` sweep writes the next layer: `automatic` streams it
// through a window (LayerWindow) when the two layers exceed 4 MiB, so do
// not fit in cache; `direct` and `streamed` force one way (the results are
// the same bits; tests compare them).
enum class NextLayer { automatic, direct, streamed };

struct CaRunOptions {
  std::uint64_t seed = 0;
  bool keep_floor = true;
  NextLayer next_layer = NextLayer::automatic;
  LayerObserver observer;
  // Extra loads on top-layer cells (phase 0): point loads for the ray test.
  std::vector<std::pair<std::int32_t, Vec3>> top_loads;
};

// One run. Thread-safe for distinct calls (the lattice is read-only).
CaResult run_ca(const Lattice& lattice, const CaParams& params, const CaRunOptions& options);

}  // namespace silo::ca
