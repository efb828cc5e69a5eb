#pragma once
// Plausible ranges of the inputs (docs/inputs.md). A value outside its range
// is legal, so the run goes ahead, but it is more often a slip of units (a
// diameter in mm, an angle in radians) than a real silo: the user is warned.
// Values no model can use are refused by build_config, not listed here.

#include <string>
#include <vector>

#include "silo/io/config.hpp"

namespace silo::io {

struct InputRange {
  const char* key;       // the key the warning names
  const char* quantity;  // what is compared, where it is not the key's value itself ("" otherwise)
  double low, high;      // the plausible interval, in `unit`
  const char* unit;
  const char* why;
  // The compared value, NaN where the row does not apply (a key of another
  // shape, an optional key not given); `key` is the row's own.
  double (*value)(const Config&, const char* key);
};

// The one table of plausible ranges.
const std::vector<InputRange>& input_ranges();

// One message per value outside its range: "key = value (origin): ...".
std::vector<std::string> range_warnings(const Config& c);

}  // namespace silo::io
