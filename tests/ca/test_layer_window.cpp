// The `normal` sweep's next layer through a window of a few rows, written
// out with non-temporal stores (LayerWindow): the same bits as loading the
// layer in place, on synthetic runs with the smallest window that fits (so
// that almost every run writes cells out), and on whole silos.
#include "layer_window.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "ca_fixtures.hpp"
#include "silo/ca/automaton.hpp"
#include "silo/geometry/shapes.hpp"

using namespace silo;
using namespace silo::ca;
using namespace silo::ca::test;

namespace {

// Rows of 12 cells; row r's run rests on row r and row r - 1 of the layer
// below, like the lattice's runs, with gaps: some rows have no run, and the
// runs do not cover their rows, so some cells get no load at all.
std::vector<ca::Run> synthetic_runs() {
  std::vector<ca::Run> runs;
  for (std::int32_t r = 1; r < 30; ++r) {
    if (r % 7 == 3) continue;
    const std::int32_t len = 5 + r % 4;
    runs.push_back({0, len, 12 * r + 2, 12 * (r - 1) + 1});
  }
  return runs;
}

TEST(LayerWindow, WritesTheSameLayerAsLoadingItInPlace) {
  const std::vector<ca::Run> runs = synthetic_runs();
  const std::int32_t cells = 12 * 31;
  const std::ptrdiff_t stride = cells + 4;
  LayerWindow::Plan plan = LayerWindow::plan(runs, 1 << 20);
  ASSERT_TRUE(plan.fits);
  std::int32_t widest = 0;
  for (std::size_t r = 0; r < runs.size(); ++r)
    widest = std::max(widest, plan.high[r] + 1 - plan.final_below[r]);
  for (const std::int32_t capacity : {widest, widest + 5, 4 * widest}) {
    plan = LayerWindow::plan(runs, capacity);
    ASSERT_TRUE(plan.fits) << capacity;
    std::vector<double> direct(3 * stride, 0.0), layer(3 * stride, -7.0);  // -7: garbage to be overwritten
    LayerWindow w(capacity);
    w.begin(layer.data(), stride);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      w.make_room(plan, r);
      const ca::Run& run = runs[r];
      for (std::int32_t i = 0; i <= run.end - run.begin; ++i)
        for (int x = 0; x < 3; ++x) {
          const double v = 0.1 * (x + 1) + 1e-3 * static_cast<double>(r) + 1e-6 * i;
          direct[x * stride + run.sup0 - 1 + i] += v;
          w.at(run.sup0 - 1)[x * w.stride() + i] += v;
          if (i == run.end - run.begin) continue;
          direct[x * stride + run.sup2 + i] += 2 * v;
          w.at(run.sup2)[x * w.stride() + i] += 2 * v;
        }
    }
    w.finish(cells);
    for (int x = 0; x < 3; ++x)
      for (std::int32_t c = 0; c < cells; ++c)
        ASSERT_EQ(layer[x * stride + c], direct[x * stride + c]) << "capacity " << capacity << " cell " << c;
    EXPECT_EQ(layer[cells], -7.0);  // nothing past the layer's cells
  }
  EXPECT_FALSE(LayerWindow::plan(runs, widest - 1).fits);
}

// A run that loads cells far below the others keeps them from being final
// until it comes: the plan must see that no window of a few rows fits.
TEST(LayerWindow, PlanRefusesRunsThatReachBack) {
  std::vector<ca::Run> runs = synthetic_runs();
  runs.push_back({0, 4, 13, 1});  // last, but loads the first rows again
  EXPECT_FALSE(LayerWindow::plan(runs, 100).fits);
  EXPECT_TRUE(LayerWindow::plan(runs, 1000).fits);
}

void expect_same(const CaResult& a, const CaResult& b, const char* what) {
  ASSERT_EQ(a.layers.size(), b.layers.size()) << what;
  for (std::size_t k = 0; k < a.layers.size(); ++k) {
    EXPECT_EQ(a.layers[k].vertical_load_N, b.layers[k].vertical_load_N) << what << " layer " << k;
    EXPECT_EQ(a.layers[k].wall_normal_N, b.layers[k].wall_normal_N) << what << " layer " << k;
    EXPECT_EQ(a.layers[k].wall_vertical_N, b.layers[k].wall_vertical_N) << what << " layer " << k;
  }
  ASSERT_EQ(a.floor.size(), b.floor.size()) << what;
  for (std::size_t i = 0; i < a.floor.size(); ++i)
    for (int x = 0; x < 3; ++x)
      ASSERT_EQ(a.floor[i].force_N[x], b.floor[i].force_N[x]) << what << " floor " << i;
  EXPECT_EQ(a.counters.friction_fallbacks, b.counters.friction_fallbacks) << what;
}

// Whole silos, `normal`: flat and heap surfaces, rough and smooth walls, and
// a tilted point load whose site pulls (split alone after the runs).
TEST(LayerWindow, NormalSweepGivesTheSameBitsStreamedOrInPlace) {
  struct Case {
    const char* what;
    WallMode wall;
    Surface surface;
    double weight;
  };
  const Case cases[] = {{"flat rough", WallMode::grains, Surface::flat, 1.0},
                        {"heap smooth", WallMode::smooth, Surface::heap, 1.0},
                        {"weightless point load", WallMode::grains, Surface::flat, 0.0}};
  for (const Case& cs : cases) {
    const Lattice lat(geometry::make_circle(0.3, 48), options(0.01, cs.wall));
    CaParams p;
    p.rule = parse_rule("normal");
    p.layers = 40;
    p.grain_weight_N = cs.weight;
    p.surface = cs.surface;
    CaRunOptions ro;
    if (cs.weight == 0.0) {
      const Vec3 gap = lat.support_normals()[0] + lat.support_normals()[1];
      ro.top_loads = {{centre_cell(lat.phase(0)), Vec3(0.5 * gap.x(), 0.5 * gap.y(), -1.0)}};
    }
    for (int ph = 0; ph < 3; ++ph)  // else `streamed` would quietly load in place
      ASSERT_TRUE(LayerWindow::plan(lat.phase(ph).runs, 1 << 17).fits) << cs.what;
    ro.next_layer = NextLayer::direct;
    const CaResult direct = run_ca(lat, p, ro);
    ro.next_layer = NextLayer::streamed;
    const CaResult streamed = run_ca(lat, p, ro);
    expect_same(direct, streamed, cs.what);
    if (cs.weight == 0.0) {
      EXPECT_GT(streamed.counters.friction_fallbacks, 0);
    }
  }
}

}  // namespace
