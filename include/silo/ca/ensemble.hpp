#pragma once
// Ensembles of stochastic CA runs (DESIGN §4): runs with seeds
// seed0 .. seed0 + N - 1, statistics per layer: Welford mean and variance,
// the maximum, and quantiles. Runs are computed in parallel in batches and
// merged in run order, so the output is bit-identical for any thread count.
//
// Quantiles follow Hyndman & Fan's (1996) type 7 (numpy's default 'linear',
// R's default): of N sorted values x[0] <= ... <= x[N-1], the q quantile is
// x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]) with h = (N - 1) q.
// Up to EnsembleOptions::exact_runs runs every run's value is kept and the
// quantiles are these exact order statistics; a larger ensemble moves its
// values into a QuantileSketch, whose quantiles lie within relative error
// sketch_relative_error of the exact ones.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "silo/ca/automaton.hpp"
#include "silo/common/layer_profile.hpp"

namespace silo::ca {

// Stored values cost runs x layers x 3 x 8 bytes: 673 MiB for the 6 m
// default silo's 5,878 layers at 5,000 runs (docs/ca.md).
inline constexpr int default_exact_runs = 5000;
inline constexpr double sketch_relative_error = 1e-3;

// The two order statistics type 7 interpolates between (0-based ranks) and
// the weight of the upper one; n > 0.
struct Type7Ranks {
  std::uint64_t lo, hi;
  double weight;
};
Type7Ranks type7_ranks(std::uint64_t n, double q);

// Type 7 quantile of a sorted, non-empty sample.
double type7_quantile(const std::vector<double>& sorted, double q);

// Mergeable log-bucket sketch of relative accuracy alpha (DDSketch, Masson,
// Rim & Lee 2019). |x| falls in bucket i = ceil(log_gamma |x|), gamma =
// (1 + alpha) / (1 - alpha); the bucket's representative 2 gamma^i /
// (gamma + 1) lies within relative error alpha of every value in
// (gamma^(i-1), gamma^i]. Negative values have their own buckets, zeros a
// count. quantile(q) takes the representatives of the buckets holding ranks
// floor h and floor h + 1 and interpolates them with type 7's weight, so
// |estimate - exact| <= alpha max(|x[floor h]|, |x[floor h + 1]|) (to
// rounding). Its state is bucket counts, which add: the sketch does not
// depend on the order of insertion, and sketches of parts merge into the
// sketch of the whole (issue 21: runs spread over MPI ranks). Memory: 8 bytes
// a bucket between the smallest and the largest |x| of each sign, about
// ln(max / min) / (2 alpha) buckets (30 for one layer whose runs scatter by
// +-3 %).
class QuantileSketch {
 public:
  explicit QuantileSketch(double alpha = sketch_relative_error);
  void add(double x);                       // finite x
  void merge(const QuantileSketch& other);  // same alpha
  std::uint64_t count() const { return count_; }
  double quantile(double q) const;  // 0 when empty

 private:
  // Counts of buckets offset, offset + 1, ...: dense, grown as needed.
  struct Store {
    std::int32_t offset = 0;
    std::vector<std::uint64_t> counts;
    void add(std::int32_t bucket, std::uint64_t n);
  };
  std::int32_t bucket(double magnitude) const;
  double representative(std::int32_t bucket) const;
  double value_at_rank(std::uint64_t rank) const;
  double gamma_, log_gamma_;
  Store positive_, negative_;  // negative_ by the bucket of |x|
  std::uint64_t zeros_ = 0, count_ = 0;
};

// Quantiles of one quantity in one layer across the runs: every value while
// there are at most exact_limit, then a QuantileSketch (the values moved into
// it and freed).
class RunQuantiles {
 public:
  RunQuantiles(std::int64_t exact_limit, std::int64_t expected_count);
  void add(double x);
  bool exact() const { return !sketching_; }
  double quantile(double q) const;  // 0 when empty

 private:
  std::int64_t exact_limit_;
  bool sketching_ = false;
  // Sorted in place by the first quantile(): their order matters to nothing else.
  mutable std::vector<double> values_;
  mutable bool sorted_ = true;
  QuantileSketch sketch_;
};

// Statistics of one quantity in one layer.
class RunningStats {
 public:
  // expected_count reserves the stored values (min(expected, exact_limit)).
  explicit RunningStats(std::vector<double> quantiles, std::int64_t exact_limit = default_exact_runs,
                        std::int64_t expected_count = 0);
  void add(double x);
  double mean() const { return mean_; }
  double stddev() const;  // sample standard deviation (N - 1); 0 for one run
  double max() const { return max_; }
  double quantile(std::size_t k) const { return values_.quantile(q_[k]); }
  std::int64_t count() const { return n_; }

 private:
  std::int64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, max_ = 0.0;
  std::vector<double> q_;
  RunQuantiles values_;
};

// Per-layer pressures of one run: p_v = vertical load / A, p_h = wall normal
// force / (U h), p_w = wall vertical force / (U h), the wall pressures
// averaged over the three layers of one ABC stacking period (single-layer
// values, which oscillate with the phase, in p_h_layer_Pa and p_w_layer_Pa).
LayerProfile ca_profile(const Lattice& lattice, const CaResult& result);
// Per row, the in-layer push on the walls per unit lambda as a pressure,
// averaged over the stacking period as p_h is: p_h(lambda) - p_h(0).
std::vector<double> lateral_unit_profile(const Lattice& lattice, const CaResult& result);

// Several processes sharing one ensemble (MPI ranks: src/cli/mpi_team.cpp;
// the automaton itself knows nothing of MPI). The runs go in rounds of
// `ranks` batches; rank r computes the r-th batch of each round (seeds
// consecutive within it) on its threads, and `gather` brings every rank's
// packed runs to rank 0, concatenated in rank order, which is run order.
// Rank 0 alone merges them, one run at a time in run order as a single
// process does, so its statistics are a serial run's to the bit; the other
// ranks return an empty result. The packed runs are raw bytes: every rank
// must run the same build on the same kind of machine.
struct EnsembleTeam {
  int rank = 0, ranks = 1;
  std::function<std::vector<char>(const std::vector<char>& mine)> gather;  // all ranks' bytes on rank 0
};

struct EnsembleOptions {
  int runs = 100;
  std::uint64_t seed0 = 0;
  int threads = 1;
  std::vector<double> quantiles{0.05, 0.5, 0.95};
  int exact_runs = default_exact_runs;  // more runs: quantiles from a QuantileSketch
  // Called after each merged batch with the number of runs done (on rank 0).
  std::function<void(int done)> progress;
  EnsembleTeam team;  // one process by default
  // Also the mean push of the in-layer contacts per unit lambda
  // (EnsembleResult::lateral_unit_Pa): p_h is affine in lambda.
  bool lateral_unit = false;
};

// How run_ensemble computes the quantiles of these options, for the summary.
std::string quantile_method(const EnsembleOptions& options);

struct EnsembleResult {
  // rows: z and the mean p_v, p_h, p_w; extra columns p_X_mean_Pa, p_X_std_Pa,
  // p_X_qNN_Pa, p_X_max_Pa for X in v, h, w. Empty on a team's ranks but 0.
  LayerProfile profile;
  CaCounters counters;                // summed over the runs
  double max_balance_residual = 0.0;  // largest |balance residual| of any run
  // With EnsembleOptions::lateral_unit, per row: the mean of
  // lateral_unit_profile over the runs (Pa per unit lambda), else empty.
  std::vector<double> lateral_unit_Pa;
};

EnsembleResult run_ensemble(const Lattice& lattice, const CaParams& params, const EnsembleOptions& options);

}  // namespace silo::ca
