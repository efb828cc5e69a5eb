#include "silo/ca/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace silo::ca {
namespace {

// Insertion sort of at most five values (std::sort here trips g++ 12's
// -Warray-bounds under the sanitizer flags, a false positive).
void sort_small(double* v, int n) {
  for (int i = 1; i < n; ++i)
    for (int k = i; k > 0 && v[k - 1] > v[k]; --k) std::swap(v[k - 1], v[k]);
}

}  // namespace

void P2Quantile::add(double x) {
  if (count_ < 5) {
    height_[count_++] = x;
    if (count_ == 5) {
      sort_small(height_, 5);
      for (int i = 0; i < 5; ++i) pos_[i] = i + 1;
      desired_[0] = 1;
      desired_[1] = 1 + 2 * q_;
      desired_[2] = 1 + 4 * q_;
      desired_[3] = 3 + 2 * q_;
      desired_[4] = 5;
    }
    return;
  }
  ++count_;
  int k;
  if (x < height_[0]) {
    height_[0] = x;
    k = 0;
  } else if (x >= height_[4]) {
    height_[4] = x;
    k = 3;
  } else {
    k = 0;
    while (k < 3 && x >= height_[k + 1]) ++k;
  }
  for (int i = k + 1; i < 5; ++i) pos_[i] += 1;
  const double inc[5] = {0, q_ / 2, q_, (1 + q_) / 2, 1};
  for (int i = 0; i < 5; ++i) desired_[i] += inc[i];
  for (int i = 1; i < 4; ++i) {
    const double d = desired_[i] - pos_[i];
    if ((d >= 1 && pos_[i + 1] - pos_[i] > 1) || (d <= -1 && pos_[i - 1] - pos_[i] < -1)) {
      const double s = d >= 0 ? 1.0 : -1.0;
      // piecewise-parabolic prediction, linear if it would leave the bracket
      const double hp =
          height_[i] +
          s / (pos_[i + 1] - pos_[i - 1]) *
              ((pos_[i] - pos_[i - 1] + s) * (height_[i + 1] - height_[i]) / (pos_[i + 1] - pos_[i]) +
               (pos_[i + 1] - pos_[i] - s) * (height_[i] - height_[i - 1]) / (pos_[i] - pos_[i - 1]));
      if (height_[i - 1] < hp && hp < height_[i + 1]) {
        height_[i] = hp;
      } else {
        const int j = i + static_cast<int>(s);
        height_[i] += s * (height_[j] - height_[i]) / (pos_[j] - pos_[i]);
      }
      pos_[i] += s;
    }
  }
}

double P2Quantile::value() const {
  if (count_ == 0) return 0.0;
  if (count_ >= 5) return height_[2];
  double v[5];
  std::copy(height_, height_ + count_, v);
  sort_small(v, count_);
  const double r = q_ * (count_ - 1);
  const int lo = static_cast<int>(std::floor(r));
  const int hi = std::min(lo + 1, count_ - 1);
  return v[lo] + (r - lo) * (v[hi] - v[lo]);
}

RunningStats::RunningStats(const std::vector<double>& quantiles) {
  for (double q : quantiles) q_.emplace_back(q);
}

void RunningStats::add(double x) {
  ++n_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (x - mean_);
  max_ = n_ == 1 ? x : std::max(max_, x);
  for (auto& q : q_) q.add(x);
}

double RunningStats::stddev() const { return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : 0.0; }

LayerProfile ca_profile(const Lattice& lattice, const CaResult& result) {
  LayerProfile prof;
  const double wall_area = lattice.perimeter_m() * lattice.h();
  const std::size_t L = result.layers.size();
  std::vector<double> ph(L, 0.0), pw(L, 0.0);
  for (std::size_t k = 0; k < L; ++k) {
    if (wall_area <= 0.0) break;
    ph[k] = result.layers[k].wall_normal_N / wall_area;
    pw[k] = result.layers[k].wall_vertical_N / wall_area;
  }
  for (std::size_t k = 0; k < L; ++k) {
    const CaLayerResult& l = result.layers[k];
    LayerRow row;
    row.layer = static_cast<int>(k);
    row.z_m = l.z_m;
    row.p_v_Pa = l.vertical_load_N / lattice.area_m2();
    // The wall grains a layer touches depend on its ABC phase, so the wall
    // load of single layers oscillates with period 3; the pressure is the
    // mean over the stacking period centred on the layer (shifted inward at
    // the top and the bottom).
    const std::size_t lo = L < 3 ? 0 : std::min(k == 0 ? 0 : k - 1, L - 3);
    const std::size_t hi = std::min(L, lo + 3);
    for (std::size_t m = lo; m < hi; ++m) {
      row.p_h_Pa += ph[m] / static_cast<double>(hi - lo);
      row.p_w_Pa += pw[m] / static_cast<double>(hi - lo);
    }
    prof.rows.push_back(row);
  }
  prof.add_column("p_h_layer_Pa", ph);
  prof.add_column("p_w_layer_Pa", pw);
  return prof;
}

namespace {

std::string quantile_name(double q) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "q%02d", static_cast<int>(std::lround(q * 100)));
  std::string s = buf;
  if (std::abs(q * 100 - std::round(q * 100)) > 1e-9) {
    std::snprintf(buf, sizeof buf, "q%g", q * 100);
    s = buf;
  }
  return s;
}

}  // namespace

EnsembleResult run_ensemble(const Lattice& lattice, const CaParams& params, const EnsembleOptions& options) {
  const std::size_t L = static_cast<std::size_t>(params.layers);
  // stats[quantity][layer], quantity 0 = p_v, 1 = p_h, 2 = p_w
  std::vector<std::vector<RunningStats>> stats(3,
                                               std::vector<RunningStats>(L, RunningStats(options.quantiles)));
  EnsembleResult out;
  std::vector<double> z(L, 0.0);
  const int batch = std::max(1, 4 * options.threads);
  std::vector<LayerProfile> slot(static_cast<std::size_t>(batch));
  std::vector<CaCounters> slot_counters(static_cast<std::size_t>(batch));
  std::vector<double> slot_balance(static_cast<std::size_t>(batch));
  for (int first = 0; first < options.runs; first += batch) {
    const int n = std::min(batch, options.runs - first);
#pragma omp parallel for schedule(dynamic, 1) num_threads(options.threads)
    for (int b = 0; b < n; ++b) {
      CaRunOptions ro;
      ro.seed = options.seed0 + static_cast<std::uint64_t>(first + b);
      ro.keep_floor = false;
      const CaResult r = run_ca(lattice, params, ro);
      slot[b] = ca_profile(lattice, r);
      slot_counters[b] = r.counters;
      slot_balance[b] = std::abs(r.balance_residual());
    }
    for (int b = 0; b < n; ++b) {  // merge in run order: thread-count independent
      const LayerProfile& p = slot[b];
      for (std::size_t k = 0; k < L; ++k) {
        z[k] = p.rows[k].z_m;
        stats[0][k].add(p.rows[k].p_v_Pa);
        stats[1][k].add(p.rows[k].p_h_Pa);
        stats[2][k].add(p.rows[k].p_w_Pa);
      }
      const CaCounters& c = slot_counters[b];
      out.counters.site_updates += c.site_updates;
      out.counters.friction_fallbacks += c.friction_fallbacks;
      out.counters.random_fallbacks += c.random_fallbacks;
      out.counters.infeasible += c.infeasible;
      out.counters.relaxed += c.relaxed;
      out.counters.lateral_friction += c.lateral_friction;
      out.counters.wall_reversed += c.wall_reversed;
      out.counters.ring_supports += c.ring_supports;
      out.counters.max_relax_factor = std::max(out.counters.max_relax_factor, c.max_relax_factor);
      out.max_balance_residual = std::max(out.max_balance_residual, slot_balance[b]);
    }
    if (options.progress) options.progress(first + n);
  }
  for (std::size_t k = 0; k < L; ++k)
    out.profile.rows.push_back(
        {static_cast<int>(k), z[k], stats[0][k].mean(), stats[1][k].mean(), stats[2][k].mean()});
  const char* names[3] = {"p_v", "p_h", "p_w"};
  for (int qty = 0; qty < 3; ++qty) {
    std::vector<double> mean(L), sd(L), mx(L);
    for (std::size_t k = 0; k < L; ++k) {
      mean[k] = stats[qty][k].mean();
      sd[k] = stats[qty][k].stddev();
      mx[k] = stats[qty][k].max();
    }
    const std::string base = names[qty];
    out.profile.add_column(base + "_mean_Pa", mean);
    out.profile.add_column(base + "_std_Pa", sd);
    for (std::size_t qi = 0; qi < options.quantiles.size(); ++qi) {
      std::vector<double> qv(L);
      for (std::size_t k = 0; k < L; ++k) qv[k] = stats[qty][k].quantile(qi);
      out.profile.add_column(base + "_" + quantile_name(options.quantiles[qi]) + "_Pa", qv);
    }
    out.profile.add_column(base + "_max_Pa", mx);
  }
  return out;
}

}  // namespace silo::ca
