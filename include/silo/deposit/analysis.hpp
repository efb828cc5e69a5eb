#pragma once
// Measurements on a deposited packing and its forces (DESIGN §4 per-layer
// output, §5). Definitions:
//  * bulk packing fraction and coordination: grains whose centre lies in the
//    interior region: plan columns of side `margin` wholly inside the section
//    scaled about its inscribed centre to keep `margin` from the walls, each
//    from `margin` above the floor to `margin` below its own highest grain
//    top (so heaps are measured under their slope); phi = sum V_i / V_region
//    (centre counting: unbiased for a homogeneous packing), coordination =
//    supports + grains carried, averaged.
//  * surface: the equivalent level surface z_s = sum V_i / (A phi_bulk).
//  * bands of one mean diameter b downward from z_s (band 0 also takes all
//    above z_s); z_m = depth of the band centre below z_s.
//    p_v = (weight of the grains with centre above the band centre - wall
//          vertical loads above it) / A: the vertical force crossing the
//          horizontal plane through the band centre, per area;
//    p_h = sum of wall normal loads in the band / (U b), p_w likewise with
//          the vertical (frictional) wall loads;
//    packing_fraction = exact sphere-slab volume of the grains in the band /
//          (A b); coordination = mean over grains with centre in the band;
//    infeasible_fraction = share of those grains whose load lies outside
//          the admissible cone of the force rule (forces.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "silo/common/layer_profile.hpp"
#include "silo/deposit/forces.hpp"
#include "silo/deposit/packing.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::deposit {

struct BulkStats {
  double packing_fraction = 0.0;
  double coordination = 0.0;
  std::int64_t grains = 0;  // grains in the region
  double margin_m = 0.0;
};

BulkStats bulk_stats(const Packing& pk, const ForceResult& f, const geometry::SiloSection& section,
                     double margin_m);

double grain_volume_m3(const Packing& pk);
double equivalent_surface_m(const Packing& pk, const geometry::SiloSection& section, double packing_fraction);

// Layer profile with extra columns packing_fraction, coordination, infeasible_fraction.
LayerProfile band_profile(const Packing& pk, const ForceResult& f, const geometry::SiloSection& section,
                          double band_m, double surface_m, double density_kg_m3, double gravity_m_s2);

// Histogram of |f| / <|f|> over all contacts with a nonzero force, bins of
// `width`; CSV columns f_over_mean_lo,f_over_mean_hi,count,pdf.
std::string force_histogram_csv(const ForceResult& f, double width);

// x_m,y_m,F_z_N per floor contact.
std::string floor_csv(const ForceResult& f);

}  // namespace silo::deposit
