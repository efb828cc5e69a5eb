#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "run_silo.hpp"

using namespace silo::test;
namespace fs = std::filesystem;

namespace {
const std::string good = R"([silo]
shape = circle
diameter = 6
height = 24

[material]
name = wheat
grain_diameter = 0.005
)";
}

// Every shipped config must load and validate, with every value in its
// plausible range (no warning).
TEST(Cli, EveryShippedConfigPassesCheck) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SILO_SOURCE_DIR) / "configs")) {
    if (e.path().extension() != ".ini") continue;
    const auto r = run_silo("check --config " + e.path().string(), "check");
    EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.err;
    EXPECT_EQ(r.err, "") << e.path();
    EXPECT_NE(r.out.find("valid"), std::string::npos) << r.out;
    ++n;
  }
  EXPECT_GE(n, 5);
}

// `silo check` reads every command's section as that command does, so a bad
// [dem], [compare] or [calibrate] value in a config fails the check, not
// only the run.
TEST(Cli, CheckValidatesTheDemCompareAndCalibrateSections) {
  const auto cfg = write_config("check_sections.ini", good);
  for (const auto& [set, needle] : std::vector<std::pair<std::string, std::string>>{
           {"dem.restitution=2", "dem.restitution = 2: must be in (0, 1] (--set)"},
           {"dem.steps_per_contact=10", "dem.steps_per_contact = 10: must be in [15, 1e4]"},
           {"compare.dem_grains=5", "compare.dem_grains = 5 (--set): must be in [100, 1e7]"},
           {"compare.calibration=/no/such/file.ini",
            "compare.calibration = /no/such/file.ini (--set): no such file"},
           {"calibrate.runs=1", "calibrate.runs = 1 (--set): must be in [2, 1e5]"},
           {"calibrate.band_height=-1", "calibrate.band_height = -1 (--set): must be in (0, silo.height]"}}) {
    const auto r = run_silo("check --config " + cfg.string() + " --set " + set, "check_sections");
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_NE(r.err.find(needle), std::string::npos) << set << ": " << r.err;
  }
  const auto ok = run_silo("check --config " + cfg.string() + " --set dem.grains=500", "check_sections_ok");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("dem            500 grains"), std::string::npos) << ok.out;
}

TEST(Cli, JanssenWritesCsvAndSummary) {
  const auto out = scratch_dir("janssen_out");
  const auto cfg = write_config("good.ini", good);
  const auto r = run_silo("janssen --config " + cfg.string() + " --out " + out.string(), "janssen");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = slurp_file(out / "janssen_layers.csv");
  EXPECT_EQ(csv.rfind("layer,z_m,p_v_Pa,p_h_Pa,p_w_Pa,p_v_janssen_Pa", 0), 0u) << csv.substr(0, 200);
  EXPECT_NE(slurp_file(out / "janssen_summary.json").find("\"slenderness\": \"slender\""), std::string::npos);
  EXPECT_NE(r.out.find("p_hf_en1991_Pa"), std::string::npos) << r.out;  // as the CSV names it
  EXPECT_NE(r.out.find("wrote " + out.string() + "/: janssen_layers.csv, janssen_summary.json\n"),
            std::string::npos)
      << r.out;
  // The wrote line names the plot too, when output.plot made one.
  const auto p =
      run_silo("janssen --config " + cfg.string() + " --out " + out.string() + " --set output.plot=true",
               "janssen_plot");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_NE(p.out.find("janssen_summary.json, janssen_profile.png\n"), std::string::npos) << p.out;
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(run_silo("--help").status, 0);
  EXPECT_NE(run_silo("--help").out.find("janssen"), std::string::npos);
  EXPECT_EQ(run_silo("--version").status, 0);
  EXPECT_EQ(run_silo("janssen --help").status, 0);
  EXPECT_EQ(run_silo("").status, 2);
}

// A table of bad inputs: each gives exit status 2 and a message naming the culprit.
struct Bad {
  const char* name;
  std::string config;  // file content ("" = use `good`)
  std::string args;    // extra arguments
  const char* expect;
};

// Each case: exit status 2, a message naming the culprit, and no output file.
template <std::size_t N>
void check_bad_inputs(const std::string& command, const Bad (&cases)[N]) {
  for (const auto& bc : cases) {
    std::string args = bc.args;
    if (args.find("--config") == std::string::npos) {
      const auto cfg = write_config(std::string(bc.name) + ".ini", bc.config.empty() ? good : bc.config);
      args = "--config " + cfg.string() + " " + args;
    }
    const auto out = scratch_dir(std::string("bad_") + bc.name);
    const auto r = run_silo(command + " " + args + " --out " + out.string(), bc.name);
    EXPECT_EQ(r.status, 2) << bc.name << ": " << r.err;
    EXPECT_NE(r.err.find(bc.expect), std::string::npos)
        << bc.name << ": stderr was '" << r.err << "', expected to contain '" << bc.expect << "'";
    EXPECT_FALSE(fs::exists(out / (command + "_layers.csv"))) << bc.name << " wrote output despite the error";
  }
}

TEST(Cli, BadInputsExitTwoNamingTheCulprit) {
  const Bad cases[] = {
      {"unknown_key", good + "colour = red\n", "", "unknown key material.colour"},
      {"unknown_section", good + "[silos]\nshape = circle\n", "", "unknown section [silos]"},
      {"bad_number",
       "[silo]\nshape = circle\ndiameter = six\nheight = 24\n[material]\nname = wheat\ngrain_diameter = "
       "0.005\n",
       "", "silo.diameter = 'six'"},
      {"line_number",
       "[silo]\nshape = circle\ndiameter = six\nheight = 24\n[material]\nname = wheat\ngrain_diameter = "
       "0.005\n",
       "", ".ini:3"},
      {"no_equals", good + "oops\n", "", ":9: expected 'key = value'"},
      {"twice", good + "name = maize\n", "", "material.name given twice"},
      {"bowtie",
       "[silo]\nshape = polygon\nvertices = \"0 0, 2 2, 2 0, 0 2\"\nheight = 5\n[material]\nname = "
       "sand\ngrain_diameter = 0.001\n",
       "", "crosses"},
      {"bad_set", good, "--set silo.diameter=-3", "silo.diameter = -3 (--set)"},
      {"set_syntax", good, "--set diameter", "--set 'diameter'"},
      {"missing_file", "", "--config /nonexistent/x.ini", "cannot open"},
      {"bad_option", good, "--frobnicate", "frobnicate"},
      {"bad_threads", good, "--threads 0", "--threads"},
      {"angle", good, "--set material.friction_angle=90", "material.friction_angle"},
      {"negative_angle", good, "--set material.wall_friction_angle=-10",
       "material.wall_friction_angle = -10"},
      {"grain_wider_than_section", good, "--set material.grain_diameter=7",
       "material.grain_diameter = 7 (--set): a grain larger than the section (d_c = "},
      {"grain_reason", good, "--set material.grain_diameter=7", "not one grain fits across"},
      {"misspelt_key", "[silo]\nshape = circle\ndiamter = 6\nheight = 24\n[material]\nname = wheat\n", "",
       "misspelt_key.ini:3); did you mean silo.diameter? [silo] keys are: shape, diameter"},
      {"misspelt_set", good, "--set material.grain_diametre=0.004", "did you mean material.grain_diameter?"},
      {"misspelt_section", good + "[sillo]\nshape = circle\n", "", "unknown section [sillo]"},
      {"section_hint", good + "[sillo]\nshape = circle\n", "", "did you mean [silo]?"},
      {"wrong_section", good, "--set silo.grain_diameter=0.004", "did you mean material.grain_diameter?"},
  };
  check_bad_inputs("janssen", cases);
}

// The automaton's own keys, through `silo ca` / `silo ensemble`.
TEST(Cli, BadCaInputsExitTwoNamingTheCulprit) {
  const Bad cases[] = {
      {"ca_rule", good + "[ca]\nrule = magic\n", "", "ca.rule: unknown rule 'magic'"},
      {"ca_wall", good, "--set ca.wall=glass", "ca.wall = glass (--set)"},
      {"ca_periodic", good, "--set ca.periodic=true",
       "ca.periodic = true (--set): only for silo.shape = rectangle"},
      {"ca_supports", good, "--set ca.supports=4", "ca.supports = 4"},
      {"ca_layers", good, "--set ca.layers=0", "ca.layers = 0"},
      {"ca_smooth", good, "--set ca.wall=smooth --set material.wall_friction_angle=40",
       "material.wall_friction_angle"},
      {"ca_qmodel_smooth", good, "--set ca.wall=smooth --set ca.rule=qmodel",
       "a scalar rule needs ca.wall = grains"},
      {"ca_heap_outside", good, "--set ca.surface=heap --set ca.heap_x=9", "apex outside the section"},
      {"ca_tiny_grain", good, "--set material.grain_diameter=1e-5", "lattice sites per layer"},
  };
  check_bad_inputs("ca", cases);
  const Bad ens[] = {
      {"ens_rule", good, "--set ca.rule=normal",
       "ca.rule = normal (--set): an ensemble needs a stochastic rule (random or qmodel); try --set "
       "ca.rule=random"},
      {"ens_runs", good, "--set ensemble.runs=0", "ensemble.runs = 0"},
      {"ens_exact", good, "--set ensemble.exact_runs=-1", "ensemble.exact_runs = -1"},
      {"ens_q", good, "--set ensemble.quantiles=0.5,1.5", "each quantile must lie in (0, 1)"},
  };
  check_bad_inputs("ensemble", ens);
}

// A 0.1 m square bin of wheat, 0.3 m high, 5 mm grains; `ca` the [ca] and
// later sections.
std::string small_square(const std::string& ca) {
  return "[silo]\nshape = square\nside = 0.1\nheight = 0.3\n[material]\nname = wheat\n"
         "grain_diameter = 0.005\n[ca]\n" +
         ca;
}

TEST(Cli, CaAndEnsembleRunAndBalance) {
  const auto cfg = write_config("ca_small.ini", small_square("rule = random\n[ensemble]\nruns = 6\n"));
  const auto out = scratch_dir("ca_out");
  const auto r = run_silo("ca --config " + cfg.string() + " --out " + out.string() + " --seed 4", "ca");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"ca_layers.csv", "ca_floor.csv", "ca_summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(slurp_file(out / "ca_layers.csv").find("p_h_janssen_Pa"), std::string::npos);
  const auto e1 = run_silo(
      "ensemble --config " + cfg.string() + " --out " + (out / "t1").string() + " --threads 1 --quiet", "e1");
  const auto e2 = run_silo(
      "ensemble --config " + cfg.string() + " --out " + (out / "t2").string() + " --threads 2 --quiet", "e2");
  ASSERT_EQ(e1.status, 0) << e1.err;
  ASSERT_EQ(e2.status, 0) << e2.err;
  // same bytes whatever the thread count
  EXPECT_EQ(slurp_file(out / "t1" / "ensemble_layers.csv"), slurp_file(out / "t2" / "ensemble_layers.csv"));
  EXPECT_NE(slurp_file(out / "t1" / "ensemble_layers.csv").find("p_h_q95_Pa"), std::string::npos);
}

// No shipped config names a rule: the ensemble's default is random (silo
// ca's stays normal), its quantiles exact for so few runs.
TEST(Cli, EnsembleRunsOnAShippedConfig) {
  const auto out = scratch_dir("ens_shipped");
  const std::string config = (fs::path(SILO_SOURCE_DIR) / "configs" / "goda_ebert.ini").string();
  const auto r = run_silo("ensemble --config " + config +
                              " --set silo.height=0.1 --set ensemble.runs=3 --quiet --out " + out.string(),
                          "ens_shipped");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = slurp_file(out / "ensemble_summary.json");
  EXPECT_NE(json.find("\"rule\": \"random\""), std::string::npos) << json.substr(0, 800);
  EXPECT_NE(json.find("\"quantile_method\": \"exact order statistics, type 7 linear interpolation\""),
            std::string::npos);
  const auto normal =
      run_silo("ensemble --config " + config + " --set ca.rule=normal --out " + out.string(), "ens_normal");
  EXPECT_EQ(normal.status, 2);
  EXPECT_NE(normal.err.find("--set ca.rule=random"), std::string::npos) << normal.err;
}

// EN 1991-4's h_c follows the fill, not the wall: 30 layers of 5 mm grains
// (h = 4.082 mm) in a 0.3 m high square fill 0.1225 m: h_c/d_c = 1.22, an
// intermediate bin, where the full wall would make it slender (3.0).
TEST(Cli, CaTakesEnHcFromTheFill) {
  const auto cfg = write_config("ca_part.ini", small_square("layers = 30\n"));
  const auto out = scratch_dir("ca_part_out");
  const auto r = run_silo("ca --config " + cfg.string() + " --out " + out.string() + " --quiet", "ca");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = slurp_file(out / "ca_summary.json");
  EXPECT_NE(json.find("\"h_c_m\": 0.12247"), std::string::npos) << json.substr(0, 600);
  EXPECT_NE(json.find("\"slenderness\": \"intermediate\""), std::string::npos);
}

TEST(Cli, UnknownCommandExitsTwo) {
  const auto r = run_silo("frobnicate --config x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos);
}

// Legal values that are more likely slips of units (docs/inputs.md): a warning
// on stderr naming key, value, origin and range, once, whatever --quiet says;
// the run goes on.
TEST(Cli, ImplausibleValuesWarnButRun) {
  const std::string def = (fs::path(SILO_SOURCE_DIR) / "configs" / "default.ini").string();
  const auto out = scratch_dir("warn_out");
  struct Case {
    const char* set;
    const char* expect;
    std::size_t warnings = 1;
  };
  const Case cases[] = {
      {"silo.diameter=6000",
       "silo janssen: warning: silo.diameter = 6000 (--set) is outside the plausible range of 0.01 to 200 m"},
      {"material.friction_angle=0.5",
       "silo janssen: warning: material.friction_angle = 0.5 (--set) is outside the plausible range of 5 to "
       "60 deg"},
      // 1.2 grains across: a column of 1 site per layer, and a grain over 0.1 m
      {"material.grain_diameter=5",
       "silo janssen: warning: material.grain_diameter = 5 (--set): grains across the section d_c / d = 1.19",
       2},
      {"material.grain_diameter=0.5", "material.grain_diameter = 0.5 (--set) is outside the plausible range"},
      {"material.density=2.5", "material.density = 2.5 (--set) is outside the plausible range of 100 to"},
      {"silo.height=24000", "silo.height = 24000 (--set)"},
  };
  for (const auto& c : cases) {
    const auto r =
        run_silo("janssen --quiet --config " + def + " --out " + out.string() + " --set " + c.set, "warn");
    EXPECT_EQ(r.status, 0) << c.set << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.set << ": stderr was '" << r.err << "'";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), std::ptrdiff_t(c.warnings)) << c.set << "\n"
                                                                                        << r.err;
  }
  EXPECT_TRUE(fs::exists(out / "janssen_layers.csv"));
  // silo check warns too, naming the file's line.
  const auto cfg = write_config("radians.ini", good + "friction_angle = 0.5\n");
  const auto r = run_silo("check --config " + cfg.string(), "warn_check");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("silo check: warning: material.friction_angle = 0.5 (" + cfg.string() + ":9)"),
            std::string::npos)
      << r.err;
}

namespace {

// A copy of the build's bin/silo and share/silo/plot_profile.py under `root`
// (the installed layout), or of the binary alone; the binary's path, quoted
// for the shell.
std::string copy_of_build(const fs::path& root, bool with_script) {
  fs::remove_all(root);
  fs::create_directories(root / "bin");
  fs::copy_file(SILO_BINARY, root / "bin" / "silo");
  if (with_script) {
    fs::create_directories(root / "share" / "silo");
    fs::copy_file(fs::path(SILO_BINARY).parent_path().parent_path() / "share" / "silo" / "plot_profile.py",
                  root / "share" / "silo" / "plot_profile.py");
  }
  return "'" + (root / "bin" / "silo").string() + "'";
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

// output.plot needs neither the source tree nor a shell: a copy of the build
// in a directory whose name has spaces plots every command's profile.
TEST(Cli, PlotsFromACopyOfTheBuild) {
  const fs::path root = scratch_dir("plot") / "copy of build";
  const std::string silo = copy_of_build(root, true);
  const auto cfg = write_config("plot.ini", small_square("layers = 20\n[ensemble]\nruns = 2\n[deposit]\n"
                                                         "fill_height = 0.03\n[dem]\ngrains = 60\n"
                                                         "max_time = 0.05\nsettle_time = 0.02\n"));
  for (const std::string command : {"janssen", "ca", "ensemble", "deposit", "dem"}) {
    const fs::path out = root / ("out " + command);
    // The DEM stops at 0.05 s, unsettled: its files are marked invalid (a
    // first '#' line, which the script skips) and it warns so.
    const std::string extra = command == "dem" ? " --allow-unsettled" : "";
    const auto r = run_program(silo,
                               command + " --quiet --config " + cfg.string() + " --out " + quoted(out) +
                                   " --set output.plot=true" + extra,
                               "plot_" + command);
    ASSERT_EQ(r.status, 0) << command << ": " << r.err;
    EXPECT_EQ(r.err.find("output.plot"), std::string::npos) << command << ": " << r.err;
    const fs::path png = out / (command + "_profile.png");
    ASSERT_TRUE(fs::exists(png)) << command << ": " << r.err;
    EXPECT_GT(fs::file_size(png), 1000u) << command;
  }
}

// Without the script the plot is lost, nothing else: a warning naming what
// was looked for, exit 0 and the results. SILO_PLOT_SCRIPT points elsewhere.
TEST(Cli, PlotWithoutItsScriptWarns) {
  const fs::path root = scratch_dir("noplot") / "bare";
  const std::string silo = copy_of_build(root, false);
  const auto cfg = write_config("noplot.ini", good);
  const fs::path out = root / "out";
  const std::string args =
      "janssen --quiet --config " + cfg.string() + " --out " + quoted(out) + " --set output.plot=true";
  const auto r = run_program(silo, args, "noplot");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("silo janssen: warning: output.plot = true (--set): no "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the plot script " + (root / "share" / "silo" / "plot_profile.py").string() +
                       " does not exist"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(out / "janssen_layers.csv"));
  EXPECT_TRUE(fs::exists(out / "janssen_summary.json"));
  EXPECT_FALSE(fs::exists(out / "janssen_profile.png"));

  const fs::path script = fs::path(SILO_BINARY).parent_path().parent_path() / "share/silo/plot_profile.py";
  const auto e = run_program("SILO_PLOT_SCRIPT=" + quoted(script) + " " + silo, args, "envplot");
  EXPECT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(e.err, "");
  EXPECT_TRUE(fs::exists(out / "janssen_profile.png"));
}
