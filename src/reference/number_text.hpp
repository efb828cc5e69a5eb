#pragma once
// Number formatting for the reference module's InputError messages (private
// header): ten significant digits.

#include <sstream>
#include <string>

namespace silo::reference::detail {

inline std::string fmt(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace silo::reference::detail
