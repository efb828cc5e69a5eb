// Phase-resolved profiling of the DEM step on the paired-run scenario of
// tools/liggghts_compare.sh (Goda & Ebert square silo, 27 d x 85 d, d = 6 mm,
// Hooke + tangential history, e = mu = 0.5, dt = 1e-5 s, lattice start).
// Wall-clock rates on the shared machine are noisy, so optimisation decisions
// come from instruction counts under callgrind; this program lets callgrind
// see a few hundred steps of a chosen phase (fall, impact, settled bed)
// without simulating the steps before it under valgrind:
//
//   dem_profile save N PREFIX S1 S2 ...  run natively, save the state at steps S1, S2, ...
//                                        to PREFIX<S>.bin
//   dem_profile run N FILE|- STEPS [T [DUMP]]  load FILE (or start fresh), run STEPS steps on T
//                                        threads; DUMP: write the grain arrays (bit-for-bit checks)
//
// e.g. valgrind --tool=callgrind --dump-instr=no --toggle-collect='*Engine::step*'
//        build/release/tools/bench/dem_profile run 5000 /tmp/s40000.bin 500
// As in `silo dem`, every 2000th step is a recording step.

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "silo/dem/filling.hpp"
#include "silo/geometry/shapes.hpp"

namespace {

using namespace silo;

constexpr double kD = 0.006;
constexpr double kRho = 1150.0;

dem::SiloEngine scenario(std::uint64_t grains) {
  dem::DemParams p;
  p.grains = grains;
  p.friction = 0.5;
  p.wall_friction = 0.5;
  p.dt_s = 1e-5;
  p.law.restitution = 0.5;
  const geometry::SiloGeometry g{geometry::make_square(27 * kD), 85 * kD};
  return dem::make_silo_engine(g, kD, kRho, p);
}

void run_steps(dem::Engine& e, std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) e.step((e.steps() + 1) % 2000 == 0);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (argc < 5 || (mode != "save" && mode != "run")) {
    std::fprintf(stderr,
                 "usage: dem_profile save N PREFIX S1 [S2 ...] | run N FILE|- STEPS [THREADS [DUMP]]\n");
    return 2;
  }
  const auto grains = std::stoull(argv[2]);
  dem::SiloEngine se = scenario(grains);
  dem::Engine& e = se.engine;
  if (mode == "save") {
    omp_set_num_threads(2);
    for (int a = 4; a < argc; ++a) {
      const std::uint64_t at = std::stoull(argv[a]);
      if (at > e.steps()) run_steps(e, at - e.steps());
      ByteWriter w;
      e.save_state(w);
      std::ofstream(std::string(argv[3]) + argv[a] + ".bin", std::ios::binary) << w.bytes();
    }
    return 0;
  }
  if (std::string(argv[3]) != "-") {
    std::ifstream in(argv[3], std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    ByteReader r(bytes);
    e.load_state(r);
  }
  omp_set_num_threads(argc > 5 ? std::stoi(argv[5]) : 1);
  const std::uint64_t steps = std::stoull(argv[4]);
  const std::uint64_t builds0 = e.lists().builds;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  run_steps(e, steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // CPU seconds of all threads: on a loaded machine closer to the work done than the wall time.
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf(
      "%llu grains, steps %llu..%llu: %.3g grain-steps/s, %.3g per CPU s, %llu builds, %.0f bytes/grain\n",
      static_cast<unsigned long long>(e.grains().size()), static_cast<unsigned long long>(e.steps() - steps),
      static_cast<unsigned long long>(e.steps()), double(e.grains().size()) * double(steps) / s,
      double(e.grains().size()) * double(steps) / cpu,
      static_cast<unsigned long long>(e.lists().builds - builds0),
      double(e.memory_bytes()) / double(e.grains().size()));
  if (argc > 6) {
    ByteWriter w;
    for_each_array(e.grains(), [&](const auto& v) { w.put(v); });
    std::ofstream(argv[6], std::ios::binary) << w.bytes();
  }
  return 0;
}
