#pragma once
// What `silo dem` accumulates for its output files while the run goes on:
// the energy log (dem_energy.csv). It is part of a checkpoint, so that a
// resumed run writes the same bytes as an uninterrupted one.

#include <sstream>
#include <string>

#include "silo/common/bytes.hpp"
#include "silo/dem/filling.hpp"

namespace silo::cli {

// dem_energy.csv: one row per output step; balance_error = total - inserted
// (the energy the grains had when they were created).
class EnergyLog {
 public:
  explicit EnergyLog(const dem::Energies& start);
  void add(const dem::Progress& p) { row(p.time_s, p.step, p.energies, p.unbalanced, p.kinetic_ratio); }
  double last_error_J() const { return last_error_; }
  double last_inserted_J() const { return last_inserted_; }
  const std::string& text() const { return text_; }
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  void row(double t, std::uint64_t step, const dem::Energies& e, double unb, double kin);
  double last_error_ = 0.0;
  double last_inserted_ = 0.0;
  std::string text_;
};

}  // namespace silo::cli
