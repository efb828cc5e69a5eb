// `silo ca` (one automaton run) and `silo ensemble` (N stochastic runs).

#include <chrono>
#include <cstdio>

#include "cli.hpp"
#include "model_run.hpp"
#include "mpi_team.hpp"
#include "report.hpp"
#include "silo/ca/ensemble.hpp"
#include "silo/io/ca_result.hpp"
#include "silo/io/output.hpp"

namespace silo::cli {
namespace {

io::CaInputs prepare(const CommonOptions& opts, const io::Config& c, bool ensemble) {
  const io::CaSetup s = io::read_ca_setup(c, ensemble ? "random" : "normal");
  if (ensemble) {
    const io::EnsembleSetup e = io::read_ensemble_setup(c);
    require_memory(opts, io::ca_footprint(c, s, &e, worker_threads(opts)));
  } else {
    require_memory(opts, io::ca_footprint(c, s, nullptr, 1));
  }
  io::CaInputs in = io::prepare_ca(c, ensemble);
  io::ensure_output_dir(opts.out_dir);
  return in;
}

// A progress line a second on stderr, once past the first, for a long run.
ca::LayerObserver progress_line(const CommonOptions& opts, int layers, Clock::time_point t_run,
                                ProgressLine& line) {
  if (opts.quiet) return {};
  return [&line, layers, t_run, last = t_run](int k, const ca::Phase&, const ca::LayerLoads&) mutable {
    if (k % 64 != 0 || seconds_since(last) < 1.0) return;
    last = Clock::now();
    const double el = seconds_since(t_run);
    char text[160];
    std::snprintf(text, sizeof text, "ca: layer %d/%d, %.0f s, eta %.0f s   ", k, layers, el,
                  el / k * (layers - k));
    line.print(text);
  };
}

void print_ca(const io::CaInputs& in, const ca::CaResult& r, const io::RunResult& run) {
  const auto& c = r.counters;
  std::printf("ca: rule %s, %d layers x %lld sites, %.3g site updates/s\n",
              ca::to_string(in.setup.params.rule), in.setup.params.layers,
              static_cast<long long>(in.lattice.material_sites(0)),
              run.summary["site_updates_per_s"].get<double>());
  if (run.validity.valid()) {
    std::printf("weight %.6g N = wall %.6g N + floor %.6g N (residual %.2e); wall carries %.1f %%\n",
                r.weight_N, r.wall_vertical_N, r.floor_N, r.balance_residual(),
                100 * r.wall_vertical_N / r.weight_N);
    print_fit("p_h", run.fit, in.config.silo.section.hydraulic_radius_m());
  } else {
    std::printf("ca: the result is not valid (on stderr and in ca_summary.json)\n");
  }
  if (c.relaxed > 0)
    std::printf(
        "note: %lld of %lld site loads lay outside their supports' friction cones; their friction "
        "limits were scaled by up to %.3g (%lld without any split: tension)\n",
        static_cast<long long>(c.relaxed), static_cast<long long>(c.site_updates), c.max_relax_factor,
        static_cast<long long>(c.infeasible));
}

}  // namespace

io::RunResult run_ca_files(const CommonOptions& opts, const io::Config& config) {
  const auto t0 = Clock::now();
  const io::CaInputs in = prepare(opts, config, false);
  ca::CaRunOptions ro;
  ro.seed = opts.seed.value_or(1);
  const auto t_run = Clock::now();
  ProgressLine line;
  ro.observer = progress_line(opts, in.setup.params.layers, t_run, line);
  const ca::CaResult r = ca::run_ca(in.lattice, in.setup.params, ro);
  line.finish();
  const double run_s = seconds_since(t_run);
  io::RunResult run = io::ca_result(in, r, ro.seed, {seconds_since(t0), run_s, 0.0});

  io::write_stream_atomic(opts.out_dir / "ca_layers.csv", [&](std::ostream& o) {
    o << run.validity.csv_comment();
    io::write_profile_csv(o, run.profile);
  });
  io::write_stream_atomic(opts.out_dir / "ca_floor.csv",
                          [&](std::ostream& o) { io::write_ca_floor_csv(o, r); });
  io::write_json_atomic(opts.out_dir / "ca_summary.json", run.summary);
  std::vector<std::string> wrote{"ca_layers.csv", "ca_floor.csv", "ca_summary.json"};
  if (plot_profile(in.config, opts)) wrote.push_back("ca_profile.png");
  if (!opts.quiet) {
    print_ca(in, r, run);
    print_wrote(opts, wrote);
  }
  return run;
}

int run_ca(const CommonOptions& opts) { return finish(opts, run_ca_files(opts, load_config(opts)).validity); }

io::RunResult run_ensemble_files(const CommonOptions& opts, const io::Config& config) {
  const auto t0 = Clock::now();
  const io::CaInputs in = prepare(opts, config, true);
  const io::EnsembleSetup e = io::read_ensemble_setup(in.config);
  ca::EnsembleOptions eo;
  eo.runs = e.runs;
  eo.quantiles = e.quantiles;
  eo.exact_runs = e.exact_runs;
  eo.seed0 = opts.seed.value_or(1);
  eo.threads = worker_threads(opts);
  eo.team = mpi_team();
  const auto t_run = Clock::now();
  ProgressLine line;
  eo.progress = [&](int done) {
    const double el = seconds_since(t_run);
    if (opts.quiet || el < 1.0) return;
    char text[160];
    std::snprintf(text, sizeof text, "ensemble: %d/%d runs, %.1f s, eta %.0f s   ", done, e.runs, el,
                  el / done * (e.runs - done));
    line.print(text, done == e.runs);
  };
  const ca::EnsembleResult r = ca::run_ensemble(in.lattice, in.setup.params, eo);
  line.finish();
  if (eo.team.rank != 0) return {};  // rank 0 merged, and writes
  const double run_s = seconds_since(t_run);
  io::RunResult run = io::ensemble_result(in, r, e, eo, {seconds_since(t0), run_s, 0.0});

  io::write_stream_atomic(opts.out_dir / "ensemble_layers.csv", [&](std::ostream& o) {
    o << run.validity.csv_comment();
    io::write_profile_csv(o, run.profile);
  });
  io::write_json_atomic(opts.out_dir / "ensemble_summary.json", run.summary);
  std::vector<std::string> wrote{"ensemble_layers.csv", "ensemble_summary.json"};
  if (plot_profile(in.config, opts)) wrote.push_back("ensemble_profile.png");
  if (!opts.quiet) {
    std::printf("ensemble: %d runs of %s on %d rank(s) x %d threads in %.3g s (%.3g site updates/s)\n",
                e.runs, ca::to_string(in.setup.params.rule), eo.team.ranks, eo.threads, run_s,
                run.summary["site_updates_per_s"].get<double>());
    print_wrote(opts, wrote);
  }
  return run;
}

int run_ensemble(const CommonOptions& opts) {
  return finish(opts, run_ensemble_files(opts, load_config(opts)).validity);
}

}  // namespace silo::cli
