#include "silo/ca/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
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

namespace {

// The wall grains a layer touches depend on its ABC phase, so the wall load
// of single layers oscillates with period 3; the pressure is the mean over
// the stacking period centred on the layer (shifted inward at the top and
// the bottom).
double stacking_mean(const std::vector<double>& per_layer, std::size_t k) {
  const std::size_t L = per_layer.size();
  const std::size_t lo = L < 3 ? 0 : std::min(k == 0 ? 0 : k - 1, L - 3);
  const std::size_t hi = std::min(L, lo + 3);
  double mean = 0.0;
  for (std::size_t m = lo; m < hi; ++m) mean += per_layer[m] / static_cast<double>(hi - lo);
  return mean;
}

}  // namespace

std::vector<double> lateral_unit_profile(const Lattice& lattice, const CaResult& result) {
  const double wall_area = lattice.perimeter_m() * lattice.h();
  std::vector<double> unit(result.layers.size(), 0.0);
  for (std::size_t k = 0; k < unit.size() && wall_area > 0.0; ++k)
    unit[k] = result.layers[k].lateral_unit_N / wall_area;
  std::vector<double> rows(unit.size());
  for (std::size_t k = 0; k < unit.size(); ++k) rows[k] = stacking_mean(unit, k);
  return rows;
}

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
    row.p_h_Pa = stacking_mean(ph, k);
    row.p_w_Pa = stacking_mean(pw, k);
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

namespace {

// One run as the merge needs it, and as a team's ranks send it: its
// counters, |balance residual| and per layer z, p_v, p_h, p_w (and, with
// EnsembleOptions::lateral_unit, the push per unit lambda).
struct RunPieces {
  CaCounters counters;
  double balance = 0.0;
  std::vector<double> layer;  // `per` per layer: z, p_v, p_h, p_w[, lateral unit]

  static std::size_t packed_bytes(std::size_t values) {
    return sizeof(CaCounters) + sizeof(double) * (1 + values);
  }
  void pack(std::vector<char>& out) const {
    const std::size_t at = out.size();
    out.resize(at + packed_bytes(layer.size()));
    char* c = out.data() + at;
    std::memcpy(c, &counters, sizeof counters);
    std::memcpy(c + sizeof counters, &balance, sizeof balance);
    std::memcpy(c + sizeof counters + sizeof balance, layer.data(), sizeof(double) * layer.size());
  }
  void unpack(const char* c, std::size_t values) {
    std::memcpy(&counters, c, sizeof counters);
    std::memcpy(&balance, c + sizeof counters, sizeof balance);
    layer.resize(values);
    std::memcpy(layer.data(), c + sizeof counters + sizeof balance, sizeof(double) * layer.size());
  }
};

void add_counters(CaCounters& sum, const CaCounters& c) {
  sum.site_updates += c.site_updates;
  sum.friction_fallbacks += c.friction_fallbacks;
  sum.random_fallbacks += c.random_fallbacks;
  sum.infeasible += c.infeasible;
  sum.unphysical_layers += c.unphysical_layers;
  sum.relaxed += c.relaxed;
  sum.lateral_friction += c.lateral_friction;
  sum.wall_reversed += c.wall_reversed;
  sum.ring_supports += c.ring_supports;
  sum.max_relax_factor = std::max(sum.max_relax_factor, c.max_relax_factor);
}

}  // namespace

EnsembleResult run_ensemble(const Lattice& lattice, const CaParams& params, const EnsembleOptions& options) {
  const std::size_t L = static_cast<std::size_t>(params.layers);
  const std::size_t per = options.lateral_unit ? 5 : 4;
  const EnsembleTeam& team = options.team;
  if (team.ranks < 1 || team.rank < 0 || team.rank >= team.ranks || (team.ranks > 1 && !team.gather))
    throw std::invalid_argument("run_ensemble: a team needs 0 <= rank < ranks and a gather");
  const bool merges = team.rank == 0;
  // stats[quantity][layer], quantity 0 = p_v, 1 = p_h, 2 = p_w; rank 0 only
  std::vector<std::vector<RunningStats>> stats(3);
  for (auto& quantity : stats) {
    if (!merges) break;
    quantity.reserve(L);  // built in place: a copy would not keep the reserved values
    for (std::size_t k = 0; k < L; ++k)
      quantity.emplace_back(options.quantiles, options.exact_runs, options.runs);
  }
  EnsembleResult out;
  std::vector<double> z(L, 0.0), unit_sum(options.lateral_unit ? L : 0, 0.0);
  const int batch = std::max(1, 4 * options.threads);
  std::vector<RunPieces> slot(static_cast<std::size_t>(batch));
  RunPieces received;  // one run of a team's round, on rank 0
  std::vector<char> packed;
  const auto merge = [&](const RunPieces& r) {
    for (std::size_t k = 0; k < L; ++k) {
      z[k] = r.layer[per * k];
      for (int q = 0; q < 3; ++q) stats[std::size_t(q)][k].add(r.layer[per * k + 1 + std::size_t(q)]);
      if (per == 5) unit_sum[k] += r.layer[per * k + 4];
    }
    add_counters(out.counters, r.counters);
    out.max_balance_residual = std::max(out.max_balance_residual, r.balance);
  };
  const int per_round = batch * team.ranks;
  for (int first = 0; first < options.runs; first += per_round) {
    const int round = std::min(per_round, options.runs - first);
    const int lo = std::min(round, team.rank * batch), n = std::min(round, lo + batch) - lo;
#pragma omp parallel for schedule(dynamic, 1) num_threads(options.threads)
    for (int b = 0; b < n; ++b) {
      CaRunOptions ro;
      ro.seed = options.seed0 + static_cast<std::uint64_t>(first + lo + b);
      ro.keep_floor = false;
      const CaResult r = run_ca(lattice, params, ro);
      const LayerProfile prof = ca_profile(lattice, r);
      RunPieces& piece = slot[std::size_t(b)];
      piece.counters = r.counters;
      piece.balance = std::abs(r.balance_residual());
      piece.layer.resize(per * L);
      const std::vector<double> unit = per == 5 ? lateral_unit_profile(lattice, r) : std::vector<double>{};
      for (std::size_t k = 0; k < L; ++k) {
        const LayerRow& row = prof.rows[k];
        piece.layer[per * k] = row.z_m;
        piece.layer[per * k + 1] = row.p_v_Pa;
        piece.layer[per * k + 2] = row.p_h_Pa;
        piece.layer[per * k + 3] = row.p_w_Pa;
        if (per == 5) piece.layer[per * k + 4] = unit[k];
      }
    }
    if (team.ranks == 1) {
      for (int b = 0; b < n; ++b) merge(slot[std::size_t(b)]);  // in run order: thread-count independent
    } else {
      packed.clear();
      for (int b = 0; b < n; ++b) slot[std::size_t(b)].pack(packed);
      const std::vector<char> all = team.gather(packed);
      if (merges) {
        const std::size_t bytes = RunPieces::packed_bytes(per * L);
        if (all.size() != bytes * std::size_t(round))
          throw std::runtime_error("run_ensemble: a rank sent " + std::to_string(all.size()) +
                                   " bytes for a round of " + std::to_string(round) + " runs");
        for (int b = 0; b < round; ++b) {
          received.unpack(all.data() + bytes * std::size_t(b), per * L);
          merge(received);
        }
      }
    }
    if (options.progress && merges) options.progress(first + round);
  }
  if (!merges) return out;
  for (const double s : unit_sum) out.lateral_unit_Pa.push_back(s / options.runs);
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
