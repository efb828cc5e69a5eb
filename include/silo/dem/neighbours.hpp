#pragma once
// Neighbour search of the DEM core: linked cells + Verlet lists with a skin.
//
// The grid's cells are at least 2 r_max + skin wide, so every pair closer than
// r_i + r_j + skin lies in adjacent cells; grains outside the grid box are
// clamped into its edge cells (clamping is monotone, so this stays true).
// A rebuild (1) sorts the grains by cell (a stable counting sort: memory
// locality, and a deterministic order), (2) builds a *half* list (each pair
// once, in the row of its lower slot) and its reverse index (for each grain,
// the entries that name it as partner), so the force stage can evaluate each
// pair once into per-entry slots and then gather per grain in a fixed order,
// independent of the thread count; (3) lists the wall facets within
// r + skin; (4) carries the tangential history over, keyed by the stable ids
// (lower id, higher id) or (id, facet); an entry's history is oriented from
// its row grain to its partner. The caller rebuilds when a grain has moved
// more than skin/2 since the last build.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "silo/common/bytes.hpp"
#include "silo/common/vec.hpp"
#include "silo/dem/particles.hpp"
#include "silo/dem/walls.hpp"

namespace silo::dem {

struct CellGrid {
  Vec3 origin{0, 0, 0};  // lower corner of the grid box, m
  double cell_m = 0.0;   // cell edge, m
  int nx = 1, ny = 1, nz = 1;

  std::size_t cells() const { return std::size_t(nx) * std::size_t(ny) * std::size_t(nz); }
  // Cell coordinates of a point, each clamped to the grid.
  void coords(const Vec3& p, int& ix, int& iy, int& iz) const;
  std::size_t index(int ix, int iy, int iz) const {
    return (std::size_t(iz) * std::size_t(ny) + std::size_t(iy)) * std::size_t(nx) + std::size_t(ix);
  }
};

// A grid over [lo, hi] with cells of at least `min_cell_m`.
CellGrid make_grid(const Vec3& lo, const Vec3& hi, double min_cell_m);

// Not a character type: a store through uint8_t may alias any object, and
// the force loop would reload every array pointer after each flag store.
enum class Touch : std::uint8_t { no = 0, yes = 1 };
}  // namespace silo::dem
template <>
struct silo::is_raw<silo::dem::Touch> : std::true_type {};  // checkpoints store the flags as bytes
namespace silo::dem {

struct NeighbourLists {
  // Grain-grain, CSR by grain slot: row i is entries offset[i] .. offset[i+1].
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> partner;  // slot j
  std::vector<Vec3> xi;                // tangential history, m, from the row grain to the partner
  std::vector<Vec3> roll;              // epsd's rolling torque on the row grain, N m (cdt: 0)
  // Per-entry result of the last force stage (pair pass -> gather pass).
  // An entry that does not touch holds force +0 and partner torque -0 (the
  // gather adds them without a test: no change to any double).
  std::vector<Vec3> force;                // force on the row grain, N (the partner gets -force)
  std::vector<Vec3> partner_torque;       // torque on the partner, N m: -(r_j - delta/2) n x F_t - T_roll
  std::vector<Touch> touching;            // the pair touched at the last force stage
  std::vector<std::uint32_t> rev_offset;  // CSR by grain slot: entries naming the grain as partner
  std::vector<std::uint32_t> rev_entry;
  // Grain-wall, CSR by grain slot.
  std::vector<std::uint32_t> wall_offset;
  std::vector<std::uint32_t> wall_facet;
  std::vector<Vec3> wall_xi;       // m
  std::vector<Vec3> wall_roll;     // N m, as roll
  std::vector<Vec3> wall_force;    // force of the facet on the grain at the last step, N
  std::vector<Vec3> wall_point;    // its contact point, m
  std::vector<Vec3> pos_at_build;  // m
  std::uint64_t builds = 0;
};

// Calls f(array) for every array of the lists (checkpoints, memory).
template <class L, class F>
requires std::same_as<std::remove_const_t<L>, NeighbourLists>
void for_each_array(L& l, F&& f) {
  f(l.offset), f(l.partner), f(l.xi), f(l.roll), f(l.force), f(l.partner_torque), f(l.touching);
  f(l.rev_offset), f(l.rev_entry), f(l.wall_offset), f(l.wall_facet), f(l.wall_xi), f(l.wall_roll);
  f(l.wall_force), f(l.wall_point);
  f(l.pos_at_build);
}

// Sorts `p` by cell and rebuilds `lists` (see the header comment). With
// `remove` (one flag per slot) the flagged grains are dropped first and the
// ids renumbered densely in their old order; the others keep their history.
void rebuild(Particles& p, NeighbourLists& lists, const CellGrid& grid, const Walls& walls, double skin_m,
             std::ptrdiff_t parallel_min = kParallelMin, const std::vector<std::uint8_t>& remove = {});

}  // namespace silo::dem
