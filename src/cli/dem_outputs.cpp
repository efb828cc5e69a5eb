#include "dem_outputs.hpp"

#include <cstdio>

#include "silo/io/output.hpp"

namespace silo::cli {

EnergyLog::EnergyLog(const dem::Energies& start) {
  text_ =
      "t_s,step,kinetic_J,potential_J,elastic_J,dissipated_normal_J,dissipated_tangential_J,"
      "dissipated_damping_J,dissipated_J,inserted_J,removed_J,balance_error_J,unbalanced_ratio,kinetic_"
      "ratio\n";
  row(0.0, 0, start, 0.0, 0.0);
}

void EnergyLog::row(double t, std::uint64_t step, const dem::Energies& e, double unb, double kin) {
  last_error_ = e.balance_error_J();
  last_inserted_ = e.inserted_J;
  text_ += io::format_double(t) + ',' + std::to_string(step);
  for (double v :
       {e.kinetic_J, e.potential_J, e.elastic_J, e.dissipated_normal_J, e.dissipated_tangential_J,
        e.dissipated_damping_J, e.dissipated_J(), e.inserted_J, e.removed_J, last_error_, unb, kin})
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

void VtkSeries::write_frame(const std::filesystem::path& dir, const dem::Engine& e) {
  const dem::Particles& p = e.grains();
  const dem::GrainRecord& rec = e.record();
  io::PointCloud c;
  c.points = p.pos;
  std::vector<double> id(p.id.begin(), p.id.end()), force(p.size()), contacts(p.size());
  // The record of the last recording step: the run records every frame step
  // and its last one, so it covers the grains; zeros if it does not.
  const bool recorded = rec.contacts.size() == p.size();
  std::vector<double> contact_force(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    force[i] = p.force[i].norm();
    if (!recorded) continue;
    contacts[i] = rec.contacts[i];
    contact_force[i] = rec.contact_force_N[i];
  }
  c.add_scalar("id", std::move(id), true);
  c.add_scalar("radius_m", p.radius);
  c.add_vector("velocity_m_s", p.vel);
  c.add_vector("omega_rad_s", p.omega);
  c.add_scalar("force_N", std::move(force));
  c.add_scalar("contact_force_N", std::move(contact_force));
  c.add_scalar("contacts", std::move(contacts), true);
  char name[48];
  std::snprintf(name, sizeof name, "dem_grains_%012llu.vtp", static_cast<unsigned long long>(e.steps()));
  io::write_stream_atomic(dir / name, [&](std::ostream& out) { io::write_vtp(out, c); });
  frames_.emplace_back(e.time_s(), name);
  last_step_ = e.steps();
  io::write_file_atomic(dir / "dem_grains.pvd", io::pvd_text(frames_));
}

void VtkSeries::save(ByteWriter& out) const {
  out.put(std::uint64_t(frames_.size()));
  for (const auto& [t, name] : frames_) {
    out.put(t);
    out.put(name);
  }
  out.put(last_step_);
}

void VtkSeries::load(ByteReader& in) {
  const auto n = in.get<std::uint64_t>();
  frames_.clear();
  for (std::uint64_t k = 0; k < n; ++k) {  // a bad n ends in "truncated data"
    const auto t = in.get<double>();
    frames_.emplace_back(t, in.get<std::string>());
  }
  in.get(last_step_);
}

}  // namespace silo::cli
