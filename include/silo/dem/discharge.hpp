#pragma once
// Mass flow rate of a discharge and its classical reference (DESIGN §6).
//
// Rate: the least-squares slope of the discharged mass against time over the
// log's samples between 20 % and 80 % of the mass discharged at the end:
// after the start-up of the flow, before the silo runs empty. (A silo's
// discharge rate does not depend on the fill height, the Janssen effect; so
// the middle of the log is a straight line.)
// Beverloo, Leniger & van de Velde, Chem. Eng. Sci. 15 (1961) 260, for a
// circular outlet of diameter D:  W = C rho_b sqrt(g) (D - k d)^(5/2),
// C = 0.58, k = 1.5 (their fit; DEM and experiments on glass beads give
// C = 0.5-0.65, k = 1.3-2.9), rho_b the bulk density of the fill.

#include <vector>

namespace silo::dem {

struct FlowRate {
  bool ok = false;  // at least 3 samples in the window
  double kg_s = 0.0;
  double r2 = 0.0;
  double from_s = 0.0, to_s = 0.0;  // the window
  int points = 0;
};

FlowRate steady_flow_rate(const std::vector<double>& t_s, const std::vector<double>& kg);

// 0 for D <= k d (the outlet jams).
double beverloo_kg_s(double bulk_density_kg_m3, double outlet_m, double d_m);

}  // namespace silo::dem
