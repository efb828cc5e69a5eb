// The calibrated automaton's two bed-stress parameters (docs/calibration.md):
// the in-layer contacts' lateral stress (CaParams::lateral_ratio) and the
// wall friction mobilised with depth (CaParams::wall_mobilisation_m). Both
// keep every invariant of the automaton: global balance to round-off, every
// friction limit, and none of the runaway self-stress the automaton flags.
#include <gtest/gtest.h>

#include <cmath>

#include "ca_fixtures.hpp"
#include "silo/ca/automaton.hpp"
#include "silo/ca/ensemble.hpp"
#include "silo/geometry/shapes.hpp"

using namespace silo;
using namespace silo::ca;
using namespace silo::ca::test;

namespace {

CaParams params(Rule rule, int layers, double lateral = 0.0, double mobilisation_m = 0.0) {
  CaParams p;
  p.rule = rule;
  p.layers = layers;
  p.grain_weight_N = 1.0;
  p.lateral_ratio = lateral;
  p.wall_mobilisation_m = mobilisation_m;
  return p;
}

LatticeOptions bed(WallMode wall, bool in_layer) {
  LatticeOptions o = options(0.005, wall);
  o.in_layer_contacts = in_layer;
  return o;
}

// K = p_h / p_v of a layer, from its sums.
double lateral_of(const CaLayerResult& l, const Lattice& lat) {
  return (l.wall_normal_N / (lat.perimeter_m() * lat.h())) / (l.vertical_load_N / lat.area_m2());
}

}  // namespace

// The in-layer contacts' stress closes on the walls and leaves every
// grain's load as it was: the floor, the wall friction and every split are
// the plain automaton's bit for bit, for every rule and wall; only each
// layer's wall normal force grows, by exactly c = lambda V h / (1.5 d) (V the
// layer's mean vertical load per grain) times the phase's wall push.
TEST(BedStress, LateralRatioOnlyAddsTheWallsNormalPush) {
  for (const auto& section : {geometry::make_square(0.2), geometry::make_circle(0.2, 48)}) {
    for (WallMode wall : {WallMode::grains, WallMode::smooth}) {
      const Lattice plain(section, bed(wall, false)), lat(section, bed(wall, true));
      for (Rule rule : {parse_rule("normal"), parse_rule("friction"), parse_rule("random")}) {
        CaRunOptions ro;
        ro.seed = 7;
        ro.keep_floor = true;
        const CaResult a = run_ca(plain, params(rule, 120), ro);
        const CaResult r = run_ca(lat, params(rule, 120, 0.4), ro);
        EXPECT_LT(std::abs(r.balance_residual()), 1e-12) << to_string(rule) << " wall " << int(wall);
        EXPECT_EQ(r.floor_N, a.floor_N) << to_string(rule);
        EXPECT_EQ(r.wall_vertical_N, a.wall_vertical_N) << to_string(rule);
        for (std::size_t k = 0; k < r.layers.size(); ++k) {
          const auto& l = r.layers[k];
          const double c = 0.4 * l.vertical_load_N / double(l.sites) * lat.h() / (1.5 * lat.d());
          EXPECT_NEAR(l.wall_normal_N - a.layers[k].wall_normal_N, c * lat.phase(int(k % 3)).wall_push_total,
                      1e-12 * l.vertical_load_N)
              << to_string(rule) << " layer " << k;
        }
      }
    }
  }
}

// A lateral ratio that runs from the surface to a depth (CaParams::
// lateral_depth_m): each layer's push is that of the layer's own lambda,
// taken mid-layer, and nothing else changes. Below the ramp, the uniform
// ratio's push bit for bit.
TEST(BedStress, ARampOfTheLateralRatioPushesWithEachLayersOwnRatio) {
  const auto square = geometry::make_square(0.2);
  const Lattice lat(square, bed(WallMode::smooth, true));
  CaRunOptions ro;
  ro.seed = 3;
  ro.keep_floor = true;
  const CaResult a = run_ca(lat, params(parse_rule("random"), 90), ro);
  const CaResult u = run_ca(lat, params(parse_rule("random"), 90, 0.1), ro);
  CaParams p = params(parse_rule("random"), 90, 0.1);
  p.lateral_ratio_surface = 0.6;
  p.lateral_depth_m = 40 * lat.h();
  EXPECT_TRUE(p.any_lateral());
  const CaResult r = run_ca(lat, p, ro);
  EXPECT_EQ(r.floor_N, a.floor_N);
  EXPECT_EQ(r.wall_vertical_N, a.wall_vertical_N);
  EXPECT_LT(std::abs(r.balance_residual()), 1e-12);
  for (std::size_t k = 0; k < r.layers.size(); ++k) {
    const auto& l = r.layers[k];
    const double mid = double(k) + 0.5;
    const double lambda = k < 40 ? 0.6 + (0.1 - 0.6) * mid / 40.0 : 0.1;
    EXPECT_DOUBLE_EQ(p.lateral_at(mid * lat.h()), lambda) << k;
    const double c = lambda * l.vertical_load_N / double(l.sites) * lat.h() / (1.5 * lat.d());
    EXPECT_NEAR(l.wall_normal_N - a.layers[k].wall_normal_N, c * lat.phase(int(k % 3)).wall_push_total,
                1e-12 * l.vertical_load_N)
        << k;
    if (k >= 40) {
      EXPECT_EQ(l.wall_normal_N, u.layers[k].wall_normal_N) << k;
    }
  }
  // A ramp from 0 to 0 is no lateral stress at all.
  CaParams none = params(parse_rule("random"), 10);
  none.lateral_depth_m = 1.0;
  EXPECT_FALSE(none.any_lateral());
}

// The ensemble's push per unit lambda (EnsembleOptions::lateral_unit) is
// what a ratio adds to its mean p_h, row by row: the calibration's model of
// every lambda(z) from one ensemble (calibrate::fit_lateral).
TEST(BedStress, TheEnsemblesUnitPushIsWhatARatioAddsToItsMeanPh) {
  const auto circle = geometry::make_circle(0.15, 48);
  const Lattice lat(circle, bed(WallMode::smooth, true));
  EnsembleOptions eo;
  eo.runs = 6;
  eo.seed0 = 4;
  eo.threads = 2;
  eo.lateral_unit = true;
  const EnsembleResult a = run_ensemble(lat, params(parse_rule("random"), 70), eo);
  eo.lateral_unit = false;
  const EnsembleResult r = run_ensemble(lat, params(parse_rule("random"), 70, 0.35), eo);
  ASSERT_EQ(a.lateral_unit_Pa.size(), a.profile.rows.size());
  EXPECT_TRUE(r.lateral_unit_Pa.empty());
  for (std::size_t k = 0; k < a.profile.rows.size(); ++k) {
    EXPECT_GT(a.lateral_unit_Pa[k], 0.0) << k;
    EXPECT_EQ(a.profile.rows[k].p_w_Pa, r.profile.rows[k].p_w_Pa) << k;
    EXPECT_NEAR(r.profile.rows[k].p_h_Pa - a.profile.rows[k].p_h_Pa, 0.35 * a.lateral_unit_Pa[k],
                1e-12 * r.profile.rows[k].p_h_Pa)
        << k;
  }
}

// Without walls the lattice has no open side: the in-layer contacts push
// every grain evenly, and the results are the plain automaton's bit for bit.
// On a section with walls a ratio of 0 leaves them out entirely.
TEST(BedStress, NoOpenSideOrNoRatioLeavesTheAutomatonAsItWas) {
  const auto rect = geometry::make_rectangle(0.1, 0.1);
  LatticeOptions periodic = options(0.005, WallMode::grains, true);
  const Lattice plain(rect, periodic);
  periodic.in_layer_contacts = true;
  const Lattice pushed(rect, periodic);
  for (int p = 0; p < 3; ++p) EXPECT_EQ(pushed.phase(p).wall_push_total, 0.0);
  CaRunOptions ro;
  ro.seed = 2;
  ro.keep_floor = true;
  const CaResult a = run_ca(plain, params(parse_rule("random"), 60), ro);
  const CaResult b = run_ca(pushed, params(parse_rule("random"), 60, 0.5), ro);
  ASSERT_EQ(a.floor.size(), b.floor.size());
  for (std::size_t i = 0; i < a.floor.size(); ++i) EXPECT_EQ(a.floor[i].force_N, b.floor[i].force_N) << i;
  for (std::size_t k = 0; k < a.layers.size(); ++k)
    EXPECT_EQ(a.layers[k].wall_normal_N, b.layers[k].wall_normal_N);

  const auto square = geometry::make_square(0.2);
  const Lattice walls(square, bed(WallMode::smooth, false)), walls_in(square, bed(WallMode::smooth, true));
  EXPECT_GT(walls_in.phase(0).wall_push_total, 0.0);
  const CaResult c = run_ca(walls, params(parse_rule("random"), 60), ro);
  const CaResult d = run_ca(walls_in, params(parse_rule("random"), 60), ro);
  for (std::size_t k = 0; k < c.layers.size(); ++k)
    EXPECT_EQ(c.layers[k].wall_normal_N, d.layers[k].wall_normal_N);
}

// A straight wall of the square takes sigma_h = lambda p_v from the in-layer
// contacts to within the lattice's discretisation along it: measured below.
TEST(BedStress, TheWallTakesLambdaTimesTheVerticalStress) {
  const auto square = geometry::make_square(0.2);
  const Lattice lat(square, bed(WallMode::smooth, true));
  const CaResult a = run_ca(lat, params(parse_rule("normal"), 30), CaRunOptions{});
  const CaResult r = run_ca(lat, params(parse_rule("normal"), 30, 0.5), CaRunOptions{});
  for (std::size_t k = 0; k < r.layers.size(); ++k) {
    const double dK = lateral_of(r.layers[k], lat) - lateral_of(a.layers[k], lat);
    EXPECT_NEAR(dK, 0.5, 0.05) << k;
  }
}

// Wall friction mobilised with depth: at depth z the smooth wall's limit is
// tan(phi_w) min(1, z / z_m), so every layer's p_w / p_h stays within it
// (each contact's |T| <= mu N sums to the layer's); below z_m the full limit.
TEST(BedStress, WallFrictionGrowsWithDepthWithinItsLimit) {
  const auto square = geometry::make_square(0.2);
  const Lattice lat(square, bed(WallMode::smooth, false));
  const double z_m = 0.15;
  CaRunOptions ro;
  ro.seed = 4;
  const CaResult full = run_ca(lat, params(parse_rule("random"), 200), ro);
  const CaResult ramp = run_ca(lat, params(parse_rule("random"), 200, 0.0, z_m), ro);
  EXPECT_LT(std::abs(ramp.balance_residual()), 1e-12);
  EXPECT_EQ(ramp.counters.relaxed, 0);
  for (std::size_t k = 0; k < ramp.layers.size(); ++k) {
    const auto& l = ramp.layers[k];
    const double f = std::min(1.0, (double(k) + 0.5) * lat.h() / z_m);
    EXPECT_LE(l.wall_vertical_N, mu_w * f * l.wall_normal_N * (1 + 1e-9) + 1e-12) << k;
  }
  // Less friction near the surface: the walls carry less of the weight.
  EXPECT_LT(ramp.wall_vertical_N, full.wall_vertical_N);
}

// A reversed surface fraction s < 0 (CaParams::wall_mobilisation_surface):
// the mobilised fraction f(z) = s + (1 - s) min(1, z / z_m) runs from s at
// the surface to 1 at z_m; where f < 0 the wall holds the grains down, so
// each such layer's wall friction points down (wall_vertical_N <= 0) within
// |f| mu_w of its normal force, the balance still closes to round-off, and
// the floor carries more than the plain ramp's (s = 0) floor does.
TEST(BedStress, AReversedSurfaceFractionHoldsTheTopDownWithinItsLimit) {
  const auto square = geometry::make_square(0.2);
  const Lattice lat(square, bed(WallMode::smooth, false));
  const double z_m = 0.15, s = -0.6;
  CaRunOptions ro;
  ro.seed = 4;
  const CaResult ramp = run_ca(lat, params(parse_rule("random"), 200, 0.0, z_m), ro);
  CaParams p = params(parse_rule("random"), 200, 0.0, z_m);
  p.wall_mobilisation_surface = s;
  const CaResult rev = run_ca(lat, p, ro);
  EXPECT_LT(std::abs(rev.balance_residual()), 1e-12);
  EXPECT_EQ(rev.counters.unphysical_layers, 0);
  int reversed_layers = 0;
  for (std::size_t k = 0; k < rev.layers.size(); ++k) {
    const auto& l = rev.layers[k];
    const double f = s + (1.0 - s) * std::min(1.0, (double(k) + 0.5) * lat.h() / z_m);
    const double tol = 1e-9 * l.wall_normal_N + 1e-12;
    if (f < 0.0) {
      ++reversed_layers;
      EXPECT_LE(l.wall_vertical_N, tol) << k;
      EXPECT_GE(l.wall_vertical_N, -mu_w * -f * l.wall_normal_N - tol) << k;
    } else {
      EXPECT_GE(l.wall_vertical_N, -tol) << k;
      EXPECT_LE(l.wall_vertical_N, mu_w * f * l.wall_normal_N + tol) << k;
    }
  }
  EXPECT_GT(reversed_layers, 5);
  EXPECT_LT(rev.wall_vertical_N, ramp.wall_vertical_N);
  EXPECT_GT(rev.floor_N, ramp.floor_N);
}

// A layer whose vertical load leaves [0, 2 x the weight above] is no
// result (steep contacts can feed a self-stressed state; measured at 65 deg
// before such friction was refused: p_v ~ -30 p_h). The automaton counts
// such layers and the commands mark the run invalid; here a load pulling
// the top layer up stands in for one.
TEST(BedStress, LoadsOutsideTheWeightAreFlagged) {
  const Lattice lat(geometry::make_square(0.1), bed(WallMode::smooth, false));
  const CaResult calm = run_ca(lat, params(parse_rule("random"), 40), CaRunOptions{});
  EXPECT_EQ(calm.counters.unphysical_layers, 0);
  CaRunOptions ro;
  ro.top_loads = {{centre_cell(lat.phase(0)), Vec3(0, 0, 1e4)}};
  const CaResult pulled = run_ca(lat, params(parse_rule("random"), 40), ro);
  EXPECT_GT(pulled.counters.unphysical_layers, 0);
}
