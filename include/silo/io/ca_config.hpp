#pragma once
// The [ca] and [ensemble] sections: the automaton's options, validated
// against the silo and material they run on.

#include <vector>

#include "silo/ca/automaton.hpp"
#include "silo/ca/ensemble.hpp"
#include "silo/ca/lattice.hpp"
#include "silo/io/config.hpp"

namespace silo::io {

struct CaSetup {
  ca::LatticeOptions lattice;
  ca::CaParams params;
  int supports = 3;
};

struct EnsembleSetup {
  int runs = 100;
  std::vector<double> quantiles{0.05, 0.5, 0.95};
  int exact_runs = ca::default_exact_runs;
};

// Throws InputError naming the key for a bad value or a combination the
// model cannot honour (e.g. rule = qmodel with wall = smooth). default_rule
// applies without ca.rule: an ensemble of a deterministic rule would repeat
// one run.
CaSetup read_ca_setup(const Config& c, const char* default_rule = "normal");
EnsembleSetup read_ensemble_setup(const Config& c);

// Solid fraction of the lattice as clipped to the section: grains of the
// three phases per layer volume A h (0.7405 for an unbounded FCC lattice).
double lattice_packing(const ca::Lattice& lattice);

// The solid fraction whose weight the automaton carries: the lattice's own,
// or ca.packing_fraction (a calibration's: the DEM's bulk packing), in
// which case every grain's weight is scaled by it / the lattice's. The
// automaton is linear in its loads (every split rule is homogeneous of
// degree one in F), so this scales every pressure and keeps every
// equilibrium exact. Throws InputError for a value outside (0, 0.7405].
double carried_packing(const Config& c, const ca::Lattice& lattice, ca::CaParams& params);

}  // namespace silo::io
