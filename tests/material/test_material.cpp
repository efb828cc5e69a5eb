#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"
#include "silo/material/material.hpp"

using namespace silo;
using namespace silo::material;

// The compiled-in table must be the transcription kept in tests/data (the
// table as the project was given it); exact equality, since both are the
// same decimals.
TEST(En1991Table, MatchesTheTranscribedCsv) {
  const std::string path = std::string(SILO_SOURCE_DIR) + "/tests/data/en1991-4_table_e1.csv";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line;
  int rows = 0;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream ss(line);
    std::string name, cell;
    std::getline(ss, name, ',');
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 12u) << line;
    const En1991Row* r = find_en1991_row(name);
    ASSERT_NE(r, nullptr) << name;
    const double expect[] = {r->gamma_l_kN_m3, r->gamma_u_kN_m3, r->phi_r_deg, r->phi_im_deg,
                             r->a_phi,         r->K_m,           r->a_K,       r->mu_m_D1,
                             r->mu_m_D2,       r->mu_m_D3,       r->a_mu,      r->C_op};
    for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(v[i], expect[i]) << name << " column " << i;
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(en1991_rows().size()));
}

TEST(En1991Table, HasTheIssueMaterials) {
  for (const char* n : {"wheat", "barley", "maize", "cement", "sand", "coal", "iron_ore_pellets", "default"})
    EXPECT_NE(find_en1991_row(n), nullptr) << n;
  EXPECT_EQ(find_en1991_row("gravel"), nullptr);
}

Material glass() {
  return {.grain_diameter_m = 0.006,
          .density_kg_m3 = 2500,
          .friction_angle_deg = 25,
          .wall_friction_angle_deg = 15,
          .repose_angle_deg = 24};
}

TEST(Material, DerivedQuantities) {
  const Material m = glass();
  EXPECT_NEAR(m.mu(), std::tan(25 * pi / 180), 1e-15);
  EXPECT_NEAR(m.grain_mass_kg(), 2500 * pi * 0.006 * 0.006 * 0.006 / 6, 1e-18);
  EXPECT_NO_THROW(validate(m));
}

TEST(Material, ValidationNamesTheKey) {
  auto expect_msg = [](Material m, const char* key) {
    try {
      validate(m);
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  Material m = glass();
  m.friction_angle_deg = 90;
  expect_msg(m, "material.friction_angle");
  m = glass();
  m.wall_friction_angle_deg = 0;
  expect_msg(m, "material.wall_friction_angle");
  m = glass();
  m.grain_diameter_m = -1;
  expect_msg(m, "material.grain_diameter");
  m = glass();
  m.density_kg_m3 = std::nan("");
  expect_msg(m, "material.density");
}

// A custom material's EN 1991-4 K_m follows eq. (4.7) and it takes the
// conservative factors of the "default" row.
TEST(Material, CustomEn1991Basis) {
  const auto e = to_en1991(glass(), 15000);
  EXPECT_NEAR(e.K_m, 1.1 * (1 - std::sin(25 * pi / 180)), 1e-15);
  EXPECT_DOUBLE_EQ(e.a_K, 1.5);
  EXPECT_DOUBLE_EQ(e.gamma_u_N_m3, 15000);
  EXPECT_NEAR(e.mu_m, std::tan(15 * pi / 180), 1e-15);
}

TEST(Material, NamedEn1991Basis) {
  Material m = glass();
  m.name = "wheat";
  m.en1991 = find_en1991_row("wheat");
  const auto e = to_en1991(m, 1.0);
  EXPECT_DOUBLE_EQ(e.gamma_u_N_m3, 9000);
  EXPECT_DOUBLE_EQ(e.K_m, 0.54);
  EXPECT_DOUBLE_EQ(e.a_mu, 1.16);
}
