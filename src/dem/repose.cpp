#include "silo/dem/repose.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace silo::dem {

ReposeFit measure_repose(const Particles& p, const geometry::SiloSection& section, const Vec2& axis,
                         double d_m) {
  ReposeFit fit;
  const double rho_wall = section.distance_to_wall_m(axis);
  const int rings = static_cast<int>(std::floor(rho_wall / d_m));
  if (rings < 1) return fit;
  // Sector tables: ring k holds sectors start[k] .. start[k+1].
  std::vector<int> start(std::size_t(rings) + 1, 0);
  for (int k = 0; k < rings; ++k) {
    const double rho_c = (k + 0.5) * d_m;
    start[std::size_t(k) + 1] =
        start[std::size_t(k)] + std::max(1, static_cast<int>(std::floor(pi * rho_c / d_m)));
  }
  std::vector<double> top(std::size_t(start.back()), -1.0);  // -1: no grain
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 v(p.pos[i].x() - axis.x(), p.pos[i].y() - axis.y());
    const int k = static_cast<int>(std::floor(v.norm() / d_m));
    if (k >= rings) continue;
    const int m = start[std::size_t(k) + 1] - start[std::size_t(k)];
    const double frac = (std::atan2(v.y(), v.x()) + pi) / (2 * pi);
    const int s = std::min(m - 1, static_cast<int>(frac * m));
    double& t = top[std::size_t(start[std::size_t(k)] + s)];
    t = std::max(t, p.pos[i].z() + p.radius[i]);
  }
  // The toe: the outermost ring (short of the wall band) at least half
  // occupied. Inside it an empty sector is bare floor, height 0 (a heap of
  // frictionless grains has holes where the stream hits the floor).
  const double rho_max = rho_wall - 2 * d_m;
  int toe = -1;
  for (int k = 0; k < rings && (k + 0.5) * d_m <= rho_max; ++k) {
    int filled = 0;
    for (int s = start[std::size_t(k)]; s < start[std::size_t(k) + 1]; ++s)
      filled += top[std::size_t(s)] >= 0;
    if (2 * filled >= start[std::size_t(k) + 1] - start[std::size_t(k)]) toe = k;
  }
  std::vector<double> x, y;
  for (int k = 0; k <= toe; ++k) {
    const double rho_c = (k + 0.5) * d_m;
    if (rho_c < 1.5 * d_m) continue;
    double sum = 0.0;
    for (int s = start[std::size_t(k)]; s < start[std::size_t(k) + 1]; ++s)
      sum += std::max(0.0, top[std::size_t(s)]);
    x.push_back(rho_c);
    y.push_back(sum / (start[std::size_t(k) + 1] - start[std::size_t(k)]));
  }
  fit.rings = static_cast<int>(x.size());
  if (fit.rings < 3) return fit;
  const double n = double(x.size());
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  fit.ok = true;
  fit.slope = sxy / sxx;
  fit.apex_m = my - fit.slope * mx;
  fit.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
  fit.angle_deg = rad_to_deg(std::atan(-fit.slope));
  fit.from_m = x.front();
  fit.to_m = x.back();
  return fit;
}

}  // namespace silo::dem
