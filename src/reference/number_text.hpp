#pragma once
// Number formatting for the reference module's InputError messages (private
// header): ten significant digits.

#include <string>

#include "silo/common/number_text.hpp"

namespace silo::reference::detail {

inline std::string fmt(double v) { return number_text(v, 10); }

}  // namespace silo::reference::detail
