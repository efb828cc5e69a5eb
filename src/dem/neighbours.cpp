#include "silo/dem/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace silo::dem {
namespace {

int clamp_cell(double v, double origin, double cell, int n) {
  const double k = std::floor((v - origin) / cell);
  if (!(k >= 0.0)) return 0;  // also NaN
  if (k > double(n - 1)) return n - 1;
  return static_cast<int>(k);
}

// A contact's history: the tangential spring and epsd's rolling torque.
struct Spring {
  Vec3 xi = Vec3::Zero(), roll = Vec3::Zero();
  bool open() const { return xi != Vec3::Zero() || roll != Vec3::Zero(); }
  Spring flipped() const { return {Vec3(-xi), Vec3(-roll)}; }  // seen from the partner
};

// History of the previous build, keyed by stable id: for grain id g, entries
// start[g] .. start[g+1] of `key` (partner id or facet) and `spring`. Only
// open contacts (some history != 0) are kept.
struct SavedHistory {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> key;
  std::vector<Spring> spring;

  Spring find(std::uint32_t g, std::uint32_t k) const {
    if (start.empty()) return {};
    for (std::uint32_t e = start[g]; e < start[g + 1]; ++e)
      if (key[e] == k) return spring[e];
    return {};
  }
};

template <class KeyOf>
SavedHistory save_history(const Particles& p, const std::vector<std::uint32_t>& offset,
                          const std::vector<Vec3>& xi, const std::vector<Vec3>& roll, KeyOf key_of) {
  const auto at_entry = [&](std::uint32_t e) { return Spring{xi[e], roll[e]}; };
  SavedHistory h;
  const std::size_t n = p.size();
  // Grains appended since the build (rain) sit after the old slots and have no history yet.
  if (offset.empty() || offset.size() - 1 > n) return h;
  const std::size_t n_old = offset.size() - 1;
  h.start.assign(n + 1, 0);
  for (std::size_t s = 0; s < n_old; ++s)
    for (std::uint32_t e = offset[s]; e < offset[s + 1]; ++e)
      if (at_entry(e).open()) ++h.start[p.id[s] + 1];
  for (std::size_t g = 0; g < n; ++g) h.start[g + 1] += h.start[g];
  h.key.resize(h.start[n]);
  h.spring.resize(h.start[n]);
  std::vector<std::uint32_t> fill(h.start.begin(), h.start.end() - 1);
  for (std::size_t s = 0; s < n_old; ++s)
    for (std::uint32_t e = offset[s]; e < offset[s + 1]; ++e)
      if (at_entry(e).open()) {
        const std::uint32_t at = fill[p.id[s]]++;
        h.key[at] = key_of(e);
        h.spring[at] = at_entry(e);
      }
  return h;
}

// Pair history in the canonical orientation (from the lower to the higher
// id), grouped under the lower id.
SavedHistory save_pair_history(const Particles& p, const NeighbourLists& l) {
  SavedHistory h;
  const std::size_t n = p.size();
  if (l.offset.empty() || l.offset.size() - 1 > n) return h;
  const std::size_t n_old = l.offset.size() - 1;
  const auto at_entry = [&](std::uint32_t e) { return Spring{l.xi[e], l.roll[e]}; };
  h.start.assign(n + 1, 0);
  for (std::size_t s = 0; s < n_old; ++s)
    for (std::uint32_t e = l.offset[s]; e < l.offset[s + 1]; ++e)
      if (at_entry(e).open()) ++h.start[std::min(p.id[s], p.id[l.partner[e]]) + 1];
  for (std::size_t g = 0; g < n; ++g) h.start[g + 1] += h.start[g];
  h.key.resize(h.start[n]);
  h.spring.resize(h.start[n]);
  std::vector<std::uint32_t> fill(h.start.begin(), h.start.end() - 1);
  for (std::size_t s = 0; s < n_old; ++s)
    for (std::uint32_t e = l.offset[s]; e < l.offset[s + 1]; ++e)
      if (at_entry(e).open()) {
        const std::uint32_t a = p.id[s], b = p.id[l.partner[e]];
        const std::uint32_t at = fill[std::min(a, b)]++;
        h.key[at] = std::max(a, b);
        h.spring[at] = a < b ? at_entry(e) : at_entry(e).flipped();
      }
  return h;
}

// Stable counting sort of the grains by cell; returns the cell start table.
std::vector<std::uint32_t> sort_by_cell(Particles& p, const CellGrid& grid, std::ptrdiff_t parallel_min) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> cell_of(n);
  for_each_grain(
      n,
      [&](std::size_t s) {
        int ix = 0, iy = 0, iz = 0;
        grid.coords(p.pos[s], ix, iy, iz);
        cell_of[s] = static_cast<std::uint32_t>(grid.index(ix, iy, iz));
      },
      parallel_min);
  std::vector<std::uint32_t> start(grid.cells() + 1, 0);
  for (std::size_t s = 0; s < n; ++s) ++start[cell_of[s] + 1];
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::uint32_t> new_to_old(n);
  for (std::size_t s = 0; s < n; ++s) new_to_old[fill[cell_of[s]]++] = static_cast<std::uint32_t>(s);
  p.permute(new_to_old);
  return start;
}

// Calls visit(j) for every grain j > i (slots) within r_i + r_j + skin, in a fixed order.
template <class Visit>
void for_each_near(const Particles& p, const CellGrid& g, const std::vector<std::uint32_t>& cell_start,
                   std::size_t i, double skin, Visit visit) {
  int cx = 0, cy = 0, cz = 0;
  g.coords(p.pos[i], cx, cy, cz);
  for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, g.nz - 1); ++z)
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, g.ny - 1); ++y)
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, g.nx - 1); ++x) {
        const std::size_t c = g.index(x, y, z);
        for (std::uint32_t j = cell_start[c]; j < cell_start[c + 1]; ++j) {
          if (j <= i) continue;
          const double cut = p.radius[i] + p.radius[j] + skin;
          if ((p.pos[i] - p.pos[j]).squaredNorm() < cut * cut) visit(j);
        }
      }
}

// Drops the grains of slots with remove[s] != 0 and renumbers the ids densely
// in their old order (so a pair's (lower, higher) key keeps its orientation).
// Returns the old id of each new id.
std::vector<std::uint32_t> remove_grains(Particles& p, const std::vector<std::uint8_t>& remove) {
  const std::size_t n = p.size();
  std::vector<std::uint8_t> gone(n, 0);  // by id
  std::vector<std::uint32_t> keep;       // slots
  for (std::size_t s = 0; s < n; ++s)
    if (remove[s])
      gone[p.id[s]] = 1;
    else
      keep.push_back(static_cast<std::uint32_t>(s));
  std::vector<std::uint32_t> new_of_old(n, 0), old_of_new;
  for (std::uint32_t g = 0; g < n; ++g)
    if (!gone[g]) {
      new_of_old[g] = static_cast<std::uint32_t>(old_of_new.size());
      old_of_new.push_back(g);
    }
  p.permute(keep);
  for (auto& id : p.id) id = new_of_old[id];
  return old_of_new;
}

// Sets v to n copies of `value` with at most 1/8 spare capacity, exact when
// it grows. resize() and assign() keep a capacity once grown, and resize()
// doubles it when it grows: as a bed compacts, the lists grow a little at
// many rebuilds, and that slack was about a fifth of the memory per grain
// (docs/dem.md). A reallocation at a rebuild costs little next to the fill.
template <class T>
void fill_tight(std::vector<T>& v, std::size_t n, const T& value) {
  if (n > v.capacity() || v.capacity() > n + n / 8) {
    std::vector<T> fresh;
    fresh.reserve(n);
    v.swap(fresh);
  }
  v.assign(n, value);
}

void prefix(std::vector<std::uint32_t>& offset) {
  for (std::size_t i = 0; i + 1 < offset.size(); ++i) offset[i + 1] += offset[i];
}

// The row starts of a list built per grain: offset[i + 1] = count(i), counted
// in parallel, then summed in order.
template <class Count>
void row_offsets(std::size_t n, std::vector<std::uint32_t>& offset, std::ptrdiff_t parallel_min,
                 Count&& count) {
  offset.assign(n + 1, 0);
  for_each_grain(
      n, [&](std::size_t i) { offset[i + 1] = count(i); }, parallel_min);
  prefix(offset);
}

}  // namespace

void CellGrid::coords(const Vec3& p, int& ix, int& iy, int& iz) const {
  ix = clamp_cell(p.x(), origin.x(), cell_m, nx);
  iy = clamp_cell(p.y(), origin.y(), cell_m, ny);
  iz = clamp_cell(p.z(), origin.z(), cell_m, nz);
}

CellGrid make_grid(const Vec3& lo, const Vec3& hi, double min_cell_m) {
  CellGrid g;
  g.origin = lo;
  g.cell_m = min_cell_m;
  auto count = [&](double extent) { return std::max(1, static_cast<int>(std::floor(extent / min_cell_m))); };
  g.nx = count(hi.x() - lo.x());
  g.ny = count(hi.y() - lo.y());
  g.nz = count(hi.z() - lo.z());
  return g;
}

void rebuild(Particles& p, NeighbourLists& l, const CellGrid& grid, const Walls& walls, double skin_m,
             std::ptrdiff_t parallel_min, const std::vector<std::uint8_t>& remove) {
  // Keys before the slots move: partner ids and facets.
  const SavedHistory pair_h = save_pair_history(p, l);
  const SavedHistory wall_h = save_history(p, l.wall_offset, l.wall_xi, l.wall_roll,
                                           [&](std::uint32_t e) { return l.wall_facet[e]; });
  // The history is keyed by the ids before a removal.
  const std::vector<std::uint32_t> old_id =
      remove.empty() ? std::vector<std::uint32_t>{} : remove_grains(p, remove);
  const auto was = [&](std::uint32_t id) { return old_id.empty() ? id : old_id[id]; };
  const std::size_t n = p.size();

  const std::vector<std::uint32_t> cell_start = sort_by_cell(p, grid, parallel_min);

  // Grain-grain rows: count, prefix, fill (each row in a fixed order).
  row_offsets(n, l.offset, parallel_min, [&](std::size_t i) {
    std::uint32_t c = 0;
    for_each_near(p, grid, cell_start, i, skin_m, [&](std::uint32_t) { ++c; });
    return c;
  });
  fill_tight(l.partner, l.offset[n], 0u);
  fill_tight(l.xi, l.offset[n], Vec3(Vec3::Zero()));
  fill_tight(l.roll, l.offset[n], Vec3(Vec3::Zero()));
  fill_tight(l.force, l.offset[n], Vec3(Vec3::Zero()));
  fill_tight(l.partner_torque, l.offset[n], Vec3(-0.0, -0.0, -0.0));
  fill_tight(l.touching, l.offset[n], Touch::no);
  for_each_grain(
      n,
      [&](std::size_t i) {
        std::uint32_t e = l.offset[i];
        for_each_near(p, grid, cell_start, i, skin_m, [&](std::uint32_t j) {
          const std::uint32_t a = p.id[i], b = p.id[j];
          l.partner[e] = j;
          const Spring h = a < b ? pair_h.find(was(a), was(b)) : pair_h.find(was(b), was(a)).flipped();
          l.xi[e] = h.xi;
          l.roll[e] = h.roll;
          // An entry with history touched at the last force stage: if it
          // does not touch at the next, its springs must be reset.
          l.touching[e] = h.open() ? Touch::yes : Touch::no;
          ++e;
        });
      },
      parallel_min);

  // Reverse index: for each grain, the entries of other rows that name it,
  // in row order (a serial pass: a fixed order for the gather).
  l.rev_offset.assign(n + 1, 0);
  for (std::uint32_t e = 0; e < l.offset[n]; ++e) ++l.rev_offset[l.partner[e] + 1];
  prefix(l.rev_offset);
  fill_tight(l.rev_entry, l.offset[n], 0u);
  {
    std::vector<std::uint32_t> fill(l.rev_offset.begin(), l.rev_offset.end() - 1);
    for (std::uint32_t e = 0; e < l.offset[n]; ++e) l.rev_entry[fill[l.partner[e]]++] = e;
  }

  // Grain-wall rows (count, prefix, fill; per grain, so in parallel).
  const std::size_t nf = walls.facet_count();
  const auto near_wall = [&](std::size_t i, std::size_t f) {
    return walls.distance(f, p.pos[i]) < p.radius[i] + skin_m;
  };
  row_offsets(n, l.wall_offset, parallel_min, [&](std::size_t i) {
    std::uint32_t c = 0;
    for (std::size_t f = 0; f < nf; ++f) c += near_wall(i, f) ? 1u : 0u;
    return c;
  });
  fill_tight(l.wall_facet, l.wall_offset[n], 0u);
  fill_tight(l.wall_xi, l.wall_offset[n], Vec3(Vec3::Zero()));
  fill_tight(l.wall_roll, l.wall_offset[n], Vec3(Vec3::Zero()));
  fill_tight(l.wall_force, l.wall_offset[n], Vec3(Vec3::Zero()));
  fill_tight(l.wall_point, l.wall_offset[n], Vec3(Vec3::Zero()));
  for_each_grain(
      n,
      [&](std::size_t i) {
        std::uint32_t e = l.wall_offset[i];
        for (std::size_t f = 0; f < nf; ++f)
          if (near_wall(i, f)) {
            l.wall_facet[e] = static_cast<std::uint32_t>(f);
            const Spring h = wall_h.find(was(p.id[i]), static_cast<std::uint32_t>(f));
            l.wall_xi[e] = h.xi;
            l.wall_roll[e] = h.roll;
            ++e;
          }
      },
      parallel_min);
  l.pos_at_build = p.pos;
  ++l.builds;
}

}  // namespace silo::dem
