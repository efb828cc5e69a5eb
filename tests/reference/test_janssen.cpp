// Janssen solution: limits, identities and the K rules.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"
#include "silo/reference/janssen.hpp"

namespace silo::reference {
namespace {

// A wheat-like fill in a 6 m circular silo: R = A/U = D/4 = 1.5 m.
JanssenParams wheat_like() { return {9000.0, 0.5, 0.4, 1.5}; }

TEST(Janssen, DepthIsHydraulicRadiusOverKMu) {
  // z0 = R/(K mu) = 1.5/(0.5*0.4) = 7.5 m; one division: round-off only.
  EXPECT_NEAR(janssen_depth_m(wheat_like()), 7.5, 1e-15 * 7.5);
}

TEST(Janssen, SaturationAtFiftyJanssenDepths) {
  // p_h -> gamma A/(mu U) = gamma R / mu; at z = 50 z0 the remainder is
  // exp(-50) ~ 2e-22, far below the 1e-12 relative tolerance (round-off level).
  const JanssenParams p = wheat_like();
  const double z0 = janssen_depth_m(p);
  const double p_sat = p.unit_weight_N_m3 * p.hydraulic_radius_m / p.mu_w;
  EXPECT_NEAR(janssen_saturation_p_h_Pa(p), p_sat, 1e-14 * p_sat);
  EXPECT_NEAR(janssen(p, 50.0 * z0).p_h_Pa, p_sat, 1e-12 * p_sat);
}

TEST(Janssen, NinetyNinePercentOfSaturationAtZ0Ln100) {
  // 1 - exp(-ln 100) = 0.99 exactly; only round-off in exp/log: 1e-12 relative.
  const JanssenParams p = wheat_like();
  const double z0 = janssen_depth_m(p);
  const double p_h = janssen(p, z0 * std::log(100.0)).p_h_Pa;
  EXPECT_NEAR(p_h / janssen_saturation_p_h_Pa(p), 0.99, 1e-12);
}

TEST(Janssen, WallTractionIsMuTimesNormalPressure) {
  // p_w = mu p_h and p_h = K p_v by definition: one multiplication, 1e-15.
  const JanssenParams p = wheat_like();
  for (double z : {0.1, 1.0, 5.0, 20.0, 100.0}) {
    const Pressures q = janssen(p, z);
    EXPECT_NEAR(q.p_w_Pa, p.mu_w * q.p_h_Pa, 1e-15 * q.p_w_Pa) << "z = " << z;
    EXPECT_NEAR(q.p_h_Pa, p.K * q.p_v_Pa, 1e-15 * q.p_h_Pa) << "z = " << z;
  }
}

TEST(Janssen, HydrostaticLimitNearTheSurface) {
  // p_v = gamma z (1 - z/(2 z0) + ...): the relative deviation from gamma z is
  // z/(2 z0). At z = 1e-6 z0 that is 5e-7, so a 1e-6 tolerance tests the limit
  // (and that 1 - exp(-x) is not lost to cancellation, which would give ~1e-10
  // absolute error on x = 1e-6, i.e. 1e-4 relative).
  const JanssenParams p = wheat_like();
  const double z = 1e-6 * janssen_depth_m(p);
  EXPECT_NEAR(janssen(p, z).p_v_Pa / (p.unit_weight_N_m3 * z), 1.0, 1e-6);
  EXPECT_EQ(janssen(p, 0.0).p_v_Pa, 0.0);
}

TEST(Janssen, SliceEquilibrium) {
  // dp_v/dz = gamma - (U/A) mu p_h (the ODE Janssen solved): central
  // difference with h = 1e-3 m has truncation error ~h^2 p''' / 6 ~ 1e-9
  // relative of gamma; 1e-6 leaves room for round-off in the difference.
  const JanssenParams p = wheat_like();
  const double h = 1e-3;
  for (double z : {0.5, 3.0, 7.5, 15.0}) {
    const double dpv = (janssen(p, z + h).p_v_Pa - janssen(p, z - h).p_v_Pa) / (2.0 * h);
    const double rhs = p.unit_weight_N_m3 - p.mu_w * janssen(p, z).p_h_Pa / p.hydraulic_radius_m;
    EXPECT_NEAR(dpv, rhs, 1e-6 * p.unit_weight_N_m3) << "z = " << z;
  }
}

TEST(Janssen, InvalidParametersThrowInputError) {
  JanssenParams p = wheat_like();
  p.mu_w = 0.0;
  EXPECT_THROW(janssen_depth_m(p), InputError);
  p = wheat_like();
  p.K = -1.0;
  EXPECT_THROW(janssen(p, 1.0), InputError);
  EXPECT_THROW(janssen(wheat_like(), -1.0), std::invalid_argument);
}

TEST(KRule, ValuesAtThirtyDegrees) {
  // sin 30 deg = 1/2 (to round-off in deg_to_rad and sin): 1e-14.
  EXPECT_NEAR(lateral_ratio(KRule::jaky, 30.0), 0.5, 1e-14);
  EXPECT_NEAR(lateral_ratio(KRule::koenen, 30.0), 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(lateral_ratio(KRule::en1991, 30.0), 0.55, 1e-14);
  EXPECT_EQ(lateral_ratio(KRule::given, 30.0, 0.42), 0.42);
}

TEST(KRule, GivenNeedsAPositiveK) {
  try {
    lateral_ratio(KRule::given, 30.0);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "reference.K_rule = given needs material.K");
  }
  EXPECT_THROW(lateral_ratio(KRule::given, 30.0, 0.0), InputError);
  EXPECT_THROW(lateral_ratio(KRule::given, 30.0, std::nan("")), InputError);
}

TEST(KRule, AngleOutsideOpenIntervalNamesTheKey) {
  for (double phi : {0.0, 90.0, -5.0, 120.0, std::nan("")}) {
    try {
      lateral_ratio(KRule::jaky, phi);
      FAIL() << "no throw for phi = " << phi;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("material.friction_angle"), std::string::npos) << e.what();
    }
  }
}

TEST(KRule, ParseRoundTripsAndListsTheWords) {
  for (KRule r : {KRule::jaky, KRule::koenen, KRule::en1991, KRule::given}) {
    EXPECT_EQ(parse_k_rule(to_string(r)), r);
  }
  try {
    parse_k_rule("x");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "reference.K_rule: unknown rule 'x' (expected one of: jaky, koenen, en1991, given)");
  }
}

// EN 1991-4 Annex E, Table E.1: K_m tabulated next to phi_im. For every
// material row, K_m is within 0.025 of 1.1 (1 - sin phi_im) (eq. 4.7); the
// 'default' row is a conservative envelope (0.031 off) and is excluded. The
// tolerance is the table's scatter about the formula (the tabulated K_m are
// rounded to 0.01 and are not computed from eq. 4.7), as stated in the CSV.
TEST(KRule, En1991RuleMatchesTableE1) {
  const std::string path = std::string(SILO_SOURCE_DIR) + "/tests/data/en1991-4_table_e1.csv";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line;
  std::vector<std::string> header;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    auto column = [&](const std::string& name) {
      for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == name) return std::stod(cells.at(i));
      }
      ADD_FAILURE() << "column " << name << " missing";
      return 0.0;
    };
    if (cells.at(0) == "default") continue;
    const double K_rule = lateral_ratio(KRule::en1991, column("phi_im_deg"));
    EXPECT_LE(std::abs(column("K_m") - K_rule), 0.025) << cells.at(0);
    ++rows;
  }
  EXPECT_GE(rows, 8);
}

}  // namespace
}  // namespace silo::reference
