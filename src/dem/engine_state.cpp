// The engine's state as bytes (checkpoints) and its memory footprint. Both go
// through the for_each_array visitors of Particles, NeighbourLists and
// GrainRecord, so an array added there is saved and counted without a change
// here.
//
// Everything is saved, including what the next force stage overwrites before
// reading (the per-entry forces): the cost is small, and it keeps "the next
// step reads only saved bits" true without an argument per array. The slot
// order and the lists are saved as they are, not rebuilt: a rebuild at the
// resume step would re-sort the grains and change the summation order, and
// the resumed run would no longer be bit-identical to the uninterrupted one.

#include <string>

#include "silo/dem/engine.hpp"

namespace silo::dem {
namespace {

constexpr std::uint32_t kStateTag = 0x454e4735;  // "ENG5": plane walls (ENG4: per-grain work)

template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

void Engine::save_state(ByteWriter& out) const {
  out.put(kStateTag);
  out.put(std::uint64_t(p_.size()));
  for_each_array(p_, [&](const auto& v) { out.put(v); });
  for_each_array(lists_, [&](const auto& v) { out.put(v); });
  out.put(lists_.builds);
  for_each_array(rec_, [&](const auto& v) { out.put(v); });
  out.put(grid_.origin);
  out.put(grid_.cell_m);
  for (int c : {grid_.nx, grid_.ny, grid_.nz}) out.put(c);
  out.put(max_disp2_);
  out.put(time_s_);
  out.put(steps_);
  out.put(inserted_J_);
  out.put(removed_J_);
  out.put(removed_kg_);
  out.put(removed_dissipation_J_);
  out.put(static_cast<std::uint8_t>(s_.walls.outlet_open));
  out.put(std::uint64_t(s_.walls.planes.size()));
  for (const PlaneWall& w : s_.walls.planes) out.put(w.offset_m), out.put(w.speed_m_s);
  out.put(plane_offset_at_build_);
}

void Engine::load_state(ByteReader& in) {
  if (in.get<std::uint32_t>() != kStateTag) throw InputError("not an engine state");
  const auto n = in.get<std::uint64_t>();
  Particles p;
  for_each_array(p, [&](auto& v) {
    in.get(v);
    if (v.size() != n) throw InputError("grain arrays of unequal length");
  });
  NeighbourLists l;
  for_each_array(l, [&](auto& v) { in.get(v); });
  in.get(l.builds);
  GrainRecord rec;
  for_each_array(rec, [&](auto& v) { in.get(v); });
  CellGrid g;
  in.get(g.origin);
  in.get(g.cell_m);
  for (int* c : {&g.nx, &g.ny, &g.nz}) in.get(*c);
  // The lists index the grains: a mismatch would read out of bounds.
  const bool lists_ok =
      l.offset.size() == n + 1 && l.rev_offset.size() == n + 1 && l.wall_offset.size() == n + 1 &&
      l.partner.size() == l.offset.back() && l.wall_facet.size() == l.wall_offset.back() &&
      l.pos_at_build.size() == n && l.xi.size() == l.partner.size() && l.roll.size() == l.partner.size() &&
      l.force.size() == l.partner.size() && l.partner_torque.size() == l.partner.size() &&
      l.touching.size() == l.partner.size() && l.rev_entry.size() == l.partner.size() &&
      l.wall_xi.size() == l.wall_facet.size() && l.wall_roll.size() == l.wall_facet.size() &&
      l.wall_force.size() == l.wall_facet.size() && l.wall_point.size() == l.wall_facet.size();
  if (!lists_ok) throw InputError("neighbour lists do not match the grains");
  if (g.nx != grid_.nx || g.ny != grid_.ny || g.nz != grid_.nz || g.cell_m != grid_.cell_m)
    throw InputError("cell grid differs from this set-up's");
  in.get(max_disp2_);
  in.get(time_s_);
  in.get(steps_);
  in.get(inserted_J_);
  in.get(removed_J_);
  in.get(removed_kg_);
  in.get(removed_dissipation_J_);
  s_.walls.outlet_open = in.get<std::uint8_t>() != 0;
  if (in.get<std::uint64_t>() != s_.walls.planes.size())
    throw InputError("plane walls differ from this set-up's");
  for (PlaneWall& w : s_.walls.planes) in.get(w.offset_m), in.get(w.speed_m_s);
  in.get(plane_offset_at_build_);
  p_ = std::move(p);
  lists_ = std::move(l);
  rec_ = std::move(rec);
  make_pair_constants();  // derived from the grains and the lists
}

std::size_t Engine::memory_bytes() const {
  std::size_t b = 0;
  const auto add = [&](const auto& v) { b += bytes(v); };
  for_each_array(p_, add);
  for_each_array(lists_, add);
  for_each_array(rec_, add);
  add(entry_pc_), add(wall_pc_);
  return b;
}

}  // namespace silo::dem
