// The run result is what `silo compare` reads of a model (issue 17): its
// totals, packing and grain size must be the model's own numbers, the same
// that its summary reports, and the weight balance must hold in them.

#include <gtest/gtest.h>

#include <cmath>

#include "silo/ca/automaton.hpp"
#include "silo/deposit/depositor.hpp"
#include "silo/io/ca_result.hpp"
#include "silo/io/deposit_result.hpp"

using namespace silo;
using namespace silo::io;

namespace {

// A square silo of 40 grains' side, 60 grains high: a few thousand sites a layer.
Config small_silo(const char* height) {
  RawConfig r;
  r.file = "test.ini";
  r.set("silo.shape", "square");
  r.set("silo.side", "0.2");
  r.set("silo.height", height);
  r.set("material.grain_diameter", "0.005");
  r.set("material.density", "1500");
  r.set("material.friction_angle", "30");
  r.set("material.wall_friction_angle", "20");
  return build_config(r);
}

// The uniform fields agree with the summary the model's command writes.
void expect_matches_summary(const RunResult& run) {
  const auto& t = run.summary.at("totals");
  EXPECT_EQ(run.totals.weight_N, t.at("weight_N").get<double>());
  EXPECT_EQ(run.totals.floor_N, t.at("floor_N").get<double>());
  EXPECT_EQ(run.totals.wall_vertical_N, t.at("wall_vertical_N").get<double>());
  EXPECT_EQ(run.totals.wall_fraction, run.totals.wall_vertical_N / run.totals.weight_N);
  EXPECT_EQ(run.counts, run.summary.at("counts"));
  EXPECT_EQ(run.grain_diameter_m, 0.005);
  EXPECT_TRUE(run.profile.extra_columns.count("p_h_janssen_Pa"));
}

}  // namespace

TEST(RunResult, CaTotalsBalanceAndMatchItsSummary) {
  const CaInputs in = prepare_ca(small_silo("0.3"), false);
  const ca::CaResult r = ca::run_ca(in.lattice, in.setup.params, {});
  const RunResult run = ca_result(in, r, 1, {});
  expect_matches_summary(run);
  // Equilibrium is exact in the automaton: the balance to round-off.
  EXPECT_LT(std::abs(run.totals.balance_error), 1e-12);
  EXPECT_TRUE(std::isnan(run.totals.wall_normal_N));
  EXPECT_EQ(run.packing_fraction, run.summary.at("references").at("packing_fraction").get<double>());
  EXPECT_EQ(run.profile.rows.size(), r.layers.size());
  EXPECT_TRUE(run.validity.valid());
}

TEST(RunResult, AnEnsembleHasNoOneWeight) {
  Config c = small_silo("0.1");
  const CaInputs in = prepare_ca(c, true);
  ca::EnsembleOptions eo;
  eo.runs = 2;
  eo.threads = 1;
  const EnsembleSetup e = read_ensemble_setup(in.config);
  const RunResult run = ensemble_result(in, ca::run_ensemble(in.lattice, in.setup.params, eo), e, eo, {});
  EXPECT_TRUE(std::isnan(run.totals.weight_N));
  EXPECT_TRUE(std::isnan(run.totals.wall_fraction));
  EXPECT_EQ(run.totals.balance_error, run.summary.at("totals").at("max_balance_residual").get<double>());
  EXPECT_EQ(run.packing_fraction, run.summary.at("references").at("packing_fraction").get<double>());
}

TEST(RunResult, DepositionTotalsBalanceAndMatchItsSummary) {
  RawConfig raw = small_silo("0.05").raw;
  raw.set("deposit.grains", "8000");
  const Config c = build_config(raw);
  const DepositSetup setup = read_deposit_setup(c);
  deposit::Depositor dep(c.silo.section, setup.params, 1);
  for (std::int64_t i = 0; i < setup.params.grains && dep.stats().top_m < setup.params.fill_height_m; ++i)
    dep.drop_next();
  const deposit::ForceResult f = deposit::back_propagate(dep.packing(), c.silo.section, setup.forces);
  const RunResult run = deposit_result(c, setup, dep, f, 1, {});
  expect_matches_summary(run);
  // The back-propagation passes every load on exactly (docs/deposit.md).
  EXPECT_LT(std::abs(run.totals.balance_error), 1e-9);
  EXPECT_EQ(run.packing_fraction, run.summary.at("bulk").at("packing_fraction").get<double>());
  EXPECT_GT(run.packing_fraction, 0.3);
  EXPECT_LT(run.packing_fraction, 0.7405);
}
