#pragma once
// A number for an error message, to a given count of significant digits
// (each module's private header says how many it uses, and why).

#include <sstream>
#include <string>

namespace silo {

inline std::string number_text(double v, int significant_digits) {
  std::ostringstream os;
  os.precision(significant_digits);
  os << v;
  return os.str();
}

}  // namespace silo
