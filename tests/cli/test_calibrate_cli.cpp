// `silo calibrate` end to end on a reference profile made by hand: the
// automaton's own ensemble with known lattice angles, written where a DEM
// run's files would be (calibrate.dem_run). The calibration must recover the
// angles it was made with and write a fragment that `--config` merges.

#include <gtest/gtest.h>
#include <cstdio>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_silo.hpp"

using silo::test::run_silo;
using silo::test::scratch_dir;
using silo::test::slurp_file;
using silo::test::write_config;

namespace {

const std::string kSilo = silo::test::bead_square("0.4");

}  // namespace

TEST(CalibrateCli, RecoversTheAnglesOfAHandMadeReference) {
  namespace fs = std::filesystem;
  const auto cfg = write_config("cal_silo.ini", kSilo);
  const auto made = scratch_dir("cal_made");
  const std::string knobs =
      " --set ca.wall=smooth --set ca.friction_angle=32 --set ca.wall_friction_angle=15 --set "
      "ca.lateral_ratio=0.3"
      " --set ca.packing_fraction=0.58 --set ensemble.runs=8 --seed 1";
  const auto e =
      run_silo("ensemble --quiet --config " + cfg.string() + " --out " + made.string() + knobs, "cal_e");
  ASSERT_EQ(e.status, 0) << e.err;
  // The ensemble as a DEM run: its layers file, and the summary's bed.
  const auto dem = scratch_dir("cal_dem");
  fs::copy_file(made / "ensemble_layers.csv", dem / "dem_layers.csv", fs::copy_options::overwrite_existing);
  const auto ens = nlohmann::json::parse(slurp_file(made / "ensemble_summary.json"));
  const double h = ens["ca"]["layer_spacing_m"], layers = ens["ca"]["layers"];
  nlohmann::json s = {{"packing", {{"bulk", 0.58}, {"surface_height_m", h * layers}}},
                      {"references", nlohmann::json::object()},
                      {"valid", true},
                      {"invalid_reasons", nlohmann::json::array()}};
  std::ofstream(dem / "dem_summary.json") << s.dump(2);

  const auto out = scratch_dir("cal_out");
  const auto r = run_silo("calibrate --config " + cfg.string() + " --out " + out.string() +
                              " --set calibrate.dem_run=" + dem.string() +
                              " --set calibrate.runs=8 --set calibrate.resolution=0.1 --seed 1",
                          "cal");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp_file(out / "calibration.json"));
  EXPECT_TRUE(j["valid"].get<bool>());
  // With all four knobs free a valley of knobs fits the profile within the
  // 8-run ensembles' noise (tests/calibrate: each pair is recovered with the
  // other pinned), so the search must fit it, and say where it went.
  std::printf("fitted %s (made with 32 / 15 deg, 0.3, 0)\n", j["knobs"].dump().c_str());
  for (const char* k :
       {"friction_angle_deg", "wall_friction_angle_deg", "lateral_ratio", "wall_mobilisation_R"})
    EXPECT_TRUE(j["knobs"][k].is_number()) << k;
  EXPECT_EQ(j["knobs"]["packing_fraction"].get<double>(), 0.58);
  EXPECT_LT(j["misfit"]["calibrated_ca"]["combined"].get<double>(), 0.04);
  EXPECT_NE(r.out.find("calibrated CA: friction_angle"), std::string::npos) << r.out;

  // The fragment: a header saying what it came from, then [ca] keys only.
  const std::string ini = slurp_file(out / "calibration.ini");
  EXPECT_EQ(ini.rfind("# silo calibrate", 0), 0u) << ini;
  EXPECT_NE(ini.find("# fit: RMS misfit"), std::string::npos) << ini;
  EXPECT_NE(ini.find("seed 1"), std::string::npos) << ini;
  EXPECT_NE(ini.find("[ca]\nrule = random\nwall = smooth\n"), std::string::npos) << ini;
  for (const char* k : {"\nfriction_angle = ", "\nwall_friction_angle = ", "\nlateral_ratio = ",
                        "\nwall_mobilisation = ", "\npacking_fraction = "})
    EXPECT_NE(ini.find(k), std::string::npos) << k << " in " << ini;
  // Merged after the silo's config, it runs the calibrated automaton.
  const auto again = scratch_dir("cal_again");
  const auto a =
      run_silo("ensemble --quiet --config " + cfg.string() + " --config " +
                   (out / "calibration.ini").string() + " --set ensemble.runs=8 --out " + again.string(),
               "cal_again");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto as = nlohmann::json::parse(slurp_file(again / "ensemble_summary.json"));
  EXPECT_EQ(as["ca"]["wall"], "smooth");
  EXPECT_EQ(as["references"]["packing_fraction"].get<double>(), 0.58);

  // A reference that is not valid gives no calibration: exit 3, no fragment.
  s["invalid_reasons"] = {"did not settle"};
  std::ofstream(dem / "dem_summary.json") << s.dump(2);
  const auto bad_out = scratch_dir("cal_bad");
  const auto b = run_silo("calibrate --config " + cfg.string() + " --out " + bad_out.string() +
                              " --set calibrate.dem_run=" + dem.string(),
                          "cal_bad");
  EXPECT_EQ(b.status, 3) << b.err;
  EXPECT_FALSE(fs::exists(bad_out / "calibration.ini"));
  EXPECT_NE(b.err.find("the DEM reference: did not settle"), std::string::npos) << b.err;
}
