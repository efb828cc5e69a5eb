#pragma once
// The silo's surfaces as triangles, for the programs that take a silo as a
// mesh (silo export liggghts writes them as STL). Every triangle's vertices
// run counter-clockwise seen from the bulk solid, so its normal
// (b - a) x (c - a) points into the silo.

#include <vector>

#include "silo/common/vec.hpp"
#include "silo/geometry/silo_geometry.hpp"

namespace silo::geometry {

struct Triangle {
  Vec3 a, b, c;
  Vec3 normal() const;  // unit, into the silo
  double area_m2() const;
};

struct SiloSurfaces {
  std::vector<Triangle> walls;   // the prismatic part's sides, z = 0 .. height
  std::vector<Triangle> hopper;  // the hopper's sides, z = -hopper_height .. 0 (none for a flat floor)
  std::vector<Triangle> floor;   // the flat floor, or the hopper's bottom plate, less the outlet
  std::vector<Triangle> outlet;  // the outlet's plug at the floor's level (none without an outlet)
};

// A circular outlet is cut as a polygon of outlet_segments sides with the
// circle's area (as silo.circle_mode = area makes a circular section).
SiloSurfaces silo_surfaces(const SiloGeometry& g, int outlet_segments = 48);

// The plane polygon `outline` (counter-clockwise) less `hole` (none if
// empty) at height z, as triangles facing up (constrained Delaunay).
std::vector<Triangle> plane_polygon(const std::vector<Vec2>& outline, const std::vector<Vec2>& hole,
                                    double z);

// The outlet's outline at the floor's level as a counter-clockwise polygon
// (empty without an outlet): the hole silo_surfaces cuts.
std::vector<Vec2> outlet_outline(const Outlet& o, int segments = 48);

}  // namespace silo::geometry
