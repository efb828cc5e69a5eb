#pragma once
// The typed, validated configuration of one run (DESIGN §8): one silo, one
// material, the reference options and the output switches. Model sections
// ([ca], [deposit], [dem], ...) are read by their own modules' readers.

#include <cstdint>
#include <string>
#include <vector>

#include "silo/common/error.hpp"
#include "silo/common/radii.hpp"
#include "silo/geometry/shapes.hpp"
#include "silo/geometry/silo_geometry.hpp"
#include "silo/io/raw_config.hpp"
#include "silo/material/material.hpp"
#include "silo/reference/janssen.hpp"

namespace silo::io {

struct ReferenceConfig {
  reference::KRule K_rule = reference::KRule::jaky;
  // Solid fraction used for the bulk unit weight gamma = rho_s g packing when
  // neither material.unit_weight nor a named material gives gamma. A model
  // replaces it by the packing it actually has (FCC 0.7405 for the CA).
  double packing_fraction = 0.6;
  int points = 41;  // depth samples of `silo janssen`, from the surface to the floor
};

struct OutputConfig {
  bool vtk = false;
  bool plot = false;
};

struct Config {
  RawConfig raw;  // echoed into summaries
  std::string shape;
  geometry::SiloGeometry silo;
  material::Material material;
  ReferenceConfig reference;
  OutputConfig output;
};

// Throws InputError naming key, value and origin for: unknown keys, malformed
// numbers, out-of-range values, invalid polygons and outlets.
Config build_config(const RawConfig& raw);

// Typed readers shared by every module's section reader. Each names the key,
// the value and its origin on error. `fallback` is used if the key is absent.
double read_double(const RawConfig& raw, const std::string& key, double fallback);
int read_int(const RawConfig& raw, const std::string& key, int fallback);
std::uint64_t read_uint64(const RawConfig& raw, const std::string& key, std::uint64_t fallback);
bool read_bool(const RawConfig& raw, const std::string& key, bool fallback);
std::string read_word(const RawConfig& raw, const std::string& key, const std::string& fallback);
bool has_key(const RawConfig& raw, const std::string& key);
// "a, b, c": finite numbers separated by commas.
std::vector<double> read_number_list(const RawConfig& raw, const std::string& key,
                                     const std::vector<double>& fallback);
// "key = value (origin)" for messages about a value that parsed but is out of range.
std::string describe(const RawConfig& raw, const std::string& key);
// The grain sizes of `section` ("deposit", "dem"): `<section>.radii` (a listed
// distribution "r1 w1, r2 w2, ...", radius m and number weight, weight 1 if
// omitted), or `<section>.r_min` / `.r_max` (uniform; absent: the defaults).
// Refuses both forms together, non-positive or non-finite entries and
// r_max < r_min, naming the key, the value and its origin.
RadiusDistribution read_radius_distribution(const RawConfig& raw, const std::string& section,
                                            double r_min_default_m, double r_max_default_m);
// The list form alone: `key` = "r1 w1, r2 w2, ...", each class one or two
// finite numbers, both positive, the weights' sum finite.
std::vector<RadiusClass> parse_radius_list(const RawConfig& raw, const std::string& key);
// The modules below io name their keys and values but not where they came
// from: "dem.dt = 0.0002 s exceeds ..." or "silo.outlet_x/outlet_y/outlet_size:
// the circular outlet ...". This appends the origin ("file:line" or "--set")
// of each key so named that the config gives; `e` unchanged if none.
InputError with_origin(const RawConfig& raw, const InputError& e);

// The CA and the deposition model fill the prismatic part over a flat floor
// only (DESIGN §1): a silo with a hopper is refused with exit 2, naming the
// keys, rather than computed silently as a flat-floored box (issue 16).
void require_flat_floor(const Config& c, const char* model);

// The geometrically similar silo (issue 17's coarsening): every length of the
// silo and of the positions the models take (fill points, the heap's apex,
// fill and insertion heights) times s, the grains and the material kept.
// Each scaled value's origin says so. Keys that count grains or layers are
// the caller's to set.
RawConfig scale_lengths(const RawConfig& raw, double s);

// Bulk unit weight for the Janssen reference and how it was chosen.
struct UnitWeight {
  double gamma_N_m3 = 0.0;
  std::string source;  // "material.unit_weight", "EN 1991-4 Table E.1 mean", "rho_s g packing ..."
};
UnitWeight reference_unit_weight(const Config& c, double packing_fraction);

}  // namespace silo::io
