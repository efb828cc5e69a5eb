// FillState as bytes, for checkpoints (see filling.hpp).

#include "silo/dem/filling.hpp"

namespace silo::dem {
namespace {

constexpr std::uint32_t kFillTag =
    0x46494c34;  // "FIL4" (FIL3: before the work ledger, FIL2: the discharge loads)

// Every field, in one order shared by save and load.
template <class E, class F>
void energy_fields(E& e, F&& f) {
  f(e.kinetic_J), f(e.potential_J), f(e.elastic_J), f(e.dissipated_normal_J), f(e.dissipated_tangential_J);
  f(e.dissipated_damping_J), f(e.work_J), f(e.inserted_J);
}

template <class S, class F>
void state_fields(S& st, F&& f) {
  f(st.stop_time_s), f(st.at_stop.time_s), f(st.at_stop.step), f(st.at_stop.unbalanced), f(st.at_stop.grains);
  f(st.at_stop.kinetic_ratio);
  energy_fields(st.at_stop.energies, f);
  f(st.layout.surface_z_m), f(st.layout.band_m), f(st.layout.bands), f(st.layout.packing_bulk);
  f(st.layout.floor_z_m), f(st.layout.volume_m3), f(st.layout.wall_area_m2);
  f(st.layout.wall_zones), f(st.layout.zone_lo), f(st.layout.zone_hi);
  band_sums_fields(st.sums, f);
  f(st.window_steps), f(st.window_done), f(st.discharge_open_s), f(st.discharge_t_s), f(st.discharge_kg);
}

}  // namespace

void FillState::save(ByteWriter& out) const {
  out.put(kFillTag);
  out.put(static_cast<std::uint8_t>(phase));
  out.put(static_cast<std::uint8_t>(stop));
  state_fields(*this, [&](const auto& v) { out.put(v); });
  insert.save(out);
  loads.save(out);
}

void FillState::load(ByteReader& in) {
  if (in.get<std::uint32_t>() != kFillTag) throw InputError("not a filling state");
  const auto ph = in.get<std::uint8_t>();
  const auto sr = in.get<std::uint8_t>();
  if (ph > static_cast<std::uint8_t>(FillPhase::done) ||
      sr > static_cast<std::uint8_t>(StopReason::time_limit))
    throw InputError("bad filling phase");
  phase = static_cast<FillPhase>(ph);
  stop = static_cast<StopReason>(sr);
  state_fields(*this, [&](auto& v) { in.get(v); });
  insert.load(in);
  loads.load(in);
  at_stop.phase = "settle";  // the stop is always taken in the settle phase
}

}  // namespace silo::dem
