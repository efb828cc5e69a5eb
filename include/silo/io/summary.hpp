#pragma once
// Pieces every `<command>_summary.json` shares: the inputs echoed as given
// (with their origins), the derived geometry, the material, the references
// and the JSON form of a Janssen fit.

#include <nlohmann/json.hpp>

#include "silo/io/config.hpp"
#include "silo/io/references.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::io {

nlohmann::json inputs_json(const RawConfig& raw);
nlohmann::json geometry_json(const Config& c);
nlohmann::json material_json(const Config& c);

// The part every <command>_summary.json opens with: the command, the inputs
// as given, the derived geometry, the material and the references.
nlohmann::json summary_header(const char* command, const Config& c, const ReferenceSetup& ref);

// A fit's numbers only when it is determined (janssen_fit.hpp); otherwise
// its status and why, and for a profile that has not saturated the lower
// bound of z0. R^2 and the depth range describe the attempt either way.
nlohmann::json fit_json(const reference::JanssenFit& f);

// Peak resident memory of this process so far (VmHWM), MiB; 0 where /proc is absent.
double peak_rss_MiB();

}  // namespace silo::io
