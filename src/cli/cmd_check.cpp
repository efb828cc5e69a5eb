// `silo check`: reads every section as the commands read it and prints the
// derived geometry and each model's set-up, without running one.

#include <cstdio>

#include "cli.hpp"
#include "silo/io/config_words.hpp"
#include "silo/io/element_config.hpp"
#include "silo/io/references.hpp"

namespace silo::cli {

namespace {

bool section_present(const io::Config& c, const char* prefix) {
  const auto it = c.raw.values.lower_bound(prefix);
  return it != c.raw.values.end() && it->first.rfind(prefix, 0) == 0;
}

}  // namespace

Sections read_sections(const io::Config& c) {
  Sections r;
  // A [deposit] section is validated against the silo and material (it
  // needs both for its grain count; without one `silo deposit` does not run).
  r.has_deposit = section_present(c, "deposit.");
  if (r.has_deposit) r.deposit = io::read_deposit_setup(c);
  // The automaton's keys (all defaulted) too: `silo ca` runs on every config.
  r.ca = io::read_ca_setup(c);
  // [dem]: its parameters and their limits (the time step against the
  // contact time and the insertion rate need the engine, which `silo dem`
  // checks before it runs); [compare] and [calibrate] as those commands read them.
  r.has_dem = section_present(c, "dem.");
  r.dem = io::read_dem_params(c);
  check_compare_keys(c);
  r.has_calibrate = section_present(c, "calibrate.");
  r.calibrate = read_calibrate_keys(c);
  io::read_element_params(c);  // [element]: its limits, as silo element reads them
  return r;
}

namespace {

void print_geometry(const io::Config& c, const io::ReferenceSetup& ref) {
  const auto& s = c.silo.section;
  std::printf("section        %s, %zu vertices, %s\n", c.shape.c_str(), s.vertices().size(),
              s.is_convex() ? "convex" : "non-convex");
  std::printf("area A         %.6g m^2\n", s.area_m2());
  std::printf("perimeter U    %.6g m\n", s.perimeter_m());
  std::printf("A/U            %.6g m\n", s.hydraulic_radius_m());
  std::printf("d_c            %.6g m (largest inscribed circle)\n", s.inscribed_diameter_m());
  std::printf("bounding box   [%.6g, %.6g] x [%.6g, %.6g] m\n", s.bbox_min().x(), s.bbox_max().x(),
              s.bbox_min().y(), s.bbox_max().y());
  std::printf("wall height H  %.6g m, h_c/d_c = %.4g (%s)\n", c.silo.height_m,
              c.silo.height_m / s.inscribed_diameter_m(), reference::to_string(ref.slenderness));
  if (c.silo.has_hopper())
    std::printf("hopper         height %.6g m, outlet %.6g m, half-angle %.4g deg\n", c.silo.hopper_height_m,
                c.silo.hopper_outlet_m, c.silo.hopper_half_angle_deg());
  else
    std::printf("floor          flat\n");
  if (c.silo.outlet.shape != geometry::OutletShape::none)
    std::printf("outlet         %s, size %.6g m at (%.6g, %.6g) m\n",
                word_of(io::outlet_shape_words, c.silo.outlet.shape), c.silo.outlet.size_m,
                c.silo.outlet.centre.x(), c.silo.outlet.centre.y());
}

void print_material(const io::Config& c, const io::ReferenceSetup& ref) {
  std::printf(
      "material       %s: d = %.4g m, rho_s = %.6g kg/m^3, phi = %.4g deg, phi_w = %.4g deg, phi_r = %.4g "
      "deg\n",
      c.material.name.empty() ? "custom" : c.material.name.c_str(), c.material.grain_diameter_m,
      c.material.density_kg_m3, c.material.friction_angle_deg, c.material.wall_friction_angle_deg,
      c.material.repose_angle_deg);
  std::printf("Janssen        gamma = %.6g N/m^3 (%s), K = %.4g (%s), mu_w = %.4g, z0 = %.6g m\n",
              ref.gamma.gamma_N_m3, ref.gamma.source.c_str(), ref.janssen.K,
              reference::to_string(c.reference.K_rule), ref.janssen.mu_w,
              reference::janssen_depth_m(ref.janssen));
}

void print_models(const io::Config& c, const Sections& r) {
  if (c.silo.has_hopper())
    std::printf("ca             not applicable: the automaton and the deposition model need a flat floor\n");
  else
    std::printf("ca             %d layers, rule %s, wall %s, %s surface\n", r.ca.params.layers,
                ca::to_string(r.ca.params.rule), word_of(io::ca_wall_words, r.ca.lattice.wall),
                word_of(io::ca_surface_words, r.ca.params.surface));
  if (r.has_deposit)
    std::printf("deposit        %lld grains, r %.4g-%.4g m, %s fill, wall %s, %s\n",
                static_cast<long long>(r.deposit.params.grains), r.deposit.params.min_radius_m(),
                r.deposit.params.max_radius_m(), word_of(io::deposit_fill_words, r.deposit.params.fill),
                word_of(io::deposit_wall_words, r.deposit.params.wall),
                r.deposit.forces.friction ? "friction (no lift)" : "frictionless");
  if (r.has_dem)
    std::printf("dem            %llu grains, %s insertion, %s contact, mu = %.4g, mu_w = %.4g\n",
                static_cast<unsigned long long>(r.dem.grains), r.dem.insert.c_str(), r.dem.contact.c_str(),
                r.dem.friction, r.dem.wall_friction);
  if (r.has_calibrate)
    std::printf("calibrate      %d runs per ensemble, resolution %.4g deg, bands of %.4g m\n",
                r.calibrate.runs, r.calibrate.resolution_deg, r.calibrate.band_height_m);
}

}  // namespace

int run_check(const CommonOptions& opts) {
  const io::Config c = load_config(opts);
  const auto ref = io::make_reference_setup(c, c.reference.packing_fraction, io::UnitWeightBasis::config);
  const Sections sections = read_sections(c);
  std::printf("config %s: valid\n", c.raw.file.c_str());
  print_geometry(c, ref);
  print_material(c, ref);
  print_models(c, sections);
  return 0;
}

}  // namespace silo::cli
