#include <gtest/gtest.h>

#include <cmath>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"
#include "silo/io/config.hpp"
#include "silo/io/input_ranges.hpp"
#include "silo/io/references.hpp"

using namespace silo;
using namespace silo::io;

namespace {

RawConfig base() {
  RawConfig r;
  r.file = "test.ini";
  r.set("silo.shape", "circle", "test.ini:2");
  r.set("silo.diameter", "6", "test.ini:3");
  r.set("silo.height", "24", "test.ini:4");
  r.set("material.name", "wheat", "test.ini:6");
  r.set("material.grain_diameter", "0.005", "test.ini:7");
  return r;
}

std::string error_of(const RawConfig& r) {
  try {
    build_config(r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, NamedMaterialTakesTableValues) {
  const Config c = build_config(base());
  EXPECT_DOUBLE_EQ(c.material.friction_angle_deg, 30.0);  // wheat phi_im
  EXPECT_DOUBLE_EQ(c.material.repose_angle_deg, 34.0);    // wheat phi_r
  EXPECT_NEAR(c.material.mu_w(), 0.38, 1e-12);            // D2 by default
  EXPECT_NEAR(c.silo.section.area_m2(), pi * 9.0, 1e-9);  // area-preserving 64-gon
}

TEST(Config, ExplicitKeysOverrideTheTable) {
  RawConfig r = base();
  r.set("material.friction_angle", "28");
  r.set("material.wall_class", "D3");
  const Config c = build_config(r);
  EXPECT_DOUBLE_EQ(c.material.friction_angle_deg, 28.0);
  EXPECT_NEAR(c.material.mu_w(), 0.57, 1e-12);
}

TEST(Config, UnitWeightSources) {
  const Config c = build_config(base());
  EXPECT_DOUBLE_EQ(reference_unit_weight(c, 0.6).gamma_N_m3, 8250.0);  // (7.5 + 9.0)/2 kN/m^3
  RawConfig r = base();
  r.set("material.unit_weight", "8000");
  EXPECT_DOUBLE_EQ(reference_unit_weight(build_config(r), 0.6).gamma_N_m3, 8000.0);
  r = base();
  r.set("material.density", "1400");
  EXPECT_NEAR(reference_unit_weight(build_config(r), 0.7405).gamma_N_m3, 1400 * gravity_m_s2 * 0.7405, 1e-9);
}

// Each bad input must name its culprit: the key (or section), and where the
// value came from when it came from the file.
struct BadCase {
  const char* key;
  const char* value;
  const char* expect;  // substring of the message
};

TEST(Config, BadInputsNameTheCulprit) {
  const BadCase cases[] = {
      {"silo.shape", "triangle", "silo.shape = triangle (test.ini:2): unknown shape"},
      {"silo.diameter", "abc", "silo.diameter = 'abc' (test.ini:3): not a number"},
      {"silo.diameter", "-1", "silo.diameter = -1 (test.ini:3): must be positive"},
      {"silo.diameter", "inf", "not a finite number"},
      {"silo.height", "0", "silo.height = 0"},
      {"silo.segments", "2", "silo.segments = 2"},
      {"silo.width", "3", "silo.width = 3 (--set): not used by silo.shape = circle"},
      {"silo.colour", "red", "unknown key silo.colour (--set)"},
      {"silos.shape", "circle", "unknown section [silos] (--set); did you mean [silo]?"},
      {"silo.heigth", "24", "unknown key silo.heigth (--set); did you mean silo.height?"},
      {"material.frictionangle", "30", "did you mean material.friction_angle?"},
      {"silo.grain_diameter", "0.004", "did you mean material.grain_diameter?"},
      {"material.name", "gravel", "material.name = gravel (test.ini:6): not in EN 1991-4 Table E.1"},
      {"material.friction_angle", "95", "material.friction_angle"},
      {"material.wall_friction_angle", "0", "material.wall_friction_angle"},
      {"material.grain_diameter", "7", "a grain larger than the section"},
      {"material.wall_class", "D9", "material.wall_class: unknown class 'D9'"},
      {"reference.K_rule", "magic", "reference.K_rule"},
      {"reference.K_rule", "given", "needs material.K"},
      {"reference.packing_fraction", "0.9", "reference.packing_fraction"},
      {"output.vtk", "maybe", "output.vtk = 'maybe' (--set): not a boolean"},
      {"silo.outlet_size", "0.5", "silo.outlet_size = 0.5 (--set): not used with silo.outlet_shape = none"},
      {"silo.hopper_outlet", "0.5", "needs silo.hopper_height > 0"},
  };
  for (const auto& bc : cases) {
    RawConfig r = base();
    const RawValue* old = r.find(bc.key);
    r.set(bc.key, bc.value, old ? old->origin : "--set");
    const std::string msg = error_of(r);
    EXPECT_NE(msg.find(bc.expect), std::string::npos)
        << bc.key << " = " << bc.value << " gave: '" << msg << "', expected to contain '" << bc.expect << "'";
  }
}

// A key far from every known one gets no guess.
TEST(Config, NoGuessForAnUnrelatedKey) {
  RawConfig r = base();
  r.set("material.colour", "red");
  EXPECT_EQ(error_of(r).find("did you mean"), std::string::npos) << error_of(r);
}

TEST(Config, PlausibleValuesGiveNoWarning) { EXPECT_TRUE(range_warnings(build_config(base())).empty()); }

// Each row of the table, one value past its bound: one warning naming the key.
TEST(Config, ImplausibleValuesWarnNamingTheKey) {
  struct Case {
    const char* key;
    const char* value;
    const char* expect;
    std::size_t warnings = 1;
  };
  const Case cases[] = {
      {"silo.diameter", "6000",
       "silo.diameter = 6000 (test.ini:3) is outside the plausible range of 0.01 to 200 m"},
      {"silo.height", "0.005", "silo.height = 0.005 (test.ini:4) is outside"},
      {"material.grain_diameter", "5e-6", "material.grain_diameter = 5e-6 (test.ini:7) is outside"},
      // a grain under 5 across the 6 m silo is over 0.1 m too: two warnings
      {"material.grain_diameter", "2", "(test.ini:7): grains across the section d_c / d = 2.99", 2},
      {"material.density", "25000",
       "material.density = 25000 (--set) is outside the plausible range of 100 to 20000 kg/m^3"},
      {"material.unit_weight", "8", "material.unit_weight = 8 (--set) is outside"},
      {"material.friction_angle", "0.5", "material.friction_angle = 0.5 (--set)"},
      {"material.wall_friction_angle", "0.3", "material.wall_friction_angle = 0.3 (--set)"},
      {"material.repose_angle", "70",
       "material.repose_angle = 70 (--set) is outside the plausible range of 5 to 60 deg"},
  };
  for (const auto& c : cases) {
    RawConfig r = base();
    const RawValue* old = r.find(c.key);
    r.set(c.key, c.value, old ? old->origin : "--set");
    const auto w = range_warnings(build_config(r));
    ASSERT_EQ(w.size(), c.warnings) << c.key << " = " << c.value;
    EXPECT_NE(w.back().find(c.expect), std::string::npos) << w.back();
  }
}

// The rows of a polygon and of a value the run takes from the material's table.
TEST(Config, ImplausibleBoundingBoxAndDefaultsWarn) {
  RawConfig r = base();
  r.values.erase("silo.diameter");
  r.set("silo.shape", "polygon");
  r.set("silo.vertices", "\"0 0, 3000 0, 3000 1000, 0 1000\"", "test.ini:9");
  const auto w = range_warnings(build_config(r));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("silo.vertices = 0 0, 3000 0, 3000 1000, 0 1000 (test.ini:9): the larger side of its "
                      "bounding box = 3000 m, plausibly 0.01 to 200 m"),
            std::string::npos)
      << w[0];
  for (const auto& row : input_ranges()) EXPECT_LT(row.low, row.high) << row.key;
}

TEST(Config, CustomMaterialNeedsItsAngles) {
  RawConfig r = base();
  r.values.erase("material.name");
  r.set("material.density", "2500");
  EXPECT_NE(error_of(r).find("material.friction_angle is required"), std::string::npos);
}

TEST(Config, PolygonErrorsNameTheKey) {
  RawConfig r = base();
  r.values.erase("silo.diameter");
  r.set("silo.shape", "polygon");
  r.set("silo.vertices", "\"0 0, 2 2, 2 0, 0 2\"", "test.ini:9");  // a bow-tie
  const std::string msg = error_of(r);
  EXPECT_NE(msg.find("silo.vertices (test.ini:9)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("edge"), std::string::npos) << msg;
}

TEST(Config, OutletMustLieInTheFloor) {
  RawConfig r = base();
  r.set("silo.outlet_shape", "circle");
  r.set("silo.outlet_size", "1");
  r.set("silo.outlet_x", "2.8");
  EXPECT_NE(error_of(r).find("outlet"), std::string::npos) << error_of(r);
  r.set("silo.outlet_x", "0");
  EXPECT_EQ(error_of(r), "");
}

TEST(Config, ReferenceSetupIsConsistent) {
  const Config c = build_config(base());
  const auto ref = make_reference_setup(c, 0.6, UnitWeightBasis::config);
  EXPECT_DOUBLE_EQ(ref.gamma.gamma_N_m3, 8250.0);
  // A model's packing gives its own unit weight beside the config's, which
  // the references keep (issue 16: the same in every command).
  const auto model = make_reference_setup(c, 0.7);
  EXPECT_EQ(model.gamma.gamma_N_m3, ref.gamma.gamma_N_m3);
  ASSERT_TRUE(model.model_gamma.has_value());
  EXPECT_NEAR(model.model_gamma->gamma_N_m3, c.material.density_kg_m3 * gravity_m_s2 * 0.7, 1e-9);
  EXPECT_FALSE(ref.model_gamma.has_value());
  EXPECT_NEAR(ref.janssen.K, 1 - std::sin(30 * pi / 180), 1e-12);  // Jaky by default
  EXPECT_NEAR(ref.en1991_silo.h_c_m / ref.en1991_silo.d_c_m, 24.0 / ref.en1991_silo.d_c_m, 1e-12);
  EXPECT_EQ(ref.slenderness, reference::Slenderness::slender);
}
