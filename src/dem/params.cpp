#include "silo/dem/params.hpp"

#include <cstdio>

#include "silo/common/error.hpp"

namespace silo::dem {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void require(bool ok, const std::string& key, double value, const std::string& limit) {
  if (!ok) throw InputError(key + " = " + num(value) + ": " + limit);
}

}  // namespace

void validate(const DemParams& p) {
  make_contact_law(p.contact, p.law, PairConstants{}, PairConstants{});  // checks the keyword
  require(p.law.youngs_modulus_Pa > 0, "dem.youngs_modulus", p.law.youngs_modulus_Pa,
          "must be positive (Pa)");
  require(p.law.poisson_ratio > -1 && p.law.poisson_ratio < 0.5, "dem.poisson_ratio", p.law.poisson_ratio,
          "must be in (-1, 0.5)");
  require(p.law.restitution > 0 && p.law.restitution <= 1, "dem.restitution", p.law.restitution,
          "must be in (0, 1]");
  require(p.law.characteristic_velocity_m_s > 0, "dem.characteristic_velocity",
          p.law.characteristic_velocity_m_s, "must be positive (m/s)");
  require(p.law.cohesion_Pa >= 0, "dem.cohesion", p.law.cohesion_Pa, "must be >= 0 (Pa)");
  require(p.friction >= 0, "dem.friction", p.friction, "must be >= 0");
  require(p.wall_friction >= 0, "dem.wall_friction", p.wall_friction, "must be >= 0");
  require(p.rolling_friction >= 0, "dem.rolling_friction", p.rolling_friction, "must be >= 0");
  if (!find_word(kRollingModels, p.rolling_model))
    throw InputError("dem.rolling_model = " + p.rolling_model + ": must be one of " +
                     word_list(kRollingModels));
  require(p.rolling_damping >= 0 && p.rolling_damping <= 1, "dem.rolling_damping", p.rolling_damping,
          "must be in [0, 1] (the rolling dashpot's ratio to critical)");
  require(p.damping_1_s >= 0, "dem.damping", p.damping_1_s, "must be >= 0 (1/s)");
  require(p.grains >= 1 && p.grains <= 50000000, "dem.grains", double(p.grains), "must be in [1, 5e7]");
  if (p.insert != "lattice" && p.insert != "rain" && p.insert != "point")
    throw InputError("dem.insert = " + p.insert + ": expected lattice|rain|point");
  if (p.insert != "lattice" && p.rate_grains_s.has_value() == p.mass_rate_kg_s.has_value())
    throw InputError("dem.insert = " + p.insert +
                     ": give one of dem.rate (grains/s) or dem.mass_rate (kg/s)");
  if (p.rate_grains_s)
    require(*p.rate_grains_s > 0, "dem.rate", *p.rate_grains_s, "must be positive (grains/s)");
  if (p.mass_rate_kg_s)
    require(*p.mass_rate_kg_s > 0, "dem.mass_rate", *p.mass_rate_kg_s, "must be positive (kg/s)");
  if (p.inlet_diameter_m)
    require(*p.inlet_diameter_m > 0, "dem.inlet_diameter", *p.inlet_diameter_m, "must be positive (m)");
  require(p.insert_speed_m_s >= 0, "dem.insert_speed", p.insert_speed_m_s, "must be >= 0 (m/s, downward)");
  require(p.lattice_spacing_d >= 1.0, "dem.lattice_spacing", p.lattice_spacing_d,
          "must be >= 1 (grain diameters; the lattice must not overlap)");
  require(p.initial_speed_m_s >= 0, "dem.initial_speed", p.initial_speed_m_s, "must be >= 0 (m/s)");
  if (p.dt_s) require(*p.dt_s > 0, "dem.dt", *p.dt_s, "must be positive (s)");
  require(p.steps_per_contact >= kMinStepsPerContact && p.steps_per_contact <= 1e4, "dem.steps_per_contact",
          p.steps_per_contact, "must be in [15, 1e4] (fewer steps do not resolve a collision)");
  if (p.skin_m) require(*p.skin_m > 0, "dem.skin", *p.skin_m, "must be positive (m)");
  require(p.settle_time_s >= 0, "dem.settle_time", p.settle_time_s, "must be >= 0 (s)");
  require(p.max_time_s > 0, "dem.max_time", p.max_time_s, "must be positive (s)");
  require(p.settle_unbalanced >= 0, "dem.settle_unbalanced", p.settle_unbalanced, "must be >= 0");
  require(p.settle_kinetic >= 0, "dem.settle_kinetic", p.settle_kinetic, "must be >= 0");
  require(p.average_time_s >= 0, "dem.average_time", p.average_time_s, "must be >= 0 (s)");
  require(p.sample_every >= 1, "dem.sample_every", p.sample_every, "must be >= 1 (steps)");
  require(p.output_every >= 1, "dem.output_every", p.output_every, "must be >= 1 (steps)");
  if (p.discharge_at_s)
    require(*p.discharge_at_s >= 0, "dem.discharge_at", *p.discharge_at_s, "must be >= 0 (s)");
  require(p.discharge_time_s > 0, "dem.discharge_time", p.discharge_time_s, "must be positive (s)");
  require(p.window_time_s > 0, "dem.window_time", p.window_time_s, "must be positive (s)");
  if (p.band_height_m)
    require(*p.band_height_m > 0, "dem.band_height", *p.band_height_m, "must be positive (m)");
}

RadiusDistribution grain_sizes(const DemParams& p, double d_m) {
  if (p.sizes.r_max_m > 0.0 || !p.sizes.radii.empty()) return p.sizes;
  RadiusDistribution one;
  one.r_min_m = one.r_max_m = 0.5 * d_m;
  return one;
}

double resolve_time_step(const DemParams& p, double t_contact_s) {
  const double limit = t_contact_s / kMinStepsPerContact;
  if (!p.dt_s) return t_contact_s / p.steps_per_contact;
  if (*p.dt_s > limit)
    throw InputError("dem.dt = " + num(*p.dt_s) + " s exceeds t_contact/" + num(kMinStepsPerContact) + " = " +
                     num(limit) + " s (t_contact = " + num(t_contact_s) + " s)");
  return *p.dt_s;
}

}  // namespace silo::dem
