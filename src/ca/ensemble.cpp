#include "silo/ca/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace silo::ca {

Type7Ranks type7_ranks(std::uint64_t n, double q) {
  const double h = static_cast<double>(n - 1) * q;
  const auto lo = std::min(static_cast<std::uint64_t>(std::floor(h)), n - 1);
  return {lo, std::min(lo + 1, n - 1), h - static_cast<double>(lo)};
}

double type7_quantile(const std::vector<double>& sorted, double q) {
  const Type7Ranks r = type7_ranks(sorted.size(), q);
  return sorted[r.lo] + r.weight * (sorted[r.hi] - sorted[r.lo]);
}

QuantileSketch::QuantileSketch(double alpha)
    : gamma_((1 + alpha) / (1 - alpha)), log_gamma_(std::log((1 + alpha) / (1 - alpha))) {}

void QuantileSketch::Store::add(std::int32_t bucket, std::uint64_t n) {
  if (counts.empty()) offset = bucket;
  if (bucket < offset) {
    counts.insert(counts.begin(), static_cast<std::size_t>(offset - bucket), 0);
    offset = bucket;
  }
  const auto k = static_cast<std::size_t>(bucket - offset);
  if (k >= counts.size()) counts.resize(k + 1, 0);
  counts[k] += n;
}

std::int32_t QuantileSketch::bucket(double magnitude) const {
  return static_cast<std::int32_t>(std::ceil(std::log(magnitude) / log_gamma_));
}

double QuantileSketch::representative(std::int32_t bucket) const {
  return 2 * std::pow(gamma_, bucket) / (gamma_ + 1);
}

void QuantileSketch::add(double x) {
  ++count_;
  if (x == 0.0)
    ++zeros_;
  else
    (x > 0 ? positive_ : negative_).add(bucket(std::abs(x)), 1);
}

void QuantileSketch::merge(const QuantileSketch& other) {
  if (other.gamma_ != gamma_) throw std::invalid_argument("QuantileSketch::merge: different accuracies");
  for (auto [mine, theirs] :
       {std::pair{&positive_, &other.positive_}, std::pair{&negative_, &other.negative_}})
    for (std::size_t k = 0; k < theirs->counts.size(); ++k)
      if (theirs->counts[k] > 0) mine->add(theirs->offset + static_cast<std::int32_t>(k), theirs->counts[k]);
  zeros_ += other.zeros_;
  count_ += other.count_;
}

// Ascending order: the negatives from the largest |x| down, the zeros, the
// positives from the smallest up.
double QuantileSketch::value_at_rank(std::uint64_t rank) const {
  std::uint64_t below = 0;
  for (std::size_t k = negative_.counts.size(); k-- > 0;) {
    below += negative_.counts[k];
    if (rank < below) return -representative(negative_.offset + static_cast<std::int32_t>(k));
  }
  below += zeros_;
  if (rank < below) return 0.0;
  for (std::size_t k = 0; k + 1 < positive_.counts.size(); ++k) {
    below += positive_.counts[k];
    if (rank < below) return representative(positive_.offset + static_cast<std::int32_t>(k));
  }
  return representative(positive_.offset + static_cast<std::int32_t>(positive_.counts.size()) - 1);
}

double QuantileSketch::quantile(double q) const {
  if (count_ == 0) return 0.0;
  const Type7Ranks r = type7_ranks(count_, q);
  const double lo = value_at_rank(r.lo);
  return lo + r.weight * (value_at_rank(r.hi) - lo);
}

RunQuantiles::RunQuantiles(std::int64_t exact_limit, std::int64_t expected_count)
    : exact_limit_(exact_limit) {
  values_.reserve(static_cast<std::size_t>(std::max<std::int64_t>(0, std::min(expected_count, exact_limit))));
}

void RunQuantiles::add(double x) {
  if (!sketching_ && static_cast<std::int64_t>(values_.size()) < exact_limit_) {
    values_.push_back(x);
    sorted_ = false;
    return;
  }
  if (!sketching_) {
    for (double v : values_) sketch_.add(v);
    std::vector<double>().swap(values_);
    sketching_ = true;
  }
  sketch_.add(x);
}

double RunQuantiles::quantile(double q) const {
  if (sketching_) return sketch_.quantile(q);
  if (values_.empty()) return 0.0;
  if (!sorted_) std::sort(values_.begin(), values_.end());
  sorted_ = true;
  return type7_quantile(values_, q);
}

RunningStats::RunningStats(std::vector<double> quantiles, std::int64_t exact_limit,
                           std::int64_t expected_count)
    : q_(std::move(quantiles)), values_(exact_limit, expected_count) {}

void RunningStats::add(double x) {
  ++n_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (x - mean_);
  max_ = n_ == 1 ? x : std::max(max_, x);
  values_.add(x);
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

std::string quantile_method(const EnsembleOptions& options) {
  if (options.runs <= options.exact_runs) return "exact order statistics, type 7 linear interpolation";
  char buf[96];
  std::snprintf(buf, sizeof buf, "log-bucket sketch, type 7 linear interpolation, relative error <= %g",
                sketch_relative_error);
  return buf;
}

EnsembleResult run_ensemble(const Lattice& lattice, const CaParams& params, const EnsembleOptions& options) {
  const std::size_t L = static_cast<std::size_t>(params.layers);
  // stats[quantity][layer], quantity 0 = p_v, 1 = p_h, 2 = p_w
  std::vector<std::vector<RunningStats>> stats(3);
  for (auto& quantity : stats) {
    quantity.reserve(L);  // built in place: a copy would not keep the reserved values
    for (std::size_t k = 0; k < L; ++k)
      quantity.emplace_back(options.quantiles, options.exact_runs, options.runs);
  }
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
      out.counters.unphysical_layers += c.unphysical_layers;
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
