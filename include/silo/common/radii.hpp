#pragma once
// A grain-size distribution, shared by the deposition model ([deposit]) and
// the DEM ([dem]): radii uniform in [r_min_m, r_max_m] (one size when they are
// equal), or, when `radii` is not empty, a listed distribution of radii with
// relative number weights (r_min/r_max then unused). Plain aggregate; the
// config readers (io) check it and name the keys.

#include <algorithm>
#include <vector>

#include "silo/common/vec.hpp"  // pi

namespace silo {

struct RadiusClass {
  double radius_m = 0.0;
  double weight = 1.0;  // relative number frequency
};

struct RadiusDistribution {
  double r_min_m = 0.0;
  double r_max_m = 0.0;
  std::vector<RadiusClass> radii;

  double min_radius_m() const {
    if (radii.empty()) return r_min_m;
    double m = radii.front().radius_m;
    for (const auto& c : radii) m = std::min(m, c.radius_m);
    return m;
  }
  double max_radius_m() const {
    if (radii.empty()) return r_max_m;
    double m = radii.front().radius_m;
    for (const auto& c : radii) m = std::max(m, c.radius_m);
    return m;
  }
  bool one_size() const { return min_radius_m() == max_radius_m(); }
  double mean_radius_m() const {  // number mean
    if (radii.empty()) return 0.5 * (r_min_m + r_max_m);
    double w = 0.0, s = 0.0;
    for (const auto& c : radii) w += c.weight, s += c.weight * c.radius_m;
    return s / w;
  }
  // <4/3 pi r^3>: uniform r in [a, b] gives pi (b^4 - a^4) / (3 (b - a)).
  double mean_volume_m3() const {
    if (radii.empty()) {
      const double a = r_min_m, b = r_max_m;
      return b - a < 1e-15 * b ? 4.0 / 3.0 * pi * a * a * a
                               : pi * (b * b * b * b - a * a * a * a) / (3.0 * (b - a));
    }
    double w = 0.0, s = 0.0;
    for (const auto& c : radii)
      w += c.weight, s += c.weight * 4.0 / 3.0 * pi * c.radius_m * c.radius_m * c.radius_m;
    return s / w;
  }
  // One radius from `rng` (common/rng.hpp's interface). A single size draws
  // nothing, so a one-size run's random stream is that of a monodisperse one.
  template <class Rng>
  double draw(Rng& rng) const {
    if (radii.empty()) return r_min_m == r_max_m ? r_min_m : rng.uniform(r_min_m, r_max_m);
    double total = 0.0;
    for (const auto& c : radii) total += c.weight;
    double u = rng.uniform() * total;
    for (const auto& c : radii) {
      if (u < c.weight) return c.radius_m;
      u -= c.weight;
    }
    return radii.back().radius_m;
  }
};

}  // namespace silo
