#include <cmath>
#include <string>

#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/element/element.hpp"

namespace silo::element {
namespace {

void require(bool ok, const std::string& key, double value, const std::string& limit) {
  if (!ok) throw InputError(key + " = " + number_text(value, 6) + ": " + limit);
}

void require_stresses(const std::vector<double>& v, const std::string& key) {
  if (v.empty()) throw InputError(key + ": needs at least one stress (Pa)");
  for (double s : v) require(std::isfinite(s) && s > 0.0, key, s, "every stress must be positive (Pa)");
}

}  // namespace

void validate(const ElementParams& e) {
  require(e.grains >= 8 && e.grains <= 2000000, "element.grains", double(e.grains), "must be in [8, 2e6]");
  require(e.inertial_number > 0.0 && e.inertial_number <= 1e-2, "element.inertial_number", e.inertial_number,
          "must be in (0, 0.01] (a quasi-static test needs I < 1e-3)");
  require(e.prep_inertial_number > 0.0 && e.prep_inertial_number <= 0.1, "element.prep_inertial_number",
          e.prep_inertial_number, "must be in (0, 0.1]");
  if (e.prep_friction)
    require(*e.prep_friction >= 0.0 && *e.prep_friction <= 10.0, "element.prep_friction", *e.prep_friction,
            "must be in [0, 10]");
  require_stresses(e.stresses_Pa, "element.stresses");
  for (std::size_t k = 1; k < e.stresses_Pa.size(); ++k)
    require(e.stresses_Pa[k] > e.stresses_Pa[k - 1], "element.stresses", e.stresses_Pa[k],
            "the levels must increase");
  require_stresses(e.confining_Pa, "element.confining");
  require(e.max_strain > 0.0 && e.max_strain <= 0.5, "element.max_strain", e.max_strain,
          "must be in (0, 0.5]");
  require_stresses(e.wave_pressures_Pa, "element.wave_pressures");
  for (std::size_t k = 1; k < e.wave_pressures_Pa.size(); ++k)
    require(e.wave_pressures_Pa[k] > e.wave_pressures_Pa[k - 1], "element.wave_pressures",
            e.wave_pressures_Pa[k], "the pressures must increase (one sample is loaded through them)");
  require(e.wave_speed > 0.0 && e.wave_speed <= 0.05, "element.wave_speed", e.wave_speed,
          "must be in (0, 0.05] (the piston's speed over sqrt(p / rho_s): a small strain)");
  if (e.wave_laws.empty()) throw InputError("element.wave_laws: needs at least one contact law");
  require(e.tolerance > 0.0 && e.tolerance <= 0.2, "element.tolerance", e.tolerance, "must be in (0, 0.2]");
  require(e.max_time_s > 0.0 && e.max_time_s <= 1000.0, "element.max_time", e.max_time_s,
          "must be in (0, 1000] s");
}

}  // namespace silo::element
