// `silo ca` (one automaton run) and `silo ensemble` (N stochastic runs).

#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "cli.hpp"
#include "model_run.hpp"
#include "report.hpp"
#include "silo/ca/ensemble.hpp"
#include "silo/common/error.hpp"
#include "silo/io/ca_config.hpp"
#include "silo/io/output.hpp"
#include "silo/io/references.hpp"
#include "silo/io/summary.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::cli {
namespace {

struct Prepared {
  io::Config config;
  io::CaSetup setup;
  ca::Lattice lattice;
  double packing;
  io::ReferenceSetup ref;
  double setup_s;
};

// Validates everything (config, [ca], [ensemble] where asked) before the
// lattice is built, so bad input fails fast.
Prepared prepare(const CommonOptions& opts, io::Config c, bool ensemble) {
  const auto t0 = Clock::now();
  io::require_flat_floor(c, "the lattice automaton");
  io::CaSetup s = io::read_ca_setup(c, ensemble ? ca::Rule::random : ca::Rule::normal);
  if (ensemble) {
    io::read_ensemble_setup(c);
    if (s.params.rule != ca::Rule::random && s.params.rule != ca::Rule::qmodel)
      throw InputError(io::describe(c.raw, "ca.rule") +
                       ": an ensemble needs a stochastic rule (random or qmodel); try --set ca.rule=random");
  }
  io::ensure_output_dir(opts.out_dir);
  ca::Lattice lat(c.silo.section, s.lattice);
  const double packing = io::carried_packing(c, lat, s.params);
  io::ReferenceSetup ref = io::make_reference_setup(c, packing);
  return Prepared{std::move(c), s, std::move(lat), packing, ref, seconds_since(t0)};
}

reference::JanssenFit fit_p_h(const LayerProfile& prof, const Prepared& p) {
  std::vector<double> z, ph;
  for (const auto& r : prof.rows) {
    z.push_back(r.z_m);
    ph.push_back(r.p_h_Pa);
  }
  return reference::fit_janssen(z, ph, p.config.material.mu_w(), p.config.silo.section.hydraulic_radius_m());
}

nlohmann::json fit_json(const reference::JanssenFit& f, const Prepared& p) {
  nlohmann::json j = silo::cli::fit_json(f);
  j["quantity"] = "p_h";
  if (f.determined()) j["z0_over_hydraulic_radius"] = f.z0_m / p.config.silo.section.hydraulic_radius_m();
  return j;
}

// EN 1991-4's h_c is the fill's height above the floor, to its equivalent
// surface (as in silo dem and silo deposit): the depth of the bottom layer,
// which ca.layers may put below or above the wall's top.
void set_fill_height(Prepared& p, const LayerProfile& prof) {
  if (!prof.rows.empty()) io::set_fill_height(p.ref, prof.rows.back().z_m);
}

nlohmann::json common_summary(const char* command, const Prepared& p) {
  nlohmann::json s = summary_header(command, p.config, p.ref);
  s["references"]["packing_fraction"] = p.packing;
  s["references"]["packing_source"] = "CA lattice clipped to the section (FCC 0.7405 unbounded)";
  s["ca"] = {{"rule", ca::to_string(p.setup.params.rule)},
             {"supports", p.setup.supports},
             {"wall", p.setup.lattice.wall == ca::WallMode::grains ? "grains" : "smooth"},
             {"surface", p.setup.params.surface == ca::Surface::flat ? "flat" : "heap"},
             {"periodic", p.setup.lattice.periodic},
             {"lattice_mu", p.setup.lattice.mu},
             {"lattice_mu_w", p.setup.lattice.mu_w},
             {"lateral_ratio", p.setup.params.lateral_ratio},
             {"layers", p.setup.params.layers},
             {"layer_spacing_m", p.lattice.h()},
             {"sites_per_layer",
              {p.lattice.material_sites(0), p.lattice.material_sites(1), p.lattice.material_sites(2)}},
             {"pressure_area_m2", p.lattice.area_m2()},
             {"pressure_perimeter_m", p.lattice.perimeter_m()}};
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
          {"infeasible_sites", c.infeasible}};
}

void write_floor_csv(std::ostream& out, const ca::CaResult& r) {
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

}  // namespace

ModelRun run_ca_files(const CommonOptions& opts, const io::Config& config) {
  const auto t0 = Clock::now();
  Prepared p = prepare(opts, config, false);
  ca::CaRunOptions ro;
  ro.seed = opts.seed.value_or(1);
  const auto t_run = Clock::now();
  auto last = t_run;
  bool printed = false;
  const int layers = p.setup.params.layers;
  if (!opts.quiet)
    ro.observer = [&](int k, const ca::Phase&, const ca::LayerLoads&) {
      if (k % 64 != 0 || seconds_since(last) < 1.0) return;  // a line a second, once past the first
      last = Clock::now();
      const double el = seconds_since(t_run);
      std::fprintf(stderr, "\rca: layer %d/%d, %.0f s, eta %.0f s   ", k, layers, el, el / k * (layers - k));
      printed = true;
    };
  const ca::CaResult r = ca::run_ca(p.lattice, p.setup.params, ro);
  if (printed) std::fprintf(stderr, "\n");
  const double run_s = seconds_since(t_run);
  LayerProfile prof = ca::ca_profile(p.lattice, r);
  set_fill_height(p, prof);
  io::add_reference_columns(prof, p.ref);
  io::write_stream_atomic(opts.out_dir / "ca_layers.csv",
                          [&](std::ostream& o) { io::write_profile_csv(o, prof); });
  io::write_stream_atomic(opts.out_dir / "ca_floor.csv", [&](std::ostream& o) { write_floor_csv(o, r); });
  nlohmann::json s = common_summary("ca", p);
  s["seed"] = ro.seed;
  s["totals"] = {{"weight_N", r.weight_N},
                 {"wall_vertical_N", r.wall_vertical_N},
                 {"floor_N", r.floor_N},
                 {"balance_residual", r.balance_residual()},
                 {"wall_fraction", r.wall_vertical_N / r.weight_N}};
  s["counts"] = counters_json(r.counters);
  s["counts"]["floor_sites"] = r.floor.size();
  s["surface_offset_m"] = r.surface_offset_m;
  const reference::JanssenFit fit = fit_p_h(prof, p);
  s["fit"] = fit_json(fit, p);
  s["elapsed_s"] = seconds_since(t0);
  s["setup_s"] = p.setup_s;
  s["run_s"] = run_s;
  s["site_updates_per_s"] = static_cast<double>(r.counters.site_updates) / run_s;
  s["peak_rss_MiB"] = io::peak_rss_MiB();
  io::write_json_atomic(opts.out_dir / "ca_summary.json", s);
  plot_profile(p.config, opts);
  if (!opts.quiet) {
    std::printf("ca: rule %s, %d layers x %lld sites, %.3g site updates/s\n",
                ca::to_string(p.setup.params.rule), p.setup.params.layers,
                static_cast<long long>(p.lattice.material_sites(0)), s["site_updates_per_s"].get<double>());
    std::printf("weight %.6g N = wall %.6g N + floor %.6g N (residual %.2e); wall carries %.1f %%\n",
                r.weight_N, r.wall_vertical_N, r.floor_N, r.balance_residual(),
                100 * r.wall_vertical_N / r.weight_N);
    print_fit("p_h", fit, p.config.silo.section.hydraulic_radius_m());
    if (r.counters.relaxed > 0)
      std::printf(
          "note: %lld of %lld site loads lay outside their supports' friction cones; their friction "
          "limits were scaled by up to %.3g (%lld without any split: tension)\n",
          static_cast<long long>(r.counters.relaxed), static_cast<long long>(r.counters.site_updates),
          r.counters.max_relax_factor, static_cast<long long>(r.counters.infeasible));
    std::printf("wrote %s/ca_layers.csv, ca_floor.csv, ca_summary.json\n", opts.out_dir.c_str());
  }
  return ModelRun{std::move(prof), std::move(s), {}};
}

int run_ca(const CommonOptions& opts) { return finish(opts, run_ca_files(opts, load_config(opts)).validity); }

ModelRun run_ensemble_files(const CommonOptions& opts, const io::Config& config) {
  const auto t0 = Clock::now();
  Prepared p = prepare(opts, config, true);
  const io::EnsembleSetup e = io::read_ensemble_setup(p.config);
  ca::EnsembleOptions eo;
  eo.runs = e.runs;
  eo.quantiles = e.quantiles;
  eo.exact_runs = e.exact_runs;
  eo.seed0 = opts.seed.value_or(1);
  eo.threads = opts.threads.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const auto t_run = Clock::now();
  bool printed = false;
  eo.progress = [&](int done) {
    const double el = seconds_since(t_run);
    if (opts.quiet || el < 1.0) return;
    std::fprintf(stderr, "\rensemble: %d/%d runs, %.1f s, eta %.0f s   ", done, e.runs, el,
                 el / done * (e.runs - done));
    printed = true;
  };
  const ca::EnsembleResult r = ca::run_ensemble(p.lattice, p.setup.params, eo);
  if (printed) std::fprintf(stderr, "\n");
  const double run_s = seconds_since(t_run);
  LayerProfile prof = r.profile;
  set_fill_height(p, prof);
  io::add_reference_columns(prof, p.ref);
  io::write_stream_atomic(opts.out_dir / "ensemble_layers.csv",
                          [&](std::ostream& o) { io::write_profile_csv(o, prof); });
  nlohmann::json s = common_summary("ensemble", p);
  s["runs"] = e.runs;
  s["seed0"] = eo.seed0;
  s["threads"] = eo.threads;
  s["quantiles"] = e.quantiles;
  s["exact_runs"] = e.exact_runs;
  s["quantile_method"] = ca::quantile_method(eo);
  s["counts"] = counters_json(r.counters);
  s["totals"] = {{"max_balance_residual", r.max_balance_residual}};
  s["fit"] = fit_json(fit_p_h(prof, p), p);
  s["fit"]["quantity"] = "p_h mean";
  s["elapsed_s"] = seconds_since(t0);
  s["run_s"] = run_s;
  s["site_updates_per_s"] = static_cast<double>(r.counters.site_updates) / run_s;
  s["peak_rss_MiB"] = io::peak_rss_MiB();
  io::write_json_atomic(opts.out_dir / "ensemble_summary.json", s);
  plot_profile(p.config, opts);
  if (!opts.quiet)
    std::printf(
        "ensemble: %d runs of %s on %d threads in %.3g s (%.3g site updates/s); wrote "
        "%s/ensemble_layers.csv\n",
        e.runs, ca::to_string(p.setup.params.rule), eo.threads, run_s, s["site_updates_per_s"].get<double>(),
        opts.out_dir.c_str());
  return ModelRun{std::move(prof), std::move(s), {}};
}

int run_ensemble(const CommonOptions& opts) {
  return finish(opts, run_ensemble_files(opts, load_config(opts)).validity);
}

}  // namespace silo::cli
