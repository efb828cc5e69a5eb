#include "silo/io/deposit_config.hpp"

#include <cmath>
#include <string>

#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/config_words.hpp"

namespace silo::io {
namespace {

constexpr double kMaxGrains = 5e7;  // ~150 bytes per grain: 7.5 GB

}  // namespace

DepositSetup read_deposit_setup(const Config& c) {
  const RawConfig& raw = c.raw;
  const auto& section = c.silo.section;
  const double d = c.material.grain_diameter_m;
  DepositSetup s;
  auto& p = s.params;
  static_cast<RadiusDistribution&>(p) = read_radius_distribution(raw, "deposit", 0.45 * d, 0.55 * d);
  if (2.0 * p.max_radius_m() >= section.inscribed_diameter_m())
    throw InputError(describe(raw, has_key(raw, "deposit.radii") ? "deposit.radii" : "deposit.r_max") +
                     ": the largest grain does not fit in the section (d_c = " +
                     std::to_string(section.inscribed_diameter_m()) + " m)");
  p.fill = read_keyword(raw, "deposit.fill", deposit_fill_words, deposit::Fill::rain);
  for (const char* k : {"deposit.fill_x", "deposit.fill_y"})
    if (has_key(raw, k) && p.fill != deposit::Fill::point)
      throw InputError(describe(raw, k) + ": only used with deposit.fill = point");
  const Vec2 centre = section.central_point();
  p.fill_point =
      Vec2(read_double(raw, "deposit.fill_x", centre.x()), read_double(raw, "deposit.fill_y", centre.y()));
  if (p.fill == deposit::Fill::point &&
      (!section.contains(p.fill_point) || section.distance_to_wall_m(p.fill_point) < p.max_radius_m()))
    throw InputError(describe(raw, "deposit.fill_x") + ", " + describe(raw, "deposit.fill_y") +
                     ": the inlet must lie inside the section, at least the largest radius from the wall");
  p.wall = read_keyword(raw, "deposit.wall", deposit_wall_words, deposit::WallModel::spheres);
  p.fill_height_m = read_double(raw, "deposit.fill_height", c.silo.height_m);
  if (!(p.fill_height_m > 0.0) || p.fill_height_m > c.silo.height_m)
    throw InputError(describe(raw, "deposit.fill_height") + ": must be in (0, silo.height]");
  const double to_fill = std::ceil(section.area_m2() * p.fill_height_m * 0.6 / p.mean_volume_m3());
  if (has_key(raw, "deposit.grains")) {
    const int n = read_int(raw, "deposit.grains", 0);
    if (n < 1 || n > kMaxGrains) throw InputError(describe(raw, "deposit.grains") + ": must be in [1, 5e7]");
    p.grains = n;
  } else {
    // Negated, so that a NaN is refused too; the count is a double for the
    // message (tiny radii make it beyond any integer type, even inf).
    if (!(to_fill <= kMaxGrains))
      throw InputError("deposit.grains is required: filling " + describe(raw, "deposit.fill_height") +
                       " with grains of " +
                       describe(raw, has_key(raw, "deposit.radii") ? "deposit.radii" : "deposit.r_min") +
                       " takes about " + number_text(to_fill, 3) + " grains, above the limit of 5e7");
    p.grains = static_cast<std::int64_t>(to_fill);
  }
  p.max_roll_steps = read_int(raw, "deposit.max_roll_steps", 200);
  if (p.max_roll_steps < 4 || p.max_roll_steps > 1000000)
    throw InputError(describe(raw, "deposit.max_roll_steps") + ": must be in [4, 1e6]");
  p.friction = read_bool(raw, "deposit.friction", true);
  s.forces.density_kg_m3 = c.material.density_kg_m3;
  s.forces.gravity_m_s2 = gravity_m_s2;
  s.forces.friction = p.friction;
  s.forces.mu = c.material.mu();
  s.forces.mu_w = c.material.mu_w();
  deposit::validate(p, section);
  return s;
}

}  // namespace silo::io
