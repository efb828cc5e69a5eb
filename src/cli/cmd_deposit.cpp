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
#include "silo/io/output.hpp"
#include "silo/io/references.hpp"
#include "silo/io/summary.hpp"
#include "silo/io/vtk.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::cli {
namespace {

// Drop every grain of the run; stop early when the packing reaches the fill height.
deposit::Depositor fill(const geometry::SiloSection& section, const deposit::DepositParams& p,
                        std::uint64_t seed) {
  deposit::Depositor dep(section, p, seed);
  for (std::int64_t i = 0; i < p.grains && dep.stats().top_m < p.fill_height_m; ++i) dep.drop_next();
  return dep;
}

// The grains for ParaView: radius_m, force_N (|load passed on|), supports.
io::PointCloud grains_cloud(const deposit::Packing& pk, const deposit::ForceResult& f) {
  io::PointCloud c;
  std::vector<double> r, force, supports;
  for (std::size_t i = 0; i < pk.size(); ++i) {
    if (!pk.is_grain(i)) continue;
    c.points.push_back(pk.centre(i));
    r.push_back(pk.r[i]);
    force.push_back(f.load[i].norm());
    supports.push_back(pk.n_support[i]);
  }
  c.add_scalar("radius_m", std::move(r));
  c.add_scalar("force_N", std::move(force));
  c.add_scalar("supports", std::move(supports), true);
  return c;
}

}  // namespace

ModelRun run_deposit_files(const CommonOptions& opts, const io::Config& c) {
  const auto t0 = Clock::now();
  io::require_flat_floor(c, "the deposition model");
  const io::DepositSetup setup = io::read_deposit_setup(c);
  io::ensure_output_dir(opts.out_dir);
  const auto& section = c.silo.section;
  const std::uint64_t seed = opts.seed.value_or(1);

  // Stages: deposit -> forces -> measurements -> references -> files.
  const auto t_dep = Clock::now();
  const deposit::Depositor dep = fill(section, setup.params, seed);
  const double dep_s = seconds_since(t_dep);
  const auto& pk = dep.packing();
  const auto& st = dep.stats();
  const deposit::ForceResult f = deposit::back_propagate(pk, section, setup.forces);
  const double d_mean = 2.0 * setup.params.mean_radius_m();
  deposit::BulkStats bulk = deposit::bulk_stats(pk, f, section, 3.0 * d_mean);
  if (bulk.grains < 100) bulk = deposit::bulk_stats(pk, f, section, d_mean);  // narrow or shallow packings
  const double phi = bulk.grains > 0
                         ? bulk.packing_fraction
                         : deposit::grain_volume_m3(pk) / (section.area_m2() * std::max(st.top_m, d_mean));
  const double z_s = deposit::equivalent_surface_m(pk, section, phi);
  LayerProfile profile = deposit::band_profile(pk, f, section, d_mean, z_s, setup.forces.density_kg_m3,
                                               setup.forces.gravity_m_s2);
  auto ref = io::make_reference_setup(c, phi);
  // The packing ends where its grains do: EN 1991-4's h_c is its equivalent
  // surface's height, not the wall's (as in silo dem).
  io::set_fill_height(ref, z_s);
  io::add_reference_columns(profile, ref);
  std::vector<double> z, ph;
  for (const auto& r : profile.rows) z.push_back(r.z_m), ph.push_back(r.p_h_Pa);
  const auto fit = reference::fit_janssen(z, ph, setup.forces.mu_w, section.hydraulic_radius_m());

  io::write_file_atomic(opts.out_dir / "deposit_layers.csv", io::profile_csv(profile));
  io::write_file_atomic(opts.out_dir / "deposit_floor.csv", deposit::floor_csv(f));
  io::write_file_atomic(opts.out_dir / "deposit_forces_hist.csv", deposit::force_histogram_csv(f, 0.1));
  if (c.output.vtk)
    io::write_stream_atomic(opts.out_dir / "deposit_grains.vtk", [&](std::ostream& out) {
      io::write_legacy_vtk(out, grains_cloud(pk, f), "silo deposit grains");
    });
  nlohmann::json s = summary_header("deposit", c, ref);
  s["seed"] = seed;
  s["model"] = {{"wall", setup.params.wall == deposit::WallModel::spheres ? "spheres" : "planes"},
                {"fill", setup.params.fill == deposit::Fill::rain ? "rain" : "point"},
                {"friction", setup.params.friction},
                {"force_rule", setup.params.friction
                                   ? "CA friction split with the no-lift condition; proportional where "
                                     "no admissible split exists"
                                   : "frictionless, unique (tension kept and counted)"},
                {"mean_diameter_m", d_mean},
                {"band_m", d_mean},
                {"surface_m", z_s},
                {"surface_rule", "equivalent level: grain volume / (A bulk packing fraction)"},
                {"top_m", st.top_m}};
  s["counts"] = {{"grains_attempted", st.attempted},
                 {"grains", st.placed},
                 {"failed_grains", st.failed()},
                 {"failed_no_rest", st.failed_no_rest},
                 {"failed_escaped", st.failed_escaped},
                 {"failed_no_entry", st.failed_no_entry},
                 {"wall_spheres", st.wall_spheres},
                 {"contacts", f.contacts},
                 {"stages", st.stages},
                 {"disturbances", st.disturbances},
                 {"tensile_contacts", f.tensile},
                 {"over_friction_contacts", f.over_friction},
                 {"lifting_contacts", f.lifting},
                 {"infeasible_grains", f.infeasible},
                 {"singular_grains", f.singular},
                 {"upward_supports", f.upward},
                 {"wall_contacts", f.wall.size()},
                 {"floor_contacts", f.floor.size()}};
  s["totals"] = {{"weight_N", f.weight_N},
                 {"wall_vertical_N", f.wall_vertical_N},
                 {"floor_N", f.floor_N},
                 {"balance_residual", f.balance_residual()},
                 {"max_contact_N", f.max_contact_N},
                 {"max_contact_over_total_weight", f.max_contact_N / f.weight_N}};
  s["bulk"] = {{"packing_fraction", phi},
               {"coordination", bulk.coordination},
               {"grains", bulk.grains},
               {"margin_m", bulk.margin_m}};
  s["fit"] = {{"p_h", fit_json(fit)}};
  s["deposition_s"] = dep_s;
  s["grains_per_second"] = dep_s > 0 ? static_cast<double>(st.placed) / dep_s : 0.0;
  s["bytes_per_grain"] =
      st.placed > 0 ? static_cast<double>(dep.bytes() + f.bytes()) / static_cast<double>(st.placed) : 0.0;
  s["elapsed_s"] = seconds_since(t0);
  io::write_json_atomic(opts.out_dir / "deposit_summary.json", s);
  plot_profile(c, opts);

  if (!opts.quiet) {
    std::printf("deposited %lld grains (%lld failed) in %.3g s (%.3g grains/s); top %.4g m, surface %.4g m\n",
                static_cast<long long>(st.placed), static_cast<long long>(st.failed()), dep_s,
                s["grains_per_second"].get<double>(), st.top_m, z_s);
    std::printf(
        "bulk packing fraction %.4f, coordination %.3f; weight %.6g N = wall %.6g N + floor %.6g N "
        "(residual %.2g)\n",
        phi, bulk.coordination, f.weight_N, f.wall_vertical_N, f.floor_N, f.balance_residual());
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
    print_fit("p_h", fit, section.hydraulic_radius_m());
    std::printf(
        "wrote deposit_layers.csv, deposit_floor.csv, deposit_forces_hist.csv, deposit_summary.json%s in "
        "%s\n",
        c.output.vtk ? ", deposit_grains.vtk" : "", opts.out_dir.c_str());
  }
  return ModelRun{std::move(profile), std::move(s), {}};
}

int run_deposit(const CommonOptions& opts) {
  return finish(opts, run_deposit_files(opts, load_config(opts)).validity);
}

}  // namespace silo::cli
