#pragma once
// What `silo dem` accumulates for its output files while the run goes on:
// the energy log (dem_energy.csv) and the list of VTK frames (dem_grains.pvd).
// Both are part of a checkpoint, so that a resumed run writes the same bytes
// as an uninterrupted one.

#include <filesystem>
#include <string>

#include "silo/common/bytes.hpp"
#include "silo/dem/filling.hpp"
#include "silo/io/vtk.hpp"

namespace silo::cli {

// dem_energy.csv: one row per output step; balance_error = total + removed -
// inserted (the energy the grains had when they were created, and when they
// left through the outlet).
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

// dem_grains_<step>.vtp, one per frame (id, radius_m, velocity_m_s,
// omega_rad_s, force_N = |net force|, contact_force_N = sum of |f_c|,
// contacts), and dem_grains.pvd naming them with their times. Each file is
// written atomically, the .pvd after its frame, so it names only whole files.
class VtkSeries {
 public:
  // A frame of the engine's grains; its last step must have been a recording step.
  void write_frame(const std::filesystem::path& dir, const dem::Engine& e);
  std::uint64_t last_step() const { return last_step_; }
  std::size_t frames() const { return frames_.size(); }
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  io::PvdFrames frames_;
  std::uint64_t last_step_ = 0;
};

}  // namespace silo::cli
