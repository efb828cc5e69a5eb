// The calibration of the automaton against a reference profile: the misfit
// measure on profiles of known difference, and recovery of the knobs a
// target profile was made with.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "silo/calibrate/calibration.hpp"
#include "silo/geometry/shapes.hpp"

namespace silo::calibrate {
namespace {

TEST(Misfit, IsTheRmsRelativeToTheTargetsMaximum) {
  const WallProfile target{{0.1, 0.2, 0.3, 0.4}, {10, 20, 30, 40}, {1, 2, 3, 4}};
  WallProfile model = target;
  EXPECT_EQ(misfit(target, model).combined, 0.0);
  for (double& p : model.p_h_Pa) p *= 1.1;  // 10 % of each band: RMS = 0.1 sqrt(mean p^2) / 40
  const Misfit m = misfit(target, model);
  EXPECT_NEAR(m.p_h, 0.1 * std::sqrt((100 + 400 + 900 + 1600) / 4.0) / 40.0, 1e-12);
  EXPECT_EQ(m.p_w, 0.0);
  EXPECT_NEAR(m.combined, m.p_h / std::pow(2.0, 0.25), 1e-12);  // the 4-norm mean of p_h and 0
  EXPECT_EQ(m.bands, 4);
  // The model interpolated at the target's depths; bands beyond the model left out.
  const WallProfile coarse{{0.0, 0.3}, {0.0, 30.0}, {0.0, 3.0}};
  const Misfit c = misfit(target, coarse);
  EXPECT_EQ(c.bands, 3);
  EXPECT_NEAR(c.p_h, 0.0, 1e-12);  // 10 z: linear, exact at 0.1, 0.2, 0.3
}

// An evaluator with a known optimum: the search finds it to its resolution.
TEST(Calibrate, FindsTheMinimumOfAKnownSurface) {
  auto bowl = [](const Knobs& k) {
    Evaluation e{k, {}};
    e.knobs.lateral_ratio = 0.42;  // as an evaluator solves the lateral knobs
    Misfit& m = e.misfit;
    m.p_h = std::abs(k.friction_angle_deg - 37.3) / 50.0 + std::abs(k.wall_mobilisation_R - 7.7) / 100.0;
    m.p_w = std::abs(k.wall_friction_angle_deg - 12.6) / 50.0;
    m.combined = std::sqrt(std::sqrt(0.5 * (std::pow(m.p_h, 4) + std::pow(m.p_w, 4))));
    return e;
  };
  const Calibration c = calibrate(bowl, Bounds{}, 0.01);
  EXPECT_NEAR(c.knobs.friction_angle_deg, 37.3, 0.02);
  EXPECT_NEAR(c.knobs.wall_friction_angle_deg, 12.6, 0.02);
  EXPECT_NEAR(c.knobs.wall_mobilisation_R, 7.7, 0.01);
  EXPECT_EQ(c.knobs.lateral_ratio, 0.42);
  EXPECT_FALSE(c.at_bound);
  // The same inputs, the same answer.
  const Calibration again = calibrate(bowl, Bounds{}, 0.01);
  EXPECT_EQ(again.knobs.friction_angle_deg, c.knobs.friction_angle_deg);
  EXPECT_EQ(again.trace.size(), c.trace.size());
}

// p_h is affine in lambda, so the lateral knobs of a point are solved, not
// searched: a target made of a base profile and a known ramp of lambda over
// the push g is recovered exactly when the ramp's depth is on the solver's
// 0.5 A/U steps, and without a ramp when there is none. p_w is the base's.
TEST(FitLateral, RecoversTheRampATargetWasMadeWith) {
  const double R_m = 0.025, h = 0.004;
  WallProfile without;
  for (int k = 0; k < 90; ++k) {
    const double z = (k + 1) * h;
    without.z_m.push_back(z);
    without.p_h_Pa.push_back(300.0 * (1.0 - std::exp(-z / 0.1)));
    without.p_w_Pa.push_back(60.0 * (1.0 - std::exp(-z / 0.1)));
  }
  std::vector<double> g;
  for (const double z : without.z_m) g.push_back(900.0 * (1.0 - std::exp(-z / 0.12)));
  ca::CaParams truth;
  truth.lateral_ratio = 0.08, truth.lateral_ratio_surface = 0.55, truth.lateral_depth_m = 6.5 * R_m;
  for (const bool ramp : {true, false}) {
    if (!ramp) truth.lateral_depth_m = 0.0;
    WallProfile target = without;
    for (std::size_t i = 0; i < target.z_m.size(); ++i)
      target.p_h_Pa[i] += truth.lateral_at(target.z_m[i] - 0.5 * h) * g[i];
    const Evaluation e = fit_lateral(target, without, g, Knobs{}, Bounds{}, R_m);
    EXPECT_NEAR(e.knobs.lateral_ratio, 0.08, 1e-9) << ramp;
    EXPECT_NEAR(e.misfit.p_h, 0.0, 1e-12) << ramp;
    EXPECT_NEAR(e.misfit.p_w, 0.0, 1e-15) << ramp;
    if (ramp) {
      EXPECT_NEAR(e.knobs.lateral_ratio_surface, 0.55, 1e-9);
      EXPECT_EQ(e.knobs.lateral_depth_R, 6.5);
    } else {
      EXPECT_EQ(e.knobs.lateral_depth_R, 0.0);
      EXPECT_EQ(e.knobs.lateral_ratio_surface, e.knobs.lateral_ratio);
    }
  }
  // Held inside its bounds: a target asking for more than lateral_hi gets it.
  WallProfile high = without;
  for (std::size_t i = 0; i < high.z_m.size(); ++i) high.p_h_Pa[i] += 2.0 * g[i];
  const Evaluation e = fit_lateral(high, without, g, Knobs{}, Bounds{}, R_m);
  EXPECT_EQ(e.knobs.lateral_ratio, Bounds{}.lateral_hi);
  EXPECT_GT(e.misfit.p_h, 0.1);
}

// Targets made with known knobs (the ensemble of the same seeds, so the
// misfit at those knobs is exactly zero). The five knobs are not all told
// apart by p_h(z) and p_w(z): friction and lateral ratio both raise K, and
// lambda lowers p_w/p_h as the wall friction does, so with all four free a
// valley of knobs fits a profile within the ensemble's noise (measured: 44 /
// 10 deg, 0.08, 0.2 A/U fit a target of 32 / 14 deg, 0.3, 0 to 0.026). Each
// pair is recovered with the other pinned by the bounds; the full search's
// own test is that it fits (CalibrateCli).
const Knobs kTruth{32.0, 14.0, 0.3, 4.0, -0.5};

// Calibrates against the ensemble of kTruth on a 0.1 m square (80 layers,
// sixteen runs) with the angles or the bed-stress knobs pinned at the truth.
Calibration recover(bool pin_angles) {
  const geometry::SiloSection section = geometry::make_square(0.1);
  CaModel model;
  model.section = &section;
  model.lattice.grain_diameter_m = 0.006;
  model.params.layers = 80;
  model.params.grain_weight_N = 1150 * 9.81 * M_PI * 0.006 * 0.006 * 0.006 / 6;
  model.runs = 16;
  const WallProfile target = run_model(model, kTruth);
  EXPECT_EQ(target.z_m.size(), 80u);
  EXPECT_EQ(misfit(target, run_model(model, kTruth)).combined, 0.0);
  Bounds b;
  if (pin_angles) {
    b.friction_lo_deg = b.friction_hi_deg = kTruth.friction_angle_deg;
    b.wall_lo_deg = b.wall_hi_deg = kTruth.wall_friction_angle_deg;
    b.lateral_depth_hi_R = 0.0;  // the truth's ratio is uniform; a ramp trades with the wall's top
  } else {
    b.lateral_lo = b.lateral_hi = kTruth.lateral_ratio;
    b.mobilisation_lo_R = b.mobilisation_hi_R = kTruth.wall_mobilisation_R;
    b.surface_lo = b.surface_hi = kTruth.wall_mobilisation_surface;
  }
  const Calibration c = calibrate(model, target, b, 0.1);
  std::printf(
      "recovered %.3f / %.3f deg, %.3f, %.3f A/U from %.3f (made with %.1f / %.1f, %.2f, %.1f from %.2f), "
      "misfit %.4f, %zu evaluations\n",
      c.knobs.friction_angle_deg, c.knobs.wall_friction_angle_deg, c.knobs.lateral_ratio,
      c.knobs.wall_mobilisation_R, c.knobs.wall_mobilisation_surface, kTruth.friction_angle_deg,
      kTruth.wall_friction_angle_deg, kTruth.lateral_ratio, kTruth.wall_mobilisation_R,
      kTruth.wall_mobilisation_surface, c.misfit.combined, c.trace.size());
  // Away from the exact knobs the sixteen runs' draws land differently: a
  // profile scatters by some 2 % between neighbouring knobs.
  EXPECT_LT(c.misfit.combined, 0.04);
  EXPECT_FALSE(c.at_bound);
  return c;
}

// The misfit is flat within that noise near its minimum: a degree or so.
TEST(Calibrate, RecoversTheAnglesATargetWasMadeWith) {
  const Calibration c = recover(false);
  EXPECT_NEAR(c.knobs.friction_angle_deg, kTruth.friction_angle_deg, 1.5);
  EXPECT_NEAR(c.knobs.wall_friction_angle_deg, kTruth.wall_friction_angle_deg, 1.5);
}

TEST(Calibrate, RecoversTheBedStressATargetWasMadeWith) {
  const Calibration c = recover(true);
  EXPECT_NEAR(c.knobs.lateral_ratio, kTruth.lateral_ratio, 0.05);
  EXPECT_NEAR(c.knobs.wall_mobilisation_R, kTruth.wall_mobilisation_R, 1.0);
  // Depth and surface fraction trade along a valley too (a deeper ramp
  // from a more reversed top, measured 3.75 A/U from -0.75): what the
  // profile fixes best is the depth where the wall friction turns from
  // holding the top down to carrying it, z_m (-s) / (1 - s).
  EXPECT_NEAR(c.knobs.wall_mobilisation_surface, kTruth.wall_mobilisation_surface, 0.3);
  auto crossing = [](const Knobs& k) {
    return k.wall_mobilisation_R * -k.wall_mobilisation_surface / (1.0 - k.wall_mobilisation_surface);
  };
  EXPECT_NEAR(crossing(c.knobs), crossing(kTruth), 0.4);
}

}  // namespace
}  // namespace silo::calibrate
