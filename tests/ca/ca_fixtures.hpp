#pragma once
// Shared by the automaton's tests: a wheat-like lattice and its centre site.
#include <cmath>
#include <cstdint>

#include "silo/ca/lattice.hpp"

namespace silo::ca::test {

inline const double mu30 = std::tan(30.0 * pi / 180.0);
inline const double mu_w = 0.38;

inline LatticeOptions options(double d, WallMode wall = WallMode::grains, bool periodic = false) {
  LatticeOptions o;
  o.grain_diameter_m = d;
  o.wall = wall;
  o.mu = mu30;
  o.mu_w = mu_w;
  o.periodic = periodic;
  return o;
}

// The material cell of phase ph nearest the section's centroid (the origin).
inline std::int32_t centre_cell(const Phase& ph) {
  std::int32_t centre = 0;
  for (std::int32_t c = 0; c < ph.cells; ++c)
    if (ph.material[c] && ph.position[c].norm() < ph.position[centre].norm()) centre = c;
  return centre;
}

}  // namespace silo::ca::test
