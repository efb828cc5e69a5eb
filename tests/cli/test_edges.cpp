// Numbers at the edges (issue 20): extreme but valid inputs, one table per
// command. Each row is one edge input (friction angles of 0 and 89.9 deg,
// mu_w = 0, a section one grain wide, one layer, a very flat and a very
// slender silo, a polygon of 1000 vertices, grains of radius ratio 10) and
// what the command must do with it:
//  * ok: exit 0; every number in every CSV of --out finite, and the run's
//    own balance closed (weight = wall vertical load + floor load, below);
//  * refused: exit 2 with "silo COMMAND: error: ", the key with its value and
//    its origin (every edge value here comes by --set).
// docs/reliability.md, "Numbers at the edges", lists the outcomes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_silo.hpp"

using namespace silo::test;
namespace fs = std::filesystem;

namespace {

enum class Expect { ok, refused };

struct Row {
  std::string name;
  std::string config;  // the --config file's text
  std::string args;    // --set options
  Expect expect = Expect::ok;
  std::string names = "";          // refused: the key and value the message must name ...
  std::string origin = "(--set)";  // ... and where the value came from
};

// A regular n-gon of circumradius r about (r, r), as a silo.vertices value.
std::string ngon(int n, double r) {
  std::string v;
  char buf[64];
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / n;
    std::snprintf(buf, sizeof buf, "%s%.9f %.9f", k ? ", " : "", r + r * std::cos(a), r + r * std::sin(a));
    v += buf;
  }
  return v;
}
std::string polygon_silo(double r, const char* height) {
  return "[silo]\nshape = polygon\nvertices = \"" + ngon(1000, r) + "\"\nheight = " + height + "\n";
}

// The glass-bead square of the CA tests (d = 6 mm, 0.1 m wide, 20 layers).
const std::string beads_material =
    "[material]\ngrain_diameter = 0.006\ndensity = 1150\nfriction_angle = 26.565\nwall_friction_angle = 20\n";
const std::string beads = "[silo]\nshape = square\nside = 0.1\nheight = 0.1\n" + beads_material;
// A slot one grain wide: 1.01 d by 17 d.
const std::string beads_slot =
    "[silo]\nshape = rectangle\nwidth = 0.00606\ndepth = 0.1\nheight = 0.1\n" + beads_material;
const std::string beads_polygon = polygon_silo(0.05, "0.1") + beads_material;
// Wheat in a 6 m circle (the references' silo).
const std::string wheat_material = "[material]\nname = wheat\ngrain_diameter = 0.005\n";
const std::string wheat = "[silo]\nshape = circle\ndiameter = 6\nheight = 24\n" + wheat_material;
const std::string wheat_polygon = polygon_silo(3.0, "24") + wheat_material;
// 300 grains of d = 1 mm (r 0.45-0.55 mm) in a 20 d square.
const std::string dep_material =
    "[material]\ngrain_diameter = 0.001\ndensity = 2500\nfriction_angle = 30\nwall_friction_angle = 20\n";
const std::string dep_fill = "[silo]\nshape = square\nside = 0.02\nheight = 0.1\n" + dep_material;
const std::string dep = dep_fill + "[deposit]\ngrains = 300\n";
const std::string dep_polygon = polygon_silo(0.01, "0.03") + dep_material + "[deposit]\ngrains = 300\n";
// 45 grains of d = 6 mm settling in a 4 d square (tests/dem's bin).
const std::string dem_material =
    "[material]\ngrain_diameter = 0.006\ndensity = 1150\nfriction_angle = 26.565\nwall_friction_angle = "
    "26.565\n";
const std::string dem_keys = "[dem]\ngrains = 45\ndamping = 20\nsettle_time = 0.05\nmax_time = 0.8\n";
const std::string dem_bin = "[silo]\nshape = square\nside = 0.024\nheight = 0.04\n" + dem_material + dem_keys;
const std::string dem = dem_bin + "dt = 1e-5\n";
// The default time step (t_contact / dem.steps_per_contact), for mixed sizes.
const std::string dem_polygon = polygon_silo(0.015, "0.04") + dem_material + dem_keys + "dt = 1e-5\n";

std::vector<Row> janssen_rows() {
  return {
      {"phi_0", wheat, "--set material.friction_angle=0", Expect::refused, "material.friction_angle = 0"},
      {"phi_89.9", wheat, "--set material.friction_angle=89.9"},
      {"phi_89.9_koenen", wheat, "--set material.friction_angle=89.9 --set reference.K_rule=koenen"},
      {"phi_w_0", wheat, "--set material.wall_friction_angle=0", Expect::refused,
       "material.wall_friction_angle = 0"},
      {"phi_w_89.9_slender", wheat, "--set material.wall_friction_angle=89.9"},
      // squat: EN 1991-4's squat expressions need h_o < z_o
      {"phi_w_89.9_squat", wheat, "--set material.wall_friction_angle=89.9 --set silo.height=3",
       Expect::refused, "material.wall_friction_angle = 89.9"},
      {"one_grain_wide", wheat, "--set silo.diameter=0.00505"},
      {"grain_as_wide_as_section", wheat, "--set silo.diameter=0.005", Expect::refused,
       "material.grain_diameter = 0.005", "a grain larger than the section"},
      {"one_grain_high", wheat, "--set silo.height=0.005"},
      {"flat", wheat, "--set silo.diameter=200 --set silo.height=0.01"},
      {"slender", wheat, "--set silo.diameter=0.05 --set silo.height=200"},
      {"polygon_1000", wheat_polygon, ""},
  };
}

// Adds rows named `name_prefix` + name with `args_prefix` before their
// options: one command's variant (a rule, a wall) of the shared rows.
struct Adder {
  std::vector<Row>& rows;
  std::string name_prefix, args_prefix;
  void operator()(const std::string& name, const std::string& config, const std::string& args,
                  Expect e = Expect::ok, const std::string& names = "",
                  const std::string& origin = "(--set)") const {
    rows.push_back({name_prefix + name, config, args_prefix + args, e, names, origin});
  }
};

// The edges every automaton command (ca, ensemble) meets on the bead bin.
void automaton_rows(const Adder& add) {
  add("phi_0", beads, "--set ca.friction_angle=0");
  add("phi_89.9", beads, "--set material.friction_angle=89.9", Expect::refused,
      "material.friction_angle = 89.9");
  add("one_grain_wide", beads, "--set silo.side=0.00606");
  add("slot_one_grain_wide", beads_slot, "");
  add("one_layer", beads, "--set ca.layers=1");
  add("flat", beads, "--set silo.side=1 --set silo.height=0.01");
  add("slender", beads, "--set silo.side=0.05 --set silo.height=20");
  add("polygon_1000", beads_polygon, "");
}

std::vector<Row> ca_rows() {
  std::vector<Row> rows;
  for (const char* rule : {"normal", "friction", "random", "qmodel"}) {
    const Adder add{rows, std::string(rule) + "/", std::string("--set ca.rule=") + rule + " "};
    automaton_rows(add);
    add("ca_phi_89.9", beads, "--set ca.friction_angle=89.9", Expect::refused, "ca.friction_angle = 89.9");
    if (std::string(rule) == "qmodel") continue;  // the q-model takes no smooth wall
    // A smooth wall no rougher than frictionless grains: mu_w = 0 under the shared rows.
    const Adder smooth{rows, add.name_prefix + "smooth_mu_w_0/",
                       add.args_prefix + "--set ca.wall=smooth --set ca.wall_friction_angle=0 "};
    automaton_rows(smooth);
    const std::string s = "--set ca.wall=smooth ";
    add("smooth/one_grain_wide", beads, s + "--set silo.side=0.00606");
    add("smooth/slender", beads, s + "--set silo.side=0.05 --set silo.height=20");
    add("smooth/polygon_1000", beads_polygon, s);
  }
  rows.push_back({"six_supports/one_grain_wide", beads, "--set ca.supports=6 --set silo.side=0.00606"});
  rows.push_back({"six_supports/one_layer", beads, "--set ca.supports=6 --set ca.layers=1"});
  rows.push_back({"six_supports/polygon_1000", beads_polygon, "--set ca.supports=6"});
  rows.push_back({"phi_w_89.9", beads, "--set material.wall_friction_angle=89.9", Expect::refused,
                  "material.wall_friction_angle = 89.9"});
  rows.push_back(
      {"phi_w_89.9_slender", beads, "--set material.wall_friction_angle=89.9 --set silo.height=1"});
  rows.push_back({"heap/repose_89.9", beads, "--set ca.surface=heap --set material.repose_angle=89.9",
                  Expect::refused, "material.repose_angle = 89.9"});
  // A slender wall, but one layer fills it squat: refused after the sweep, before any file.
  rows.push_back({"one_layer_phi_w_89.9", beads,
                  "--set silo.height=1 --set ca.layers=2 --set material.wall_friction_angle=89.9 --set "
                  "ca.wall_friction_angle=20",
                  Expect::refused, "material.wall_friction_angle = 89.9"});
  return rows;
}

std::vector<Row> ensemble_rows() {
  std::vector<Row> rows;
  for (const char* rule : {"random", "qmodel"})
    automaton_rows(
        {rows, std::string(rule) + "/", std::string("--set ensemble.runs=4 --set ca.rule=") + rule + " "});
  rows.push_back({"random/smooth/mu_w_0", beads,
                  "--set ensemble.runs=4 --set ca.wall=smooth --set ca.wall_friction_angle=0"});
  return rows;
}

std::vector<Row> deposit_rows() {
  std::vector<Row> rows;
  for (const char* wall : {"spheres", "planes"}) {
    const Adder add{rows, std::string(wall) + "/", std::string("--set deposit.wall=") + wall + " "};
    add("phi_0", dep, "--set material.friction_angle=0", Expect::refused, "material.friction_angle = 0");
    add("phi_89.9", dep, "--set material.friction_angle=89.9");
    add("phi_89.9_frictionless", dep, "--set material.friction_angle=89.9 --set deposit.friction=false");
    add("phi_w_0", dep, "--set material.wall_friction_angle=0", Expect::refused,
        "material.wall_friction_angle = 0");
    add("phi_w_89.9", dep, "--set material.wall_friction_angle=89.9", Expect::refused,
        "material.wall_friction_angle = 89.9");
    // 1.01 d: the largest default grain (r_max = 0.55 d) does not fit; 1.15 d holds one column.
    add("one_grain_wide_too_big", dep, "--set silo.side=0.00101", Expect::refused,
        "deposit.r_max (default): the largest grain does not fit", "d_c = 0.001010 m");
    add("one_grain_wide", dep, "--set silo.side=0.00115 --set deposit.grains=100");
    add("one_grain_wide_frictionless", dep,
        "--set silo.side=0.00115 --set deposit.grains=100 --set deposit.friction=false");
    add("one_layer", dep_fill, "--set deposit.fill_height=0.001");
    add("one_grain", dep, "--set deposit.grains=1");
    add("flat", dep_fill, "--set silo.side=0.1 --set silo.height=0.01 --set deposit.fill_height=0.002");
    add("slender", dep, "--set silo.side=0.005 --set silo.height=1 --set deposit.grains=2000");
    add("slender_frictionless", dep,
        "--set silo.side=0.005 --set silo.height=1 --set deposit.grains=2000 --set deposit.friction=false");
    add("polygon_1000", dep_polygon, "");
    add("radius_ratio_10", dep,
        "--set deposit.r_min=0.00005 --set deposit.r_max=0.0005 --set deposit.grains=2000");
    add("radius_ratio_10_list", dep, "--set \"deposit.radii=0.00005 1, 0.0005 1\" --set deposit.grains=2000");
  }
  rows.push_back({"point/radius_ratio_10", dep,
                  "--set deposit.fill=point --set deposit.r_min=0.00005 --set deposit.r_max=0.0005 --set "
                  "deposit.grains=2000"});
  rows.push_back({"point/flat", dep_fill,
                  "--set deposit.fill=point --set silo.side=0.1 --set silo.height=0.01 --set "
                  "deposit.fill_height=0.002"});
  return rows;
}

std::vector<Row> dem_rows() {
  // The smallest grain sets the time step: the ratio-10 rows run at 15 steps per contact.
  const std::string r10 = "--set dem.grains=12 --set dem.steps_per_contact=15 ";
  return {
      {"phi_0", dem, "--set material.friction_angle=0", Expect::refused, "material.friction_angle = 0"},
      {"mu_0", dem, "--set dem.friction=0"},
      {"phi_89.9", dem, "--set material.friction_angle=89.9"},
      {"mu_w_0", dem, "--set dem.wall_friction=0"},
      {"phi_w_89.9", dem, "--set material.wall_friction_angle=89.9", Expect::refused,
       "material.wall_friction_angle = 89.9"},
      {"one_grain_wide", dem, "--set silo.side=0.0065 --set dem.grains=5"},
      {"one_grain", dem, "--set dem.grains=1"},
      {"one_layer", dem, "--set dem.grains=9"},
      {"flat", dem, "--set silo.side=0.2 --set silo.height=0.012 --set dem.grains=60"},
      {"slender", dem,
       "--set silo.side=0.013 --set silo.height=0.2 --set dem.grains=20 --set dem.max_time=1.2 --set "
       "dem.settle_time=0.4"},
      {"polygon_1000", dem_polygon, ""},
      {"radius_ratio_10", dem_bin, r10 + "--set dem.r_min=0.0003 --set dem.r_max=0.003"},
      {"radius_ratio_10_list", dem_bin, r10 + "--set \"dem.radii=0.0003 1, 0.003 1\""},
  };
}

std::vector<Row> check_rows() {
  return {
      {"phi_0", beads, "--set material.friction_angle=0", Expect::refused, "material.friction_angle = 0"},
      {"phi_w_0", beads, "--set material.wall_friction_angle=0", Expect::refused,
       "material.wall_friction_angle = 0"},
      // `silo ca` runs on every config, so check holds the lattice's limit too.
      {"phi_89.9", beads, "--set material.friction_angle=89.9", Expect::refused,
       "material.friction_angle = 89.9"},
      // EN 1991-4's squat expressions need h_o < z_o; a slender silo takes the slender ones.
      {"phi_w_89.9", beads, "--set material.wall_friction_angle=89.9", Expect::refused,
       "material.wall_friction_angle = 89.9"},
      {"phi_w_89.9_slender", beads, "--set material.wall_friction_angle=89.9 --set silo.height=1"},
      {"ca_mu_w_0", beads, "--set ca.wall=smooth --set ca.wall_friction_angle=0"},
      {"dem_mu_0", beads, "--set dem.friction=0 --set dem.wall_friction=0"},
      {"one_grain_wide", beads, "--set silo.side=0.00606"},
      {"one_layer", beads, "--set ca.layers=1"},
      {"flat", beads, "--set silo.side=2 --set silo.height=0.01"},
      // 200 m of 6 mm grains: 1.3e9 lattice sites a layer, beyond the lattice's 32-bit cell indices.
      {"flat_200m", beads, "--set silo.side=200 --set silo.height=0.01", Expect::refused,
       "material.grain_diameter = 0.006", "lattice sites per layer exceed the 1e9"},
      {"slender", beads, "--set silo.side=0.01 --set silo.height=200"},
      {"polygon_1000", beads_polygon, ""},
      {"radius_ratio_10", dep, "--set deposit.r_min=0.00005 --set deposit.r_max=0.0005"},
  };
}

// Every cell of the CSV a finite number, except two documented markers: a
// distribution factor D_w* is nan where it is undefined (0/0: no stress in the
// band, or no grain beside the wall), and the DEM's unbalanced_ratio is inf
// while there is no contact (engine.hpp). Returns the first offence.
std::string non_finite_cell(const fs::path& csv) {
  std::istringstream in(slurp_file(csv));
  std::string line;
  std::vector<std::string> header;
  for (int row = 0; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    ++row;
    if (cells.size() != header.size()) return "row " + std::to_string(row) + ": " + line;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      const bool number = !cells[i].empty() && *end == '\0';
      if (number && std::isfinite(v)) continue;
      if (number && std::isnan(v) && header[i].rfind("D_w", 0) == 0) continue;
      if (number && std::isinf(v) && v > 0 && header[i] == "unbalanced_ratio") continue;
      return header[i] + " = '" + cells[i] + "' in row " + std::to_string(row);
    }
  }
  return header.empty() ? "no header" : "";
}

// The run's balance, from its summary (returns an empty string when closed).
//  ca, ensemble: the weight and the wall and floor loads are sums over up to
//    ~1e5 sites (the flat silo's floor), each term exact to round-off, so the
//    relative residual is bounded by about N eps = 1e5 x 1.1e-16 ~ 1e-11;
//  deposit: likewise over its grains, times the largest contact force over the
//    weight where the frictionless split amplifies loads with depth (its
//    tensions reach 1e11 times the weight in the slender column, and the
//    totals are differences of such terms);
//  dem: a dynamic bed, balanced to its own tolerance (the summary's
//    balance_tolerance, 2 %) and valid.
std::string balance(const std::string& command, const fs::path& out) {
  const fs::path file = out / (command + "_summary.json");
  if (!fs::exists(file)) return command == "janssen" ? "" : "no summary";
  const auto s = nlohmann::json::parse(slurp_file(file));
  if (!s.contains("totals")) return command == "janssen" ? "" : "no totals";
  const auto& t = s["totals"];
  for (const auto& [k, v] : t.items())
    if (!v.is_number()) return "totals." + k + " is " + v.dump();
  const auto fail = [](const char* what, double v, double tol) {
    return std::string(what) + " = " + std::to_string(v) + " beyond " + std::to_string(tol);
  };
  constexpr double tol = 1e-11;
  if (command == "ca") {
    const double r = t["balance_residual"].get<double>();
    return std::abs(r) <= tol ? "" : fail("balance_residual", r, tol);
  }
  if (command == "ensemble") {
    const double r = t["max_balance_residual"].get<double>();
    return r <= tol ? "" : fail("max_balance_residual", r, tol);
  }
  if (command == "deposit") {
    const double r = t["balance_residual"].get<double>();
    const double scaled = tol * std::max(1.0, t["max_contact_over_total_weight"].get<double>());
    return std::abs(r) <= scaled ? "" : fail("balance_residual", r, scaled);
  }
  if (command == "dem") {
    if (!s["valid"].get<bool>()) return "not valid: " + s["invalid_reasons"].dump();
    const double e = t["balance_error"].get<double>();
    const double dem_tol = t["balance_tolerance"].get<double>();
    return std::abs(e) <= dem_tol ? "" : fail("balance_error", e, dem_tol);
  }
  return "";
}

void run_rows(const std::string& command, const std::vector<Row>& rows) {
  int ok = 0, refused = 0;
  for (const Row& row : rows) {
    const std::string tag = command + "_" + row.name;
    std::string file = tag;
    for (char& ch : file)
      if (ch == '/') ch = '_';
    const auto cfg = write_config("edge_" + file + ".ini", row.config);
    const fs::path out = scratch_dir("edges_out") / file;
    fs::remove_all(out);
    const auto r =
        run_silo(command + " --quiet --config " + cfg.string() + " --out " + out.string() + " " + row.args,
                 "edge_" + file);
    const std::string where = tag + ": ";
    if (row.expect == Expect::refused) {
      ++refused;
      EXPECT_EQ(r.status, 2) << where << r.err;
      EXPECT_NE(r.err.find("silo " + command + ": error: "), std::string::npos) << where << r.err;
      EXPECT_NE(r.err.find(row.names), std::string::npos)
          << where << "expected '" << row.names << "' in " << r.err;
      EXPECT_NE(r.err.find(row.origin), std::string::npos)
          << where << "expected '" << row.origin << "' in " << r.err;
      EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out)) << where << "a refused run wrote files";
      continue;
    }
    ++ok;
    ASSERT_EQ(r.status, 0) << where << r.err;
    if (command == "check") {
      EXPECT_NE(r.out.find(": valid"), std::string::npos) << where << r.out;
      continue;
    }
    int csvs = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      if (e.path().extension() != ".csv") continue;
      ++csvs;
      const std::string bad = non_finite_cell(e.path());
      EXPECT_EQ(bad, "") << where << e.path().filename().string();
    }
    EXPECT_GE(csvs, 1) << where << "no CSV";
    EXPECT_EQ(balance(command, out), "") << where;
  }
  EXPECT_GE(ok, 1) << command;
  EXPECT_GE(refused, 1) << command;
}

}  // namespace

TEST(EdgeInputs, Janssen) { run_rows("janssen", janssen_rows()); }
TEST(EdgeInputs, CaEveryRule) { run_rows("ca", ca_rows()); }
TEST(EdgeInputs, Ensemble) { run_rows("ensemble", ensemble_rows()); }
TEST(EdgeInputs, Deposit) { run_rows("deposit", deposit_rows()); }
TEST(EdgeInputs, Dem) { run_rows("dem", dem_rows()); }
TEST(EdgeInputs, Check) { run_rows("check", check_rows()); }
