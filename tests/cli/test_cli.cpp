#include <gtest/gtest.h>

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

// Every shipped config must load and validate.
TEST(Cli, EveryShippedConfigPassesCheck) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SILO_SOURCE_DIR) / "configs")) {
    if (e.path().extension() != ".ini") continue;
    const auto r = run_silo("check --config " + e.path().string(), "check");
    EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.err;
    EXPECT_NE(r.out.find("valid"), std::string::npos) << r.out;
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(Cli, JanssenWritesCsvAndSummary) {
  const auto out = scratch_dir("janssen_out");
  const auto cfg = write_config("good.ini", good);
  const auto r = run_silo("janssen --config " + cfg.string() + " --out " + out.string(), "janssen");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = slurp_file(out / "janssen_layers.csv");
  EXPECT_EQ(csv.rfind("layer,z_m,p_v_Pa,p_h_Pa,p_w_Pa,p_v_janssen_Pa", 0), 0u) << csv.substr(0, 200);
  EXPECT_NE(slurp_file(out / "janssen_summary.json").find("\"slenderness\": \"slender\""), std::string::npos);
  EXPECT_NE(r.out.find("p_hf_EN_Pa"), std::string::npos);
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
       "q-model needs ca.wall = grains"},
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
