#include "silo/io/ca_result.hpp"

#include <charconv>
#include <chrono>
#include <cmath>

#include "silo/common/error.hpp"
#include "silo/io/config_words.hpp"
#include "silo/io/output.hpp"
#include "silo/io/summary.hpp"

namespace silo::io {
namespace {

// EN 1991-4's h_c is the fill's height above the floor, to its equivalent
// surface (as in silo dem and silo deposit): the depth of the bottom layer,
// which ca.layers may put below or above the wall's top.
ReferenceSetup references_at_fill(const CaInputs& in, const LayerProfile& prof) {
  ReferenceSetup ref = in.ref;
  if (!prof.rows.empty()) set_fill_height(ref, prof.rows.back().z_m);
  return ref;
}

nlohmann::json ca_fit_json(const reference::JanssenFit& f, const CaInputs& in, const char* quantity) {
  nlohmann::json j = fit_json(f);
  j["quantity"] = quantity;
  if (f.determined()) j["z0_over_hydraulic_radius"] = f.z0_m / in.config.silo.section.hydraulic_radius_m();
  return j;
}

reference::JanssenFit ca_fit(const LayerProfile& prof, const CaInputs& in) {
  return fit_p_h(prof, in.config.material.mu_w(), in.config.silo.section.hydraulic_radius_m());
}

nlohmann::json common_summary(const char* command, const CaInputs& in, const ReferenceSetup& ref) {
  nlohmann::json s = summary_header(command, in.config, ref);
  s["references"]["packing_fraction"] = in.packing;
  s["references"]["packing_source"] = "CA lattice clipped to the section (FCC 0.7405 unbounded)";
  const CaSetup& st = in.setup;
  const ca::Lattice& lat = in.lattice;
  s["ca"] = {{"rule", ca::to_string(st.params.rule)},
             {"supports", st.supports},
             {"wall", word_of(ca_wall_words, st.lattice.wall)},
             {"surface", word_of(ca_surface_words, st.params.surface)},
             {"periodic", st.lattice.periodic},
             {"lattice_mu", st.lattice.mu},
             {"lattice_mu_w", st.lattice.mu_w},
             {"lateral_ratio", st.params.lateral_ratio},
             {"lateral_depth_m", st.params.lateral_depth_m},
             {"lateral_ratio_surface", st.params.lateral_ratio_surface},
             {"wall_mobilisation_m", st.params.wall_mobilisation_m},
             {"wall_mobilisation_surface", st.params.wall_mobilisation_surface},
             {"layers", st.params.layers},
             {"layer_spacing_m", lat.h()},
             {"sites_per_layer", {lat.material_sites(0), lat.material_sites(1), lat.material_sites(2)}},
             {"pressure_area_m2", lat.area_m2()},
             {"pressure_perimeter_m", lat.perimeter_m()}};
  return s;
}

nlohmann::json counters_json(const ca::CaCounters& c) {
  return {{"site_updates", c.site_updates},
          {"friction_fallbacks", c.friction_fallbacks},
          {"random_fallbacks", c.random_fallbacks},
          {"lateral_friction_sites", c.lateral_friction},
          {"wall_reversed_sites", c.wall_reversed},
          {"ring_support_sites", c.ring_supports},
          {"relaxed_sites", c.relaxed},
          {"max_relax_factor", c.max_relax_factor},
          {"infeasible_sites", c.infeasible},
          {"unphysical_layers", c.unphysical_layers}};
}

// A run whose loads ran away (CaCounters::unphysical_layers) is no result.
io::Validity ca_validity(const ca::CaCounters& c, const CaInputs& in) {
  io::Validity v;
  if (c.unphysical_layers > 0)
    v.reasons.push_back(
        std::to_string(c.unphysical_layers) +
        " layer(s) carried a vertical load below zero or above twice the weight above: a self-stressed state "
        "that steep contacts amplified, not a result (lattice friction " +
        format_double(std::atan(in.setup.lattice.mu) * 180 / 3.14159265358979323846) +
        " deg; a lower ca.friction_angle keeps the contacts' forces pointing down)");
  return v;
}

// The fields both CA commands' results share, from their summary.
RunResult result_of(const CaInputs& in, LayerProfile prof, nlohmann::json s, const RunTimes& t,
                    std::int64_t site_updates) {
  s["elapsed_s"] = t.elapsed_s;
  s["run_s"] = t.run_s;
  s["site_updates_per_s"] = static_cast<double>(site_updates) / t.run_s;
  s["peak_rss_MiB"] = peak_rss_MiB();
  RunResult out;
  out.profile = std::move(prof);
  out.packing_fraction = in.packing;
  out.grain_diameter_m = in.config.material.grain_diameter_m;
  out.counts = s["counts"];
  out.seconds = t.elapsed_s;
  out.summary = std::move(s);
  return out;
}

}  // namespace

CaInputs prepare_ca(Config c, bool ensemble) {
  const auto t0 = std::chrono::steady_clock::now();
  require_flat_floor(c, "the lattice automaton");
  CaSetup s = read_ca_setup(c, ensemble ? "random" : "normal");
  if (ensemble) {
    read_ensemble_setup(c);
    if (!ca::info(s.params.rule).stochastic) {
      std::vector<ca::RuleInfo> stochastic;
      for (const auto& r : ca::rule_table())
        if (r.stochastic) stochastic.push_back(r);
      throw InputError(describe(c.raw, "ca.rule") + ": an ensemble needs a stochastic rule (" +
                       word_list(stochastic, " or ") + "); try --set ca.rule=random");
    }
  }
  ca::Lattice lat(c.silo.section, s.lattice);
  const double packing = carried_packing(c, lat, s.params);
  ReferenceSetup ref = make_reference_setup(c, packing);
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return CaInputs{std::move(c), s, std::move(lat), packing, ref, setup_s};
}

RunResult ca_result(const CaInputs& in, const ca::CaResult& r, std::uint64_t seed, const RunTimes& t) {
  LayerProfile prof = ca::ca_profile(in.lattice, r);
  const ReferenceSetup ref = references_at_fill(in, prof);
  add_reference_columns(prof, ref);
  nlohmann::json s = common_summary("ca", in, ref);
  s["seed"] = seed;
  s["totals"] = {{"weight_N", r.weight_N},
                 {"wall_vertical_N", r.wall_vertical_N},
                 {"floor_N", r.floor_N},
                 {"balance_residual", r.balance_residual()},
                 {"wall_fraction", r.wall_vertical_N / r.weight_N}};
  s["counts"] = counters_json(r.counters);
  s["counts"]["floor_sites"] = r.floor.size();
  s["surface_offset_m"] = r.surface_offset_m;
  const reference::JanssenFit fit = ca_fit(prof, in);
  s["fit"] = ca_fit_json(fit, in, "p_h");
  s["setup_s"] = in.setup_s;
  RunResult out = result_of(in, std::move(prof), std::move(s), t, r.counters.site_updates);
  out.validity = ca_validity(r.counters, in);
  out.validity.add_to(out.summary);
  out.fit = fit;
  out.totals.weight_N = r.weight_N;
  out.totals.floor_N = r.floor_N;
  out.totals.wall_vertical_N = r.wall_vertical_N;
  out.totals.wall_fraction = r.wall_vertical_N / r.weight_N;
  out.totals.balance_error = -r.balance_residual();
  return out;
}

RunResult ensemble_result(const CaInputs& in, const ca::EnsembleResult& r, const EnsembleSetup& e,
                          const ca::EnsembleOptions& eo, const RunTimes& t) {
  LayerProfile prof = r.profile;
  const ReferenceSetup ref = references_at_fill(in, prof);
  add_reference_columns(prof, ref);
  nlohmann::json s = common_summary("ensemble", in, ref);
  s["runs"] = e.runs;
  s["seed0"] = eo.seed0;
  s["threads"] = eo.threads;
  s["mpi_ranks"] = eo.team.ranks;
  s["quantiles"] = e.quantiles;
  s["exact_runs"] = e.exact_runs;
  s["quantile_method"] = ca::quantile_method(eo);
  s["counts"] = counters_json(r.counters);
  s["totals"] = {{"max_balance_residual", r.max_balance_residual}};
  const reference::JanssenFit fit = ca_fit(prof, in);
  s["fit"] = ca_fit_json(fit, in, "p_h mean");
  RunResult out = result_of(in, std::move(prof), std::move(s), t, r.counters.site_updates);
  out.validity = ca_validity(r.counters, in);
  out.validity.add_to(out.summary);
  out.fit = fit;
  out.totals.balance_error = r.max_balance_residual;
  return out;
}

void write_ca_floor_csv(std::ostream& out, const ca::CaResult& r) {
  out << "x_m,y_m,F_x_N,F_y_N,F_z_N\n";
  char buf[160];
  for (const auto& f : r.floor) {
    char* p = buf;
    for (double v : {f.position.x(), f.position.y(), f.force_N.x(), f.force_N.y(), -f.force_N.z()}) {
      p = std::to_chars(p, buf + sizeof buf, v, std::chars_format::general, 9).ptr;
      *p++ = ',';
    }
    p[-1] = '\n';
    out.write(buf, p - buf);
  }
}

}  // namespace silo::io
