#include "silo/io/run_result.hpp"

#include <vector>

#include "silo/io/references.hpp"

namespace silo::io {

reference::JanssenFit fit_p_h(const LayerProfile& profile, double mu_w, double hydraulic_radius_m,
                              const ReferenceSetup* hopper_of) {
  std::vector<double> z, ph;
  for (const auto& row : profile.rows) {
    if (hopper_of && is_hopper_row(*hopper_of, row.z_m)) continue;
    z.push_back(row.z_m);
    ph.push_back(row.p_h_Pa);
  }
  return reference::fit_janssen(z, ph, mu_w, hydraulic_radius_m);
}

}  // namespace silo::io
