#pragma once
// Walls of the DEM silo, built from a SiloSection (DESIGN §6): one vertical
// rectangular facet per section edge, from the floor z = 0 to the wall top
// z = H, and the flat floor z = 0 (closed outlet). A sphere touches a facet at
// the facet's nearest point to its centre, which may lie on the face, on an
// edge or on a corner. Every wall point is counted once:
//  * face: the projection falls inside the facet -> normal = the edge's inward normal;
//  * vertical edge at a vertex: counted only where the section is reflex
//    (non-convex), by the facet starting there; at a convex vertex the
//    neighbouring face is always nearer, so the clamped point is shadowed;
//  * bottom edge (z = 0): shadowed by the floor, never counted;
//  * top edge and top corners (z = H, the rim): counted (a grain above the rim).
// The floor is the plane z = z_floor under the whole section: grains cannot
// leave the section sideways, so no containment test is needed. A floor outlet
// (silo.outlet_shape) is closed until discharge opens it; then the floor is
// the plane less the opening, and a grain whose centre lies over the opening
// touches the floor at the nearest point of the opening's rim (circle or
// rectangle edge at z_floor), from above, beside or below. A grain under the
// plate outside the opening does not touch it (it has fallen through and
// left).
//
// A hopper (SiloGeometry::has_hopper) adds one inclined planar facet per
// section edge below the transition z = 0: the edge at z = 0 joined to the
// same edge of the section scaled about the outlet centre to the outlet size
// at z = -hopper_height, where the floor (the closed outlet) then lies. Its
// face always counts; its inclined side edges count where the section is
// reflex (owned by the facet starting there); its top edge (the transition,
// a convex fold seen from inside) and bottom edge (on the floor) never do.

#include <cstddef>
#include <vector>

#include "silo/common/vec.hpp"
#include "silo/geometry/silo_geometry.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::dem {

struct SideFacet {
  Vec2 a;               // start vertex (CCW), m
  Vec2 tangent;         // unit a -> b
  Vec2 outward_normal;  // unit, out of the section
  double length_m = 0.0;
  bool reflex_start = false;  // the section is non-convex at `a`: this facet owns that vertical edge
};

// An inclined hopper facet: the planar quad bottom[0] -> bottom[1] (at
// z_floor) -> top[1] -> top[0] (at z = 0).
struct HopperFacet {
  Vec3 bottom[2], top[2];
  Vec3 inward_normal;  // unit, into the silo (has a positive z part)
  bool reflex_start = false;
};

// A moving plane (the element tests' box, element/): grains live on the side
// n . x > offset_m and touch it at their foot point. It is infinite, so six
// of them close a box without edges or corners to count. It translates along
// its normal at speed_m_s (positive: into the grains), set between steps by
// whoever drives it (a servo or a strain rate); the engine moves it with the
// grains' drift and rebuilds the wall lists when it has moved skin/2.
struct PlaneWall {
  Vec3 inward_normal{0, 0, 1};  // unit
  double offset_m = 0.0;        // n . x of the plane's points
  double speed_m_s = 0.0;       // along inward_normal
};

struct WallPoint3 {
  bool counted = false;  // false where the point is shadowed (see above)
  Vec3 point{0, 0, 0};   // nearest point of the facet, m
  double distance_m = 0.0;
};

struct Walls {
  std::vector<SideFacet> sides;     // facet index f < sides.size()
  std::vector<HopperFacet> hopper;  // then the hopper facets (empty: flat floor)
  double height_m = 0.0;            // top of the vertical facets
  double floor_z_m = 0.0;           // the floor: 0, or -hopper height
  bool floor = true;                // the last facet index is the floor
  geometry::Outlet outlet;          // opening in the floor (shape none: none)
  bool outlet_open = false;         // closed: the floor is whole
  std::vector<PlaneWall> planes;    // facet indices after the floor (empty in a silo)

  std::size_t facet_count() const { return first_plane() + planes.size(); }
  bool is_floor(std::size_t f) const { return floor && f == sides.size() + hopper.size(); }
  bool is_hopper(std::size_t f) const { return f >= sides.size() && f < sides.size() + hopper.size(); }
  std::size_t first_plane() const { return sides.size() + hopper.size() + (floor ? 1u : 0u); }
  bool is_plane(std::size_t f) const { return f >= first_plane(); }
  // Velocity of facet f's points, m/s: zero but for a moving plane.
  Vec3 velocity(std::size_t f) const {
    if (!is_plane(f)) return Vec3::Zero();
    const PlaneWall& w = planes[f - first_plane()];
    return w.speed_m_s * w.inward_normal;
  }
  // Outward unit normal of facet f (into the wall), for the pressure accounting.
  Vec3 outward_normal(std::size_t f) const;
  // Nearest point of facet f to the centre c, with the counting rule applied.
  WallPoint3 nearest(std::size_t f, const Vec3& c) const;
  // Plain distance from c to facet f (no counting rule): the neighbour-list test.
  double distance(std::size_t f, const Vec3& c) const;
};

// Vertical facets along every edge of `section` (height `height_m`) plus the floor.
Walls make_walls(const geometry::SiloSection& section, double height_m);
// The same with the hopper of `silo` (if it has one) and its floor.
Walls make_walls(const geometry::SiloGeometry& silo);

// Nearest point of a hopper facet to c; `on_face` is true if it lies inside
// the quad, `on_start_edge` if it lies on the inclined edge bottom[0]-top[0].
Vec3 nearest_on_hopper(const HopperFacet& f, const Vec3& c, bool& on_face, bool& on_start_edge);

// Nearest point of a vertical facet (no counting rule): the plan point clamped
// to the edge, z clamped to [0, height]. `t_m` returns the clamped-free
// position along the edge (m from `a`).
Vec3 nearest_on_side(const SideFacet& f, double height_m, const Vec3& c, double& t_m);

}  // namespace silo::dem
