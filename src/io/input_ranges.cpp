#include "silo/io/input_ranges.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "silo/common/vec.hpp"

namespace silo::io {
namespace {

constexpr double no_value = std::numeric_limits<double>::quiet_NaN();
constexpr double unbounded = std::numeric_limits<double>::infinity();

// Section lengths are read as written: the section keeps only its vertices.
double given(const Config& c, const char* key) { return read_double(c.raw, key, no_value); }

double bbox_larger_side_m(const Config& c, const char*) {
  if (c.shape != "polygon") return no_value;  // the shape's own length key has its row
  const Vec2 extent = c.silo.section.bbox_max() - c.silo.section.bbox_min();
  return std::max(extent.x(), extent.y());
}

double grains_across(const Config& c, const char*) {
  return c.silo.section.inscribed_diameter_m() / c.material.grain_diameter_m;
}

const char* const section_why =
    "silos and laboratory models span about 0.05 to 100 m; a larger value is likely in mm";
const char* const angle_why =
    "friction and repose angles of granular solids lie between about 10 and 50 deg; below 5 deg the value "
    "is likely in radians";

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string with_unit(double v, const char* unit) {
  return format_number(v) + (*unit ? std::string(" ") + unit : "");
}

std::string interval(const InputRange& r) {
  if (r.high == unbounded) return "at least " + with_unit(r.low, r.unit);
  return format_number(r.low) + " to " + with_unit(r.high, r.unit);
}

// "key = value (origin)" as written; the value the run uses where the key is absent.
std::string stated(const Config& c, const InputRange& r, double value) {
  if (has_key(c.raw, r.key)) return describe(c.raw, r.key);
  return std::string(r.key) + " = " + with_unit(value, r.unit) + " (default)";
}

}  // namespace

const std::vector<InputRange>& input_ranges() {
  static const std::vector<InputRange> table{
      {"silo.diameter", "", 0.01, 200, "m", section_why, given},
      {"silo.width", "", 0.01, 200, "m", section_why, given},
      {"silo.depth", "", 0.01, 200, "m", section_why, given},
      {"silo.side", "", 0.01, 200, "m", section_why, given},
      {"silo.vertices", "the larger side of its bounding box", 0.01, 200, "m", section_why,
       bbox_larger_side_m},
      {"silo.height", "", 0.01, 200, "m",
       "walls stand about 0.05 to 100 m high; a larger value is likely in mm",
       [](const Config& c, const char*) { return c.silo.height_m; }},
      {"material.grain_diameter", "", 1e-5, 0.1, "m",
       "grains run from fine powders (about 1e-5 m) to coarse ore (about 0.1 m); outside, mm or um were "
       "likely meant",
       [](const Config& c, const char*) { return c.material.grain_diameter_m; }},
      {"material.grain_diameter", "grains across the section d_c / d", 5, unbounded, "",
       "fewer than 5 grains across make a column of grains, not a bulk solid: Janssen and EN 1991-4 do not "
       "apply and the CA lattice has a handful of sites per layer",
       grains_across},
      {"material.density", "", 100, 20000, "kg/m^3",
       "solid densities run from about 100 (light organics) to 19300 kg/m^3 (tungsten); outside, g/cm^3 "
       "were likely meant",
       [](const Config& c, const char*) { return c.material.density_kg_m3; }},
      {"material.unit_weight", "", 1e3, 2e5, "N/m^3",
       "bulk unit weights run from about 1 to 200 kN/m^3 (EN 1991-4 Table E.1: 6 to 22); a smaller value is "
       "likely in kN/m^3",
       given},
      {"material.friction_angle", "", 5, 60, "deg", angle_why,
       [](const Config& c, const char*) { return c.material.friction_angle_deg; }},
      {"material.wall_friction_angle", "", 5, 60, "deg", angle_why,
       [](const Config& c, const char*) { return c.material.wall_friction_angle_deg; }},
      {"material.repose_angle", "", 5, 60, "deg", angle_why,
       [](const Config& c, const char*) { return c.material.repose_angle_deg; }},
  };
  return table;
}

std::vector<std::string> range_warnings(const Config& c) {
  std::vector<std::string> out;
  for (const auto& r : input_ranges()) {
    const double v = r.value(c, r.key);
    if (std::isnan(v) || (v >= r.low && v <= r.high)) continue;
    const std::string what = *r.quantity ? stated(c, r, no_value) + ": " + r.quantity + " = " +
                                               with_unit(v, r.unit) + ", plausibly "
                                         : stated(c, r, v) + " is outside the plausible range of ";
    out.push_back(what + interval(r) + " (" + r.why + ")");
  }
  return out;
}

}  // namespace silo::io
