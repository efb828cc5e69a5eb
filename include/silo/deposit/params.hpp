#pragma once
// Parameters of the sequential-deposition model (DESIGN §5, issue 4): plain
// aggregates with defaults, units in the field names. The [deposit] config
// reader (io/deposit_config.cpp) fills them and names keys in its messages;
// validate() here guards programmatic use.

#include <cstdint>
#include <limits>
#include <vector>

#include "silo/common/radii.hpp"
#include "silo/common/vec.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::deposit {

enum class Fill { rain, point };           // uniform over the section | point inlet
enum class WallModel { spheres, planes };  // fixed wall spheres | the exact wall planes

using silo::RadiusClass;

// The radii (common/radii.hpp: uniform in [r_min_m, r_max_m], or the listed
// `radii`) are the distribution's members.
struct DepositParams : RadiusDistribution {
  std::int64_t grains = 0;  // grains dropped (attempts); the run may stop earlier at fill_height_m
  Fill fill = Fill::rain;
  Vec2 fill_point{0.0, 0.0};  // point inlet, m (fill = point)
  WallModel wall = WallModel::spheres;
  bool friction = false;  // back-propagation with the seed's friction rule
  double fill_height_m = std::numeric_limits<double>::infinity();  // stop when the packing top reaches it
  int max_roll_steps = 200;  // bound on fall/roll stages per grain; beyond it the grain fails
};

// Throws InputError naming the field: grains > 0, 0 < r_min <= r_max,
// positive weights, the point inlet at least r_max inside the section.
void validate(const DepositParams& p, const geometry::SiloSection& section);

}  // namespace silo::deposit
