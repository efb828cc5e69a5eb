#pragma once
// The angle of repose of a heap's free surface (DESIGN §6, issue 5).
//
// Surface height vs distance rho from the vertical axis through the apex
// (the fill point): rings of width d around the axis, each cut into sectors
// of about 2 d of arc; a sector's surface is the highest grain top (z + r) in
// it, or 0 (bare floor) if it holds none; a ring's surface is the mean over
// its sectors. Fitted by least squares, h(rho) = h_0 - tan(alpha) rho, over
// the rings from rho = 1.5 d (the rounded cap at the apex is not the slope)
// to the toe: the outermost ring at least half occupied, and at most 2 d
// before the nearest wall (grains lean on the wall there).
// alpha = atan(-slope) in degrees; fewer than 3 rings give ok = false.

#include "silo/common/vec.hpp"
#include "silo/dem/particles.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::dem {

struct ReposeFit {
  bool ok = false;
  double angle_deg = 0.0;
  double slope = 0.0;               // dh/drho
  double apex_m = 0.0;              // h_0, the fitted height at the axis
  double r2 = 0.0;                  // of the fit
  int rings = 0;                    // in the fit
  double from_m = 0.0, to_m = 0.0;  // rho range of the fit (ring centres)
};

ReposeFit measure_repose(const Particles& p, const geometry::SiloSection& section, const Vec2& axis,
                         double d_m);

}  // namespace silo::dem
