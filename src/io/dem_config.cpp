#include "silo/io/dem_config.hpp"

#include <algorithm>
#include <cmath>

#include "silo/common/error.hpp"

namespace silo::io {
namespace {

std::optional<double> optional_double(const RawConfig& raw, const std::string& key) {
  if (!has_key(raw, key)) return std::nullopt;
  return read_double(raw, key, 0.0);
}

}  // namespace

dem::DemParams read_dem_params(const Config& c) {
  const RawConfig& raw = c.raw;
  dem::DemParams p;
  p.contact = read_word(raw, "dem.contact", p.contact);
  p.law.youngs_modulus_Pa = read_double(raw, "dem.youngs_modulus", p.law.youngs_modulus_Pa);
  p.law.poisson_ratio = read_double(raw, "dem.poisson_ratio", p.law.poisson_ratio);
  p.law.restitution = read_double(raw, "dem.restitution", p.law.restitution);
  p.law.characteristic_velocity_m_s =
      read_double(raw, "dem.characteristic_velocity", p.law.characteristic_velocity_m_s);
  p.law.cohesion_Pa = read_double(raw, "dem.cohesion", p.law.cohesion_Pa);
  p.friction = read_double(raw, "dem.friction", c.material.mu());
  p.wall_friction = read_double(raw, "dem.wall_friction", c.material.mu_w());
  p.rolling_friction = read_double(raw, "dem.rolling_friction", p.rolling_friction);
  p.rolling_model = read_word(raw, "dem.rolling_model", p.rolling_model);
  p.rolling_damping = read_double(raw, "dem.rolling_damping", p.rolling_damping);
  p.damping_1_s = read_double(raw, "dem.damping", p.damping_1_s);
  p.grains = read_uint64(raw, "dem.grains", p.grains);
  const double r = 0.5 * c.material.grain_diameter_m;
  if (has_key(raw, "dem.radii") || has_key(raw, "dem.r_min") || has_key(raw, "dem.r_max"))
    p.sizes = read_radius_distribution(raw, "dem", r, r);
  p.insert = read_word(raw, "dem.insert", p.insert);
  p.lattice_spacing_d = read_double(raw, "dem.lattice_spacing", p.lattice_spacing_d);
  p.rate_grains_s = optional_double(raw, "dem.rate");
  p.mass_rate_kg_s = optional_double(raw, "dem.mass_rate");
  p.fill_x_m = optional_double(raw, "dem.fill_x");
  p.fill_y_m = optional_double(raw, "dem.fill_y");
  p.inlet_diameter_m = optional_double(raw, "dem.inlet_diameter");
  p.insert_height_m = optional_double(raw, "dem.insert_height");
  p.insert_speed_m_s = read_double(raw, "dem.insert_speed", p.insert_speed_m_s);
  p.initial_speed_m_s = read_double(raw, "dem.initial_speed", p.initial_speed_m_s);
  p.dt_s = optional_double(raw, "dem.dt");
  p.steps_per_contact = read_double(raw, "dem.steps_per_contact", p.steps_per_contact);
  p.skin_m = optional_double(raw, "dem.skin");
  p.settle_time_s = read_double(raw, "dem.settle_time", p.settle_time_s);
  p.max_time_s = read_double(raw, "dem.max_time", p.max_time_s);
  p.settle_unbalanced = read_double(raw, "dem.settle_unbalanced", p.settle_unbalanced);
  p.settle_kinetic = read_double(raw, "dem.settle_kinetic", p.settle_kinetic);
  p.average_time_s = read_double(raw, "dem.average_time", p.average_time_s);
  p.sample_every = read_int(raw, "dem.sample_every", p.sample_every);
  p.output_every = read_int(raw, "dem.output_every", p.output_every);
  p.band_height_m = optional_double(raw, "dem.band_height");
  p.discharge_at_s = optional_double(raw, "dem.discharge_at");
  p.discharge_time_s = read_double(raw, "dem.discharge_time", p.discharge_time_s);
  p.window_time_s = read_double(raw, "dem.window_time", p.window_time_s);
  p.checkpoint_every = read_uint64(raw, "dem.checkpoint_every", p.checkpoint_every);
  // Frames with output.vtk or a given dem.vtk_every; by default every 10th output step.
  p.vtk_every =
      read_uint64(raw, "dem.vtk_every", c.output.vtk ? 10 * std::uint64_t(std::max(1, p.output_every)) : 0);
  try {
    dem::validate(p);
  } catch (const InputError& e) {
    throw with_origin(raw, e);
  }
  return p;
}

}  // namespace silo::io
