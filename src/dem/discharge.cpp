#include "silo/dem/discharge.hpp"

#include <cmath>

#include "silo/common/vec.hpp"

namespace silo::dem {

FlowRate steady_flow_rate(const std::vector<double>& t, const std::vector<double>& m) {
  FlowRate f;
  if (t.size() != m.size() || m.empty()) return f;
  const double m0 = m.front(), total = m.back() - m0;
  std::vector<double> x, y;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (m[i] - m0 >= 0.2 * total && m[i] - m0 <= 0.8 * total) x.push_back(t[i]), y.push_back(m[i]);
  f.points = static_cast<int>(x.size());
  if (f.points < 3 || total <= 0) return f;
  const double n = double(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0) return f;
  f.ok = true;
  f.kg_s = sxy / sxx;
  f.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
  f.from_s = x.front();
  f.to_s = x.back();
  return f;
}

double beverloo_kg_s(double rho_b, double outlet_m, double d_m) {
  const double w = outlet_m - 1.5 * d_m;
  return w > 0 ? 0.58 * rho_b * std::sqrt(gravity_m_s2) * std::pow(w, 2.5) : 0.0;
}

}  // namespace silo::dem
