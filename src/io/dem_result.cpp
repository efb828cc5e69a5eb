#include "silo/io/dem_result.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "silo/dem/discharge.hpp"
#include "silo/dem/repose.hpp"
#include "silo/io/dem_discharge.hpp"
#include "silo/io/output.hpp"
#include "silo/io/references.hpp"
#include "silo/io/summary.hpp"

namespace silo::io {

// A settled bed's wall and floor forces carry its weight to within the
// window's residual motion: the stop test asks for an unbalanced-force ratio
// below 1 % (dem.settle_unbalanced), and a bed that passes it balances far
// better (measured: 5.5e-5 for configs/goda_ebert.ini's 2,000 grains, 3e-4
// for the dem_heap.ini heap). A larger balance error means grains still
// falling or bouncing in the window.
constexpr double kBalanceTolerance = 0.02;

void add_balance_reason(Validity& v, double balance_error) {
  if (!std::isfinite(balance_error)) {
    v.reasons.push_back("no weight in the silo to balance (no grain inserted yet, or none sampled)");
  } else if (!(std::abs(balance_error) <= kBalanceTolerance)) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "the wall and floor forces carry the weight to %.3g, more than the tolerance %g: the bed "
                  "was still moving in the averaging window",
                  balance_error, kBalanceTolerance);
    v.reasons.push_back(buf);
  }
}

namespace {

// The reasons a finished fill is not a result (issue 16).
Validity fill_validity(const dem::FillResult& r, const dem::DemParams& p, double balance_error) {
  Validity v;
  char buf[320];
  if (r.stop == dem::StopReason::time_limit) {
    std::snprintf(buf, sizeof buf,
                  "did not settle by dem.max_time = %g s: unbalanced-force ratio %.3g (settled below "
                  "dem.settle_unbalanced = %g), E_kin/(N m g d) = %.3g (below dem.settle_kinetic = %g)",
                  p.max_time_s, r.at_stop.unbalanced, p.settle_unbalanced, r.at_stop.kinetic_ratio,
                  p.settle_kinetic);
    v.reasons.push_back(buf);
  }
  if (p.insert != "lattice" && r.insert.inserted < p.grains) {
    std::snprintf(buf, sizeof buf, "only %llu of dem.grains = %llu grains were inserted",
                  static_cast<unsigned long long>(r.insert.inserted),
                  static_cast<unsigned long long>(p.grains));
    v.reasons.push_back(buf);
  }
  add_balance_reason(v, balance_error);
  return v;
}

// The summary's "discharge": the discharged mass over time, the steady mass
// flow rate and Beverloo's for a circular outlet.
nlohmann::json discharge_json(const dem::FillState& st, const Config& c, double rho_bulk, double d,
                              std::size_t grains_left) {
  const dem::FlowRate w = dem::steady_flow_rate(st.discharge_t_s, st.discharge_kg);
  const auto& o = c.silo.outlet;
  const bool circle = o.shape == geometry::OutletShape::circle;
  const double w_b = circle ? dem::beverloo_kg_s(rho_bulk, o.size_m, d) : 0.0;
  nlohmann::json j = {
      {"opened_at_s", st.discharge_open_s},
      {"discharged_kg", st.discharge_kg.empty() ? 0.0 : st.discharge_kg.back()},
      {"grains_left", grains_left},
      {"mass_flow_kg_s", w.ok ? nlohmann::json(w.kg_s) : nlohmann::json()},
      {"fit",
       {{"r2", w.r2},
        {"from_s", w.from_s - st.discharge_open_s},
        {"to_s", w.to_s - st.discharge_open_s},
        {"points", w.points}}},
      {"rule", "least-squares slope of the discharged mass between 20 % and 80 % of the total"},
      {"beverloo_kg_s", circle ? nlohmann::json(w_b) : nlohmann::json()},
      {"beverloo", "W = 0.58 rho_b sqrt(g) (D - 1.5 d)^2.5, rho_b = rho_s packing_bulk (circular outlets)"}};
  if (circle && w.ok && w_b > 0) j["ratio_to_beverloo"] = w.kg_s / w_b;
  return j;
}

nlohmann::json repose_json(const dem::Engine& engine, const dem::Inserter& in, const Config& c) {
  const dem::ReposeFit rf =
      dem::measure_repose(engine.grains(), c.silo.section, in.centre(), c.material.grain_diameter_m);
  return {{"ok", rf.ok},
          {"angle_deg", rf.ok ? nlohmann::json(rf.angle_deg) : nlohmann::json()},
          {"slope", rf.slope},
          {"apex_height_m", rf.apex_m},
          {"r2", rf.r2},
          {"rings", rf.rings},
          {"fit_from_m", rf.from_m},
          {"fit_to_m", rf.to_m},
          {"axis_m", {in.centre().x(), in.centre().y()}},
          {"rule",
           "surface height (highest grain top per ~2 d sector, mean per ring of width d) vs "
           "distance from the fill axis, least squares from 1.5 d to the toe or 2 d off the wall"}};
}

// The fill's impact pressure against the settled bed's gamma A/U: a fast
// rain lands on the growing bed with a dynamic surcharge, and the bed keeps
// its imprint (measured on the compare square: 3.6 gamma A/U at 20,000
// grains/s, wall share 0.33; 0.9 at 10,000, 0.44; docs/dem.md).
nlohmann::json insertion_json(const dem::DemParams& p, const dem::Inserter* in, const dem::InsertState& s,
                              double surface_z_m, double gamma_R_Pa) {
  nlohmann::json j = {{"mode", p.insert}};
  if (in) {
    const double q_Pa = in->impact_pressure_Pa(surface_z_m);
    j.update({{"rate_grains_s", in->rate_grains_s()},
              {"inserted", s.inserted},
              {"deferred", s.deferred},
              {"last_batch_s", s.last_insert_s},
              {"batch_steps", in->batch_steps()},
              {"slab_m", in->slab_m()},
              {"impact_pressure_Pa", q_Pa},
              {"impact_over_gamma_R", gamma_R_Pa > 0 ? nlohmann::json(q_Pa / gamma_R_Pa) : nlohmann::json()},
              {"impact_rule",
               "mass flux over the insertion region x the speed of a grain falling from the slab's middle to "
               "the settled surface; gamma = rho_s g phi_bulk, R = A/U"}});
  }
  return j;
}

// The keys a resume changed (an extended run): what they were and are.
nlohmann::json extended_json(const std::vector<ConfigChange>& changes) {
  nlohmann::json j = nlohmann::json::array();
  for (const ConfigChange& c : changes) j.push_back({{"key", c.key}, {"was", c.was}, {"now", c.now}});
  return j;
}

// The grain sizes the run drew from (dem.r_min/r_max or dem.radii).
nlohmann::json sizes_json(const RadiusDistribution& d, bool per_pair) {
  nlohmann::json j = {{"r_min_m", d.min_radius_m()},
                      {"r_max_m", d.max_radius_m()},
                      {"mean_radius_m", d.mean_radius_m()},
                      {"pair_constants", per_pair ? "per pair" : "one size"}};
  if (!d.radii.empty()) {
    j["listed"] = nlohmann::json::array();
    for (const RadiusClass& c : d.radii)
      j["listed"].push_back({{"radius_m", c.radius_m}, {"weight", c.weight}});
  }
  return j;
}

}  // namespace

nlohmann::json dem_params_json(const Config& c, const dem::DemParams& p, const dem::SiloEngine& built) {
  const auto& setup = built.engine.setup();
  return {{"contact", p.contact},
          {"sizes", sizes_json(dem::grain_sizes(p, c.material.grain_diameter_m), setup.per_pair_constants)},
          {"youngs_modulus_Pa", p.law.youngs_modulus_Pa},
          {"poisson_ratio", p.law.poisson_ratio},
          {"restitution", p.law.restitution},
          {"friction", p.friction},
          {"wall_friction", p.wall_friction},
          {"rolling_friction", p.rolling_friction},
          {"damping_1_s", p.damping_1_s},
          {"dt_s", setup.dt_s},
          {"t_contact_s", built.t_contact_s},
          {"steps_per_contact", built.t_contact_s / setup.dt_s},
          {"skin_m", setup.skin_m}};
}

namespace {

// Timing and throughput of the steps this process ran.
void add_timing(nlohmann::json& s, const dem::Engine& engine, const DemRunLog& log) {
  const double n = double(engine.grains().size());
  const std::uint64_t steps_run = engine.steps() - log.first_step;
  s["threads"] = log.threads;
  s["elapsed_s"] = log.times.elapsed_s;
  s["run_s"] = log.times.run_s;
  s["grain_steps_per_s"] = n * double(steps_run) / std::max(log.times.run_s, 1e-9);
  s["cpu_s"] = log.times.cpu_s;  // on a shared machine: grain-steps per CPU second = grains * steps / cpu_s
  s["grain_steps_per_cpu_s"] = n * double(steps_run) / std::max(log.times.cpu_s, 1e-9);
  s["memory_bytes_per_grain"] = double(engine.memory_bytes()) / n;
}

}  // namespace

RunResult dem_band_result(const Config& c, const dem::DemParams& p, const dem::BandLayout& layout,
                          const dem::BandSums& sums, const std::string& command) {
  RunResult out;
  out.profile = dem::band_profile(sums, layout);
  // A bed that has not settled (a short run) may have no bulk slab to measure.
  const double phi_ref = layout.packing_bulk > 0 ? layout.packing_bulk : c.reference.packing_fraction;
  auto ref = make_reference_setup(c, phi_ref);
  // EN 1991-4's h_c is the settled fill's height above the floor or the
  // hopper top (z = 0 in DEM coordinates), not the wall's; the hopper's bands
  // get the hopper references, the transition lying h_c below the surface.
  set_fill_height(ref, layout.surface_z_m);
  add_reference_columns(out.profile, ref);
  out.fit = fit_p_h(out.profile, p.wall_friction, c.silo.section.hydraulic_radius_m(), &ref);

  const double samples = std::max(1, sums.samples);
  RunTotals& t = out.totals;
  t.weight_N = sums.weight_N;
  t.floor_N = sums.floor_N / samples;
  t.wall_vertical_N = sums.wall_vertical_N_total / samples;
  t.wall_normal_N = sums.wall_normal_N_total / samples;
  t.wall_fraction = sums.wall_vertical_N_total / samples / sums.weight_N;
  t.balance_error = (sums.floor_N + sums.wall_vertical_N_total) / samples / sums.weight_N - 1.0;

  nlohmann::json s = summary_header(command.c_str(), c, ref);
  s["totals"] = {
      {"weight_N", t.weight_N},
      {"floor_N", t.floor_N},
      {"wall_vertical_N", t.wall_vertical_N},
      {"wall_normal_N", t.wall_normal_N},
      {"floor_fraction", sums.floor_N / samples / sums.weight_N},
      {"wall_fraction", t.wall_fraction},
      {"balance_error", t.balance_error},
      {"balance_tolerance", kBalanceTolerance},
      {"mobilised_wall_friction",
       sums.wall_normal_N_total > 0 ? sums.wall_vertical_N_total / sums.wall_normal_N_total : 0.0}};
  s["packing"] = {{"bulk", layout.packing_bulk},
                  {"references", phi_ref},
                  {"surface_height_m", layout.surface_z_m},
                  {"rule", "H_fill = V_solid / (A phi_bulk), phi_bulk over 0.2..0.8 of the top height"}};
  s["fit"] = {{"p_h", fit_json(out.fit)}};
  s["counts"] = {{"bands", layout.bands}, {"samples", sums.samples}};
  out.packing_fraction = phi_ref;
  out.grain_diameter_m = c.material.grain_diameter_m;
  out.summary = std::move(s);
  return out;
}

RunResult dem_result(const Config& c, const dem::DemParams& p, const dem::SiloEngine& built,
                     const dem::FillResult& r, const DemRunLog& log) {
  const dem::Engine& engine = built.engine;
  const dem::Inserter* inserter = built.inserter ? &*built.inserter : nullptr;
  const std::size_t n = engine.grains().size();
  RunResult out = dem_band_result(c, p, r.layout, r.sums, "dem");
  out.validity = fill_validity(r, p, out.totals.balance_error);
  nlohmann::json& s = out.summary;
  s["dem"] = dem_params_json(c, p, built);
  s["counts"].update({{"grains", n}, {"steps", engine.steps()}, {"neighbour_builds", engine.lists().builds}});
  s["stop"] = {{"reason", dem::to_string(r.stop)},
               {"time_s", r.stop_time_s},
               {"unbalanced_ratio", r.at_stop.unbalanced},
               {"kinetic_ratio", r.at_stop.kinetic_ratio},
               {"end_time_s", engine.time_s()}};
  s["energy"] = {{"inserted_J", log.energy_inserted_J},
                 {"balance_error_J", log.energy_error_J},
                 {"balance_error_relative_to_inserted",
                  log.energy_inserted_J != 0 ? log.energy_error_J / log.energy_inserted_J : 0.0}};
  s["vtk"] = {{"every_steps", p.vtk_every},
              {"frames", log.vtk_frames},
              {"collection", log.vtk_frames ? "dem_grains.pvd" : ""}};
  s["seed"] = log.seed;
  s["insertion"] = insertion_json(
      p, inserter, r.insert, r.layout.surface_z_m,
      c.material.density_kg_m3 * gravity_m_s2 * r.layout.packing_bulk * c.silo.section.hydraulic_radius_m());
  if (inserter && inserter->point()) s["repose"] = repose_json(engine, *inserter, c);
  if (p.discharge_at_s) {
    s["discharge"] = discharge_json(r, c, c.material.density_kg_m3 * r.layout.packing_bulk,
                                    c.material.grain_diameter_m, n);
    s["discharge"]["loads"] = discharge_loads_json(out.profile, r, p.window_time_s);
    s["discharge"]["flow"] = discharge_flow_json(r, c.silo.hopper_half_angle_deg(),
                                                 c.material.friction_angle_deg, p.wall_friction);
  }
  s["checkpoints"] = {{"every_steps", p.checkpoint_every},
                      {"written", log.checkpoints},
                      {"resumed_from", log.resumed_from},
                      {"resumed_at_step", log.first_step},
                      {"extended", extended_json(log.extended)}};
  add_timing(s, engine, log);
  out.validity.add_to(s);
  out.counts = s["counts"];
  out.seconds = log.times.elapsed_s;
  return out;
}

}  // namespace silo::io
