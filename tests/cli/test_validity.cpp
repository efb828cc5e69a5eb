// Issue 16: no invalid result passes as a valid one. Each case ran with exit
// status 0 and printed meaningless numbers before: a silo with a hopper in the
// flat-floor models, a fit that is not determined, a reference column whose
// unit weight was not the one the docs named.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "run_silo.hpp"

using silo::test::run_silo;
using silo::test::scratch_dir;
using silo::test::slurp_file;

namespace {

const std::string kConfigs = std::string(SILO_SOURCE_DIR) + "/configs/";

nlohmann::json summary(const std::filesystem::path& out, const char* command) {
  return nlohmann::json::parse(slurp_file(out / (std::string(command) + "_summary.json")));
}

}  // namespace

// configs/sand_rectangle.ini has a 1.5 m hopper; ca and deposit used to fill a
// flat-floored box with no word of it.
TEST(Validity, FlatFloorModelsRefuseAHopperNamingTheKeys) {
  for (const char* command : {"ca", "deposit"}) {
    const auto out = scratch_dir(std::string("hopper_") + command);
    const auto r = run_silo(std::string(command) + " --config " + kConfigs + "sand_rectangle.ini" +
                                " --set deposit.grains=100 --out " + out.string(),
                            std::string("hopper_") + command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("silo.hopper_height = 1.5"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("sand_rectangle.ini:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("flat floor only"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / (std::string(command) + "_layers.csv"))) << command;
  }
  // silo check still accepts the config: the DEM and the references model the hopper.
  const auto c = run_silo("check --config " + kConfigs + "sand_rectangle.ini", "hopper_check");
  EXPECT_EQ(c.status, 0) << c.err;
}

// The glass-bead hexagon 0.1 m deep: z0 of its p_h is about three times A/U
// (0.065 m), so the profile has not saturated within the fill. The
// least-squares p_sat and z0 are extrapolations and are not printed.
TEST(Validity, AFitThatIsNotDeterminedPrintsNoNumber) {
  const auto out = scratch_dir("fit_shallow");
  const auto r = run_silo(
      "ca --config " + kConfigs + "glass_beads_hexagon.ini --set silo.height=0.1 --out " + out.string(),
      "fit_shallow");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto fit = summary(out, "ca")["fit"];
  EXPECT_EQ(fit["status"], "not_saturated") << fit.dump();
  EXPECT_FALSE(fit["valid"].get<bool>());
  EXPECT_FALSE(fit.contains("p_sat_Pa"));
  EXPECT_FALSE(fit.contains("K_eff"));
  EXPECT_GT(fit["z0_lower_bound_m"].get<double>(), 0.09);
  EXPECT_EQ(r.out.find("p_sat ="), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not saturated within the fill"), std::string::npos) << r.out;
  // The full 1.2 m column saturates: its fit is a result.
  const auto full = scratch_dir("fit_full");
  const auto f =
      run_silo("ca --config " + kConfigs + "glass_beads_hexagon.ini --out " + full.string(), "fit_full");
  ASSERT_EQ(f.status, 0) << f.err;
  const auto ok = summary(full, "ca")["fit"];
  EXPECT_EQ(ok["status"], "determined") << ok.dump();
  EXPECT_GT(ok["p_sat_Pa"].get<double>(), 0.0);
  EXPECT_NE(f.out.find("p_sat ="), std::string::npos) << f.out;
}

// docs/ca.md: a config's material.unit_weight is the unit weight of the
// references (p_X_janssen_Pa, as in silo janssen); the model's own, rho_s g
// times its packing, is in p_X_janssen_model_gamma_Pa. glass_beads gives
// 15,000 N/m^3; its lattice packs to 17,437.
TEST(Validity, ConfigUnitWeightIsTheReferencesAndTheModelsIsNamed) {
  const auto out = scratch_dir("gamma_ca");
  const auto r = run_silo("ca --quiet --config " + kConfigs +
                              "glass_beads_hexagon.ini --set silo.height=0.2 --out " + out.string(),
                          "gamma_ca");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = summary(out, "ca")["references"]["janssen"];
  EXPECT_EQ(j["unit_weight_N_m3"].get<double>(), 15000.0);
  EXPECT_EQ(j["unit_weight_source"], "material.unit_weight");
  const double packing = summary(out, "ca")["references"]["packing_fraction"];
  EXPECT_NEAR(j["model_unit_weight_N_m3"].get<double>(), 2500 * 9.81 * packing, 1e-6 * 2500 * 9.81);
  const std::string csv = slurp_file(out / "ca_layers.csv");
  EXPECT_NE(csv.find("p_h_janssen_Pa"), std::string::npos);
  EXPECT_NE(csv.find("p_h_janssen_model_gamma_Pa"), std::string::npos);
  // silo janssen on the same config takes the same unit weight.
  const auto jout = scratch_dir("gamma_janssen");
  ASSERT_EQ(
      run_silo("janssen --quiet --config " + kConfigs + "glass_beads_hexagon.ini --out " + jout.string())
          .status,
      0);
  const auto jj = summary(jout, "janssen")["references"]["janssen"];
  EXPECT_EQ(jj["unit_weight_N_m3"], j["unit_weight_N_m3"]);
  EXPECT_EQ(summary(jout, "janssen")["references"]["en1991"]["gamma_u_N_m3"],
            summary(out, "ca")["references"]["en1991"]["gamma_u_N_m3"]);
}

// Issue 17: --config repeats, the files merge in order and a later key wins,
// each value keeping the file:line it came from, in every command.
TEST(ConfigMerge, LaterFilesWinAndOriginsAreKept) {
  const auto base = silo::test::write_config("merge_base.ini",
                                             "[silo]\nshape = square\nside = 0.1\nheight = 0.3\n"
                                             "[material]\ngrain_diameter = 0.006\ndensity = 1150\n"
                                             "friction_angle = 26.565\nwall_friction_angle = 20\n");
  const auto over = silo::test::write_config("merge_over.ini", "# the second file\n[silo]\nheight = 0.2\n");
  const auto out = scratch_dir("merge");
  const auto r = run_silo(
      "janssen --quiet --config " + base.string() + " --config " + over.string() + " --out " + out.string(),
      "merge");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto in = summary(out, "janssen")["inputs"];
  EXPECT_EQ(in["values"]["silo.height"]["value"], "0.2");
  EXPECT_EQ(in["values"]["silo.height"]["origin"], over.string() + ":3");
  EXPECT_EQ(in["values"]["silo.side"]["origin"], base.string() + ":3");
  EXPECT_EQ(in["config_file"], base.string() + " + " + over.string());
  // The other order: the first file's height wins back.
  const auto r2 = run_silo(
      "janssen --quiet --config " + over.string() + " --config " + base.string() + " --out " + out.string(),
      "merge2");
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_EQ(summary(out, "janssen")["inputs"]["values"]["silo.height"]["value"], "0.3");
  // A bad value in the second file is named with its own file and line.
  const auto bad = silo::test::write_config("merge_bad.ini", "[material]\n\ndensity = heavy\n");
  const auto b = run_silo(
      "ca --config " + base.string() + " --config " + bad.string() + " --out " + out.string(), "merge_bad");
  EXPECT_EQ(b.status, 2) << b.err;
  EXPECT_NE(b.err.find("material.density = 'heavy' (" + bad.string() + ":3)"), std::string::npos) << b.err;
  // An unknown key in the second file is refused, exit 2.
  const auto unknown = silo::test::write_config("merge_unknown.ini", "[ca]\nrulez = random\n");
  const auto u =
      run_silo("ca --config " + base.string() + " --config " + unknown.string() + " --out " + out.string(),
               "merge_unknown");
  EXPECT_EQ(u.status, 2) << u.err;
  EXPECT_NE(u.err.find("ca.rulez"), std::string::npos) << u.err;
  EXPECT_NE(u.err.find(unknown.string() + ":2"), std::string::npos) << u.err;
}
