#pragma once
// The FCC lattice of the automaton, clipped to a SiloSection (DESIGN §4).
//
// Every layer is a triangular lattice of spacing d, a1 = (d, 0),
// a2 = (d/2, d sqrt(3)/2). Layers are stacked ABC: layer k is shifted by
// (k mod 3) c with c = (a1 + a2)/3, |c| = d/sqrt(3), and lies h = d sqrt(2/3)
// below layer k-1. A grain at (i, j) of phase p rests on the three grains of
// phase p+1 at (i, j), (i-1, j), (i, j-1) (each shifted by (1, 1) from phase 2
// to phase 0, where the offsets wrap round a lattice vector): contacts at
// alpha = acos(sqrt(2/3)) = 35.26 deg from the vertical, azimuths 120 deg apart.
//
// A site is a material site if its grain lies wholly inside the section
// (centre inside and at least d/2 from every edge). Only the three phases'
// site tables are stored, never a whole silo: O(sites per layer).
//
// Storage per phase: rows j, each the contiguous index range [lo_j, lo_j+len_j)
// of the row's material sites (non-material holes of non-convex sections are
// flagged). Interior sites whose three supports are material sites lie in
// "runs" with constant support offsets (the fast path); every other site is a
// "boundary" site with an explicit contact list (wall grains, smooth wall,
// periodic wrap).

#include <array>
#include <cstdint>
#include <vector>

#include "silo/ca/split_rules.hpp"
#include "silo/common/vec.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::ca {

enum class WallMode { grains, smooth };

struct LatticeOptions {
  double grain_diameter_m = 0.0;
  WallMode wall = WallMode::grains;
  double mu = 0.0;        // grain-grain friction coefficient tan(phi)
  double mu_w = 0.0;      // grain-wall friction coefficient tan(phi_w)
  bool periodic = false;  // rectangles only: a laterally periodic torus (no walls)
  // 3: the FCC tripod. 6: the ring of six base grains around the hollow under
  // the grain (the three touching ones and the three across the hollow, at
  // 54.7 deg from the vertical): the seed's non-unique case.
  int supports = 3;
  // Measure each phase's in-layer wall push (Phase::wall_push_total), which
  // ca.lateral_ratio needs; off, the lattice is as before.
  bool in_layer_contacts = false;
};

// A run of consecutive fast-path cells: cell c in [begin, end) rests on cells
// c - begin + sup0 and that minus one (same row of the next phase) and
// c - begin + sup2 (the row below in the next phase).
struct Run {
  std::int32_t begin, end, sup0, sup2;
};

// A contact target: a material cell of the next phase (>= 0) or a wall
// (kWall) whose outward unit normal is `wall_normal` (for the p_h accounting).
inline constexpr std::int32_t kWall = -1;

struct BoundarySite {
  std::int32_t cell = 0;
  ContactSet contacts;
  std::array<std::int32_t, max_contacts> target{};
  std::array<Vec2, max_contacts> wall_normal;
};

// An interior site of the six-support stencil: six material supports.
struct SixSite {
  std::int32_t cell = 0;
  std::array<std::int32_t, 6> target{};
};

// The far corners of a site's ring of six base grains around its hollow
// (the six-support stencil's other three supports, DESIGN §4) that are
// material sites of the next phase: a site's last resort where no split over
// its own contacts keeps every friction limit. stencil[r] indexes
// Lattice::six_normals().
struct Ring {
  int count = 0;
  std::array<int, 3> stencil{};
  std::array<std::int32_t, 3> target{};
};

struct Phase {
  std::int32_t cells = 0;
  std::vector<Vec2> position;          // plan position of each cell, m
  std::vector<std::uint8_t> material;  // 1 = material site
  std::vector<Run> runs;
  std::vector<BoundarySite> boundary;
  std::vector<SixSite> six;  // supports = 6 only (then `runs` is empty)
  // With LatticeOptions::in_layer_contacts: the walls' normal force per
  // unit in-layer contact force. A site that misses in-layer neighbours
  // (beside a wall or a hole) is pushed toward the wall there by the
  // contacts inside, and the wall pushes back; it adds, over the missing
  // neighbours m, max(0, n_m . n_wall(m)), n_m the unit plan vector toward m
  // and n_wall(m) the outward normal of the edge nearest to m.
  double wall_push_total = 0.0;
  bool has_in_layer = false;
};

class Lattice {
 public:
  // Throws InputError if the section holds no material site, or periodic is
  // asked for a non-rectangular section.
  Lattice(const geometry::SiloSection& section, const LatticeOptions& opt);

  const Phase& phase(int p) const { return phase_[p]; }
  double d() const { return d_; }
  double h() const { return h_; }  // layer spacing d sqrt(2/3)
  // The three lattice support normals (grain -> support), the same for every phase.
  const std::array<Vec3, 3>& support_normals() const { return normals_; }
  const ContactSet& interior_contacts() const { return interior_; }
  const ContactSet& interior_six_contacts() const { return interior_six_; }
  // The six-support stencil's normals: the tripod's, then the ring's far corners.
  const std::array<Vec3, 6>& six_normals() const { return six_normals_; }
  // The ring of material cell `cell` of phase p (empty with six supports,
  // where the ring is the stencil). A row search: for the rare site that
  // needs it, not for the sweep.
  Ring ring_of(int p, std::int32_t cell) const;
  int supports() const { return supports_; }
  // Area and perimeter the pressures are taken over: the section's, or the
  // periodic cell's area (perimeter 0) in periodic mode.
  double area_m2() const { return area_m2_; }
  double perimeter_m() const { return perimeter_m_; }
  std::int32_t max_cells() const;
  std::int64_t material_sites(int p) const;

 private:
  void build_phase(int p, const geometry::SiloSection& s, const LatticeOptions& opt);
  void build_periodic(const geometry::SiloSection& s);
  void build_in_layer(int p, const geometry::SiloSection& s);

  double d_, h_;
  Vec2 origin_;
  std::array<Phase, 3> phase_;
  // per phase: row data used to find the cell of (i, j)
  struct Rows {
    std::int32_t j_min = 0;
    std::vector<std::int32_t> lo, len, offset;
  };
  std::array<Rows, 3> rows_;
  std::array<Vec3, 3> normals_;
  ContactSet interior_;
  std::array<Vec3, 6> six_normals_;
  ContactSet interior_six_;
  int supports_ = 3;
  double area_m2_ = 0.0, perimeter_m_ = 0.0;
  bool periodic_ = false;
  std::int32_t period_i_ = 0, period_j_ = 0;

  std::int32_t cell_of(int p, std::int32_t i, std::int32_t j) const;  // -1 if not a material cell
  Vec2 site_position(int p, std::int32_t i, std::int32_t j) const;
};

}  // namespace silo::ca
