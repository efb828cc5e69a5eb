#pragma once
// What the config harnesses share: a valid base config and the typed build
// every command's config takes.

#include <string>

#include "cli.hpp"
#include "fuzz_contract.hpp"
#include "silo/io/input_ranges.hpp"
#include "silo/io/references.hpp"

namespace silo::fuzz {

// A valid config's text read as --config reads it: what a harness varies.
inline io::RawConfig base_config(const std::string& ini) {
  io::RawConfig raw;
  cli::merge_config_text(raw, ini, "base.ini");
  return raw;
}

// RawConfig -> every typed struct a command builds before it runs: the
// config, its range warnings, the references and every section as silo check
// reads it, the ensemble's, and the flat-floor check of the CA.
inline void build_everything(const io::RawConfig& raw) {
  const io::Config c = io::build_config(raw);
  (void)io::range_warnings(c);
  (void)io::make_reference_setup(c, c.reference.packing_fraction, io::UnitWeightBasis::config);
  (void)cli::read_sections(c);
  (void)io::read_ensemble_setup(c);
  io::require_flat_floor(c, "fuzz");
}

}  // namespace silo::fuzz
