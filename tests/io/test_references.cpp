// The reference columns of a silo with a hopper: the hopper's geometry as EN
// 1991-4 §6 sees it, rows above the transition unchanged, rows below it on
// the hopper formulas, continuity of the vertical stress through the
// transition, a fill ending inside the hopper, and the summary.

#include <gtest/gtest.h>

#include <cmath>

#include "silo/common/vec.hpp"
#include "silo/io/config.hpp"
#include "silo/io/references.hpp"

using namespace silo;
using namespace silo::io;

namespace {

// Wheat in a 6 m circle, H = 9 m (h_c/d_c = 1.5: intermediate), over a 4 m
// deep hopper to a 0.6 m outlet.
RawConfig hopper_silo() {
  RawConfig r;
  r.file = "test.ini";
  r.set("silo.shape", "circle");
  r.set("silo.diameter", "6");
  r.set("silo.height", "9");
  r.set("silo.hopper_height", "4");
  r.set("silo.hopper_outlet", "0.6");
  r.set("material.name", "wheat");
  r.set("material.grain_diameter", "0.005");
  return r;
}

RawConfig flat_floor() {
  RawConfig r = hopper_silo();
  r.values.erase("silo.hopper_height");
  r.values.erase("silo.hopper_outlet");
  return r;
}

LayerProfile rows_at(const std::vector<double>& z) {
  LayerProfile p;
  for (std::size_t i = 0; i < z.size(); ++i) p.rows.push_back({static_cast<int>(i), z[i], 0, 0, 0});
  return p;
}

double col(const LayerProfile& p, const char* name, std::size_t i) { return p.extra_columns.at(name)[i]; }

const char* const kColumns[] = {"p_v_janssen_Pa", "p_h_janssen_Pa", "p_w_janssen_Pa", "p_hf_en1991_Pa",
                                "p_wf_en1991_Pa", "p_vf_en1991_Pa", "p_he_en1991_Pa", "p_we_en1991_Pa"};

TEST(References, HopperGeometryFromTheSection) {
  const Config c = build_config(hopper_silo());
  const ReferenceSetup r = make_reference_setup(c, 0.6);
  ASSERT_TRUE(r.hopper.has_value());
  const double d_c = c.silo.section.inscribed_diameter_m();
  // The section's scale is 1 at the transition and 0.6/d_c at the floor, 4 m
  // lower: 0 (the apex) at 4/(1 - 0.6/d_c) below the transition. Same
  // arithmetic in another order: 1e-12.
  EXPECT_NEAR(r.hopper->geometry.h_h_m, 4.0 * d_c / (d_c - 0.6), 1e-12);
  EXPECT_NEAR(std::tan(deg_to_rad(r.hopper->geometry.beta_deg)), 0.5 * d_c / r.hopper->geometry.h_h_m, 1e-12);
  EXPECT_EQ(r.hopper->planform, "conical");
  EXPECT_EQ(r.hopper->geometry.S, 2.0);
  // Without a model's transition it lies at h_c (the wall top) and no row is a hopper row.
  EXPECT_EQ(r.hopper->transition_depth_m, 9.0);
  EXPECT_FALSE(r.hopper->rows);
  // A rectangle 6 x 3: (6.11) S = 1 + b/a = 1.5.
  RawConfig rect = hopper_silo();
  rect.values.erase("silo.diameter");
  rect.set("silo.shape", "rectangle");
  rect.set("silo.width", "6");
  rect.set("silo.depth", "3");
  rect.set("silo.hopper_outlet", "0.5");
  const ReferenceSetup rr = make_reference_setup(build_config(rect), 0.6);
  EXPECT_EQ(rr.hopper->planform, "rectangular pyramidal");
  EXPECT_NEAR(rr.hopper->geometry.S, 1.5, 1e-15);
  EXPECT_FALSE(make_reference_setup(build_config(flat_floor()), 0.6).hopper.has_value());
}

TEST(References, HopperRowsTakeTheHopperFormulas) {
  const Config c = build_config(hopper_silo());
  const ReferenceSetup plain = make_reference_setup(c, 0.6);
  ReferenceSetup r = plain;
  const double z_t = 7.0;  // the fill's surface 7 m above the transition
  set_hopper_transition(r, z_t);
  const auto& h = *r.hopper;
  const std::vector<double> z{0.0, 3.0, 6.9, 7.5, 9.0, 10.5};
  LayerProfile with = rows_at(z), without = rows_at(z);
  add_reference_columns(with, r);
  add_reference_columns(without, plain);
  for (std::size_t i = 0; i < z.size(); ++i) {
    for (const char* name : kColumns) {
      if (z[i] <= z_t) {
        EXPECT_EQ(col(with, name, i), col(without, name, i)) << name << " z = " << z[i];
        continue;
      }
      EXPECT_NE(col(with, name, i), col(without, name, i)) << name << " z = " << z[i];
    }
    if (z[i] <= z_t) continue;
    const double x = h.geometry.h_h_m - (z[i] - z_t);
    EXPECT_EQ(h.x_of_depth(z[i]), x);
    const auto f = reference::hopper_pressures(h.filling, x);
    const auto e = reference::hopper_pressures(h.discharge, x);
    const auto j = reference::hopper_pressures(h.janssen, x);
    EXPECT_EQ(col(with, "p_hf_en1991_Pa", i), f.p_n_Pa);
    EXPECT_EQ(col(with, "p_wf_en1991_Pa", i), f.p_t_Pa);
    EXPECT_EQ(col(with, "p_vf_en1991_Pa", i), f.p_v_Pa);
    EXPECT_EQ(col(with, "p_he_en1991_Pa", i), e.p_n_Pa);
    EXPECT_EQ(col(with, "p_we_en1991_Pa", i), e.p_t_Pa);
    EXPECT_EQ(col(with, "p_v_janssen_Pa", i), j.p_v_Pa);
    EXPECT_EQ(col(with, "p_h_janssen_Pa", i), j.p_n_Pa);
    EXPECT_EQ(col(with, "p_w_janssen_Pa", i), j.p_t_Pa);
  }
  // Wheat at beta = atan(3/4.44) = 34.0 deg: tan = 0.675 < 0.784 (lower K, mu): steep.
  EXPECT_EQ(h.en1991_class, reference::HopperClass::steep);
  EXPECT_GT(h.discharge.F, h.filling.F);
  // (6.2) with C_b = 1.0: p_vft is the wall's p_vf at z_t (filling: K and mu lower).
  EXPECT_EQ(h.filling.p_vft_Pa,
            reference::en1991_pressures(r.en1991, r.en1991_silo, reference::LoadCase::max_hopper_filling, z_t)
                .p_vf_Pa);
  EXPECT_EQ(h.janssen.p_vft_Pa, reference::janssen(r.janssen, z_t).p_v_Pa);
}

TEST(References, VerticalStressIsContinuousThroughTheTransition) {
  // C_b = 1 in both: p_v just below the transition meets the wall's p_v just
  // above it (the EN column's max_p_v and the hopper's max_hopper_filling
  // share K and mu lower; phi_i does not enter p_vf). 1e-6 m either side moves
  // p_v by ~gamma 1e-6 ~ 1e-2 Pa: 1e-6 relative.
  const Config c = build_config(hopper_silo());
  ReferenceSetup r = make_reference_setup(c, 0.6);
  const double z_t = 7.0;
  set_hopper_transition(r, z_t);
  LayerProfile p = rows_at({z_t - 1e-6, z_t + 1e-6});
  add_reference_columns(p, r);
  for (const char* name : {"p_v_janssen_Pa", "p_vf_en1991_Pa"})
    EXPECT_NEAR(col(p, name, 0), col(p, name, 1), 1e-6 * col(p, name, 0)) << name;
  // The wall's normal pressure and the hopper's are different things: no continuity asked.
}

TEST(References, AFillEndingInsideTheHopper) {
  // The surface 1 m below the transition: every row is a hopper row, the top
  // boundary is the surface (p_vft = 0 there), x = h_h - 1 - z.
  const Config c = build_config(hopper_silo());
  ReferenceSetup r = make_reference_setup(c, 0.6);
  set_hopper_transition(r, -1.0);
  const auto& h = *r.hopper;
  EXPECT_EQ(h.filling.p_vft_Pa, 0.0);
  EXPECT_NEAR(h.x_top_m, h.geometry.h_h_m - 1.0, 1e-12);
  LayerProfile p = rows_at({0.0, 1.0});
  add_reference_columns(p, r);
  EXPECT_EQ(col(p, "p_vf_en1991_Pa", 0), 0.0);
  EXPECT_GT(col(p, "p_vf_en1991_Pa", 1), 0.0);
  EXPECT_EQ(col(p, "p_hf_en1991_Pa", 1), reference::hopper_pressures(h.filling, h.x_top_m - 1.0).p_n_Pa);
}

TEST(References, SummaryReportsTheHopper) {
  const Config c = build_config(hopper_silo());
  ReferenceSetup r = make_reference_setup(c, 0.6);
  set_hopper_transition(r, 7.0);
  const auto j = reference_summary(r);
  const auto& h = j.at("hopper");
  EXPECT_EQ(h.at("planform"), "conical");
  EXPECT_EQ(h.at("en1991").at("class"), "steep");
  EXPECT_EQ(h.at("C_b"), 1.0);
  EXPECT_EQ(h.at("transition_depth_m"), 7.0);
  for (const char* k : {"beta_deg", "h_h_m", "S", "b"}) EXPECT_TRUE(h.contains(k)) << k;
  for (const char* k : {"F_f", "n", "mu_heff", "p_vft_Pa"})
    EXPECT_TRUE(h.at("en1991").at("filling").contains(k)) << k;
  for (const char* k : {"F_e", "n", "p_vft_Pa", "epsilon_deg"})
    EXPECT_TRUE(h.at("en1991").at("discharge").contains(k)) << k;
  EXPECT_TRUE(h.at("janssen").at("filling").contains("F_f"));
  EXPECT_FALSE(reference_summary(make_reference_setup(build_config(flat_floor()), 0.6)).contains("hopper"));
}

}  // namespace

// A fill that ends below the wall top (the DEM's): EN 1991-4's h_c is the
// fill's height, so a 15 m wall (h_c/d_c = 2.5: slender, eqs. 5.1-5.6)
// filled to 4 m is squat (0.67: eqs. 5.71-5.80), and the EN columns are the
// squat formulas with that h_c (the same function calls: exact).
TEST(References, FillHeightSetsTheSlendernessClass) {
  RawConfig raw = flat_floor();
  raw.set("silo.height", "15");
  const Config c = build_config(raw);
  ReferenceSetup r = make_reference_setup(c, 0.6);
  EXPECT_EQ(r.slenderness, reference::Slenderness::slender);
  set_fill_height(r, 4.0);
  EXPECT_EQ(r.slenderness, reference::Slenderness::squat);
  EXPECT_EQ(r.en1991_silo.h_c_m, 4.0);
  EXPECT_EQ(r.discharge.C_h, reference::discharge_factors(4.0 / r.en1991_silo.d_c_m).C_h);
  LayerProfile p = rows_at({1.0, 3.0});
  add_reference_columns(p, r);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto h =
        reference::en1991_pressures(r.en1991, r.en1991_silo, reference::LoadCase::max_p_h, p.rows[i].z_m);
    EXPECT_EQ(col(p, "p_hf_en1991_Pa", i), h.p_hf_Pa);
  }
  // ... and they differ from the wall-top fill's at the same depth.
  const ReferenceSetup full = make_reference_setup(c, 0.6);
  LayerProfile q = rows_at({1.0, 3.0});
  add_reference_columns(q, full);
  EXPECT_NE(col(p, "p_hf_en1991_Pa", 1), col(q, "p_hf_en1991_Pa", 1));
  EXPECT_NE(col(p, "p_he_en1991_Pa", 1), col(q, "p_he_en1991_Pa", 1));
}

// Issue 16: a DEM fill whose surface stays inside the hopper has h_c < 0
// above the transition. That is a valid state, not bad input: every row takes
// the hopper's loads and the vertical wall's references are absent, where
// set_fill_height used to throw "h_c/d_c = -0.0855 must be > 0".
TEST(References, AFillBelowTheTransitionHasOnlyHopperReferences) {
  const Config c = build_config(hopper_silo());
  ReferenceSetup r = make_reference_setup(c, 0.6);
  ASSERT_NO_THROW(set_fill_height(r, -1.5));
  EXPECT_FALSE(r.vertical_wall);
  ASSERT_TRUE(r.hopper.has_value());
  LayerProfile p = rows_at({0.0, 0.5, 1.0});
  ASSERT_NO_THROW(add_reference_columns(p, r));
  const auto& h = *r.hopper;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(is_hopper_row(r, p.rows[i].z_m)) << i;
    EXPECT_EQ(col(p, "p_hf_en1991_Pa", i),
              reference::hopper_pressures(h.filling, h.x_of_depth(p.rows[i].z_m)).p_n_Pa);
  }
  EXPECT_GT(col(p, "p_hf_en1991_Pa", 2), 0.0);
  const auto j = reference_summary(r);
  EXPECT_FALSE(j.at("en1991").contains("slenderness"));
  EXPECT_FALSE(j.at("en1991").contains("C_h"));
  EXPECT_TRUE(j.at("en1991").contains("vertical_wall"));
  // Set back above the transition, the vertical wall returns.
  set_fill_height(r, 4.0);
  EXPECT_TRUE(r.vertical_wall);
}
