#include "silo/io/deposit_config.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/config_words.hpp"

namespace silo::io {
namespace {

constexpr double kMaxGrains = 5e7;  // ~150 bytes per grain: 7.5 GB

}  // namespace

std::vector<deposit::RadiusClass> parse_radii(const RawConfig& raw) {
  std::vector<deposit::RadiusClass> out;
  std::stringstream ss(read_word(raw, "deposit.radii", ""));
  std::string item;
  while (std::getline(ss, item, ',')) {
    // One or two whole numbers: a stream's >> would take "0.002 w" as the
    // radius with weight 1, and "0.002x" as 0.002.
    std::istringstream in(item);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    if (words.empty()) throw InputError(describe(raw, "deposit.radii") + ": expected \"r1 w1, r2 w2, ...\"");
    deposit::RadiusClass c;
    const auto number = [](const std::string& w, double& v) {
      const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
      return ec == std::errc() && ptr == w.data() + w.size() && std::isfinite(v);
    };
    if (words.size() > 2 || !number(words[0], c.radius_m) ||
        (words.size() == 2 && !number(words[1], c.weight)) || !(c.radius_m > 0.0) || !(c.weight > 0.0))
      throw InputError(describe(raw, "deposit.radii") + ": '" + trim(item) +
                       "' is not 'radius weight' with both positive numbers");
    out.push_back(c);
  }
  if (out.empty()) throw InputError(describe(raw, "deposit.radii") + ": empty list");
  double sum = 0.0;
  for (const auto& c : out) sum += c.weight;
  if (!std::isfinite(sum))
    throw InputError(describe(raw, "deposit.radii") + ": the weights sum to " + number_text(sum) +
                     "; they are relative, give smaller ones");
  return out;
}

DepositSetup read_deposit_setup(const Config& c) {
  const RawConfig& raw = c.raw;
  const auto& section = c.silo.section;
  const double d = c.material.grain_diameter_m;
  DepositSetup s;
  auto& p = s.params;
  if (has_key(raw, "deposit.radii")) {
    for (const char* k : {"deposit.r_min", "deposit.r_max"})
      if (has_key(raw, k)) throw InputError(describe(raw, k) + ": not used together with deposit.radii");
    p.radii = parse_radii(raw);
  } else {
    p.r_min_m = read_double(raw, "deposit.r_min", 0.45 * d);
    p.r_max_m = read_double(raw, "deposit.r_max", std::max(0.55 * d, p.r_min_m));
    if (!(p.r_min_m > 0.0)) throw InputError(describe(raw, "deposit.r_min") + ": must be positive (m)");
    if (p.r_max_m < p.r_min_m)
      throw InputError(describe(raw, "deposit.r_max") + ": below " + describe(raw, "deposit.r_min"));
  }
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
