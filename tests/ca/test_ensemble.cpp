#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "silo/ca/ensemble.hpp"
#include "silo/common/rng.hpp"
#include "silo/geometry/shapes.hpp"

using namespace silo;
using namespace silo::ca;

// Hyndman & Fan type 7 on a known sample: h = (N - 1) q, x[floor h] + (h -
// floor h)(x[floor h + 1] - x[floor h]). Five and six runs are what a quick
// ensemble gives; a q95 that two of six runs exceed is no q95.
TEST(Ensemble, QuantilesOfFewRunsAreTheType7OrderStatistics) {
  RunningStats five({0.05, 0.5, 0.95});
  for (double x : {404.0, 394.0, 417.0, 399.0, 410.0}) five.add(x);
  EXPECT_DOUBLE_EQ(five.quantile(0), 394.0 + 0.2 * (399.0 - 394.0));
  EXPECT_DOUBLE_EQ(five.quantile(1), 404.0);
  EXPECT_DOUBLE_EQ(five.quantile(2), 410.0 + 0.8 * (417.0 - 410.0));
  RunningStats six({0.05, 0.5, 0.95});
  const std::vector<double> xs{404.0, 394.0, 417.0, 399.0, 410.0, 412.0};
  for (double x : xs) six.add(x);
  EXPECT_DOUBLE_EQ(six.quantile(0), 394.0 + 0.25 * (399.0 - 394.0));
  EXPECT_DOUBLE_EQ(six.quantile(1), 404.0 + 0.5 * (410.0 - 404.0));
  EXPECT_DOUBLE_EQ(six.quantile(2), 412.0 + 0.75 * (417.0 - 412.0));
  EXPECT_LE(std::count_if(xs.begin(), xs.end(), [&](double x) { return x > six.quantile(2); }), 1);
}

namespace {

// 1e5 values each: uniform, normal around zero, and a mixture of zeros and
// both signs over 16 decades.
std::vector<std::vector<double>> samples() {
  Rng rng(7);
  std::vector<std::vector<double>> out(3);
  for (int i = 0; i < 100000; ++i) {
    out[0].push_back(rng.uniform(394.0, 417.0));
    double normal = -6.0;
    for (int k = 0; k < 12; ++k) normal += rng.uniform();
    out[1].push_back(normal);
    const double u = rng.uniform();
    const double magnitude = std::pow(10.0, rng.uniform(-8.0, 8.0));
    out[2].push_back(u < 0.2 ? 0.0 : u < 0.5 ? -magnitude : magnitude);
  }
  return out;
}

const double levels[] = {0.0, 1e-5, 0.001, 0.05, 0.25, 0.5, 0.75, 0.95, 0.999, 1.0};

QuantileSketch sketch_of(const std::vector<double>& xs) {
  QuantileSketch s;
  for (double x : xs) s.add(x);
  return s;
}

// The stated bound: alpha times the larger magnitude of the two order
// statistics interpolated (a little more for the rounding of log and pow).
void expect_within_bound(double estimate, const std::vector<double>& sorted, double q) {
  const Type7Ranks r = type7_ranks(sorted.size(), q);
  const double bound =
      sketch_relative_error * (1 + 1e-9) * std::max(std::abs(sorted[r.lo]), std::abs(sorted[r.hi]));
  EXPECT_LE(std::abs(estimate - type7_quantile(sorted, q)), bound) << "q = " << q;
}

}  // namespace

TEST(Ensemble, SketchQuantilesWithinTheirBoundOfTheExactOnes) {
  for (auto xs : samples()) {
    const QuantileSketch s = sketch_of(xs);
    std::sort(xs.begin(), xs.end());
    ASSERT_EQ(s.count(), xs.size());
    for (double q : levels) expect_within_bound(s.quantile(q), xs, q);
  }
}

// Bucket counts add: any order of insertion, or sketches of parts merged,
// give the same bits.
TEST(Ensemble, SketchIndependentOfInsertionOrder) {
  for (auto xs : samples()) {
    const QuantileSketch forward = sketch_of(xs);
    std::reverse(xs.begin(), xs.end());
    std::swap(xs[0], xs[xs.size() / 2]);
    const QuantileSketch backward = sketch_of(xs);
    const std::size_t half = xs.size() / 3;
    QuantileSketch merged = sketch_of({xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(half)});
    merged.merge(sketch_of({xs.begin() + static_cast<std::ptrdiff_t>(half), xs.end()}));
    ASSERT_EQ(merged.count(), xs.size());
    for (double q : levels) {
      EXPECT_EQ(forward.quantile(q), backward.quantile(q)) << q;
      EXPECT_EQ(forward.quantile(q), merged.quantile(q)) << q;
    }
  }
}

// Past its limit a store's values move into a sketch: the same sketch as if
// every value had gone there.
TEST(Ensemble, RunQuantilesExactUpToTheLimitThenSketched) {
  const std::vector<double> xs = samples()[1];
  RunQuantiles store(1000, 2000);
  for (std::size_t i = 0; i < 1000; ++i) store.add(xs[i]);
  ASSERT_TRUE(store.exact());
  std::vector<double> sorted(xs.begin(), xs.begin() + 1000);
  std::sort(sorted.begin(), sorted.end());
  for (double q : levels) EXPECT_EQ(store.quantile(q), type7_quantile(sorted, q)) << q;
  for (std::size_t i = 1000; i < xs.size(); ++i) store.add(xs[i]);
  ASSERT_FALSE(store.exact());
  const QuantileSketch all = sketch_of(xs);
  for (double q : levels) EXPECT_EQ(store.quantile(q), all.quantile(q)) << q;
}

TEST(Ensemble, RunningStatsMeanAndDeviation) {
  RunningStats s({0.5});
  for (double x : {1.0, 2.0, 3.0, 4.0}) s.add(x);
  EXPECT_DOUBLE_EQ(s.mean(), 2.5);
  EXPECT_NEAR(s.stddev(), std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.max(), 4.0);
}

namespace {

// 60 layers of 5 mm grains in a 0.24 m circle: a few milliseconds a run.
Lattice small_lattice() {
  LatticeOptions o;
  o.grain_diameter_m = 0.005;
  o.mu = std::tan(30 * pi / 180);
  o.mu_w = 0.38;
  return Lattice(geometry::make_circle(0.12, 32), o);
}

CaParams random_params() {
  CaParams p;
  p.rule = parse_rule("random");
  p.layers = 60;
  p.grain_weight_N = 1.0;
  return p;
}

EnsembleOptions seeded_from_100(int runs) {
  EnsembleOptions e;
  e.runs = runs;
  e.seed0 = 100;
  return e;
}

const char* const quantities[] = {"p_v", "p_h", "p_w"};

double row_value(const LayerRow& row, int quantity) {
  return quantity == 0 ? row.p_v_Pa : quantity == 1 ? row.p_h_Pa : row.p_w_Pa;
}

}  // namespace

// Five runs, the size where P^2 returned its middle marker for every
// quantile: the columns are the order statistics of the runs themselves,
// computed here one run_ca at a time; beyond exact_runs, the sketch's bound.
TEST(Ensemble, QuantileColumnsAreTheOrderStatisticsOfTheRuns) {
  const Lattice lat = small_lattice();
  const CaParams p = random_params();
  EnsembleOptions e = seeded_from_100(5);
  std::vector<LayerProfile> runs;
  for (int r = 0; r < e.runs; ++r) {
    CaRunOptions ro;
    ro.seed = e.seed0 + static_cast<std::uint64_t>(r);
    runs.push_back(ca_profile(lat, run_ca(lat, p, ro)));
  }
  const EnsembleResult exact = run_ensemble(lat, p, e);
  e.exact_runs = 0;
  const EnsembleResult sketched = run_ensemble(lat, p, e);
  int differing = 0;
  for (int qty = 0; qty < 3; ++qty) {
    const std::string base = quantities[qty];
    const auto& q05 = exact.profile.extra_columns.at(base + "_q05_Pa");
    const auto& q95 = exact.profile.extra_columns.at(base + "_q95_Pa");
    for (std::size_t k = 0; k < runs[0].rows.size(); ++k) {
      std::vector<double> xs;
      for (const auto& run : runs) xs.push_back(row_value(run.rows[k], qty));
      std::sort(xs.begin(), xs.end());
      for (const auto& [name, q] :
           {std::pair{"_q05_Pa", 0.05}, std::pair{"_q50_Pa", 0.5}, std::pair{"_q95_Pa", 0.95}}) {
        EXPECT_EQ(exact.profile.extra_columns.at(base + name)[k], type7_quantile(xs, q)) << base << name << k;
        expect_within_bound(sketched.profile.extra_columns.at(base + name)[k], xs, q);
      }
      if (xs.front() < xs.back()) {
        EXPECT_LT(q05[k], q95[k]) << base << " layer " << k;
        ++differing;
      }
    }
  }
  EXPECT_GT(differing, 100);
}

// Runs are merged in run order, so the statistics do not depend on how many
// threads computed them: bit for bit. Three threads on two cores
// oversubscribe, so the runs finish out of order.
TEST(Ensemble, BitIdenticalForAnyThreadCount) {
  const Lattice lat = small_lattice();
  const CaParams p = random_params();
  EnsembleOptions e = seeded_from_100(13);
  const auto expect_same = [](const EnsembleResult& a, const EnsembleResult& b) {
    ASSERT_EQ(a.profile.rows.size(), b.profile.rows.size());
    for (std::size_t k = 0; k < a.profile.rows.size(); ++k)
      EXPECT_EQ(a.profile.rows[k].p_h_Pa, b.profile.rows[k].p_h_Pa);
    for (const auto& name : a.profile.extra_order)
      EXPECT_EQ(a.profile.extra_columns.at(name), b.profile.extra_columns.at(name)) << name;
  };
  const auto on_threads = [&](int threads) {
    e.threads = threads;
    return run_ensemble(lat, p, e);
  };
  const EnsembleResult one = on_threads(1);
  expect_same(one, on_threads(2));
  expect_same(one, on_threads(3));
  e.exact_runs = 4;  // the sketch's quantiles too
  const EnsembleResult sketched = on_threads(1);
  expect_same(sketched, on_threads(2));
  expect_same(sketched, on_threads(3));
  // the band is a band: q05 <= mean-ish <= q95 <= max in the deep layers
  const auto& q95 = one.profile.extra_columns.at("p_h_q95_Pa");
  const auto& q05 = one.profile.extra_columns.at("p_h_q05_Pa");
  const auto& mx = one.profile.extra_columns.at("p_h_max_Pa");
  for (std::size_t k = 10; k < q95.size(); ++k) {
    EXPECT_LE(q05[k], q95[k]);
    EXPECT_LE(q95[k], mx[k] + 1e-12);
  }
  EXPECT_LT(one.max_balance_residual, 1e-12);
}
