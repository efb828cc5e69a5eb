// One table of bad inputs across the commands (issue 20): each row is a
// command, a config file's text and/or --set options, and what the message
// must name: the key with its value, and the value's origin ("file:line" or
// --set). Every row must exit 2 with "silo COMMAND: error: ..." on stderr
// and leave --out as it found it. Each is refused before any model runs; the
// checkpoint rows resume from a tiny DEM run made once.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "run_silo.hpp"

using namespace silo::test;
namespace fs = std::filesystem;

namespace {

const std::string wheat_bin =
    "[silo]\nshape = circle\ndiameter = 6\nheight = 24\n[material]\nname = wheat\ngrain_diameter = 0.005\n";
// Lines 1-4 [silo], 5-9 [material], 10 [deposit]: its keys from line 11.
const std::string deposit_bin =
    "[silo]\nshape = square\nside = 0.02\nheight = 0.1\n[material]\ngrain_diameter = 0.001\n"
    "density = 2500\nfriction_angle = 30\nwall_friction_angle = 20\n[deposit]\n";
// The 4 d square of tests/dem: lines 1-4 [silo], 5-9 [material], 10 [dem] (dt on
// line 13), the keys a row adds from line 16.
const std::string dem_bin =
    "[silo]\nshape = square\nside = 0.024\nheight = 0.04\n[material]\ngrain_diameter = 0.006\n"
    "density = 1150\nfriction_angle = 26.565\nwall_friction_angle = 26.565\n"
    "[dem]\ngrains = 45\ndamping = 20\ndt = 1e-5\nsettle_time = 0.05\nmax_time = 0.8\n";

// The checkpoints' run (checkpoint_dir) differs from dem_bin by these.
const std::string ck_sets = " --set dem.grains=9 --set dem.max_time=0.002";

struct Row {
  const char* command;
  const char* name;
  std::string config;  // the --config file's text
  std::string args;    // --set options and other arguments; CK stands for the checkpoint directory
  std::string names;   // the key and its value, as the message must give them
  std::string origin;  // "@:LINE" (@ = the config file), "--set", or the option
};

std::vector<Row> rows() {
  const std::string w = wheat_bin, dep = deposit_bin, dem = dem_bin;
  return {
      // janssen: the [silo], [material], [reference] and [output] sections
      {"janssen", "number",
       "[silo]\nshape = circle\ndiameter = six\nheight = 24\n" + w.substr(w.find("[material]")), "",
       "silo.diameter = 'six'", "@:3"},
      {"janssen", "negative_set", w, "--set silo.diameter=-3", "silo.diameter = -3", "--set"},
      {"janssen", "huge_number", w, "--set silo.height=1e400", "silo.height = '1e400'", "--set"},
      {"janssen", "segments", w, "--set silo.segments=2", "silo.segments = 2", "--set"},
      {"janssen", "shape_word", w, "--set silo.shape=oval", "silo.shape = oval", "--set"},
      {"janssen", "unused_shape_key", w, "--set silo.side=3", "silo.side = 3", "--set"},
      {"janssen", "friction_90", w + "friction_angle = 90\n", "", "material.friction_angle = 90", "@:8"},
      {"janssen", "material_name", w, "--set material.name=gravel", "material.name = gravel", "--set"},
      {"janssen", "grain_too_big", w, "--set material.grain_diameter=7", "material.grain_diameter = 7",
       "--set"},
      {"janssen", "packing", w + "[reference]\npacking_fraction = 0.9\n", "",
       "reference.packing_fraction = 0.9", "@:9"},
      {"janssen", "points", w, "--set reference.points=1", "reference.points = 1", "--set"},
      {"janssen", "k_rule", w, "--set reference.K_rule=given", "reference.K_rule = given", "--set"},
      {"janssen", "plot_word", w + "[output]\nplot = maybe\n", "", "output.plot = 'maybe'", "@:9"},
      {"janssen", "unknown_key", w + "colour = red\n", "", "unknown key material.colour", "@:8"},
      {"janssen", "bowtie",
       "[silo]\nshape = polygon\nvertices = \"0 0, 2 2, 2 0, 0 2\"\nheight = 5\n" +
           w.substr(w.find("[material]")),
       "", "silo.vertices (@:3): polygon is not simple", "at (1, 1)"},
      {"janssen", "vertex_word",
       "[silo]\nshape = polygon\nvertices = \"0 0, 2 0, 2 x\"\n"
       "height = 5\n" +
           w.substr(w.find("[material]")),
       "", "vertex 2 '2 x'", "silo.vertices (@:3)"},
      {"janssen", "hopper_outlet_wider", w, "--set silo.hopper_height=2 --set silo.hopper_outlet=7",
       "silo.hopper_outlet = 7 m must be smaller than the section's d_c", "--set"},
      {"janssen", "outlet_outside", w,
       "--set silo.outlet_shape=circle --set silo.outlet_size=0.5 --set silo.outlet_x=10",
       "the circular outlet of diameter 0.5 m at (10, ", "silo.outlet_x: --set"},
      {"janssen", "outlet_wider",
       w.substr(0, w.find("[material]")) + "outlet_shape = circle\noutlet_size = 8\n" +
           w.substr(w.find("[material]")),
       "", "the circular outlet of diameter 8 m", "silo.outlet_size: @:6"},
      // ca and ensemble
      {"ca", "rule", w + "[ca]\nrule = magic\n", "", "unknown rule 'magic'", "@:9"},
      {"ca", "layers", w + "[ca]\nlayers = 0\n", "", "ca.layers = 0", "@:9"},
      {"ca", "supports", w, "--set ca.supports=4", "ca.supports = 4", "--set"},
      {"ca", "heap_apex", w, "--set ca.surface=heap --set ca.heap_x=9", "ca.heap_x = 9", "--set"},
      {"ca", "hopper", w, "--set silo.hopper_height=2 --set silo.hopper_outlet=1", "silo.hopper_height = 2",
       "--set"},
      {"ensemble", "runs", w, "--set ensemble.runs=0", "ensemble.runs = 0", "--set"},
      {"ensemble", "quantiles", w + "[ensemble]\nquantiles = 0.5,1.5\n", "", "ensemble.quantiles = 0.5,1.5",
       "@:9"},
      {"ensemble", "deterministic", w, "--set ca.rule=normal", "ca.rule = normal", "--set"},
      // deposit
      {"deposit", "radius_weight_negative", dep + "grains = 10\nradii = \"0.0005 1, 0.0004 -1\"\n", "",
       "deposit.radii = 0.0005 1, 0.0004 -1", "@:12"},
      {"deposit", "radius_weight_zero", dep + "grains = 10\nradii = \"0.0005 0\"\n", "",
       "deposit.radii = 0.0005 0", "@:12"},
      {"deposit", "radius_weight_word", dep + "grains = 10\nradii = \"0.0005 heavy\"\n", "",
       "deposit.radii = 0.0005 heavy", "@:12"},
      {"deposit", "radius_negative", dep + "grains = 10\n", "--set deposit.radii=-0.0005",
       "deposit.radii = -0.0005", "--set"},
      {"deposit", "radius_too_big", dep + "grains = 10\nradii = \"0.02\"\n", "", "deposit.radii = 0.02",
       "@:12"},
      {"deposit", "radius_tiny", dep + "radii = \"1e-300\"\n", "", "with grains of deposit.radii = 1e-300",
       "@:11"},
      {"deposit", "grains_zero", dep + "grains = 0\n", "", "deposit.grains = 0", "@:11"},
      {"deposit", "fill_height", dep + "grains = 10\n", "--set deposit.fill_height=2",
       "deposit.fill_height = 2", "--set"},
      {"deposit", "inlet_outside", dep + "grains = 10\nfill = point\nfill_x = 0.5\n", "",
       "deposit.fill_x = 0.5", "@:13"},
      {"deposit", "on_hopper", dep + "grains = 10\n",
       "--set silo.hopper_height=0.01 --set silo.hopper_outlet=0.005", "silo.hopper_outlet = 0.005", "--set"},
      // dem: refused before the first step
      {"dem", "dt_set", dem, "--set dem.dt=2e-4", "dem.dt = 0.0002 s exceeds t_contact/15", "--set"},
      {"dem", "dt_file", dem, "--set dem.youngs_modulus=1e12", "dem.dt = 1e-05 s exceeds t_contact/15",
       "@:13"},
      {"dem", "grains_over_capacity", dem, "--set dem.grains=1000", "dem.grains = 1000: the lattice",
       "--set"},
      {"dem", "grains_over_limit", dem, "--set dem.grains=60000000", "dem.grains = 6e+07", "--set"},
      {"dem", "radius_weight_zero", dem + "radii = \"0.002 0\"\n", "", "dem.radii = 0.002 0", "@:16"},
      {"dem", "radius_range_reversed", dem, "--set dem.r_min=0.003 --set dem.r_max=0.002",
       "dem.r_max = 0.002", "--set"},
      {"dem", "radius_forms_together", dem, "--set dem.r_min=0.002 --set dem.radii=0.002",
       "dem.r_min = 0.002", "--set"},

      {"dem", "rain_rate", dem + "insert = rain\nrate = 1e9\n", "",
       "dem.rate = 1e+09 grains/s: more than the section", "@:17"},
      {"dem", "point_mass_rate", dem + "insert = point\nmass_rate = 1e4\n", "",
       "dem.mass_rate = 1e+04 kg/s: more than the inlet", "@:17"},
      {"dem", "point_outside", dem + "insert = point\nrate = 100\nfill_x = 1\n", "", "dem.fill_x = 1",
       "@:18"},
      {"dem", "restitution", dem, "--set dem.restitution=2", "dem.restitution = 2", "--set"},
      {"dem", "insert_word", dem + "insert = bucket\n", "", "dem.insert = bucket", "@:16"},
      {"dem", "rolling_model", dem, "--set dem.rolling_model=spring", "dem.rolling_model = spring", "--set"},
      {"dem", "rolling_damping", dem, "--set dem.rolling_damping=2", "dem.rolling_damping = 2", "--set"},
      {"dem", "discharge_no_outlet", dem, "--set dem.discharge_at=0.1", "dem.discharge_at = 0.1", "--set"},
      {"dem", "outlet_outside",
       dem.substr(0, dem.find("[material]")) +
           "outlet_shape = circle\noutlet_size = 0.012\n"
           "outlet_x = 0.05\n" +
           dem.substr(dem.find("[material]")),
       "", "the circular outlet of diameter 0.012 m at (0.05, 0) m", "silo.outlet_x: @:7"},
      {"dem", "outlet_wider", dem, "--set silo.outlet_shape=circle --set silo.outlet_size=0.03",
       "the circular outlet of diameter 0.03 m", "silo.outlet_size: --set"},
      {"dem", "rect_outlet_wider", dem, "--set silo.outlet_shape=rectangle --set silo.outlet_size=0.03",
       "the rectangular outlet 0.03 x 0.03 m", "silo.outlet_size: --set"},
      {"dem", "hopper_outlet_wider", dem, "--set silo.hopper_height=0.012 --set silo.hopper_outlet=0.03",
       "silo.hopper_outlet = 0.03 m must be smaller than the section's d_c", "--set"},
      {"dem", "resume_nothing", dem, "--resume", "no checkpoint dem_checkpoint_*.bin in", "--resume"},
      {"dem", "resume_missing_file", dem, "--resume /no/such/ck.bin", "/no/such/ck.bin: cannot open",
       "--resume"},
      {"dem", "resume_other_config", dem, "--resume --out CK" + ck_sets + " --set dem.damping=10",
       "was written for another config: dem.damping = 20 there, 10 here", "--resume"},
      {"dem", "resume_other_seed", dem, "--resume --out CK --seed 7" + ck_sets, "seed = 1 there, 7 here",
       "--resume"},
      {"dem", "resume_truncated", dem, "--resume CK/truncated.bin", "truncated.bin: truncated data",
       "--resume"},
      {"dem", "resume_corrupt", dem, "--resume CK/corrupt.bin",
       "corrupt.bin: checksum mismatch (corrupt file)", "--resume"},
      {"dem", "resume_not_a_checkpoint", dem, "--resume CK/text.bin", "text.bin: not a silo checkpoint",
       "--resume"},
      // compare and check
      {"compare", "dem_grains", w, "--no-dem --set compare.dem_grains=5", "compare.dem_grains = 5", "--set"},
      {"compare", "calibration_missing", w + "[compare]\ncalibration = /no/such/calibration.ini\n",
       "--no-dem", "compare.calibration = /no/such/calibration.ini", "@:9"},
      {"compare", "on_hopper", w, "--no-dem --set silo.hopper_height=2 --set silo.hopper_outlet=1",
       "silo.hopper_height = 2", "--set"},
      {"compare", "resume_file", w, "--resume x.bin", "--resume x.bin: silo compare takes no file",
       "--resume"},
      // Memory bounds (io/footprint.hpp): the estimate, and the key to change.
      {"ca", "memory_lattice", w, "--set material.grain_diameter=0.0002", "the lattice automaton needs about",
       "material.grain_diameter = 0.0002 (--set)"},
      {"deposit", "memory_limit", dep + "grains = 2000\n", "--max-memory 1K", "the deposition needs about",
       "--max-memory 1 KiB"},
      {"ca", "max_memory_unit", w, "--max-memory 5Q", "--max-memory '5Q': unknown unit 'Q'", "--max-memory"},
      {"dem", "max_memory_negative", dem, "--max-memory=-1G", "--max-memory '-1G': must be a positive size",
       "--max-memory"},
      {"element", "element_grains", w + "[element]\ngrains = 2\n", "--test triaxial", "element.grains = 2",
       "@:9"},
      {"element", "element_stresses_order", w, "--test oedometer --set element.stresses=2e4,1e4",
       "element.stresses = 10000: the levels must increase", "--set"},
      {"element", "element_list_word", w, "--test triaxial --set element.confining=1e4,abc",
       "element.confining = 1e4,abc", "--set"},
      {"element", "element_test_word", w, "--test shear", "--test shear: unknown test 'shear'", "--test"},
      {"element", "element_wave_law", w, "--test wave --set element.wave_laws=hooke,hertzian",
       "element.wave_laws = hooke,hertzian (--set): unknown contact law 'hertzian'", "--set"},
      {"element", "element_material_needs_triaxial", w, "--test oedometer --write-material WM",
       "--write-material", "needs the triaxial"},
      {"check", "calibrate_runs", w + "[calibrate]\nruns = 1\n", "", "calibrate.runs = 1", "@:9"},
      {"check", "dem_restitution", w + "[dem]\nrestitution = 2\n", "", "dem.restitution = 2", "@:9"},
      {"check", "deposit_wall", w, "--set deposit.wall=glass", "deposit.wall = glass", "--set"},
      {"check", "misspelt", w + "diamter = 6\n", "", "unknown key material.diamter", "@:8"},
  };
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// Every file under `dir` with its bytes: what a refused run must leave as it was.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp_file(e.path());
  return out;
}

// A tiny DEM run that writes checkpoints (9 grains, 0.002 s, one every 100
// steps), and three damaged copies of the newest beside them.
fs::path checkpoint_dir() {
  const fs::path ck = scratch_dir("bad_inputs_ck");
  const auto cfg = write_config("bad_inputs_ck.ini", dem_bin);
  const auto r = run_silo("dem --quiet --allow-unsettled --config " + cfg.string() + " --out " + ck.string() +
                              ck_sets + " --set dem.checkpoint_every=100",
                          "bad_inputs_ck");
  EXPECT_EQ(r.status, 0) << r.err;
  fs::path newest;
  for (const auto& e : fs::directory_iterator(ck))
    if (e.path().filename().string().rfind("dem_checkpoint_", 0) == 0) newest = std::max(newest, e.path());
  const std::string bytes = slurp_file(newest);
  EXPECT_GT(bytes.size(), 100u);
  std::ofstream(ck / "truncated.bin", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::string corrupt = bytes;
  corrupt[corrupt.size() - 20] ^= 0x5a;  // inside the payload: its checksum no longer matches
  std::ofstream(ck / "corrupt.bin", std::ios::binary) << corrupt;
  std::ofstream(ck / "text.bin") << "[silo]\nshape = circle\n";
  return ck;
}

}  // namespace

TEST(BadInputs, EveryRowExitsTwoNamingKeyValueAndOriginAndWritesNothing) {
  const auto table = rows();
  ASSERT_GE(table.size(), 40u);
  std::map<std::string, int> per_command;
  const fs::path ck = checkpoint_dir();
  for (const Row& row : table) {
    ++per_command[row.command];
    const auto cfg = write_config(std::string("bad_") + row.name + ".ini", row.config);
    std::string args = replace_all(row.args, "CK", ck.string());
    fs::path out = ck;
    if (args.find("--out ") == std::string::npos) {
      out = scratch_dir("bad_inputs_out") / row.name;
      fs::remove_all(out);
      args += " --out " + out.string();
    }
    const auto before = contents(out);
    const auto r = run_silo(std::string(row.command) + " --config " + cfg.string() + " " + args, row.name);
    const std::string where = std::string(row.command) + " " + row.name + ": ";
    EXPECT_EQ(r.status, 2) << where << r.err;
    EXPECT_NE(r.err.find("silo " + std::string(row.command) + ": error: "), std::string::npos)
        << where << r.err;
    for (const std::string& needle :
         {replace_all(row.names, "@", cfg.string()), replace_all(row.origin, "@", cfg.string())})
      EXPECT_NE(r.err.find(needle), std::string::npos)
          << where << "stderr was '" << r.err << "', expected '" << needle << "'";
    EXPECT_EQ(contents(out), before) << where << "--out changed";
  }
  for (const char* c : {"janssen", "ca", "ensemble", "deposit", "dem", "compare", "element", "check"})
    EXPECT_GE(per_command[c], 3) << c;
}
