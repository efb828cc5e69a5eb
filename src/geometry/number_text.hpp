#pragma once
// Number formatting for the geometry module's InputError messages (private
// header). Nine significant digits: enough to tell two nearly equal values
// apart in a "must be smaller than" message, short enough to read.

#include <string>

#include "silo/common/number_text.hpp"
#include "silo/common/vec.hpp"

namespace silo::geometry::detail {

inline std::string num(double x) { return number_text(x, 9); }

inline std::string point_text(const Vec2& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ")"; }

}  // namespace silo::geometry::detail
