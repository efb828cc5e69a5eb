#include "dem_outputs.hpp"

#include "silo/io/output.hpp"

namespace silo::cli {

EnergyLog::EnergyLog(const dem::Energies& start) {
  text_ =
      "t_s,step,kinetic_J,potential_J,elastic_J,dissipated_normal_J,dissipated_tangential_J,"
      "dissipated_damping_J,inserted_J,balance_error_J,unbalanced_ratio,kinetic_ratio\n";
  row(0.0, 0, start, 0.0, 0.0);
}

void EnergyLog::row(double t, std::uint64_t step, const dem::Energies& e, double unb, double kin) {
  last_error_ = e.balance_error_J();
  last_inserted_ = e.inserted_J;
  text_ += io::format_double(t) + ',' + std::to_string(step);
  for (double v : {e.kinetic_J, e.potential_J, e.elastic_J, e.dissipated_normal_J, e.dissipated_tangential_J,
                   e.dissipated_damping_J, e.inserted_J, last_error_, unb, kin})
    text_ += ',' + io::format_double(v);
  text_ += '\n';
}

void EnergyLog::save(ByteWriter& out) const {
  out.put(last_error_);
  out.put(last_inserted_);
  out.put(text_);
}

void EnergyLog::load(ByteReader& in) {
  in.get(last_error_);
  in.get(last_inserted_);
  in.get(text_);
}

}  // namespace silo::cli
