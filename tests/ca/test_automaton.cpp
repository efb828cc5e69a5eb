// The automaton on whole silos: global balance, symmetry, the point-load rays
// of the frictionless rule, Janssen-like saturation with z0 proportional to
// A/U, and grid convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "ca_fixtures.hpp"
#include "silo/ca/automaton.hpp"
#include "silo/ca/ensemble.hpp"
#include "silo/geometry/shapes.hpp"
#include "silo/reference/janssen_fit.hpp"

using namespace silo;
using namespace silo::ca;

using namespace silo::ca::test;

namespace {

CaParams params(Rule rule, int layers) {
  CaParams p;
  p.rule = rule;
  p.layers = layers;
  p.grain_weight_N = 1.0;
  return p;
}

reference::JanssenFit fit_p_h(const Lattice& lat, const CaResult& r) {
  const LayerProfile prof = ca_profile(lat, r);
  std::vector<double> z, p;
  for (const auto& row : prof.rows) {
    z.push_back(row.z_m);
    p.push_back(row.p_h_Pa);
  }
  return reference::fit_janssen(z, p, mu_w, lat.area_m2() / lat.perimeter_m());
}

// Largest difference between the floor load map and its mirror image about
// x = 0, relative to the largest floor load.
double mirror_asymmetry(const CaResult& r) {
  std::map<std::pair<long, long>, Vec3> by_pos;
  auto key = [](const Vec2& p) { return std::make_pair(std::lround(p.x() * 1e7), std::lround(p.y() * 1e7)); };
  for (const auto& f : r.floor) by_pos[key(f.position)] = f.force_N;
  double worst = 0.0, scale = 0.0;
  for (const auto& f : r.floor) {
    const auto it = by_pos.find(key(Vec2(-f.position.x(), f.position.y())));
    if (it == by_pos.end()) return 1.0;  // no mirror site: maximally asymmetric
    worst = std::max(worst, (Vec3(-it->second.x(), it->second.y(), it->second.z()) - f.force_N).norm());
    scale = std::max(scale, f.force_N.norm());
  }
  return worst / scale;
}

}  // namespace

// Weight = wall vertical + floor load. Every contact force is passed on or
// recorded exactly once, so only summation round-off remains: ~1e-16 per
// addition over ~1e6 additions gives < 1e-12.
TEST(Automaton, GlobalBalanceForEveryRuleAndWall) {
  const auto section = geometry::make_circle(0.2, 48);
  for (WallMode wall : {WallMode::grains, WallMode::smooth}) {
    const Lattice lat(section, options(0.005, wall));
    for (Rule rule :
         {parse_rule("normal"), parse_rule("friction"), parse_rule("random"), parse_rule("qmodel")}) {
      if (rule == parse_rule("qmodel") && wall == WallMode::smooth) continue;
      CaRunOptions ro;
      ro.seed = 3;
      const CaResult r = run_ca(lat, params(rule, 120), ro);
      EXPECT_LT(std::abs(r.balance_residual()), 1e-12) << to_string(rule) << " wall " << int(wall);
      EXPECT_GT(r.wall_vertical_N, 0.0) << to_string(rule);
      // A smooth-wall grain whose load no split can carry hangs on the wall
      // (counted); it happens only at the wall, for < 1 % of the updates.
      if (wall == WallMode::grains)
        EXPECT_EQ(r.counters.infeasible, 0) << to_string(rule);
      else
        EXPECT_LT(r.counters.infeasible, r.counters.site_updates / 100) << to_string(rule);
    }
  }
}

// A rough wall is grains like any other (its contacts have the solid's
// friction), so every load stays in the cone of the three friction fans: the
// forces a grain receives lie in fans of the same three directions as its own
// supports, and that cone is closed under addition. No limit is ever relaxed,
// even with mu_w < mu and deep below the surface.
TEST(Automaton, RoughWallLoadsStayInsideTheFrictionCones) {
  LatticeOptions o = options(0.005);
  o.mu_w = 0.2;  // not used by a rough wall
  const Lattice lat(geometry::make_circle(0.2, 48), o);
  for (Rule rule : {parse_rule("normal"), parse_rule("friction"), parse_rule("random")}) {
    const CaResult r = run_ca(lat, params(rule, 600), CaRunOptions{});
    EXPECT_EQ(r.counters.relaxed, 0) << to_string(rule);
    EXPECT_EQ(r.counters.infeasible, 0) << to_string(rule);
  }
}

// The ABC-stacked lattice is mirror symmetric about x = 0 through a site (c
// maps to c - a1, a lattice-equivalent offset), so a deterministic rule on a
// section symmetric about x = 0 gives a mirror-symmetric floor load. Tolerance
// 1e-9 relative: the only asymmetry is the round-off of mirrored positions.
TEST(Automaton, DeterministicRulesAreMirrorSymmetric) {
  for (const auto& section : {geometry::make_square(0.2), geometry::make_circle(0.2, 64)}) {
    const Lattice lat(section, options(0.005));
    for (Rule rule : {parse_rule("normal"), parse_rule("friction")}) {
      const CaResult r = run_ca(lat, params(rule, 150), CaRunOptions{});
      EXPECT_LT(mirror_asymmetry(r), 1e-9) << to_string(rule);
    }
  }
}

// A weightless lattice with one point load: the frictionless rule sends it
// down three straight rays along the support directions (a load along n_j is
// passed whole to support j), exactly: three loaded sites per layer, at
// horizontal offsets k r_j, and nothing anywhere else (beyond the round-off
// of the 3x3 solve, 1e-12 of the load).
TEST(Automaton, NormalRulePointLoadMakesThreeStraightRays) {
  const double d = 0.01;
  const Lattice lat(geometry::make_circle(1.0, 64), options(d));
  const Phase& top = lat.phase(0);
  const std::int32_t centre = centre_cell(top);
  CaParams p = params(parse_rule("normal"), 40);
  p.grain_weight_N = 0.0;
  CaRunOptions ro;
  ro.top_loads = {{centre, Vec3(0, 0, -1.0)}};
  int checked = 0;
  const Vec2 origin = top.position[centre];
  ro.observer = [&](int k, const Phase& ph, const LayerLoads& loads) {
    if (k == 0) return;
    int loaded = 0;
    for (std::int32_t c = 0; c < ph.cells; ++c) {
      const Vec3 f = loads(c);
      if (f.norm() < 1e-12) continue;
      ++loaded;
      // on a ray: the load is along one support normal and the site lies k steps along it
      const Vec2 off = ph.position[c] - origin;
      bool on_ray = false;
      for (const Vec3& n : lat.support_normals()) {
        const Vec2 step = Vec2(n.x(), n.y()) * d;
        if ((off - k * step).norm() < 1e-9 * d && (f.normalized() - n).norm() < 1e-12) on_ray = true;
      }
      EXPECT_TRUE(on_ray) << "layer " << k << " site " << off.transpose();
    }
    EXPECT_EQ(loaded, 3) << "layer " << k;
    ++checked;
  };
  const CaResult r = run_ca(lat, p, ro);
  EXPECT_EQ(checked, 39);
  EXPECT_NEAR(r.floor_N, 1.0, 1e-14);
}

// A load tilted beyond the tripod's frictionless cone (toward the gap
// between two supports, by atan 0.5 = 26.6 deg: within the friction cones) makes an
// interior site's shares pull: the normal rule's sweep must split that site
// alone (its friction fallback) and still pass every newton down, to
// round-off. Both forms of the sweep are covered: weightless (only the
// point load; 4 layers, before the spread load reaches a wall) and with
// weight (12 layers, walls included in the balance).
TEST(Automaton, NormalRuleSplitsAPullingInteriorSiteAlone) {
  const Lattice lat(geometry::make_rectangle(0.4, 0.4), options(0.01));
  const std::int32_t centre = centre_cell(lat.phase(0));
  const Vec3 gap = lat.support_normals()[0] + lat.support_normals()[1];
  const Vec2 h = Vec2(gap.x(), gap.y()).normalized();
  for (const double weight : {0.0, 1.0}) {
    const double tilt = 0.5 * (1.0 + weight);  // horizontal / vertical of the top site's load: 0.5
    const Vec3 point(tilt * h.x(), tilt * h.y(), -1.0);
    CaParams p = params(parse_rule("normal"), weight == 0.0 ? 4 : 12);
    p.grain_weight_N = weight;
    CaRunOptions ro;
    ro.top_loads = {{centre, point}};
    const CaResult r = run_ca(lat, p, ro);
    EXPECT_GT(r.counters.friction_fallbacks, 0) << "weight " << weight;
    EXPECT_EQ(r.counters.relaxed, 0) << "weight " << weight;
    const double applied = r.weight_N + 1.0;
    EXPECT_NEAR(r.floor_N + r.wall_vertical_N, applied, 1e-12 * applied) << "weight " << weight;
    if (weight == 0.0) {
      EXPECT_EQ(r.wall_vertical_N, 0.0);
      Vec3 sum = Vec3::Zero();
      for (const auto& f : r.floor) sum += f.force_N;
      EXPECT_LT((sum - point).norm(), 1e-14);
    }
  }
}

// Saturation with walls, and a saturation depth proportional to A/U (the
// vector rules propagate load along rays, not diffusively as the scalar
// q-model with absorbing walls, whose saturation depth would grow like
// (A/U)^2): doubling the square's side doubles both the depth z95 at which
// p_h reaches 95 % of its deep value and the fitted Janssen z0. The
// frictionless rule's profile rises almost linearly and saturates at a finite
// depth (rays reaching the far wall), so the Janssen form fits it with
// R^2 ~ 0.97 (measured); lattice discreteness at the wall leaves the ratios
// 2 +- 15 %, while a diffusive law would give 4.
TEST(Automaton, SaturationDepthScalesWithHydraulicRadius) {
  const double d = 0.005;
  double z0[3], z95[3];
  const double sides[3] = {40 * d, 80 * d, 160 * d};
  for (int i = 0; i < 3; ++i) {
    const Lattice lat(geometry::make_square(sides[i]), options(d));
    const double R = sides[i] / 4;
    const int layers = static_cast<int>(std::ceil(20 * R / lat.h()));
    const CaResult r = run_ca(lat, params(parse_rule("normal"), layers), CaRunOptions{});
    const auto fit = fit_p_h(lat, r);
    ASSERT_TRUE(fit.ok);
    EXPECT_GT(fit.r2, 0.9) << sides[i];
    z0[i] = fit.z0_m;
    std::printf("side %g m: z0 = %g m, R2 = %g\n", sides[i], fit.z0_m, fit.r2);
    const LayerProfile prof = ca_profile(lat, r);
    const double deep = prof.rows[prof.rows.size() * 3 / 4].p_h_Pa;
    z95[i] = 0.0;
    for (const auto& row : prof.rows)
      if (row.p_h_Pa >= 0.95 * deep) {
        z95[i] = row.z_m;
        std::printf("  z95 = %g m\n", z95[i]);
        break;
      }
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(z0[i + 1] / z0[i], 2.0, 0.3) << i;
    EXPECT_NEAR(z95[i + 1] / z95[i], 2.0, 0.3) << i;
  }
}

// Convergence: halving d at fixed silo size changes p_h(z)/p_h,sat by a small
// amount: the fitted z0 by less than 15 % (measured 1.2 %:
// tools/ca_convergence.sh, README).
TEST(Automaton, HalvingTheGrainChangesTheNormalisedProfileLittle) {
  const auto section = geometry::make_square(0.3);
  double z0[2];
  for (int i = 0; i < 2; ++i) {
    const double d = i == 0 ? 0.01 : 0.005;
    const Lattice lat(section, options(d));
    const int layers = static_cast<int>(std::ceil(1.2 / lat.h()));
    const auto fit = fit_p_h(lat, run_ca(lat, params(parse_rule("normal"), layers), CaRunOptions{}));
    z0[i] = fit.z0_m;
  }
  EXPECT_NEAR(z0[1] / z0[0], 1.0, 0.15);
}

// q-model, laterally periodic, no walls: the mean load grows linearly with
// depth (exactly: layer k carries k grain weights per site), and load/mean
// approaches the Gamma law of shape N = 3 (variance 1/3) of Coppersmith et al.
// (1996). 40 x 46 sites x the deepest 100 layers (correlated) leave a
// sampling error of a few per cent on the variance: tolerance 0.05.
TEST(Automaton, QmodelPeriodicApproachesGammaLaw) {
  const double d = 0.01;
  const Lattice lat(geometry::make_rectangle(40 * d, 40 * d), options(d, WallMode::grains, true));
  double var_sum = 0.0;
  int var_n = 0;
  CaRunOptions ro;
  ro.seed = 5;
  ro.observer = [&](int k, const Phase& ph, const LayerLoads& loads) {
    if (k == 0) return;
    double sum = 0.0, sum2 = 0.0;
    for (std::int32_t c = 0; c < ph.cells; ++c) {
      const double w = -loads(c).z();
      sum += w;
      sum2 += w * w;
    }
    const double mean = sum / ph.cells;
    EXPECT_NEAR(mean, k, 1e-9 * k);
    if (k >= 200) {
      var_sum += sum2 / ph.cells / (mean * mean) - 1.0;
      ++var_n;
    }
  };
  const CaResult r = run_ca(lat, params(parse_rule("qmodel"), 300), ro);
  EXPECT_EQ(r.wall_vertical_N, 0.0);
  EXPECT_NEAR(var_sum / var_n, 1.0 / 3.0, 0.05);
}

TEST(Automaton, SameSeedSameResultDifferentSeedDifferent) {
  const Lattice lat(geometry::make_circle(0.15, 32), options(0.005));
  CaRunOptions a, b, c;
  a.seed = b.seed = 77;
  c.seed = 78;
  const CaResult ra = run_ca(lat, params(parse_rule("random"), 80), a);
  const CaResult rb = run_ca(lat, params(parse_rule("random"), 80), b);
  const CaResult rc = run_ca(lat, params(parse_rule("random"), 80), c);
  bool differs = false;
  for (std::size_t k = 0; k < ra.layers.size(); ++k) {
    EXPECT_EQ(ra.layers[k].wall_normal_N, rb.layers[k].wall_normal_N);
    differs |= ra.layers[k].wall_normal_N != rc.layers[k].wall_normal_N;
  }
  EXPECT_TRUE(differs);
}

TEST(Automaton, HeapSurfaceLeavesTheSlopeEmpty) {
  const Lattice lat(geometry::make_circle(0.3, 48), options(0.005));
  CaParams p = params(parse_rule("normal"), 200);
  p.surface = Surface::heap;
  p.repose_angle_deg = 30;
  const CaResult r = run_ca(lat, p, CaRunOptions{});
  EXPECT_LT(r.layers.front().sites, 10);  // only the apex
  EXPECT_EQ(r.layers.back().sites, lat.material_sites(199 % 3));
  // A cone of radius R = 0.15 m at 30 deg has the volume of a flat layer one
  // third of its height: the equivalent surface lies 2/3 h_cone below the
  // apex. The lattice's polygonal rings make it 5 % off: tolerance 0.01 m.
  EXPECT_NEAR(r.surface_offset_m, 2.0 / 3.0 * 0.15 * std::tan(pi / 6), 0.01);
  EXPECT_LT(std::abs(r.balance_residual()), 1e-12);
}

// The six-support stencil (the ring of six base grains around the hollow):
// exact balance for every rule, and the minimum-norm frictionless split keeps
// the mirror symmetry.
TEST(Automaton, SixSupportStencilBalancesAndIsSymmetric) {
  LatticeOptions o = options(0.005);
  o.supports = 6;
  const Lattice lat(geometry::make_square(0.12), o);
  for (Rule rule :
       {parse_rule("normal"), parse_rule("friction"), parse_rule("random"), parse_rule("qmodel")}) {
    CaRunOptions ro;
    ro.seed = 2;
    const CaResult r = run_ca(lat, params(rule, 60), ro);
    EXPECT_LT(std::abs(r.balance_residual()), 1e-12) << to_string(rule);
    EXPECT_EQ(r.counters.infeasible, 0) << to_string(rule);
    if (rule == parse_rule("normal")) {
      EXPECT_LT(mirror_asymmetry(r), 1e-9);
    }
  }
}

// A smooth wall keeps every friction limit: where the vertical-plane rules
// cannot carry a wall grain's load, the full Coulomb cones (split_cones) do,
// and a grain in a corner leans on both walls. Checked on a square, a
// hexagon (60 deg corners) and a 64-gon circle, 400 layers (deep enough for
// the wall loads to saturate), every rule: no limit relaxed.
TEST(Automaton, SmoothWallKeepsEveryFrictionLimit) {
  for (const auto& section :
       {geometry::make_square(0.2), geometry::make_hexagon(0.25), geometry::make_circle(0.2, 64)}) {
    const Lattice lat(section, options(0.005, WallMode::smooth));
    for (Rule rule : {parse_rule("normal"), parse_rule("friction"), parse_rule("random")}) {
      CaRunOptions ro;
      ro.seed = 5;
      const CaResult r = run_ca(lat, params(rule, 400), ro);
      EXPECT_EQ(r.counters.relaxed, 0) << to_string(rule) << " " << section.vertices().size() << " vertices";
      EXPECT_GT(r.counters.lateral_friction, 0) << to_string(rule);
      EXPECT_LT(std::abs(r.balance_residual()), 1e-12) << to_string(rule);
    }
  }
}

// The smooth wall's contacts are mirror symmetric too (a site on the axis
// of a polygonal circle gets the mean of its two edges' normals, and the
// cone split is unique), so the deterministic rules stay symmetric with it.
// Unlike the rough wall, the smooth wall amplifies the round-off of the
// mirrored positions: on the circle the asymmetry grows by ~15 % a layer
// (7e-14 after 8 layers, 1e-10 after 56, measured), until a candidate
// choice flips (~120 layers). So 60 layers, with the same 1e-9.
TEST(Automaton, SmoothWallDeterministicRulesAreMirrorSymmetric) {
  for (const auto& section : {geometry::make_square(0.2), geometry::make_circle(0.2, 64)}) {
    const Lattice lat(section, options(0.005, WallMode::smooth));
    for (Rule rule : {parse_rule("normal"), parse_rule("friction")}) {
      const CaResult r = run_ca(lat, params(rule, 60), CaRunOptions{});
      EXPECT_LT(mirror_asymmetry(r), 1e-9)
          << to_string(rule) << " " << section.vertices().size() << " vertices";
    }
  }
}

// A site by a corner whose missing supports lie beyond two walls gets a
// contact with each; a circle's neighbouring edges (5.6 deg apart) are one
// wall.
TEST(Automaton, CornerSitesLeanOnBothWalls) {
  auto max_walls = [](const Lattice& lat) {
    int most = 0;
    for (int p = 0; p < 3; ++p)
      for (const BoundarySite& b : lat.phase(p).boundary) {
        int walls = 0;
        for (int j = 0; j < b.contacts.count; ++j) walls += b.contacts.is_smooth_wall(j);
        most = std::max(most, walls);
      }
    return most;
  };
  EXPECT_EQ(max_walls(Lattice(geometry::make_square(0.1), options(0.005, WallMode::smooth))), 2);
  EXPECT_EQ(max_walls(Lattice(geometry::make_circle(0.1, 64), options(0.005, WallMode::smooth))), 1);
}
