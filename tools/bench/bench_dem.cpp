// Throughput of the DEM core on the Goda & Ebert silo (configs/goda_ebert.ini:
// square side 0.162 m = 27 d, height 0.51 m, d = 6 mm, rho = 1150 kg/m^3,
// Hooke with tangential history, e = 0.5, mu = 0.5 grain-grain and grain-wall,
// dt = 1e-5 s, skin d/2): the same physics as shared/peers/liggghts/in.silo_fill.
//
// BM_SettledBed: N grains in a close-packed (FCC, ABC-stacked triangular
// layers, nearest distance d) bed standing on the floor, given 1000 steps to
// take up the weight before timing: a static bed with about 6 loaded contacts
// and 18 list neighbours per grain (a random settled bed has ~5 and ~14, so
// this is the heavier case), the state in which LIGGGHTS makes
// 2.7-2.8e6 grain-steps/s on one core of this machine.
// BM_FallingLattice: the deck's start (lattice spacing 1.08 d, top-aligned,
// pseudo-random velocities): free fall, nearly contact-free.
// BM_MixedBed: the cost of mixed sizes (issue 18's size ratio 3 <= 1.5x the
// one-size step per grain). N grains, radii uniform in [r_max / ratio, r_max]
// (r_max = 3 mm; ratio 1: one size), dropped from a touching lattice in a
// 0.1 m square and settled under heavy damping for 0.3 s (at t_c / 15 of
// the smallest pair: a bed, not a resolved fill), then stepped as a run
// would be (t_c / 50, no damping). Both beds are made the same way, so the
// ratio of their costs per grain-step is that of the sizes alone: per-pair
// constants, and cells sized for the largest grain holding many small ones.
// Run: build-dem/tools/bench/bench_dem --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <map>
#include <utility>

#include "silo/dem/filling.hpp"
#include "silo/geometry/shapes.hpp"

namespace {

using namespace silo;

constexpr double kD = 0.006;
constexpr double kRho = 1150.0;

dem::DemParams goda_ebert(std::uint64_t grains, double spacing_d, double speed) {
  dem::DemParams p;
  p.grains = grains;
  p.friction = 0.5;
  p.wall_friction = 0.5;
  p.dt_s = 1e-5;
  p.lattice_spacing_d = spacing_d;
  p.initial_speed_m_s = speed;
  return p;
}

// FCC bed: triangular layers (spacing d, rows d sqrt(3)/2 apart), layer
// height d sqrt(2/3), ABC offsets; sites kept where the grain is inside.
dem::Particles fcc_bed(const geometry::SiloSection& sec, std::uint64_t grains) {
  dem::Particles p;
  const double r = 0.5 * kD, row = kD * std::sqrt(3.0) / 2.0, h = kD * std::sqrt(2.0 / 3.0);
  const Vec2 lo = sec.bbox_min(), hi = sec.bbox_max();
  for (int k = 0; p.size() < grains; ++k) {
    const Vec2 off((k % 3) * 0.5 * kD, (k % 3) * row / 3.0);
    for (int j = 0; lo.y() + r + j * row + off.y() <= hi.y() && p.size() < grains; ++j)
      for (int i = 0; p.size() < grains; ++i) {
        const Vec2 xy(lo.x() + r + i * kD + (j % 2) * 0.5 * kD + off.x(), lo.y() + r + j * row + off.y());
        if (xy.x() > hi.x()) break;
        if (sec.contains(xy) && sec.distance_to_wall_m(xy) >= r)
          p.add(Vec3(xy.x(), xy.y(), r + k * h), Vec3::Zero(), r, kRho);
      }
  }
  return p;
}

// The Goda & Ebert section and height times `scale`.
dem::Engine settled_bed(std::uint64_t grains, double scale = 1.0) {
  geometry::SiloGeometry g{geometry::make_square(27 * kD * scale), 85 * kD * scale};
  dem::SiloEngine se = dem::make_silo_engine(g, kD, kRho, goda_ebert(1, 1.08, 0.0));
  dem::Engine e(se.engine.setup(), fcc_bed(g.section, grains));
  for (int s = 0; s < 1000; ++s) e.step();
  return e;
}

void BM_SettledBed(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  const auto grains = static_cast<std::uint64_t>(st.range(1));
  dem::Engine e = settled_bed(grains);
  for (auto _ : st) e.step();
  st.counters["grain_steps_per_s"] =
      benchmark::Counter(double(grains) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["contacts_per_grain"] = [&] {
    e.step(true);
    double c = 0;
    for (auto k : e.record().contacts) c += k;
    return c / double(grains);
  }();
  st.counters["bytes_per_grain"] = double(e.memory_bytes()) / double(grains);
}

// The cost per grain-step against the bed's size (issue 18: flat within 25 %
// from 5,000 to 200,000 grains): the settled FCC bed in the Goda & Ebert silo
// scaled by (N / 20,000)^(1/3), so every bed has its aspect.
void BM_SettledBedSize(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  const auto grains = static_cast<std::uint64_t>(st.range(1));
  dem::Engine e = settled_bed(grains, std::cbrt(double(grains) / 20000.0));
  for (auto _ : st) e.step();
  st.counters["grain_steps_per_s"] =
      benchmark::Counter(double(grains) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["list_builds"] = double(e.lists().builds);
  st.counters["bytes_per_grain"] = double(e.memory_bytes()) / double(grains);
}

void BM_FallingLattice(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  const auto grains = static_cast<std::uint64_t>(st.range(1));
  geometry::SiloGeometry g{geometry::make_square(27 * kD), 85 * kD};
  dem::SiloEngine se = dem::make_silo_engine(g, kD, kRho, goda_ebert(grains, 1.08, 0.1));
  for (auto _ : st) se.engine.step();
  st.counters["grain_steps_per_s"] =
      benchmark::Counter(double(grains) * double(st.iterations()), benchmark::Counter::kIsRate);
}

// Made once per (grains, ratio) and kept for the repetitions.
dem::Engine mixed_bed(std::uint64_t grains, double ratio) {
  static std::map<std::pair<std::uint64_t, double>, std::pair<dem::EngineSetup, dem::Particles>> made_beds;
  if (const auto it = made_beds.find({grains, ratio}); it != made_beds.end())
    return dem::Engine(it->second.first, it->second.second);
  // The lattice fills the silo from its top down: a silo just taller than
  // the lattice, so the grains land at once.
  const double layer = std::floor(0.1 / kD) * std::floor(0.1 / kD);
  geometry::SiloGeometry g{geometry::make_square(0.1), (std::ceil(double(grains) / layer) + 1.5) * kD};
  dem::DemParams p = goda_ebert(grains, 1.0, 0.1);
  p.dt_s.reset();
  p.sizes.r_max_m = 0.5 * kD;
  p.sizes.r_min_m = 0.5 * kD / ratio;
  p.steps_per_contact = 15;  // the bed's making only
  p.damping_1_s = 30;
  dem::SiloEngine made = dem::make_silo_engine(g, kD, kRho, p);
  const auto steps = static_cast<int>(std::lround(0.3 / made.dt_s));
  for (int k = 0; k < steps; ++k) made.engine.step();
  p.steps_per_contact = dem::kDefaultStepsPerContact;
  p.damping_1_s = 0;
  dem::SiloEngine run = dem::make_silo_engine(g, kD, kRho, p);
  made_beds[{grains, ratio}] = {run.engine.setup(), made.engine.grains()};
  return dem::Engine(run.engine.setup(), made.engine.grains());
}

void BM_MixedBed(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  const auto grains = static_cast<std::uint64_t>(st.range(1));
  dem::Engine e = mixed_bed(grains, double(st.range(2)) / 10.0);
  for (int s = 0; s < 200; ++s) e.step();
  for (auto _ : st) e.step();
  st.counters["grain_steps_per_s"] =
      benchmark::Counter(double(grains) * double(st.iterations()), benchmark::Counter::kIsRate);
  e.step(true);
  double c = 0;
  for (auto k : e.record().contacts) c += k;
  st.counters["contacts_per_grain"] = c / double(grains);
  st.counters["entries_per_grain"] = double(e.lists().partner.size()) / double(grains);
}

BENCHMARK(BM_SettledBed)->Args({1, 20000})->Args({2, 20000})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SettledBedSize)
    ->Args({1, 5000})
    ->Args({1, 20000})
    ->Args({1, 80000})
    ->Args({1, 200000})
    ->Args({2, 5000})
    ->Args({2, 20000})
    ->Args({2, 80000})
    ->Args({2, 200000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_MixedBed)
    ->Args({1, 5000, 10})
    ->Args({1, 5000, 30})
    ->Args({2, 5000, 10})
    ->Args({2, 5000, 30})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FallingLattice)
    ->Args({1, 20000})
    ->Args({2, 20000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
