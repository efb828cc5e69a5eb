// `silo dem`: DEM filling of the silo (issue 5). Writes dem_layers.csv,
// dem_summary.json and dem_energy.csv; a progress line goes to stderr;
// checkpoints every dem.checkpoint_every steps, and --resume continues from
// one to the same result as an uninterrupted run.

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "cli.hpp"
#include "dem_outputs.hpp"
#include "model_run.hpp"
#include "report.hpp"
#include "silo/common/error.hpp"
#include "silo/dem/discharge.hpp"
#include "silo/dem/filling.hpp"
#include "silo/dem/repose.hpp"
#include "silo/io/checkpoint.hpp"
#include "silo/io/dem_config.hpp"
#include "silo/io/output.hpp"
#include "silo/io/references.hpp"
#include "silo/io/summary.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::cli {
namespace {

constexpr const char* kCheckpointPrefix = "dem_checkpoint_";
// Keys that may differ between a run and its resume (they change no result).
const std::vector<std::string> kResumeFree{"dem.checkpoint_every"};

std::string checkpoint_payload(const dem::Engine& e, const dem::FillState& st, const EnergyLog& log,
                               const VtkSeries& vtk) {
  ByteWriter w;
  e.save_state(w);
  st.save(w);
  log.save(w);
  vtk.save(w);
  return w.bytes();
}

// Restores the engine, the filling state and the energy log from the
// checkpoint that --resume names (or the newest in --out). Returns its path.
std::filesystem::path resume(const CommonOptions& opts, const std::string& fingerprint, dem::Engine& engine,
                             dem::FillState& st, EnergyLog& log, VtkSeries& vtk) {
  std::filesystem::path path = opts.resume_file;
  if (path.empty()) {
    const auto newest = io::newest_checkpoint(opts.out_dir, kCheckpointPrefix);
    if (!newest)
      throw InputError("--resume: no checkpoint " + std::string(kCheckpointPrefix) + "*.bin in " +
                       opts.out_dir.string() + " (a run writes them with dem.checkpoint_every = N)");
    path = *newest;
  }
  const io::CheckpointFile ck = io::read_checkpoint(path);
  io::require_same_config(path, ck, fingerprint);
  try {
    ByteReader r(ck.payload);
    engine.load_state(r);
    st.load(r);
    log.load(r);
    vtk.load(r);
    if (!r.at_end()) throw InputError("trailing bytes in the state");
  } catch (const InputError& e) {
    throw InputError("--resume " + path.string() + ": " + e.what());
  }
  return path;
}

// A fresh run starts over: checkpoints of an earlier run in --out would
// otherwise be taken for this run's by a later --resume.
void remove_old_checkpoints(const std::filesystem::path& dir) {
  while (const auto old = io::newest_checkpoint(dir, kCheckpointPrefix)) std::filesystem::remove(*old);
}

// dem_discharge.csv and the summary's "discharge": the discharged mass over
// time, the steady mass flow rate and Beverloo's for a circular outlet.
nlohmann::json discharge_json(const dem::FillState& st, const io::Config& c, double rho_bulk, double d,
                              std::size_t grains_left, const std::filesystem::path& out_dir,
                              const io::Validity& v) {
  std::string csv = v.csv_comment() + "t_s,discharged_kg\n";
  for (std::size_t i = 0; i < st.discharge_t_s.size(); ++i)
    csv += io::format_double(st.discharge_t_s[i] - st.discharge_open_s) + "," +
           io::format_double(st.discharge_kg[i]) + "\n";
  io::write_file_atomic(out_dir / "dem_discharge.csv", csv);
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

// A settled bed's wall and floor forces carry its weight to within the
// window's residual motion: the stop test asks for an unbalanced-force ratio
// below 1 % (dem.settle_unbalanced), and a bed that passes it balances far
// better (measured: 5.5e-5 for configs/goda_ebert.ini's 2,000 grains, 3e-4
// for the dem_heap.ini heap). A larger balance error means grains still
// falling or bouncing in the window.
constexpr double kBalanceTolerance = 0.02;

// The reasons a finished fill is not a result (issue 16).
io::Validity fill_validity(const dem::FillResult& r, const dem::DemParams& p, double balance_error) {
  io::Validity v;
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
  if (!(std::abs(balance_error) <= kBalanceTolerance)) {
    std::snprintf(buf, sizeof buf,
                  "the wall and floor forces carry the weight to %.3g, more than the tolerance %g: the bed "
                  "was still moving in the averaging window",
                  balance_error, kBalanceTolerance);
    v.reasons.push_back(buf);
  }
  return v;
}

}  // namespace

ModelRun run_dem_files(const CommonOptions& opts, const io::Config& c) {
  const auto t0 = Clock::now();
  const dem::DemParams p = io::read_dem_params(c);
  io::ensure_output_dir(opts.out_dir);
  if (opts.threads) omp_set_num_threads(*opts.threads);
  const double d = c.material.grain_diameter_m;
  auto built = [&] {
    try {
      return dem::make_silo_engine(c.silo, d, c.material.density_kg_m3, p);
    } catch (const InputError& e) {
      throw io::with_origin(c.raw, e);
    }
  }();
  dem::Engine& engine = built.engine;
  const double area = c.silo.section.area_m2();

  const std::uint64_t seed = opts.seed.value_or(1);
  const std::string fingerprint = io::config_fingerprint(c.raw, seed, kResumeFree);
  const dem::Inserter* inserter = built.inserter ? &*built.inserter : nullptr;
  dem::FillState st;
  if (inserter) st.insert = inserter->start(seed);
  EnergyLog energy(engine.energies());
  VtkSeries vtk;
  std::filesystem::path resumed_from;
  if (opts.resume)
    resumed_from = resume(opts, fingerprint, engine, st, energy, vtk);
  else
    remove_old_checkpoints(opts.out_dir);
  const std::uint64_t first_step = engine.steps();

  dem::FillHooks hooks;
  const auto t_run = Clock::now();
  const std::clock_t cpu_run = std::clock();
  hooks.output = [&](const dem::Progress& pr) {
    energy.add(pr);
    if (opts.quiet) return;
    const double rate =
        double(engine.grains().size()) * double(pr.step - first_step) / std::max(seconds_since(t_run), 1e-9);
    std::fprintf(
        stderr,
        "\rdem %-7s t = %.4f s  step %llu  %llu grains  E_kin/(N m g d) = %.3g  unbalanced = %.3g  %.3g "
        "grain-steps/s ",
        pr.phase, pr.time_s, static_cast<unsigned long long>(pr.step),
        static_cast<unsigned long long>(pr.grains), pr.kinetic_ratio, pr.unbalanced, rate);
  };
  hooks.frame_every = p.vtk_every;
  hooks.frame = [&](const dem::Engine& e) { vtk.write_frame(opts.out_dir, e); };
  std::uint64_t checkpoints = 0;
  hooks.checkpoint_every = p.checkpoint_every;
  hooks.checkpoint = [&](const dem::Engine& e, const dem::FillState& fs) {
    io::write_checkpoint(opts.out_dir, kCheckpointPrefix,
                         {fingerprint, e.steps(), e.time_s(), checkpoint_payload(e, fs, energy, vtk)});
    ++checkpoints;
  };
  dem::run_filling(engine, st, p, d, area, hooks, inserter);
  // The final state as the last frame (the last step recorded: a sample).
  if (p.vtk_every != 0 && vtk.last_step() != engine.steps()) vtk.write_frame(opts.out_dir, engine);
  const dem::FillResult& r = st;
  const std::size_t n = engine.grains().size();
  const double run_s = seconds_since(t_run);
  const double cpu_s = double(std::clock() - cpu_run) / CLOCKS_PER_SEC;  // all threads
  if (!opts.quiet) std::fprintf(stderr, "\n");

  LayerProfile profile = dem::band_profile(r.sums, r.layout);
  // A bed that has not settled (a short run) may have no bulk slab to measure.
  const double phi_ref = r.layout.packing_bulk > 0 ? r.layout.packing_bulk : c.reference.packing_fraction;
  auto ref = io::make_reference_setup(c, phi_ref);
  // EN 1991-4's h_c is the settled fill's height above the floor or the
  // hopper top (z = 0 in DEM coordinates), not the wall's; the hopper's bands
  // get the hopper references, the transition lying h_c below the surface.
  io::set_fill_height(ref, r.layout.surface_z_m);
  io::add_reference_columns(profile, ref);
  // Janssen's law is for the vertical walls: a hopper band's p_h_Pa is the
  // pressure normal to the sloping facet, so it stays out of the fit.
  std::vector<double> z, ph;
  for (const auto& row : profile.rows) {
    if (io::is_hopper_row(ref, row.z_m)) continue;
    z.push_back(row.z_m);
    ph.push_back(row.p_h_Pa);
  }
  const auto fit = reference::fit_janssen(z, ph, p.wall_friction, c.silo.section.hydraulic_radius_m());

  const double carried = r.sums.floor_N + r.sums.wall_vertical_N_total;
  const double samples = std::max(1, r.sums.samples);
  const double balance_error = carried / samples / r.sums.weight_N - 1.0;
  const io::Validity validity = fill_validity(r, p, balance_error);
  const std::uint64_t steps_run = engine.steps() - first_step;  // in this process
  const double steps_per_s = double(steps_run) / std::max(run_s, 1e-9);
  nlohmann::json s = summary_header("dem", c, ref);
  s["dem"] = {{"contact", p.contact},
              {"youngs_modulus_Pa", p.law.youngs_modulus_Pa},
              {"poisson_ratio", p.law.poisson_ratio},
              {"restitution", p.law.restitution},
              {"friction", p.friction},
              {"wall_friction", p.wall_friction},
              {"rolling_friction", p.rolling_friction},
              {"damping_1_s", p.damping_1_s},
              {"dt_s", engine.setup().dt_s},
              {"t_contact_s", built.t_contact_s},
              {"steps_per_contact", built.t_contact_s / engine.setup().dt_s},
              {"skin_m", engine.setup().skin_m}};
  s["counts"] = {{"grains", n},
                 {"steps", engine.steps()},
                 {"neighbour_builds", engine.lists().builds},
                 {"bands", r.layout.bands},
                 {"samples", r.sums.samples}};
  s["stop"] = {{"reason", dem::to_string(r.stop)},
               {"time_s", r.stop_time_s},
               {"unbalanced_ratio", r.at_stop.unbalanced},
               {"kinetic_ratio", r.at_stop.kinetic_ratio},
               {"end_time_s", engine.time_s()}};
  s["totals"] = {
      {"weight_N", r.sums.weight_N},
      {"floor_N", r.sums.floor_N / samples},
      {"wall_vertical_N", r.sums.wall_vertical_N_total / samples},
      {"wall_normal_N", r.sums.wall_normal_N_total / samples},
      {"floor_fraction", r.sums.floor_N / samples / r.sums.weight_N},
      {"wall_fraction", r.sums.wall_vertical_N_total / samples / r.sums.weight_N},
      {"balance_error", balance_error},
      {"balance_tolerance", kBalanceTolerance},
      {"mobilised_wall_friction",
       r.sums.wall_normal_N_total > 0 ? r.sums.wall_vertical_N_total / r.sums.wall_normal_N_total : 0.0}};
  s["packing"] = {{"bulk", r.layout.packing_bulk},
                  {"references", phi_ref},
                  {"surface_height_m", r.layout.surface_z_m},
                  {"rule", "H_fill = V_solid / (A phi_bulk), phi_bulk over 0.2..0.8 of the top height"}};
  s["energy"] = {{"inserted_J", energy.last_inserted_J()},
                 {"balance_error_J", energy.last_error_J()},
                 {"balance_error_relative_to_inserted",
                  energy.last_inserted_J() != 0 ? energy.last_error_J() / energy.last_inserted_J() : 0.0}};
  s["vtk"] = {{"every_steps", p.vtk_every},
              {"frames", vtk.frames()},
              {"collection", vtk.frames() ? "dem_grains.pvd" : ""}};
  s["seed"] = seed;
  s["insertion"] = {{"mode", p.insert}};
  if (inserter) {
    s["insertion"].update({{"rate_grains_s", inserter->rate_grains_s()},
                           {"inserted", r.insert.inserted},
                           {"deferred", r.insert.deferred},
                           {"last_batch_s", r.insert.last_insert_s},
                           {"batch_steps", inserter->batch_steps()},
                           {"slab_m", inserter->slab_m()}});
    if (inserter->point()) {
      const dem::ReposeFit rf = dem::measure_repose(engine.grains(), c.silo.section, inserter->centre(), d);
      s["repose"] = {
          {"ok", rf.ok},
          {"angle_deg", rf.ok ? nlohmann::json(rf.angle_deg) : nlohmann::json()},
          {"slope", rf.slope},
          {"apex_height_m", rf.apex_m},
          {"r2", rf.r2},
          {"rings", rf.rings},
          {"fit_from_m", rf.from_m},
          {"fit_to_m", rf.to_m},
          {"axis_m", {inserter->centre().x(), inserter->centre().y()}},
          {"rule",
           "surface height (highest grain top per ~2 d sector, mean per ring of width d) vs "
           "distance from the fill axis, least squares from 1.5 d to the toe or 2 d off the wall"}};
    }
  }
  if (p.discharge_at_s)
    s["discharge"] =
        discharge_json(st, c, c.material.density_kg_m3 * r.layout.packing_bulk, d, n, opts.out_dir, validity);
  s["checkpoints"] = {{"every_steps", p.checkpoint_every},
                      {"written", checkpoints},
                      {"resumed_from", resumed_from.string()},
                      {"resumed_at_step", first_step}};
  s["fit"] = {{"p_h", fit_json(fit)}};
  s["threads"] = omp_get_max_threads();
  s["elapsed_s"] = seconds_since(t0);
  s["run_s"] = run_s;
  s["grain_steps_per_s"] = double(n) * steps_per_s;
  s["cpu_s"] = cpu_s;  // on a shared machine: grain-steps per CPU second = grains * steps / cpu_s
  s["grain_steps_per_cpu_s"] = double(n) * double(steps_run) / std::max(cpu_s, 1e-9);
  s["memory_bytes_per_grain"] = double(engine.memory_bytes()) / double(n);
  validity.add_to(s);

  io::write_file_atomic(opts.out_dir / "dem_layers.csv", validity.csv_comment() + io::profile_csv(profile));
  io::write_file_atomic(opts.out_dir / "dem_energy.csv", validity.csv_comment() + energy.text());
  io::write_json_atomic(opts.out_dir / "dem_summary.json", s);
  plot_profile(c, opts);
  if (!opts.quiet) {
    std::printf(
        "dem: %zu grains, %llu steps of %.3g s (%s at t = %.4g s), %.3g grain-steps/s on %d threads\n", n,
        static_cast<unsigned long long>(engine.steps()), engine.setup().dt_s, dem::to_string(r.stop),
        r.stop_time_s, double(n) * steps_per_s, omp_get_max_threads());
    if (validity.valid()) {
      std::printf("dem: weight %.6g N = floor %.6g N + walls %.6g N (balance %.2e); packing %.4f\n",
                  r.sums.weight_N, r.sums.floor_N / samples, r.sums.wall_vertical_N_total / samples,
                  balance_error, r.layout.packing_bulk);
      print_fit("p_h", fit, c.silo.section.hydraulic_radius_m());
    } else {
      std::printf("dem: the result is not valid (%zu reasons, on stderr and in dem_summary.json)\n",
                  validity.reasons.size());
    }
    std::printf("wrote %s, dem_summary.json, dem_energy.csv%s%s\n", (opts.out_dir / "dem_layers.csv").c_str(),
                p.discharge_at_s ? ", dem_discharge.csv" : "",
                vtk.frames() ? ", dem_grains.pvd + dem_grains_*.vtp" : "");
  }
  return ModelRun{std::move(profile), std::move(s), validity};
}

int run_dem(const CommonOptions& opts) {
  return finish(opts, run_dem_files(opts, load_config(opts)).validity);
}

}  // namespace silo::cli
