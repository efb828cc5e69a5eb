#include "silo/io/ca_config.hpp"

#include <cmath>
#include <sstream>

#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/common/vec.hpp"
#include "silo/io/config_words.hpp"

namespace silo::io {
namespace {

// The lattice's friction coefficients are the material's unless the config
// gives the automaton its own (calibrated, docs/calibration.md): tan of the
// angle in degrees, in [0, 89].
double lattice_friction(const RawConfig& raw, const char* key, double material_mu) {
  if (!has_key(raw, key)) return material_mu;
  const double deg = read_double(raw, key, 0.0);
  if (!(deg >= 0.0 && deg <= 89.0))
    throw InputError(describe(raw, key) +
                     ": must be in [0, 89] degrees (toward 90 deg the coefficient tan(phi) grows without "
                     "bound)");
  return std::tan(deg_to_rad(deg));
}

}  // namespace

CaSetup read_ca_setup(const Config& c, const char* default_rule) {
  const RawConfig& raw = c.raw;
  CaSetup s;
  try {
    s.params.rule = ca::parse_rule(read_word(raw, "ca.rule", default_rule));
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (" + describe(raw, "ca.rule") + ")");
  }
  s.supports = read_int(raw, "ca.supports", 3);
  if (s.supports != 3 && s.supports != 6)
    throw InputError(describe(raw, "ca.supports") + ": expected 3 or 6");
  s.lattice.supports = s.supports;
  s.lattice.wall = read_keyword(raw, "ca.wall", ca_wall_words, ca::WallMode::grains);
  s.lattice.grain_diameter_m = c.material.grain_diameter_m;
  s.lattice.mu = lattice_friction(raw, "ca.friction_angle", c.material.mu());
  s.lattice.mu_w = lattice_friction(raw, "ca.wall_friction_angle", c.material.mu_w());
  // Beyond tan(phi) = sqrt 2 (phi = 54.74 deg, the complement of the
  // contacts' 35.26 deg off the vertical) a contact's frictional part can
  // point it upward: a support would be pulled up and p_v turn negative.
  if (s.lattice.mu > std::sqrt(2.0) * (1 + 1e-12))
    throw InputError(
        describe(raw, has_key(raw, "ca.friction_angle") ? "ca.friction_angle" : "material.friction_angle") +
        ": above 54.74 deg the lattice's contacts (35.26 deg off the vertical) could pull their "
        "supports up; the automaton needs tan(phi) <= sqrt 2");
  s.lattice.periodic = read_bool(raw, "ca.periodic", false);
  if (s.lattice.periodic && c.shape != "rectangle" && c.shape != "square")
    throw InputError(describe(raw, "ca.periodic") + ": only for silo.shape = rectangle or square");
  if (s.lattice.wall == ca::WallMode::smooth && s.lattice.mu_w > s.lattice.mu)
    throw InputError(describe(raw, has_key(raw, "ca.wall_friction_angle") ? "ca.wall_friction_angle"
                                                                          : "material.wall_friction_angle") +
                     ": above the lattice's friction angle; a smooth wall rougher than the solid would shear "
                     "the solid, not the wall (use ca.wall = grains)");
  if (ca::info(s.params.rule).scalar && s.lattice.wall == ca::WallMode::smooth)
    throw InputError(describe(raw, "ca.rule") + ": a scalar rule needs ca.wall = grains");
  s.params.surface = read_keyword(raw, "ca.surface", ca_surface_words, ca::Surface::flat);
  const geometry::SiloSection& sec = c.silo.section;
  const Vec2 fill_point = sec.central_point();
  s.params.heap_apex =
      Vec2(read_double(raw, "ca.heap_x", fill_point.x()), read_double(raw, "ca.heap_y", fill_point.y()));
  if ((has_key(raw, "ca.heap_x") || has_key(raw, "ca.heap_y")) && s.params.surface != ca::Surface::heap)
    throw InputError(describe(raw, has_key(raw, "ca.heap_x") ? "ca.heap_x" : "ca.heap_y") +
                     ": only used with ca.surface = heap");
  if (s.params.surface == ca::Surface::heap && !sec.contains(s.params.heap_apex))
    throw InputError(describe(raw, "ca.heap_x") + ", " + describe(raw, "ca.heap_y") +
                     ": apex outside the section");
  s.params.repose_angle_deg = c.material.repose_angle_deg;
  s.params.lateral_ratio = read_double(raw, "ca.lateral_ratio", 0.0);
  if (!(s.params.lateral_ratio >= 0.0 && s.params.lateral_ratio <= 3.0))
    throw InputError(describe(raw, "ca.lateral_ratio") +
                     ": must be in [0, 3] (sigma_h / sigma_v of the in-layer contacts)");
  const double lateral_R = read_double(raw, "ca.lateral_depth", 0.0);
  if (!(lateral_R >= 0.0 && lateral_R <= 100.0))
    throw InputError(describe(raw, "ca.lateral_depth") + ": must be in [0, 100] (depths in A/U)");
  s.params.lateral_depth_m = lateral_R * c.silo.section.hydraulic_radius_m();
  s.params.lateral_ratio_surface = read_double(raw, "ca.lateral_ratio_surface", s.params.lateral_ratio);
  if (!(s.params.lateral_ratio_surface >= 0.0 && s.params.lateral_ratio_surface <= 3.0))
    throw InputError(describe(raw, "ca.lateral_ratio_surface") + ": must be in [0, 3] (sigma_h / sigma_v)");
  if (has_key(raw, "ca.lateral_ratio_surface") && !(lateral_R > 0.0))
    throw InputError(describe(raw, "ca.lateral_ratio_surface") +
                     ": needs ca.lateral_depth > 0 (the depth over which it runs to ca.lateral_ratio)");
  const char* lateral_key = s.params.lateral_ratio > 0.0 ? "ca.lateral_ratio" : "ca.lateral_ratio_surface";
  if (s.params.any_lateral() && s.params.surface == ca::Surface::heap)
    throw InputError(describe(raw, lateral_key) +
                     ": not with ca.surface = heap (the lateral stress near a free slope is not the bed's)");
  if (s.params.any_lateral() && ca::info(s.params.rule).scalar)
    throw InputError(describe(raw, lateral_key) + ": ca.rule = " + ca::to_string(s.params.rule) +
                     " is scalar, it carries vertical loads only");
  s.lattice.in_layer_contacts = s.params.any_lateral();
  const double mobilisation_R = read_double(raw, "ca.wall_mobilisation", 0.0);
  if (!(mobilisation_R >= 0.0 && mobilisation_R <= 100.0))
    throw InputError(describe(raw, "ca.wall_mobilisation") + ": must be in [0, 100] (depths in A/U)");
  if (mobilisation_R > 0.0 && s.lattice.wall != ca::WallMode::smooth)
    throw InputError(describe(raw, "ca.wall_mobilisation") +
                     ": only for ca.wall = smooth (a wall of grains takes the grains' friction)");
  s.params.wall_mobilisation_m = mobilisation_R * c.silo.section.hydraulic_radius_m();
  s.params.wall_mobilisation_surface = read_double(raw, "ca.wall_mobilisation_surface", 0.0);
  if (!(s.params.wall_mobilisation_surface >= -1.0 && s.params.wall_mobilisation_surface <= 1.0))
    throw InputError(describe(raw, "ca.wall_mobilisation_surface") +
                     ": must be in [-1, 1] (the fraction of tan(phi_w) mobilised at the surface)");
  if (s.params.wall_mobilisation_surface != 0.0 && !(mobilisation_R > 0.0))
    throw InputError(describe(raw, "ca.wall_mobilisation_surface") +
                     ": needs ca.wall_mobilisation > 0 (the depth over which it grows to the full limit)");
  const double h = c.material.grain_diameter_m * std::sqrt(2.0 / 3.0);
  const double fill_layers = std::floor(c.silo.height_m / h * (1 + 1e-12));
  if (fill_layers > 1e8) throw InputError(describe(raw, "silo.height") + ": more than 1e8 grain layers");
  s.params.layers = read_int(raw, "ca.layers", static_cast<int>(fill_layers));
  if (s.params.layers < 1 || s.params.layers > 100000000)
    throw InputError(describe(raw, "ca.layers") + ": must be in [1, 1e8]");
  s.params.random_max_tries = read_int(raw, "ca.random_tries", 16);
  if (s.params.random_max_tries < 1 || s.params.random_max_tries > 1000000)
    throw InputError(describe(raw, "ca.random_tries") + ": must be in [1, 1e6]");
  s.params.grain_weight_N = c.material.grain_mass_kg() * gravity_m_s2;
  // One layer holds A / (d^2 sqrt(3)/2) sites. Their memory is the command's
  // check (io/footprint.hpp); here the lattice's 32-bit cell indices bound
  // them, with room for the rows' ends.
  const double sites =
      c.silo.section.area_m2() / (c.material.grain_diameter_m * c.material.grain_diameter_m * 0.866);
  if (sites > 1e9)
    throw InputError(describe(raw, "material.grain_diameter") + ": " + number_text(sites, 3) +
                     " lattice sites per layer exceed the 1e9 of the lattice's 32-bit cell indices");
  return s;
}

EnsembleSetup read_ensemble_setup(const Config& c) {
  const RawConfig& raw = c.raw;
  EnsembleSetup e;
  e.runs = read_int(raw, "ensemble.runs", 100);
  if (e.runs < 1 || e.runs > 10000000)
    throw InputError(describe(raw, "ensemble.runs") + ": must be in [1, 1e7]");
  e.exact_runs = read_int(raw, "ensemble.exact_runs", ca::default_exact_runs);
  if (e.exact_runs < 0 || e.exact_runs > 10000000)
    throw InputError(describe(raw, "ensemble.exact_runs") + ": must be in [0, 1e7]");
  if (has_key(raw, "ensemble.quantiles")) {
    e.quantiles.clear();
    std::stringstream ss(read_word(raw, "ensemble.quantiles", ""));
    std::string item;
    while (std::getline(ss, item, ',')) {
      RawConfig one;
      one.set("ensemble.quantiles", item, raw.find("ensemble.quantiles")->origin);
      const double q = read_double(one, "ensemble.quantiles", 0.0);
      if (!(q > 0.0 && q < 1.0))
        throw InputError(describe(raw, "ensemble.quantiles") + ": each quantile must lie in (0, 1), got " +
                         item);
      e.quantiles.push_back(q);
    }
    if (e.quantiles.empty()) throw InputError(describe(raw, "ensemble.quantiles") + ": empty list");
  }
  return e;
}

double lattice_packing(const ca::Lattice& lattice) {
  const double d = lattice.d();
  const double grains =
      static_cast<double>(lattice.material_sites(0) + lattice.material_sites(1) + lattice.material_sites(2)) /
      3.0;
  return grains * (3.14159265358979323846 * d * d * d / 6.0) / (lattice.area_m2() * lattice.h());
}

double carried_packing(const Config& c, const ca::Lattice& lattice, ca::CaParams& params) {
  const double own = lattice_packing(lattice);
  if (!has_key(c.raw, "ca.packing_fraction")) return own;
  const double phi = read_double(c.raw, "ca.packing_fraction", own);
  if (!(phi > 0.0 && phi <= 0.7405))
    throw InputError(describe(c.raw, "ca.packing_fraction") +
                     ": must be in (0, 0.7405] (0.7405 = densest sphere packing)");
  params.grain_weight_N *= phi / own;
  return phi;
}

}  // namespace silo::io
