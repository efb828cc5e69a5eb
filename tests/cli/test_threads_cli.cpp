// Every command with a --threads option (ensemble, dem, compare, calibrate,
// element) run through the binary on 1, 2 and 3 threads must write the same files:
// each CSV, checkpoint, VTK file and fragment byte for byte, each JSON
// summary once the fields that measure the machine rather than the run are
// removed (by name: run times, rates, memory, the thread count). This
// machine has two cores, so 3 threads oversubscribe: the team's threads are
// descheduled and finish out of order. The library's own tests
// (Ensemble.BitIdenticalForAnyThreadCount,
// Engine.DeterministicRunToRunAndAcrossThreadCounts,
// Polydisperse.BitIdenticalAcrossThreadCounts) do the same below the CLI;
// tools/tsan.sh runs these under ThreadSanitizer.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "run_silo.hpp"

using namespace silo::test;

namespace {

namespace fs = std::filesystem;

// The summaries' fields that depend on the machine, the load or the thread
// count, not on the run's numbers (src/io/*_result.cpp, src/cli/cmd_*.cpp).
const std::set<std::string> kMachineFields = {"threads",
                                              "elapsed_s",
                                              "run_s",
                                              "setup_s",
                                              "cpu_s",
                                              "fit_s",
                                              "deposition_s",
                                              "seconds",
                                              "site_updates_per_s",
                                              "grain_steps_per_s",
                                              "grain_steps_per_cpu_s",
                                              "grains_per_second",
                                              "peak_rss_MiB"};

// `j` less kMachineFields at any depth; each "threads" value goes to `threads`.
nlohmann::json without_machine_fields(const nlohmann::json& j, std::vector<int>& threads) {
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : j) out.push_back(without_machine_fields(v, threads));
    return out;
  }
  if (!j.is_object()) return j;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [k, v] : j.items()) {
    if (k == "threads" && v.is_number_integer()) threads.push_back(v.get<int>());
    if (!kMachineFields.count(k)) out[k] = without_machine_fields(v, threads);
  }
  return out;
}

// The files a run wrote under `dir`, by relative path. Left out: compare's
// HTML page and any PNG, drawings of the CSVs and summaries compared here
// (the page prints the run times and its own directory).
std::map<std::string, std::string> outputs(const fs::path& dir, std::vector<int>& threads) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const fs::path& p = e.path();
    if (p.extension() == ".html" || p.extension() == ".png") continue;
    std::string bytes = slurp_file(p);
    if (p.extension() == ".json")
      bytes = without_machine_fields(nlohmann::json::parse(bytes), threads).dump(1);
    files[fs::relative(p, dir).string()] = std::move(bytes);
  }
  return files;
}

// Runs `silo <args> --threads T --out <dir>` for T = 1, 2, 3 and requires the
// same exit status (one of `statuses`) and the same files each time.
void expect_same_files_on_1_2_3_threads(const std::string& name, const std::string& args,
                                        const std::vector<int>& statuses = {0}) {
  std::map<std::string, std::string> first;
  int first_status = -1;
  for (int t : {1, 2, 3}) {
    const std::string tag = name + "_t" + std::to_string(t);
    const fs::path out = scratch_dir(tag);
    fs::remove_all(out);  // a file from an earlier run would be compared too
    const auto r = run_silo(args + " --quiet --threads " + std::to_string(t) + " --out " + out.string(), tag);
    ASSERT_TRUE(std::find(statuses.begin(), statuses.end(), r.status) != statuses.end())
        << name << " on " << t << " threads: exit " << r.status << "\n"
        << r.err;
    std::vector<int> threads;
    const auto files = outputs(out, threads);
    for (int n : threads) EXPECT_EQ(n, t) << name << ": a summary's thread count";
    if (t == 1) {
      first = files;
      first_status = r.status;
      EXPECT_FALSE(first.empty()) << name;
      continue;
    }
    EXPECT_EQ(r.status, first_status) << name << " on " << t << " threads";
    std::vector<std::string> names, first_names;
    for (const auto& f : files) names.push_back(f.first);
    for (const auto& f : first) first_names.push_back(f.first);
    ASSERT_EQ(names, first_names) << name << " on " << t << " threads";
    for (const auto& [file, bytes] : files)  // no EXPECT_EQ: a diff of a whole file says little
      EXPECT_TRUE(bytes == first.at(file))
          << name << ": " << file << " differs between 1 and " << t << " threads";
  }
}

// The wheat square of the CLI tests (0.1 m, 5 mm grains), 0.3 m high.
const std::string kWheat =
    "[silo]\nshape = square\nside = 0.1\nheight = 0.3\n[material]\nname = wheat\ngrain_diameter = 0.005\n";

}  // namespace

// Seven runs in batches of 4 x threads (4, 8, 12 runs), and the quantile
// sketch beyond 4 exact runs.
TEST(Threads, EnsembleWritesTheSameFilesOn1To3Threads) {
  const auto cfg =
      write_config("thr_ens.ini", kWheat + "[ca]\nrule = random\n[ensemble]\nruns = 7\nexact_runs = 4\n");
  expect_same_files_on_1_2_3_threads("thr_ensemble", "ensemble --seed 5 --config " + cfg.string());
}

// 600 grains, past the 512 from which the DEM's loops run on the team
// (dem::kParallelMin), thrown about a lattice at 0.5 m/s for 5000 steps:
// contacts, list rebuilds, recording steps, a checkpoint and a VTK frame
// every 1000 steps. It does not settle in that time (exit 3, the same on
// every thread count).
TEST(Threads, DemWritesTheSameFilesOn1To3Threads) {
  const auto cfg = write_config(
      "thr_dem.ini",
      "[silo]\nshape = square\nside = 0.06\nheight = 0.12\n"
      "[material]\ngrain_diameter = 0.006\ndensity = 1150\nfriction_angle = 26.565\nwall_friction_angle = "
      "20\n"
      "[dem]\ninsert = lattice\ngrains = 600\nlattice_spacing = 1.05\ninitial_speed = 0.5\ndamping = 20\n"
      "dt = 1e-5\nsettle_time = 0.04\nmax_time = 0.05\naverage_time = 0.002\nsample_every = 50\n"
      "output_every = 200\ncheckpoint_every = 1000\nvtk_every = 1000\n");
  expect_same_files_on_1_2_3_threads("thr_dem", "dem --config " + cfg.string(), {0, 3});
}

// Without the DEM, compare's threaded models are the ensemble and the
// calibrated CA (here from a fragment): both on the glass-bead square.
TEST(Threads, CompareWritesTheSameFilesOn1To3Threads) {
  const auto cfg = write_config("thr_cmp.ini", silo::test::bead_square("0.2"));
  const auto fragment =
      write_config("thr_cmp_calibration.ini",
                   "[ca]\nrule = random\nwall = smooth\nfriction_angle = 30\n"
                   "wall_friction_angle = 18\nlateral_ratio = 0.4\nwall_mobilisation = 0.5\n"
                   "packing_fraction = 0.6\n");
  expect_same_files_on_1_2_3_threads(
      "thr_compare", "compare --no-dem --seed 2 --config " + cfg.string() +
                         " --set compare.ensemble_runs=5 --set compare.calibration=" + fragment.string());
}

// The calibration's search evaluates CA ensembles on the team: fitted to a
// reference made by the ensemble itself (as CalibrateCli does), coarsely.
TEST(Threads, CalibrateWritesTheSameFilesOn1To3Threads) {
  const auto cfg = write_config("thr_cal.ini", silo::test::bead_square("0.2"));
  const auto made = scratch_dir("thr_cal_made");
  const auto e =
      run_silo("ensemble --quiet --seed 1 --threads 1 --config " + cfg.string() + " --out " + made.string() +
                   " --set ca.wall=smooth --set ca.friction_angle=32 --set ca.wall_friction_angle=15"
                   " --set ca.lateral_ratio=0.3 --set ca.packing_fraction=0.58 --set ensemble.runs=4",
               "thr_cal_e");
  ASSERT_EQ(e.status, 0) << e.err;
  const auto dem = scratch_dir("thr_cal_dem");
  fs::copy_file(made / "ensemble_layers.csv", dem / "dem_layers.csv", fs::copy_options::overwrite_existing);
  const auto ens = nlohmann::json::parse(slurp_file(made / "ensemble_summary.json"));
  const double h = ens["ca"]["layer_spacing_m"], layers = ens["ca"]["layers"];
  const nlohmann::json s = {{"packing", {{"bulk", 0.58}, {"surface_height_m", h * layers}}},
                            {"references", nlohmann::json::object()},
                            {"valid", true},
                            {"invalid_reasons", nlohmann::json::array()}};
  std::ofstream(dem / "dem_summary.json") << s.dump(2);
  expect_same_files_on_1_2_3_threads(
      "thr_calibrate",
      "calibrate --seed 1 --config " + cfg.string() + " --set calibrate.dem_run=" + dem.string() +
          " --set calibrate.runs=4 --set calibrate.resolution=1",
      {0, 3});  // 4-run ensembles may put the best knobs on the box's edge: exit 3, the same files
}

// The element tests' box on the team (600 grains, past dem::kParallelMin):
// the preparation's six servos, then the triaxial's side servos and its
// samples to 2 % strain. One confining stress leaves the envelope
// undetermined (exit 3, the same on every thread count).
TEST(Threads, ElementWritesTheSameFilesOn1To3Threads) {
  const auto cfg = write_config(
      "thr_el.ini",
      "[silo]\nshape = square\nside = 0.1\nheight = 0.2\n"
      "[material]\ngrain_diameter = 0.006\ndensity = 1150\nfriction_angle = 26.565\nwall_friction_angle = "
      "20\n"
      "[element]\ngrains = 600\ninertial_number = 1e-3\nprep_inertial_number = 1e-2\nconfining = 1e4\n"
      "max_strain = 0.02\n");
  expect_same_files_on_1_2_3_threads("thr_element", "element --test triaxial --config " + cfg.string(), {3});
}
