#include "silo/io/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace silo::io {
namespace {

// Linear interpolation in x (ascending); the ends held.
double at(const std::vector<double>& x, const std::vector<double>& y, double x_at) {
  if (x_at <= x.front()) return y.front();
  if (x_at >= x.back()) return y.back();
  const std::size_t j = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), x_at) - x.begin());
  const double t = (x_at - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + t * (y[j] - y[j - 1]);
}

struct Dimensionless {
  std::vector<double> zeta;
  std::vector<std::vector<double>> pi;  // p_v, p_h, p_w, then the extras
};

// The rows below the surface, sorted by depth.
Dimensionless dimensionless(const ModelProfile& m) {
  Dimensionless d;
  const double pref = m.gamma_N_m3 * m.hydraulic_radius_m;
  d.pi.resize(3 + m.extra.size() + m.ratios.size());
  for (std::size_t i = 0; i < m.profile.rows.size(); ++i) {
    const LayerRow& r = m.profile.rows[i];
    if (!(r.z_m > 0.0)) continue;
    d.zeta.push_back(r.z_m / m.hydraulic_radius_m);
    d.pi[0].push_back(r.p_v_Pa / pref);
    d.pi[1].push_back(r.p_h_Pa / pref);
    d.pi[2].push_back(r.p_w_Pa / pref);
    for (std::size_t k = 0; k < m.extra.size(); ++k)
      d.pi[3 + k].push_back(m.profile.extra_columns.at(m.extra[k].first)[i] / pref);
    for (std::size_t k = 0; k < m.ratios.size(); ++k)
      d.pi[3 + m.extra.size() + k].push_back(m.profile.extra_columns.at(m.ratios[k].first)[i]);
  }
  return d;
}

}  // namespace

ComparisonTable compare_profiles(const std::vector<ModelProfile>& models, double real_R,
                                 std::size_t reference, int points) {
  std::vector<Dimensionless> dims;
  ComparisonTable t;
  t.zeta_from = 0.0;
  t.zeta_to = 1e300;
  for (const auto& m : models) {
    dims.push_back(dimensionless(m));
    if (dims.back().zeta.size() < 2)
      throw std::invalid_argument("compare: " + m.name + " has fewer than 2 depths");
    t.zeta_from = std::max(t.zeta_from, dims.back().zeta.front());
    t.zeta_to = std::min(t.zeta_to, dims.back().zeta.back());
  }
  if (!(t.zeta_to > t.zeta_from)) throw std::invalid_argument("compare: the models share no depth range");
  std::vector<double> zeta(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) zeta[k] = t.zeta_from + (t.zeta_to - t.zeta_from) * k / (points - 1);
  for (int k = 0; k < points; ++k) t.table.rows.push_back({k, zeta[k] * real_R, 0, 0, 0});
  t.table.add_column("z_over_R", zeta);
  const char* q[3] = {"p_v", "p_h", "p_w"};
  for (std::size_t m = 0; m < models.size(); ++m) {
    const double pref = models[m].gamma_N_m3 * real_R;
    auto add = [&](const std::string& stem, const std::vector<double>& pi) {
      std::vector<double> dimless(zeta.size()), pa(zeta.size());
      for (std::size_t k = 0; k < zeta.size(); ++k) {
        dimless[k] = at(dims[m].zeta, pi, zeta[k]);
        pa[k] = dimless[k] * pref;
      }
      t.table.add_column(stem + "_Pa", pa);
      t.table.add_column(stem + "_over_gammaR", dimless);
      return pa;
    };
    for (int i = 0; i < 3; ++i) {
      const auto pa = add(std::string(q[i]) + "_" + models[m].name, dims[m].pi[static_cast<std::size_t>(i)]);
      if (m != reference) continue;
      for (std::size_t k = 0; k < zeta.size(); ++k) {
        LayerRow& r = t.table.rows[k];
        (i == 0 ? r.p_v_Pa : i == 1 ? r.p_h_Pa : r.p_w_Pa) = pa[k];
      }
    }
    for (std::size_t e = 0; e < models[m].extra.size(); ++e)
      add(models[m].extra[e].second, dims[m].pi[3 + e]);
    // A ratio is undefined where a band has no grains by the wall or no
    // stress (nan in the model's file): interpolated over the defined ones.
    for (std::size_t e = 0; e < models[m].ratios.size(); ++e) {
      const auto& pi = dims[m].pi[3 + models[m].extra.size() + e];
      std::vector<double> z_ok, v_ok;
      for (std::size_t k = 0; k < pi.size(); ++k)
        if (std::isfinite(pi[k])) z_ok.push_back(dims[m].zeta[k]), v_ok.push_back(pi[k]);
      if (z_ok.size() < 2) continue;
      std::vector<double> v(zeta.size());
      for (std::size_t k = 0; k < zeta.size(); ++k) v[k] = at(z_ok, v_ok, zeta[k]);
      t.table.add_column(models[m].ratios[e].second, v);
    }
  }
  return t;
}

nlohmann::json agreement_json(const ComparisonTable& t, const std::string& model,
                              const std::string& reference) {
  nlohmann::json j;
  for (const char* q : {"p_h", "p_w", "p_v"}) {
    const auto& a = t.table.extra_columns.at(std::string(q) + "_" + model + "_over_gammaR");
    const auto& b = t.table.extra_columns.at(std::string(q) + "_" + reference + "_over_gammaR");
    double max_b = 0.0, sum = 0.0, deep_a = 0.0, deep_b = 0.0;
    const std::size_t deep = a.size() - a.size() / 4;
    for (std::size_t k = 0; k < a.size(); ++k) {
      max_b = std::max(max_b, std::abs(b[k]));
      sum += (a[k] - b[k]) * (a[k] - b[k]);
      if (k >= deep) deep_a += a[k], deep_b += b[k];
    }
    j[q] = {{"rms_relative_to_max",
             max_b > 0 ? nlohmann::json(std::sqrt(sum / double(a.size())) / max_b) : nlohmann::json()},
            {"deep_ratio", deep_b != 0 ? nlohmann::json(deep_a / deep_b) : nlohmann::json()}};
  }
  j["rule"] = "dimensionless profiles on the table's depths: RMS of (model - " + reference +
              ") relative to the maximum of " + reference +
              "; deep_ratio = mean over the deepest quarter of model / " + reference;
  return j;
}

double deep_ratio(const LayerProfile& p, bool wall_friction) {
  double num = 0.0, den = 0.0;
  const std::size_t from = p.rows.size() - p.rows.size() / 4;
  for (std::size_t i = from; i < p.rows.size(); ++i) {
    num += wall_friction ? p.rows[i].p_w_Pa : p.rows[i].p_h_Pa;
    den += wall_friction ? p.rows[i].p_h_Pa : p.rows[i].p_v_Pa;
  }
  return den != 0.0 ? num / den : 0.0;
}

}  // namespace silo::io
