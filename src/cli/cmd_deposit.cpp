// `silo deposit`: sequential deposition, back-propagated forces, per-band
// wall loads and the references (DESIGN §5, issue 4).

#include <chrono>
#include <cstdio>

#include "cli.hpp"
#include "model_run.hpp"
#include "report.hpp"
#include "silo/deposit/analysis.hpp"
#include "silo/deposit/depositor.hpp"
#include "silo/deposit/forces.hpp"
#include "silo/io/deposit_config.hpp"
#include "silo/io/deposit_result.hpp"
#include "silo/io/output.hpp"
#include "silo/io/vtk.hpp"

namespace silo::cli {
namespace {

// Drop every grain of the run; stop early when the packing reaches the fill height.
deposit::Depositor fill(const geometry::SiloSection& section, const deposit::DepositParams& p,
                        std::uint64_t seed) {
  deposit::Depositor dep(section, p, seed);
  for (std::int64_t i = 0; i < p.grains && dep.stats().top_m < p.fill_height_m; ++i) dep.drop_next();
  return dep;
}

void write_files(const CommonOptions& opts, const io::Config& c, const deposit::Depositor& dep,
                 const deposit::ForceResult& f, const io::RunResult& run) {
  io::write_file_atomic(opts.out_dir / "deposit_layers.csv", io::profile_csv(run.profile));
  io::write_file_atomic(opts.out_dir / "deposit_floor.csv", deposit::floor_csv(f));
  io::write_file_atomic(opts.out_dir / "deposit_forces_hist.csv", deposit::force_histogram_csv(f, 0.1));
  if (c.output.vtk)
    io::write_stream_atomic(opts.out_dir / "deposit_grains.vtk", [&](std::ostream& out) {
      io::write_legacy_vtk(out, io::deposit_grains_cloud(dep.packing(), f), "silo deposit grains");
    });
  io::write_json_atomic(opts.out_dir / "deposit_summary.json", run.summary);
}

void print_deposit(const io::Config& c, const io::DepositSetup& setup, const deposit::DepositStats& st,
                   const deposit::ForceResult& f, const io::RunResult& run) {
  const auto& s = run.summary;
  std::printf("deposited %lld grains (%lld failed) in %.3g s (%.3g grains/s); top %.4g m, surface %.4g m\n",
              static_cast<long long>(st.placed), static_cast<long long>(st.failed()),
              s["deposition_s"].get<double>(), s["grains_per_second"].get<double>(), st.top_m,
              s["model"]["surface_m"].get<double>());
  if (st.attempted < setup.params.grains)
    std::printf("stopped at deposit.fill_height = %.4g m after %lld of deposit.grains = %lld grains\n",
                setup.params.fill_height_m, static_cast<long long>(st.attempted),
                static_cast<long long>(setup.params.grains));
  std::printf(
      "bulk packing fraction %.4f, coordination %.3f; weight %.6g N = wall %.6g N + floor %.6g N "
      "(residual %.2g)\n",
      run.packing_fraction, s["bulk"]["coordination"].get<double>(), f.weight_N, f.wall_vertical_N, f.floor_N,
      f.balance_residual());
  std::printf(
      "forces (%s): %lld of %lld grains with the load outside the rule's cone (%s); contacts %lld, of "
      "them tensile %lld, over the friction limit %lld, lifting %lld\n",
      setup.params.friction ? "friction, no lift" : "frictionless", static_cast<long long>(f.infeasible),
      static_cast<long long>(st.placed), setup.params.friction ? "proportional split" : "tension kept",
      static_cast<long long>(f.contacts), static_cast<long long>(f.tensile),
      static_cast<long long>(f.over_friction), static_cast<long long>(f.lifting));
  if (f.max_contact_N > f.weight_N)
    std::fprintf(stderr,
                 "warning: a contact force is %.3g times the total weight: the split amplifies loads "
                 "with depth (expected for the frictionless split of an isostatic packing, "
                 "docs/deposit.md)\n",
                 f.max_contact_N / f.weight_N);
  print_fit("p_h", run.fit, c.silo.section.hydraulic_radius_m());
}

// The fill's files, by name; the PNG if output.plot made one.
std::vector<std::string> written(const io::Config& c, bool plotted) {
  std::vector<std::string> files{"deposit_layers.csv", "deposit_floor.csv", "deposit_forces_hist.csv",
                                 "deposit_summary.json"};
  if (c.output.vtk) files.push_back("deposit_grains.vtk");
  if (plotted) files.push_back("deposit_profile.png");
  return files;
}

}  // namespace

io::RunResult run_deposit_files(const CommonOptions& opts, const io::Config& c) {
  const auto t0 = Clock::now();
  io::require_flat_floor(c, "the deposition model");
  const io::DepositSetup setup = io::read_deposit_setup(c);
  require_memory(opts, io::deposit_footprint(c, setup));
  io::ensure_output_dir(opts.out_dir);
  const std::uint64_t seed = opts.seed.value_or(1);

  // Stages: deposit -> forces -> measurements and references (io) -> files.
  const auto t_dep = Clock::now();
  const deposit::Depositor dep = fill(c.silo.section, setup.params, seed);
  const double dep_s = seconds_since(t_dep);
  const deposit::ForceResult f = deposit::back_propagate(dep.packing(), c.silo.section, setup.forces);
  io::RunResult run = io::deposit_result(c, setup, dep, f, seed, {seconds_since(t0), dep_s, 0.0});
  write_files(opts, c, dep, f, run);
  const bool plotted = plot_profile(c, opts);
  if (!opts.quiet) {
    print_deposit(c, setup, dep.stats(), f, run);
    print_wrote(opts, written(c, plotted));
  }
  return run;
}

int run_deposit(const CommonOptions& opts) {
  return finish(opts, run_deposit_files(opts, load_config(opts)).validity);
}

}  // namespace silo::cli
