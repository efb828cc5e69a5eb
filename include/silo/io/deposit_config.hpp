#pragma once
// The [deposit] section: options of the sequential-deposition model,
// validated against the silo and material they run on.

#include "silo/deposit/forces.hpp"
#include "silo/deposit/params.hpp"
#include "silo/io/config.hpp"

namespace silo::io {

struct DepositSetup {
  deposit::DepositParams params;
  deposit::ForceParams forces;
};

// Throws InputError naming key, value and origin. Defaults: radii uniform in
// [0.45 d, 0.55 d] (d = material.grain_diameter; equal spheres would
// crystallise on the flat floor), rain fill, wall spheres, the friction rule
// (the CA's split with the no-lift condition, deposit/split.hpp; the
// frictionless split is exact but its tensile chains amplify loads, see
// docs/deposit.md), fill_height = silo.height; grains, when absent, is the count that fills
// fill_height at a solid fraction of 0.6 (refused above 5e7).
DepositSetup read_deposit_setup(const Config& c);

// deposit.radii, "r1 w1, r2 w2, ..." (radius in m, relative number weight;
// weight 1 if omitted): each class positive and finite. Throws InputError
// naming the key, the value and its origin.
std::vector<deposit::RadiusClass> parse_radii(const RawConfig& raw);

}  // namespace silo::io
