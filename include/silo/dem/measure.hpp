#pragma once
// Measurements of a settled DEM fill per horizontal band (DESIGN §6).
//
// Surface: the equivalent level surface H_fill = V_solid / (A phi_bulk), with
// phi_bulk the solid fraction of the slab 0.2 .. 0.8 z_top (z_top = highest
// grain top), away from the floor's layering and the loose top. Bands of
// height h run from the surface down; the last one ends on the floor (it takes
// the remainder, so it is between h and 2h high), grains above the surface
// belong to band 0. Depth z is measured
// down from the surface to the band centre.
// Per band, summed over the samples of the averaging window and divided by
// their number:
//  * p_h = sum over side-wall contacts (by contact height) of the force on the
//    wall along the facet's outward normal / (U h_k);
//  * p_w = sum of the vertical force the grains put on the walls (downward
//    positive) / (U h_k);
//  * sigma = (1/(A h_k)) sum over grains (by centre) of
//    [-sum_c f_c (x_c - x_p)^T + m v v^T]  (compressive positive; Love-Weber
//    with the kinetic part; v is not corrected for a mean flow: the bed is at
//    rest) -> p_v = sigma_zz, sigma_h = (sigma_xx + sigma_yy)/2, K = sigma_h/sigma_v;
//  * packing = volume of the grains with centre in the band / (A h_k).
// Totals: floor load and wall vertical load (N), against the weight.
// Stress distribution factor (Balevicius et al., the pyramidal container;
// rectangular sections only): per band and for sigma_11, sigma_22, sigma_33,
//   D_wx = (mean stress of the grains next to the two walls normal to x) /
//          (mean stress of all the band's grains),
// D_wy likewise, the mean stress of a set of grains being
// sum (s_p + m v v^T) / sum V_p over them (their own volume: the packing
// cancels in the ratio); "next to" = centre within one grain diameter of
// the wall.
//
// With a hopper (below z = 0) the bands continue down to its floor, each with
// the volume and wall area of the frustum it cuts; in those bands p_h is the
// pressure normal to the hopper wall (EN 1991-4's p_n) and p_w the frictional
// traction down the slope (p_t), and V_solid / phi_bulk first fills the
// hopper's volume.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "silo/common/layer_profile.hpp"
#include "silo/dem/engine.hpp"

namespace silo::dem {

// The silo as the bands see it: the prismatic part over the section, and the
// hopper below z = 0 (its section scaled linearly from 1 at z = 0 to
// bottom_scale at z = -hopper_height).
struct BandGeometry {
  double area_m2 = 0.0, perimeter_m = 0.0;
  // An axis-aligned rectangular section (four side facets with normals +-x,
  // +-y): its extent, for the stress distribution factor.
  bool rectangle = false;
  Vec2 rect_lo{0, 0}, rect_hi{0, 0};
  double hopper_height_m = 0.0;
  double bottom_scale = 1.0;
  double hopper_slant_perimeter_m = 0.0;  // sum over hopper facets of top length / sin(slope)
  double scale_at(double z_m) const;      // section scale at height z
  double volume_below(double z_m) const;  // silo volume between the floor and z, m^3
  double wall_area_between(double z0_m, double z1_m) const;  // side + hopper wall area, m^2
};
// From the section area and the walls (their sides and hopper facets).
BandGeometry band_geometry(double area_m2, const Walls& walls);

struct BandLayout {
  double surface_z_m = 0.0;  // H_fill (z of the equivalent level surface)
  double floor_z_m = 0.0;    // the floor: 0, or -hopper height
  double band_m = 0.0;       // nominal band height h
  int bands = 0;
  double packing_bulk = 0.0;                    // phi_bulk of the surface estimate
  std::vector<double> volume_m3, wall_area_m2;  // per band
  // Rectangular sections: a grain centre with x below zone_lo.x() or above
  // zone_hi.x() is next to an x-wall (likewise y); wall_zones = false else.
  bool wall_zones = false;
  Vec2 zone_lo{0, 0}, zone_hi{0, 0};

  double height_of(int k) const;  // h_k, m
  double depth_of(int k) const;   // depth of band k's centre below the surface, m
  int band_of(double z_m) const;  // band of a height (clamped)
};

// The highest grain top (at least floor_z_m) and the grains' solid volume.
struct BedVolume {
  double top_z_m = 0.0, solid_m3 = 0.0;
};
BedVolume bed_volume(const Particles& p, double floor_z_m);

// The level at which the silo's volume below holds solid_m3 / packing (the
// equivalent level surface), at most top_z_m; top_z_m itself for a packing
// under 0.05 (a bed of a few grains has no bulk to spread).
double equivalent_surface_m(const BandGeometry& g, double top_z_m, double solid_m3, double packing);

// Surface and bands from the current grains (see the header comment); the
// wall zones one largest grain diameter wide.
BandLayout make_bands(const Particles& p, const BandGeometry& g, double band_m);

struct BandSums {
  std::vector<double> wall_normal_N, wall_vertical_N, solid_m3, s_xx, s_yy, s_zz;
  // Per band: the moments (xx, yy, zz) and grain volumes of the grains next
  // to the x-walls and to the y-walls (BandLayout::wall_zones).
  std::vector<std::array<double, 3>> s_wx, s_wy;
  std::vector<double> v_wx, v_wy;
  double floor_N = 0.0;  // vertical force on the floor
  double wall_vertical_N_total = 0.0;
  double wall_normal_N_total = 0.0;
  double weight_N = 0.0;  // sum of m |g| over the grains
  int samples = 0;
};

// Every field of the sums, in one order: what a checkpoint saves and loads.
template <class S, class F>
void band_sums_fields(S& s, F&& f) {
  f(s.wall_normal_N), f(s.wall_vertical_N), f(s.solid_m3), f(s.s_xx), f(s.s_yy), f(s.s_zz);
  f(s.s_wx), f(s.s_wy), f(s.v_wx), f(s.v_wy);
  f(s.floor_N), f(s.wall_vertical_N_total), f(s.wall_normal_N_total), f(s.weight_N), f(s.samples);
}

// What a sample reads of a bed: its grains, each grain's contact moment
// -sum_c f_c (x_c - x_p)^T (xx, yy, zz, xy, xz, yz; the engine's
// GrainRecord::moment) and its wall contacts, by grain (offsets into the
// facet, force-on-the-grain and contact-point arrays). The engine gives its
// own (bed_sample); `silo import liggghts` builds one from LIGGGHTS' dumps,
// so both are measured by the same code.
struct BedSample {
  const Particles& grains;
  std::span<const std::array<double, 6>> moment;
  std::span<const std::uint32_t> wall_offset, wall_facet;
  std::span<const Vec3> wall_force, wall_point;
  const Walls& walls;
  double gravity_m_s2 = 9.81;
};
// The engine's bed; its last step must have been a recording step.
BedSample bed_sample(const Engine& engine);

// Adds one sample.
void add_sample(BandSums& sums, const BedSample& bed, const BandLayout& layout);
inline void add_sample(BandSums& sums, const Engine& engine, const BandLayout& layout) {
  add_sample(sums, bed_sample(engine), layout);
}

// Averages of the samples as a profile: the standard columns plus
// sigma_h_Pa, K_stress (sigma_h/sigma_v), K_wall (p_h/p_v), packing, grains,
// and for a rectangular section D_wx_11 .. D_wy_33.
LayerProfile band_profile(const BandSums& sums, const BandLayout& layout);

}  // namespace silo::dem
