// `silo dem`: DEM filling of the silo (issue 5). Writes dem_layers.csv,
// dem_summary.json and dem_energy.csv; a progress line goes to stderr;
// checkpoints every dem.checkpoint_every steps, and --resume continues from
// one to the same result as an uninterrupted run.

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

#include "cli.hpp"
#include "dem_outputs.hpp"
#include "model_run.hpp"
#include "report.hpp"
#include "silo/common/error.hpp"
#include "silo/dem/filling.hpp"
#include "silo/io/checkpoint.hpp"
#include "silo/io/dem_config.hpp"
#include "silo/io/dem_discharge.hpp"
#include "silo/io/dem_result.hpp"
#include "silo/io/output.hpp"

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

// Keys a resume may change where they cannot change the past (LIGGGHTS'
// restart files are used so: a run extended past its time limit, or a
// discharge added to a finished fill). Each holds under a condition on the
// checkpoint's state; every other key must be as it was.
struct Extension {
  const char* key;  // a key, or a prefix ending in '_'
  const char* when;
  bool (*allowed)(const dem::Engine& e, const dem::FillState& st, const dem::DemParams& p);
};
const Extension kExtensions[] = {
    {"dem.max_time", "only while the fill has not stopped, to a time it has not reached",
     [](const dem::Engine& e, const dem::FillState& st, const dem::DemParams& p) {
       return st.phase == dem::FillPhase::settle && e.time_s() < p.max_time_s;
     }},
    {"dem.discharge_at", "only before the outlet opened, to a time not yet reached",
     [](const dem::Engine& e, const dem::FillState& st, const dem::DemParams& p) {
       return !e.setup().walls.outlet_open &&
              (st.phase != dem::FillPhase::discharge || (p.discharge_at_s && *p.discharge_at_s > e.time_s()));
     }},
    {"dem.discharge_time", "only to a length the discharge has not yet run",
     [](const dem::Engine& e, const dem::FillState& st, const dem::DemParams& p) {
       return !e.setup().walls.outlet_open || e.time_s() < st.discharge_open_s + p.discharge_time_s;
     }},
    {"dem.window_time", "only before the discharge phase began",
     [](const dem::Engine&, const dem::FillState& st, const dem::DemParams&) {
       return st.phase != dem::FillPhase::discharge;
     }},
    {"silo.outlet_", "only before the outlet opened",
     [](const dem::Engine& e, const dem::FillState&, const dem::DemParams&) {
       return !e.setup().walls.outlet_open;
     }},
    {"dem.vtk_every", "always (frames are output only)",
     [](const dem::Engine&, const dem::FillState&, const dem::DemParams&) { return true; }},
};

const Extension* extension_of(const std::string& key) {
  for (const Extension& x : kExtensions) {
    const std::string k = x.key;
    if (k.back() == '_' ? key.rfind(k, 0) == 0 : key == k) return &x;
  }
  return nullptr;
}

// Restores the engine, the filling state and the energy log from the
// checkpoint that --resume names (or the newest in --out); returns its path
// and, in `extended`, the keys this resume changed (kExtensions).
std::filesystem::path resume(const CommonOptions& opts, const std::string& fingerprint,
                             const dem::DemParams& p, dem::Engine& engine, dem::FillState& st, EnergyLog& log,
                             VtkSeries& vtk, std::vector<io::ConfigChange>& extended) {
  std::filesystem::path path = opts.resume_file;
  if (path.empty()) {
    const auto newest = io::newest_checkpoint(opts.out_dir, kCheckpointPrefix);
    if (!newest)
      throw InputError("--resume: no checkpoint " + std::string(kCheckpointPrefix) + "*.bin in " +
                       opts.out_dir.string() + " (a run writes them with dem.checkpoint_every = N)");
    path = *newest;
  }
  const io::CheckpointFile ck = io::read_checkpoint(path);
  std::vector<io::ConfigChange> refused;
  for (io::ConfigChange& c : io::config_changes(ck, fingerprint))
    (extension_of(c.key) ? extended : refused).push_back(std::move(c));
  io::refuse_changes(path, refused,
                     "a resume needs the same config and --seed, but for dem.max_time, dem.discharge_*, "
                     "dem.window_time, silo.outlet_* and dem.vtk_every where they cannot change the past");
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
  for (const io::ConfigChange& c : extended) {
    const Extension* x = extension_of(c.key);
    if (x->allowed(engine, st, p)) continue;
    char at[64];
    std::snprintf(at, sizeof at, "%.6g s", engine.time_s());
    io::refuse_changes(path, {c},
                       "it would change the run before the checkpoint at t = " + std::string(at) + "; " +
                           c.key + " may change " + x->when);
  }
  return path;
}

// A fresh run starts over: checkpoints of an earlier run in --out would
// otherwise be taken for this run's by a later --resume.
void remove_old_checkpoints(const std::filesystem::path& dir) {
  while (const auto old = io::newest_checkpoint(dir, kCheckpointPrefix)) std::filesystem::remove(*old);
}

// What the run's observers accumulate between steps; the energy log and the
// frames are part of a checkpoint.
struct Observed {
  explicit Observed(const dem::Engine& e) : energy(e.energies()) {}
  EnergyLog energy;
  VtkSeries vtk;
  io::DemRunLog log;
  ProgressLine line;
  std::string phase;  // of the last progress line: a new phase always gets one
};

// The fill's start: from the checkpoint --resume names, else from scratch
// (the inserter's first state, no old checkpoints left in --out).
dem::FillState start(const CommonOptions& opts, const std::string& fingerprint, const dem::DemParams& p,
                     dem::SiloEngine& built, Observed& obs) {
  dem::FillState st;
  obs.log.seed = opts.seed.value_or(1);
  if (built.inserter) st.insert = built.inserter->start(obs.log.seed);
  if (opts.resume)
    obs.log.resumed_from =
        resume(opts, fingerprint, p, built.engine, st, obs.energy, obs.vtk, obs.log.extended).string();
  else
    remove_old_checkpoints(opts.out_dir);
  obs.log.first_step = built.engine.steps();
  return st;
}

// The observers between steps (STYLE §1): the energy log and a progress line
// on stderr, VTK frames, checkpoints.
dem::FillHooks observers(const CommonOptions& opts, const dem::DemParams& p, const dem::Engine& engine,
                         const std::string& fingerprint, Observed& obs, Clock::time_point t_run) {
  dem::FillHooks hooks;
  hooks.output = [&opts, &engine, &obs, t_run](const dem::Progress& pr) {
    obs.energy.add(pr);
    if (opts.quiet) return;
    const double rate = double(engine.grains().size()) * double(pr.step - obs.log.first_step) /
                        std::max(seconds_since(t_run), 1e-9);
    char text[256];
    std::snprintf(
        text, sizeof text,
        "dem %-7s t = %.4f s  step %llu  %llu grains  E_kin/(N m g d) = %.3g  unbalanced = %.3g  %.3g "
        "grain-steps/s ",
        pr.phase, pr.time_s, static_cast<unsigned long long>(pr.step),
        static_cast<unsigned long long>(pr.grains), pr.kinetic_ratio, pr.unbalanced, rate);
    obs.line.print(text, obs.phase != pr.phase);
    obs.phase = pr.phase;
  };
  hooks.frame_every = p.vtk_every;
  hooks.frame = [&opts, &obs](const dem::Engine& e) { obs.vtk.write_frame(opts.out_dir, e); };
  hooks.checkpoint_every = p.checkpoint_every;
  hooks.checkpoint = [&opts, &obs, fingerprint](const dem::Engine& e, const dem::FillState& fs) {
    io::write_checkpoint(
        opts.out_dir, kCheckpointPrefix,
        {fingerprint, e.steps(), e.time_s(), checkpoint_payload(e, fs, obs.energy, obs.vtk)});
    ++obs.log.checkpoints;
  };
  return hooks;
}

void write_files(const CommonOptions& opts, const dem::DemParams& p, const dem::FillState& st,
                 const Observed& obs, const io::RunResult& run) {
  const std::string mark = run.validity.csv_comment();
  if (p.discharge_at_s) {
    io::write_file_atomic(opts.out_dir / "dem_discharge.csv", io::dem_discharge_csv(st, run.validity));
    io::write_file_atomic(opts.out_dir / "dem_discharge_layers.csv",
                          io::dem_discharge_layers_csv(run.profile, st, run.validity));
    io::write_file_atomic(opts.out_dir / "dem_discharge_windows.csv",
                          io::dem_discharge_windows_csv(run.profile, st, run.validity));
    io::write_file_atomic(opts.out_dir / "dem_flow.csv", io::dem_flow_csv(run.profile, st, run.validity));
  }
  io::write_file_atomic(opts.out_dir / "dem_layers.csv", mark + io::profile_csv(run.profile));
  io::write_file_atomic(opts.out_dir / "dem_energy.csv", mark + obs.energy.text());
  io::write_json_atomic(opts.out_dir / "dem_summary.json", run.summary);
}

// The heap's angle of repose and the discharge against Beverloo, where the
// run has them (dem_summary.json's "repose" and "discharge").
void print_repose_and_discharge(const nlohmann::json& s) {
  if (s.contains("repose")) {
    const auto& r = s["repose"];
    if (r["angle_deg"].is_number())
      std::printf("dem: angle of repose %.3g deg (slope fit R^2 = %.3f over %d rings)\n",
                  r["angle_deg"].get<double>(), r["r2"].get<double>(), r["rings"].get<int>());
    else
      std::printf("dem: no angle of repose (the heap's surface gave no slope to fit)\n");
  }
  if (s.contains("discharge")) {
    const auto& d = s["discharge"];
    std::printf("dem: discharged %.4g kg", d["discharged_kg"].get<double>());
    if (d["mass_flow_kg_s"].is_number())
      std::printf(", steady rate %.4g kg/s", d["mass_flow_kg_s"].get<double>());
    else
      std::printf(", no steady rate (too few samples)");
    if (d["beverloo_kg_s"].is_number()) std::printf("; Beverloo %.4g kg/s", d["beverloo_kg_s"].get<double>());
    if (d.contains("ratio_to_beverloo")) std::printf(" (ratio %.3f)", d["ratio_to_beverloo"].get<double>());
    std::printf("\n");
  }
}

void print_dem(const io::Config& c, const dem::Engine& engine, const dem::FillState& r, const Observed& obs,
               const io::RunResult& run) {
  std::printf("dem: %zu grains, %llu steps of %.3g s (%s at t = %.4g s), %.3g grain-steps/s on %d threads\n",
              engine.grains().size(), static_cast<unsigned long long>(engine.steps()), engine.setup().dt_s,
              dem::to_string(r.stop), r.stop_time_s, run.summary["grain_steps_per_s"].get<double>(),
              obs.log.threads);
  if (run.validity.valid()) {
    std::printf("dem: weight %.6g N = floor %.6g N + walls %.6g N (balance %.2e); packing %.4f\n",
                run.totals.weight_N, run.totals.floor_N, run.totals.wall_vertical_N, run.totals.balance_error,
                r.layout.packing_bulk);
    print_fit("p_h", run.fit, c.silo.section.hydraulic_radius_m());
  } else {
    std::printf("dem: the result is not valid (%zu reasons, on stderr and in dem_summary.json)\n",
                run.validity.reasons.size());
  }
  print_repose_and_discharge(run.summary);
}

// The run's files, by name, in --out.
std::vector<std::string> written(const dem::DemParams& p, const Observed& obs, bool plotted) {
  std::vector<std::string> files{"dem_layers.csv", "dem_summary.json", "dem_energy.csv"};
  if (p.discharge_at_s)
    for (const char* f :
         {"dem_discharge.csv", "dem_discharge_layers.csv", "dem_discharge_windows.csv", "dem_flow.csv"})
      files.push_back(f);
  if (obs.vtk.frames())
    files.push_back("dem_grains.pvd + " + std::to_string(obs.vtk.frames()) + " dem_grains_*.vtp");
  if (obs.log.checkpoints)
    files.push_back(std::to_string(obs.log.checkpoints) + " " + kCheckpointPrefix + "*.bin");
  if (plotted) files.push_back("dem_profile.png");
  return files;
}

}  // namespace

dem::DemParams dem_params(const CommonOptions& opts, const io::Config& c) {
  dem::DemParams p = io::read_dem_params(c);
  p.seed = opts.seed.value_or(1);
  return p;
}

dem::SiloEngine dem_engine(const io::Config& c, const dem::DemParams& p) {
  try {
    return dem::make_silo_engine(c.silo, c.material.grain_diameter_m, c.material.density_kg_m3, p);
  } catch (const InputError& e) {
    throw io::with_origin(c.raw, e);
  }
}

io::RunResult run_dem_files(const CommonOptions& opts, const io::Config& c) {
  const auto t0 = Clock::now();
  const dem::DemParams p = dem_params(opts, c);
  require_memory(opts, io::dem_footprint(c, p));
  io::ensure_output_dir(opts.out_dir);
  if (opts.threads) omp_set_num_threads(*opts.threads);
  dem::SiloEngine built = dem_engine(c, p);
  dem::Engine& engine = built.engine;
  const std::string fingerprint = io::config_fingerprint(c.raw, opts.seed.value_or(1), kResumeFree);
  Observed obs(engine);
  dem::FillState st = start(opts, fingerprint, p, built, obs);

  const auto t_run = Clock::now();
  const std::clock_t cpu_run = std::clock();
  const dem::FillHooks hooks = observers(opts, p, engine, fingerprint, obs, t_run);
  const dem::Inserter* inserter = built.inserter ? &*built.inserter : nullptr;
  dem::run_filling(engine, st, p, c.material.grain_diameter_m, c.silo.section.area_m2(), hooks, inserter);
  // The final state as the last frame (the last step recorded: a sample).
  if (p.vtk_every != 0 && obs.vtk.last_step() != engine.steps()) obs.vtk.write_frame(opts.out_dir, engine);
  obs.log.times.run_s = seconds_since(t_run);
  obs.log.times.cpu_s = double(std::clock() - cpu_run) / CLOCKS_PER_SEC;  // all threads
  obs.line.finish();

  obs.log.vtk_frames = obs.vtk.frames();
  obs.log.energy_inserted_J = obs.energy.last_inserted_J();
  obs.log.energy_error_J = obs.energy.last_error_J();
  obs.log.threads = omp_get_max_threads();
  obs.log.times.elapsed_s = seconds_since(t0);
  io::RunResult run = io::dem_result(c, p, built, st, obs.log);
  write_files(opts, p, st, obs, run);
  const bool plotted = plot_profile(c, opts);
  if (!opts.quiet) {
    print_dem(c, engine, st, obs, run);
    print_wrote(opts, written(p, obs, plotted));
  }
  return run;
}

bool has_dem_checkpoint(const std::filesystem::path& dir) {
  return io::newest_checkpoint(dir, kCheckpointPrefix).has_value();
}

int run_dem(const CommonOptions& opts) {
  return finish(opts, run_dem_files(opts, load_config(opts)).validity);
}

}  // namespace silo::cli
