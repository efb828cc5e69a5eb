#pragma once
// `silo ca`'s and `silo ensemble`'s run results (ca_summary.json,
// ensemble_summary.json) from the automaton's own results.

#include <cstdint>
#include <ostream>

#include "silo/ca/automaton.hpp"
#include "silo/ca/ensemble.hpp"
#include "silo/ca/lattice.hpp"
#include "silo/io/ca_config.hpp"
#include "silo/io/references.hpp"
#include "silo/io/run_result.hpp"

namespace silo::io {

// What an automaton run reads, validated and built before it runs.
struct CaInputs {
  Config config;
  CaSetup setup;
  ca::Lattice lattice;
  double packing = 0.0;  // the solid fraction the automaton carries (carried_packing)
  ReferenceSetup ref;    // at that packing
  double setup_s = 0.0;  // validation and lattice, s
};

// Validates the config, its [ca] and, for an ensemble, its [ensemble]
// (which needs a stochastic rule) before the lattice is built, so bad input
// fails fast. Throws InputError.
CaInputs prepare_ca(Config c, bool ensemble);

// The profile with its references (EN 1991-4's h_c at the bottom layer's
// depth), the Janssen fit of p_h, the totals and the summary.
RunResult ca_result(const CaInputs& in, const ca::CaResult& r, std::uint64_t seed, const RunTimes& t);
RunResult ensemble_result(const CaInputs& in, const ca::EnsembleResult& r, const EnsembleSetup& e,
                          const ca::EnsembleOptions& eo, const RunTimes& t);

// ca_floor.csv: x_m,y_m,F_x_N,F_y_N,F_z_N, one row per floor site (F_z
// downward positive), 9 significant digits.
void write_ca_floor_csv(std::ostream& out, const ca::CaResult& r);

}  // namespace silo::io
