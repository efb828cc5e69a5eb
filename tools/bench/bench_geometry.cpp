// Cost of the section queries the models make per site or per grain.
#include <benchmark/benchmark.h>

#include "silo/geometry/shapes.hpp"

using namespace silo;

// One query at points marching along a line across a circle of range(0) sides.
template <class Query>
void query_along_a_line(benchmark::State& state, Query&& query) {
  const auto s = geometry::make_circle(6.0, static_cast<int>(state.range(0)));
  double x = -3.0;
  for (auto _ : state) {
    x = x > 3.0 ? -3.0 : x + 1e-3;
    benchmark::DoNotOptimize(query(s, Vec2(x, 0.37 * x)));
  }
  state.SetItemsProcessed(state.iterations());
}

static void BM_Classify(benchmark::State& state) {
  query_along_a_line(state, [](const auto& s, Vec2 p) { return s.classify(p); });
}
BENCHMARK(BM_Classify)->Arg(64)->Arg(256);

static void BM_NearestWall(benchmark::State& state) {
  query_along_a_line(state, [](const auto& s, Vec2 p) { return s.nearest_wall(p); });
}
BENCHMARK(BM_NearestWall)->Arg(64)->Arg(256);

BENCHMARK_MAIN();
