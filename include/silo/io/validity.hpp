#pragma once
// Whether a finished run's numbers are a result (issue 16, DESIGN §8: exit
// status 3, "finished, but the result is not valid"). A command collects the
// reasons its result is not valid; an invalid result is still written, so
// that a user can look at the transient, but every file says so: the
// summary's "valid" and "invalid_reasons", a first-line '#' comment in each
// CSV, and a warning on stderr.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace silo::io {

inline constexpr int kExitInvalidResult = 3;

struct Validity {
  std::vector<std::string> reasons;

  bool valid() const { return reasons.empty(); }
  // Records `reason` unless `ok`.
  void require(bool ok, std::string reason) {
    if (!ok) reasons.push_back(std::move(reason));
  }
  // "valid" and "invalid_reasons", for the summary.
  void add_to(nlohmann::json& summary) const {
    summary["valid"] = valid();
    summary["invalid_reasons"] = reasons;
  }
  // The CSVs' first line: empty for a valid result.
  std::string csv_comment() const {
    if (valid()) return "";
    std::string s = "# INVALID RESULT (see the summary's invalid_reasons):";
    for (const auto& r : reasons) s += " " + r + ";";
    s.back() = '\n';
    return s;
  }
};

}  // namespace silo::io
