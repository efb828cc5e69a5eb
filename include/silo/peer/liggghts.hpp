#pragma once
// LIGGGHTS-PUBLIC 3.8 (Debian's `liggghts`) as the DEM of silos beyond the
// compact core (issue 21). `silo export liggghts` writes a deck of the same
// silo, material, contact law, insertion, time step and measurement window as
// `silo dem` would run; `silo import liggghts` reads the deck's dumps back
// and measures them with silo dem's own band code (dem/measure.hpp).
// docs/liggghts.md gives the mapping, key by key, and what differs.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "silo/dem/filling.hpp"
#include "silo/dem/measure.hpp"
#include "silo/io/config.hpp"
#include "silo/io/run_result.hpp"

namespace silo::peer {

// One file of a deck, its name relative to the deck's directory.
struct DeckFile {
  std::string name;
  std::string text;
};

// in.silo and the files it reads: one STL mesh per wall part (walls.stl,
// hopper.stl, floor.stl less the outlet, outlet.stl the closed outlet's
// plug), grains.data with the lattice (insert = lattice), and README.txt
// (how to run it, what it dumps). `built` is the engine silo dem would run
// (its time step, law, walls, lattice or inserter). Throws InputError for a
// set-up LIGGGHTS cannot take (named key, value and why).
std::vector<DeckFile> liggghts_deck(const io::Config& c, const dem::DemParams& p,
                                    const dem::SiloEngine& built);

// One dumped state of the deck's measurement window: the grains (id,
// position, velocity, spin, net force, radius, mass), `wall_force` the sum
// of the mesh walls' forces on each grain (LIGGGHTS' store_force: its one
// wall fix takes every mesh), and each grain's pair moment from compute
// stress/atom pair: -(1/2) sum_j (x_i - x_j) f_ij^T, minus the stress/atom
// value. For grains of one size that is silo's -sum_c f_c (x_c - x_i)^T
// exactly (the contact point lies halfway); for mixed sizes it shares each
// contact's moment equally instead of by the radii (docs/liggghts.md).
struct Snapshot {
  std::uint64_t step = 0;
  dem::Particles grains;  // id = LIGGGHTS id - 1, sorted by id
  std::vector<Vec3> wall_force;
  std::vector<std::array<double, 6>> pair_moment;  // xx yy zz xy xz yz, N m
  // The sum of the meshes' forces at this step (mesh/surface/stress, the
  // deck's mesh_forces.txt), when that file is given: minus the sum of
  // wall_force, up to its 6 printed digits.
  std::optional<Vec3> mesh_force_N;
};

// The snapshots of LIGGGHTS text dumps, given as (name, text): atom dumps
// (ITEM: ATOMS with the columns the deck dumps, in any order; one step or
// more per file), sorted by step, and the deck's mesh_forces.txt if given. Throws InputError naming the file
// and line (a malformed block, a missing column, a bad number, a step or a grain given twice).
std::vector<Snapshot> read_dumps(const std::vector<std::pair<std::string, std::string>>& files);

// The snapshot as silo dem's measurement sees a bed: the moments of every
// contact and the wall contacts per facet of `walls`. A grain touching one
// facet gives it its whole wall force; a grain touching several (a corner, a
// wall and the floor) is split: each facet's normal force from the contact
// law at its overlap, and the rest, tangential, shared over the facets' planes
// by least squares (docs/liggghts.md).
struct ImportedBed {
  std::vector<std::array<double, 6>> moment;
  std::vector<std::uint32_t> wall_offset, wall_facet;
  std::vector<Vec3> wall_force, wall_point;
  std::size_t split_grains = 0;  // grains on more than one facet
  std::size_t unplaced = 0;      // grains with a wall force but no facet within reach (not counted)
  dem::BedSample view(const Snapshot& s, const dem::Walls& walls, double g) const;
};
ImportedBed import_bed(const Snapshot& s, const dem::EngineSetup& setup);

// What the import measured and from what: the summary's "import" block.
struct ImportLog {
  std::vector<std::string> files;
  std::uint64_t first_step = 0, last_step = 0;
  std::size_t grains = 0;  // of the last snapshot
  std::size_t split_grains = 0, lost_wall_contacts = 0;
  // |sum of the grains' wall forces + the meshes' forces| / |the grains'|,
  // the largest over the snapshots with a mesh force; -1 without any.
  double mesh_mismatch = -1.0;
  double kinetic_ratio = 0.0;  // E_kin / (N m g d) of the first snapshot (the stop)
  double seconds = 0.0;
};

// silo dem's result (dem_layers.csv, dem_summary.json) from the sums over the
// snapshots, with the same references, fit and validity rules.
io::RunResult imported_result(const io::Config& c, const dem::DemParams& p, const dem::SiloEngine& built,
                              const dem::BandLayout& layout, const dem::BandSums& sums, const ImportLog& log);

}  // namespace silo::peer
