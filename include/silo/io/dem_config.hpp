#pragma once
// The [dem] section of a config (DESIGN §8) -> dem::DemParams. Defaults that
// depend on the material: friction = tan(friction_angle), wall_friction =
// tan(wall_friction_angle). Errors name the key, the value and its origin
// (InputError, exit status 2).

#include "silo/common/error.hpp"
#include "silo/dem/params.hpp"
#include "silo/io/config.hpp"

namespace silo::io {

dem::DemParams read_dem_params(const Config& c);

}  // namespace silo::io
