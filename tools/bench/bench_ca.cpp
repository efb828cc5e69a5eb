// Throughput of the lattice automaton: site updates per second for the
// frictionless and the random rule on one core, and ensemble scaling over
// threads. README quotes these figures.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "silo/ca/ensemble.hpp"
#include "silo/common/rng.hpp"
#include "silo/geometry/shapes.hpp"
#include "tripod_kernel.hpp"

using namespace silo;

namespace {

ca::Lattice lattice(double diameter_m) {
  ca::LatticeOptions o;
  o.grain_diameter_m = 0.005;
  o.mu = std::tan(30 * pi / 180);  // wheat-like: phi = 30 deg, mu_w = 0.38
  o.mu_w = 0.38;
  return ca::Lattice(geometry::make_circle(diameter_m, 64), o);
}

void run_rule(benchmark::State& state, ca::Rule rule, ca::NextLayer next = ca::NextLayer::automatic) {
  // range(0): silo diameter in cm (grains of 5 mm)
  const ca::Lattice lat = lattice(static_cast<double>(state.range(0)) / 100.0);
  ca::CaParams p;
  p.rule = rule;
  p.layers = 60;
  p.grain_weight_N = 1e-3;
  std::int64_t updates = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    ca::CaRunOptions ro;
    ro.seed = seed++;
    ro.keep_floor = false;
    ro.next_layer = next;
    const ca::CaResult r = ca::run_ca(lat, p, ro);
    updates += r.counters.site_updates;
    benchmark::DoNotOptimize(r.floor_N);
  }
  state.counters["site_updates_per_s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
  state.counters["sites_per_layer"] = static_cast<double>(lat.material_sites(0));
}

}  // namespace

static void BM_CaNormal(benchmark::State& state) { run_rule(state, ca::parse_rule("normal")); }
static void BM_CaRandom(benchmark::State& state) { run_rule(state, ca::parse_rule("random")); }
// `normal` with the next layer written in place even where it would go
// through the window: what the window gains on a section larger than cache
static void BM_CaNormalDirect(benchmark::State& state) {
  run_rule(state, ca::parse_rule("normal"), ca::NextLayer::direct);
}
static void BM_CaFriction(benchmark::State& state) { run_rule(state, ca::parse_rule("friction")); }
// 50 cm (8.9e3 sites/layer, fits in cache) and 6 m (1.3e6 sites/layer, a real silo at 5 mm grains)
BENCHMARK(BM_CaNormal)->Arg(50)->Arg(600)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CaNormalDirect)->Arg(600)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CaRandom)->Arg(50)->Arg(600)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CaFriction)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();

// The random rule's vectorised first draws alone, on one block of 64 loads
// tilted up to 0.6 (horizontal / vertical) in random azimuths: ns a site is
// 1e9 / site_draws_per_s. docs/ca.md quotes it.
static void BM_FirstDraws(benchmark::State& state) {
  const ca::Lattice lat = lattice(0.5);
  const ca::TripodKernel kernel(lat.interior_contacts());
  auto b = std::make_unique<ca::TripodKernel::Block>();
  Rng load_rng(1), bits_rng(2);
  const int n = ca::TripodKernel::block_size;
  for (int i = 0; i < n; ++i) {
    const double az = load_rng.uniform(0, 2 * pi), tilt = load_rng.uniform(0, 0.6);
    b->fx[i] = tilt * std::cos(az);
    b->fy[i] = tilt * std::sin(az);
    b->fz[i] = -1.0;
    const std::uint64_t bits = bits_rng.next();
    for (int m = 0; m < 3; ++m) b->r[m][i] = ca::unit21(bits, m);
  }
  std::int64_t draws = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kernel.first_draws(*b, n));
    benchmark::ClobberMemory();
    draws += n;
  }
  state.counters["site_draws_per_s"] =
      benchmark::Counter(static_cast<double>(draws), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FirstDraws);

// Ensemble of random runs; range(0) = threads. Compare the rates of /1 and /2.
static void BM_Ensemble(benchmark::State& state) {
  const ca::Lattice lat = lattice(0.5);
  ca::CaParams p;
  p.rule = ca::parse_rule("random");
  p.layers = 100;
  p.grain_weight_N = 1e-3;
  ca::EnsembleOptions e;
  e.runs = 16;
  e.threads = static_cast<int>(state.range(0));
  std::int64_t updates = 0;
  for (auto _ : state) {
    const ca::EnsembleResult r = ca::run_ensemble(lat, p, e);
    updates += r.counters.site_updates;
    benchmark::DoNotOptimize(r.max_balance_residual);
  }
  state.counters["site_updates_per_s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Ensemble)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The merge's cost per value (one run's one quantity in one layer): what
// rank 0 of an MPI ensemble does alone (docs/performance.md). range(0) = 1:
// the exact path (the value stored), 0: the sketch (exact_runs = 0).
static void BM_MergeValue(benchmark::State& state) {
  ca::RunningStats stats({0.05, 0.5, 0.95}, state.range(0) ? ca::default_exact_runs : 0);
  double x = 1000.0;
  std::int64_t added = 0;
  for (auto _ : state) {
    if (state.range(0) && stats.count() == ca::default_exact_runs) {  // stay on the exact path
      state.PauseTiming();
      stats = ca::RunningStats({0.05, 0.5, 0.95}, ca::default_exact_runs);
      state.ResumeTiming();
    }
    x = x * 1.0000001 + 0.37;  // values that scatter, as a layer's runs do
    stats.add(x);
    ++added;
  }
  benchmark::DoNotOptimize(stats.mean());
  state.counters["values_per_s"] =
      benchmark::Counter(static_cast<double>(added), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MergeValue)->Arg(1)->Arg(0);

BENCHMARK_MAIN();
