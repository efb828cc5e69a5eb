#pragma once
// The filling scenario (DESIGN §6, issue 5): grains created on a simple-cubic
// lattice in the upper silo, as in Goda & Ebert (2005) and the LIGGGHTS deck
// shared/peers/liggghts/in.silo_fill, fall, settle, and are measured.
//
// Lattice: spacing a = lattice_spacing d, sites (x_min + (i+1/2) a,
// y_min + (j+1/2) a, (k+1/2) a) over the section's bounding box, kept where the
// grain lies wholly inside the section; layers are filled from the highest
// one that fits under the wall top downward, each layer in (j, i) order,
// until `grains` are placed. Initial spin 0; velocity component c (0, 1, 2 for
// x, y, z) = v0 (2 (h - floor h) - 1) with
//   h = sin(12.9898 i + 78.233 j + 37.719 k + c) * 43758.5453   (the deck's hash).
// Stop rule: after settle_time, at every output step, the run stops as
// "settled" when the unbalanced-force ratio < settle_unbalanced and
// E_kin < settle_kinetic N m g d, or as "time_limit" at max_time; then it
// runs average_time more, sampling the bands every sample_every steps.
// Discharge (dem.discharge_at): then the floor outlet opens, at discharge_at
// or at once if the window ended later, for discharge_time; grains whose
// centre falls 2 d below the floor (flat, or the hopper's bottom) leave the
// run. The wall loads are measured per window through it
// (discharge_loads.hpp).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "silo/dem/discharge_loads.hpp"
#include "silo/dem/engine.hpp"
#include "silo/dem/insertion.hpp"
#include "silo/dem/measure.hpp"
#include "silo/dem/params.hpp"
#include "silo/geometry/silo_geometry.hpp"

namespace silo::dem {

// The lattice of the header comment. Throws InputError naming dem.grains if
// the silo holds fewer sites.
Particles lattice_grains(const geometry::SiloSection& section, double height_m, double d_m, double rho_kg_m3,
                         const DemParams& p);

struct SiloEngine {
  Engine engine;
  double t_contact_s = 0.0;
  double dt_s = 0.0;
  std::optional<Inserter> inserter;  // insert = rain | point (the engine starts empty)
};

// The law's constants for the config's grains (d, rho), the time step
// (t_contact_s returns the shortest collision), skin and damping; no walls,
// no domain. Throws InputError for bad parameters or a too large dt.
EngineSetup make_engine_setup(double d_m, double rho_kg_m3, const DemParams& p, double& t_contact_s);

// Law, walls, grid and the lattice (or the inserter) for one silo and grain
// (d, rho). Throws InputError for bad parameters
// or a too large dt.
SiloEngine make_silo_engine(const geometry::SiloGeometry& silo, double d_m, double rho_kg_m3,
                            const DemParams& p);

enum class StopReason : std::uint8_t { settled, time_limit };
const char* to_string(StopReason r);

struct Progress {
  const char* phase = "settle";  // "settle" | "average" | "discharge"
  double time_s = 0.0;
  std::uint64_t step = 0;
  Energies energies;
  double unbalanced = 0.0;     // unbalanced-force ratio
  double kinetic_ratio = 0.0;  // E_kin / (N m g d)
  std::uint64_t grains = 0;
};

enum class FillPhase : std::uint8_t { settle, average, discharge, done };

// Everything the filling scenario carries from step to step besides the
// engine: the phase, the stop, the band layout and the sampling sums. With
// the engine's state it is a complete checkpoint of the run.
struct FillState {
  FillPhase phase = FillPhase::settle;
  StopReason stop = StopReason::time_limit;
  double stop_time_s = 0.0;
  Progress at_stop;
  BandLayout layout;
  BandSums sums;
  std::uint64_t window_steps = 0;                   // length of the averaging window (steps)
  std::uint64_t window_done = 0;                    // steps of it already run
  InsertState insert;                               // rain / point insertion
  double discharge_open_s = 0.0;                    // when the outlet opened
  std::vector<double> discharge_t_s, discharge_kg;  // discharged mass at the opening and every output step
  DischargeLoads loads;                             // the wall loads per window of the discharge

  void save(ByteWriter& out) const;
  void load(ByteReader& in);  // throws InputError on bad data
};
using FillResult = FillState;

// Observers, called between steps (STYLE §1): `output` at every output step
// (progress line, energy rows); `frame` after every `frame_every`-th step,
// which is then a recording step (VTK); `checkpoint` after the step that
// completes a multiple of `checkpoint_every` (the state passed is complete:
// resuming from it repeats the rest of the run exactly). 0 = never.
struct FillHooks {
  std::function<void(const Progress&)> output;
  std::uint64_t frame_every = 0;
  std::function<void(const Engine&)> frame;
  std::uint64_t checkpoint_every = 0;
  std::function<void(const Engine&, const FillState&)> checkpoint;
};

// Runs the stop rule and the averaging window from `state` (a fresh FillState
// or one loaded from a checkpoint together with the engine) to the end. With
// an inserter, grains are inserted before the steps of the settle phase, and
// the run is "settled" only once all are in.
void run_filling(Engine& engine, FillState& state, const DemParams& p, double d_m, double area_m2,
                 const FillHooks& hooks, const Inserter* inserter = nullptr);
// The same from the start, with only an output observer.
FillResult run_filling(Engine& engine, const DemParams& p, double d_m, double area_m2,
                       const std::function<void(const Progress&)>& observe);

}  // namespace silo::dem
