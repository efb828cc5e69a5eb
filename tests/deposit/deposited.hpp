#pragma once
// Shared set-up of the deposition tests: a packing deposited with a fixed
// seed, and the radius distribution the tests use.

#include <cstdint>
#include <utility>

#include <cmath>

#include "silo/deposit/depositor.hpp"
#include "silo/deposit/forces.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::deposit::test {

inline constexpr double kD = 1e-3;  // mean grain diameter of these tests, m

struct Deposited {
  geometry::SiloSection section;
  Packing pk;
  DepositStats stats;
};

inline Deposited run(geometry::SiloSection sec, DepositParams p, std::uint64_t seed) {
  Depositor dep(sec, p, seed);
  for (std::int64_t i = 0; i < p.grains; ++i) dep.drop_next();
  return {std::move(sec), dep.packing(), dep.stats()};
}

// n grains with radii uniform in [0.4 d, 0.6 d] (polydisperse: equal grains crystallise).
inline DepositParams poly(std::int64_t n, WallModel wall) {
  DepositParams p;
  p.grains = n;
  p.r_min_m = 0.4 * kD;
  p.r_max_m = 0.6 * kD;
  p.wall = wall;
  return p;
}

// rho_s = 2500 kg/m^3, phi = 30 deg, phi_w = 20 deg.
inline ForceParams force_params(bool friction) {
  ForceParams f;
  f.density_kg_m3 = 2500.0;
  f.friction = friction;
  f.mu = std::tan(deg_to_rad(30.0));
  f.mu_w = std::tan(deg_to_rad(20.0));
  return f;
}

}  // namespace silo::deposit::test
