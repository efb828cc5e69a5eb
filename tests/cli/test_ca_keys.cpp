// The automaton's own material keys (issue 17: the parameters a calibration
// fits): ca.friction_angle, ca.wall_friction_angle and ca.packing_fraction.
// Absent, the results are the material's bit for bit; given the material's
// values, the same bytes; a packing scales every load exactly (the split
// rules are homogeneous of degree one in the load).

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_silo.hpp"

using silo::test::run_silo;
using silo::test::scratch_dir;
using silo::test::slurp_file;
using silo::test::write_config;

namespace {

const std::string kSquare = silo::test::bead_square("0.2") + "[ca]\nwall = smooth\nrule = friction\n";

std::filesystem::path run_ca(const std::string& tag, const std::string& sets, int expect = 0) {
  const auto cfg = write_config("ca_keys.ini", kSquare);
  const auto out = scratch_dir("ca_keys_" + tag);
  const auto r = run_silo("ca --quiet --config " + cfg.string() + " --out " + out.string() + sets, tag);
  EXPECT_EQ(r.status, expect) << tag << ": " << r.err;
  return out;
}

}  // namespace

TEST(CaKeys, TheMaterialsValuesGiveTheSameBytes) {
  const auto plain = run_ca("plain", "");
  const auto same = run_ca("same", " --set ca.friction_angle=26.565 --set ca.wall_friction_angle=20");
  for (const char* f : {"ca_layers.csv", "ca_floor.csv"})
    EXPECT_EQ(slurp_file(plain / f), slurp_file(same / f)) << f;
  const auto other = run_ca("other", " --set ca.friction_angle=40 --set ca.wall_friction_angle=25");
  EXPECT_NE(slurp_file(plain / "ca_layers.csv"), slurp_file(other / "ca_layers.csv"));
  const auto j = nlohmann::json::parse(slurp_file(other / "ca_summary.json"));
  EXPECT_NEAR(j["ca"]["lattice_mu"].get<double>(), std::tan(40 * M_PI / 180), 1e-12);
  EXPECT_NEAR(j["ca"]["lattice_mu_w"].get<double>(), std::tan(25 * M_PI / 180), 1e-12);
  EXPECT_LT(std::abs(j["totals"]["balance_residual"].get<double>()), 1e-12);
}

TEST(CaKeys, PackingFractionScalesEveryLoadExactly) {
  const auto own = run_ca("own", "");
  const auto light = run_ca("light", " --set ca.packing_fraction=0.6");
  const auto j0 = nlohmann::json::parse(slurp_file(own / "ca_summary.json"));
  const auto j1 = nlohmann::json::parse(slurp_file(light / "ca_summary.json"));
  const double scale = 0.6 / j0["references"]["packing_fraction"].get<double>();
  EXPECT_EQ(j1["references"]["packing_fraction"].get<double>(), 0.6);
  EXPECT_NEAR(j1["totals"]["weight_N"].get<double>(), scale * j0["totals"]["weight_N"].get<double>(),
              1e-12 * j0["totals"]["weight_N"].get<double>());
  EXPECT_LT(std::abs(j1["totals"]["balance_residual"].get<double>()), 1e-12);
  // The CSV holds 10 significant digits: 1e-9 relative.
  for (const char* q : {"p_v_Pa", "p_h_Pa", "p_w_Pa"}) {
    const auto a = silo::test::csv_columns(slurp_file(own / "ca_layers.csv")).at(q);
    const auto b = silo::test::csv_columns(slurp_file(light / "ca_layers.csv")).at(q);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_NEAR(b[i], scale * a[i], 1e-9 * std::abs(a[i]) + 1e-12) << q;
  }
}

TEST(CaKeys, BadValuesExitTwoNamingTheKey) {
  for (const auto& [set, needle] : std::vector<std::pair<std::string, std::string>>{
           {"ca.friction_angle=95", "ca.friction_angle = 95 (--set): must be in [0, 89]"},
           {"ca.wall_friction_angle=-1", "ca.wall_friction_angle = -1 (--set): must be in [0, 89]"},
           {"ca.wall_friction_angle=30", "ca.wall_friction_angle = 30 (--set): above the lattice's friction"},
           // tan(55 deg) > sqrt 2: a contact could pull its support up
           {"ca.friction_angle=55", "ca.friction_angle = 55 (--set): above 54.74 deg"},
           {"ca.packing_fraction=0.8", "ca.packing_fraction = 0.8 (--set): must be in (0, 0.7405]"},
           {"ca.wall_mobilisation_surface=-0.5",
            "ca.wall_mobilisation_surface = -0.5 (--set): needs ca.wall_mobilisation > 0"},
           {"ca.wall_mobilisation_surface=1.5",
            "ca.wall_mobilisation_surface = 1.5 (--set): must be in [-1, 1]"},
           {"ca.lateral_ratio_surface=0.4",
            "ca.lateral_ratio_surface = 0.4 (--set): needs ca.lateral_depth > 0"},
           {"ca.lateral_depth=-2", "ca.lateral_depth = -2 (--set): must be in [0, 100]"},
           {"ca.lateral_depth=4 --set ca.lateral_ratio_surface=7",
            "ca.lateral_ratio_surface = 7 (--set): must be in [0, 3]"},
           // a free slope's lateral stress is not the bed's
           {"ca.surface=heap --set ca.lateral_depth=4 --set ca.lateral_ratio_surface=0.5",
            "ca.lateral_ratio_surface = 0.5 (--set): not with ca.surface = heap"}}) {
    const auto cfg = write_config("ca_keys_bad.ini", kSquare);
    const auto r = run_silo(
        "ca --config " + cfg.string() + " --out " + scratch_dir("ca_keys_bad").string() + " --set " + set,
        "ca_keys_bad");
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  }
}
