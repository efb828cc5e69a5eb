// `silo export liggghts` and `silo import liggghts` (issue 21): the DEM of a
// silo handed to LIGGGHTS-PUBLIC 3.8 and its dumps brought back through
// silo dem's measurement (peer/liggghts.hpp, docs/liggghts.md).

#include <chrono>
#include <cstdio>

#include "cli.hpp"
#include "model_run.hpp"
#include "report.hpp"
#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/dem_config.hpp"
#include "silo/io/output.hpp"
#include "silo/peer/liggghts.hpp"

namespace silo::cli {
namespace {

// The peer named by the first argument: LIGGGHTS is the only one.
void require_peer(const CommonOptions& opts) {
  if (opts.positional.empty() || opts.positional.front() != "liggghts")
    throw InputError("silo " + opts.command + ": the first argument names the peer DEM, 'liggghts' (got '" +
                     (opts.positional.empty() ? std::string() : opts.positional.front()) + "')");
}

}  // namespace

int run_export(const CommonOptions& opts) {
  require_peer(opts);
  if (opts.positional.size() > 1)
    throw InputError("silo export liggghts: unexpected argument '" + opts.positional[1] + "'");
  const io::Config c = load_config(opts);
  const dem::DemParams p = dem_params(opts, c);
  require_memory(opts, io::dem_footprint(c, p));
  const dem::SiloEngine built = dem_engine(c, p);
  std::vector<peer::DeckFile> files;
  try {
    files = peer::liggghts_deck(c, p, built);
  } catch (const InputError& e) {
    throw io::with_origin(c.raw, e);
  }
  io::ensure_output_dir(opts.out_dir);
  // in.silo comes first in the list and is written last: a deck directory
  // with an in.silo is whole.
  for (std::size_t k = files.size(); k-- > 0;)
    io::write_file_atomic(opts.out_dir / files[k].name, files[k].text);
  if (!opts.quiet) {
    std::printf("export liggghts: %s grains by %s insertion, dt = %.4g s; run it in %s with\n",
                std::to_string(p.grains).c_str(), p.insert.c_str(), built.engine.setup().dt_s,
                opts.out_dir.c_str());
    std::printf("  liggghts -in in.silo   (or mpirun -np P liggghts -in in.silo)\n");
    std::vector<std::string> names;
    for (const auto& f : files) names.push_back(f.name);
    print_wrote(opts, names);
  }
  return 0;
}

int run_import(const CommonOptions& opts) {
  const auto t0 = std::chrono::steady_clock::now();
  require_peer(opts);
  if (opts.positional.size() < 2)
    throw InputError(
        "silo import liggghts: name the dump files (dump.atoms.*, and mesh_forces.txt for the walls' check)");
  const io::Config c = load_config(opts);
  const dem::DemParams p = dem_params(opts, c);
  const dem::SiloEngine built = dem_engine(c, p);
  std::vector<std::pair<std::string, std::string>> texts;
  for (std::size_t k = 1; k < opts.positional.size(); ++k) {
    const std::string& name = opts.positional[k];
    texts.emplace_back(name, read_whole_file(name, "silo import liggghts: cannot open the dump " + name));
  }
  const std::vector<peer::Snapshot> snaps = peer::read_dumps(texts);
  if (snaps.empty()) throw InputError("silo import liggghts: the files hold no dumped step");

  const dem::EngineSetup& setup = built.engine.setup();
  const double d = c.material.grain_diameter_m, g = setup.gravity.norm();
  // The layout from the window's first state, as silo dem makes it when its window opens.
  const dem::BandLayout layout =
      dem::make_bands(snaps.front().grains, dem::band_geometry(c.silo.section.area_m2(), setup.walls),
                      dem::band_height_or_default(p, d));
  dem::BandSums sums;
  peer::ImportLog log;
  for (const auto& [name, text] : texts) log.files.push_back(name);
  for (const peer::Snapshot& s : snaps) {
    const peer::ImportedBed bed = peer::import_bed(s, setup);
    dem::add_sample(sums, bed.view(s, setup.walls, g), layout);
    log.split_grains = std::max(log.split_grains, bed.split_grains);
    log.lost_wall_contacts += bed.unplaced;
    // The window's first dump is its run's set-up step, at which LIGGGHTS'
    // mesh/surface/stress on 2 ranks gave 1.5 times the grains' wall force
    // (20,000 and 3,000 grains; the grains' own data agree with the next
    // step's): the check starts at the second.
    if (s.mesh_force_N && &s != &snaps.front()) {
      Vec3 grains(0, 0, 0);
      for (const Vec3& f : s.wall_force) grains += f;
      log.mesh_mismatch = std::max(log.mesh_mismatch, (grains + *s.mesh_force_N).norm() / grains.norm());
    }
  }
  // E_kin at the window's first dump: the state the deck's stop test passed,
  // as silo dem's summary reports its own at the stop.
  const dem::Particles& first = snaps.front().grains;
  const dem::Particles& last = snaps.back().grains;
  double kinetic = 0.0, mgd = 0.0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    kinetic += 0.5 * first.mass[i] * first.vel[i].squaredNorm() +
               0.5 / first.inv_inertia[i] * first.omega[i].squaredNorm();
    mgd += first.mass[i] * g * d;
  }
  log.kinetic_ratio = mgd > 0 ? kinetic / mgd : 0.0;
  log.first_step = snaps.front().step;
  log.last_step = snaps.back().step;
  log.grains = last.size();
  log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const io::RunResult run = peer::imported_result(c, p, built, layout, sums, log);

  io::ensure_output_dir(opts.out_dir);
  io::write_file_atomic(opts.out_dir / "dem_layers.csv",
                        run.validity.csv_comment() + io::profile_csv(run.profile));
  io::write_json_atomic(opts.out_dir / "dem_summary.json", run.summary);
  if (!opts.quiet) {
    std::printf(
        "import liggghts: %zu grains, %zu dumped steps (%llu .. %llu), %zu wall grains split over facets\n",
        last.size(), snaps.size(), static_cast<unsigned long long>(log.first_step),
        static_cast<unsigned long long>(log.last_step), log.split_grains);
    if (run.validity.valid()) {
      std::printf(
          "import liggghts: weight %.6g N = floor %.6g N + walls %.6g N (balance %.2e); packing %.4f\n",
          run.totals.weight_N, run.totals.floor_N, run.totals.wall_vertical_N, run.totals.balance_error,
          layout.packing_bulk);
      print_fit("p_h", run.fit, c.silo.section.hydraulic_radius_m());
    }
    print_wrote(opts, {"dem_layers.csv", "dem_summary.json"});
  }
  return finish(opts, run.validity);
}

}  // namespace silo::cli
