#include "silo/ca/lattice.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "silo/common/error.hpp"

namespace silo::ca {
namespace {

const double sqrt3 = std::sqrt(3.0);

// Support offsets in the next phase's (i, j) for the normals r_0 = c,
// r_1 = c - a1, r_2 = c - a2.
// The first three touch (horizontal offset d/sqrt(3)); the last three, the far
// corners of the ring of six base grains around the hollow (offset
// 2 d/sqrt(3)), are supports only in the six-support stencil.
constexpr std::int32_t di[6] = {0, -1, 0, -1, 1, -1};
constexpr std::int32_t dj[6] = {0, 0, -1, -1, -1, 1};

// Centre inside and at least `clearance` from every edge. For a convex
// section the distance of an interior point to the boundary is the smallest
// distance to the edges' lines, so one pass of dot products decides both
// (the general query costs ten times more and dominates the set-up of a large
// silo otherwise).
bool is_material(const geometry::SiloSection& s, const Vec2& p, double clearance) {
  if (!s.is_convex()) return s.classify(p) == geometry::Side::inside && s.distance_to_wall_m(p) >= clearance;
  for (const auto& e : s.edges())
    if ((p - e.a).dot(e.outward_normal) > -clearance) return false;
  return true;
}

double distance_to_edge(const geometry::Edge& e, const Vec2& q) { return (q - e.nearest_point(q)).norm(); }

// Edges whose outward normals differ by less than this are one wall: a
// polygon that approximates a curve (a 24-gon or finer) touches a grain at
// one point, a real corner (a hexagon's 60 deg) at two.
const double same_wall_cos = std::cos(15.0 * pi / 180.0);

// The smooth-wall normals of a site: one per wall that took a support away.
// The edges within d/2 of a missing support's centre, nearest first, are
// grouped into walls (normals within 15 deg of the group's first); a wall's
// normal is the mean of its edges' normals, so a site on a symmetry axis of
// a polygonal circle, equally near two edges, gets the symmetric normal. A
// site in a corner leans on both walls.
int smooth_wall_normals(const geometry::SiloSection& s, const Vec2& pos, const Vec2* missing, int n_missing,
                        double half_d, Vec2* normals) {
  std::vector<std::pair<double, int>> near;
  const auto& edges = s.edges();
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    bool hit = false;
    for (int m = 0; m < n_missing && !hit; ++m) hit = distance_to_edge(edges[e], missing[m]) < half_d;
    if (hit) near.emplace_back(distance_to_edge(edges[e], pos), e);
  }
  if (near.empty()) near.emplace_back(0.0, s.nearest_wall(pos).edge);
  std::sort(near.begin(), near.end());
  Vec2 lead[6], sum[6];
  int count = 0;
  for (const auto& [dist, e] : near) {
    const Vec2 nw = edges[e].outward_normal;
    int g = 0;
    while (g < count && nw.dot(lead[g]) <= same_wall_cos) ++g;
    if (g == count) {
      if (count == n_missing) continue;  // never more walls than missing supports
      lead[count] = nw;
      sum[count++] = Vec2::Zero();
    }
    sum[g] += nw;
  }
  for (int g = 0; g < count; ++g) normals[g] = sum[g].normalized();
  return count;
}

bool is_axis_aligned_rectangle(const geometry::SiloSection& s) {
  if (s.vertices().size() != 4) return false;
  for (const auto& e : s.edges())
    if (std::abs(e.tangent.x()) > 1e-12 && std::abs(e.tangent.y()) > 1e-12) return false;
  return true;
}

}  // namespace

Lattice::Lattice(const geometry::SiloSection& section, const LatticeOptions& opt)
    : d_(opt.grain_diameter_m), h_(opt.grain_diameter_m * std::sqrt(2.0 / 3.0)), origin_(section.centroid()) {
  const Vec2 c(0.5 * d_, 0.5 * d_ / sqrt3);
  const Vec2 a1(d_, 0.0), a2(0.5 * d_, 0.5 * sqrt3 * d_);
  const Vec2 r[6] = {c, c - a1, c - a2, c - a1 - a2, c + a1 - a2, c - a1 + a2};
  for (int k = 0; k < 6; ++k) {
    const Vec3 v(r[k].x(), r[k].y(), -h_);
    six_normals_[k] = v.normalized();
    if (k < 3) {
      normals_[k] = six_normals_[k];
      interior_.add(normals_[k], opt.mu);
    }
    interior_six_.add(six_normals_[k], opt.mu);
  }
  supports_ = opt.supports;
  if (supports_ != 3 && supports_ != 6)
    throw InputError("ca.supports = " + std::to_string(supports_) + ": expected 3 or 6");
  periodic_ = opt.periodic;
  if (periodic_) {
    if (!is_axis_aligned_rectangle(section))
      throw InputError(
          "ca.periodic = true needs an axis-aligned rectangular section (silo.shape = rectangle or square)");
    build_periodic(section);
  } else {
    for (int p = 0; p < 3; ++p) build_phase(p, section, opt);
    area_m2_ = section.area_m2();
    perimeter_m_ = section.perimeter_m();
  }
  // Pass 2: runs and boundary sites, now that every phase's rows are known.
  for (int p = 0; p < 3; ++p) {
    const int q = (p + 1) % 3;
    const std::int32_t shift = p == 2 ? 1 : 0;
    Phase& ph = phase_[p];
    const Rows& rw = rows_[p];
    for (std::size_t row = 0; row < rw.lo.size(); ++row) {
      const std::int32_t j = rw.j_min + static_cast<std::int32_t>(row);
      Run run{0, 0, 0, 0};
      auto flush = [&] {
        if (run.end > run.begin) ph.runs.push_back(run);
        run = Run{0, 0, 0, 0};
      };
      for (std::int32_t k = 0; k < rw.len[row]; ++k) {
        const std::int32_t cell = rw.offset[row] + k;
        if (!ph.material[cell]) {
          flush();
          continue;
        }
        const std::int32_t i = rw.lo[row] + k;
        const int S = supports_;
        std::int32_t t[6] = {-1, -1, -1, -1, -1, -1};
        for (int s = 0; s < S; ++s) t[s] = cell_of(q, i + shift + di[s], j + shift + dj[s]);
        const bool all = std::all_of(t, t + S, [](std::int32_t x) { return x >= 0; });
        if (S == 6 && all) {
          SixSite six;
          six.cell = cell;
          std::copy(t, t + 6, six.target.begin());
          ph.six.push_back(six);
          continue;
        }
        const bool fast = S == 3 && t[1] >= 0 && t[1] == t[0] - 1 && t[2] >= 0;
        if (fast) {
          const bool extends = run.end == cell && t[0] == run.sup0 + (cell - run.begin) &&
                               t[2] == run.sup2 + (cell - run.begin);
          if (!extends) {
            flush();
            run = Run{cell, cell, t[0], t[2]};
          }
          run.end = cell + 1;
          continue;
        }
        flush();
        BoundarySite b;
        b.cell = cell;
        const Vec2 pos = ph.position[cell];
        if (opt.wall == WallMode::grains || periodic_) {
          for (int s = 0; s < S; ++s) {
            b.contacts.add(six_normals_[s], opt.mu);
            b.target[s] = t[s] >= 0 ? t[s] : kWall;
            if (t[s] < 0)
              b.wall_normal[s] = section.edges()[section.nearest_wall(pos + r[s]).edge].outward_normal;
          }
        } else {
          Vec2 missing[6];
          int n_missing = 0;
          for (int s = 0; s < S; ++s) {
            if (t[s] < 0) {
              missing[n_missing++] = pos + r[s];
              continue;
            }
            b.target[b.contacts.count] = t[s];
            b.contacts.add(six_normals_[s], opt.mu);
          }
          Vec2 walls[6];
          const int n_walls = smooth_wall_normals(section, pos, missing, n_missing, 0.5 * d_, walls);
          for (int w = 0; w < n_walls; ++w) {
            b.target[b.contacts.count] = kWall;
            b.wall_normal[b.contacts.count] = walls[w];
            b.contacts.add_wall(Vec3(walls[w].x(), walls[w].y(), 0.0), opt.mu_w);
          }
        }
        ph.boundary.push_back(b);
      }
      flush();
    }
  }
  if (opt.in_layer_contacts)
    for (int p = 0; p < 3; ++p) build_in_layer(p, section);
  if (material_sites(0) == 0)
    throw InputError("material.grain_diameter = " + std::to_string(d_) +
                     " m: no lattice site fits wholly inside the section");
}

void Lattice::build_in_layer(int p, const geometry::SiloSection& s) {
  // The six in-layer neighbours: +-a1, +-a2, +-(a2 - a1).
  constexpr std::int32_t ni[6] = {1, -1, 0, 0, -1, 1}, nj[6] = {0, 0, 1, -1, 1, -1};
  Phase& ph = phase_[p];
  const Rows& rw = rows_[p];
  ph.has_in_layer = true;
  for (std::size_t row = 0; row < rw.lo.size(); ++row) {
    const std::int32_t j = rw.j_min + static_cast<std::int32_t>(row);
    for (std::int32_t k = 0; k < rw.len[row]; ++k) {
      const std::int32_t cell = rw.offset[row] + k;
      if (!ph.material[cell]) continue;
      const std::int32_t i = rw.lo[row] + k;
      double push = 0.0;
      for (int m = 0; m < 6; ++m) {
        if (cell_of(p, i + ni[m], j + nj[m]) >= 0) continue;
        const Vec2 n(ni[m] + 0.5 * nj[m], 0.5 * sqrt3 * nj[m]);  // unit: (i a1 + j a2) / d
        const Vec2 nw = s.edges()[s.nearest_wall(ph.position[cell] + d_ * n).edge].outward_normal;
        push += std::max(0.0, n.dot(nw));
      }
      ph.wall_push_total += push;
    }
  }
}

Vec2 Lattice::site_position(int p, std::int32_t i, std::int32_t j) const {
  const Vec2 c(0.5 * d_, 0.5 * d_ / sqrt3);
  return origin_ + p * c + Vec2(i * d_ + 0.5 * j * d_, 0.5 * sqrt3 * d_ * j);
}

void Lattice::build_phase(int p, const geometry::SiloSection& s, const LatticeOptions& opt) {
  (void)opt;
  const double dy = 0.5 * sqrt3 * d_;
  const Vec2 base = site_position(p, 0, 0);
  const auto j_lo = static_cast<std::int32_t>(std::floor((s.bbox_min().y() - base.y()) / dy)) - 1;
  const auto j_hi = static_cast<std::int32_t>(std::ceil((s.bbox_max().y() - base.y()) / dy)) + 1;
  const double clearance = 0.5 * d_ * (1.0 - 1e-9);  // grain wholly inside, to round-off
  Rows& rw = rows_[p];
  Phase& ph = phase_[p];
  rw.j_min = j_lo;
  for (std::int32_t j = j_lo; j <= j_hi; ++j) {
    const double x0 = site_position(p, 0, j).x();
    const auto i_lo = static_cast<std::int32_t>(std::floor((s.bbox_min().x() - x0) / d_)) - 1;
    const auto i_hi = static_cast<std::int32_t>(std::ceil((s.bbox_max().x() - x0) / d_)) + 1;
    std::vector<std::int32_t> inside;
    for (std::int32_t i = i_lo; i <= i_hi; ++i) {
      const Vec2 pos = site_position(p, i, j);
      if (is_material(s, pos, clearance)) inside.push_back(i);
    }
    rw.offset.push_back(ph.cells);
    if (inside.empty()) {
      rw.lo.push_back(0);
      rw.len.push_back(0);
      continue;
    }
    const std::int32_t lo = inside.front(), len = inside.back() - lo + 1;
    rw.lo.push_back(lo);
    rw.len.push_back(len);
    std::size_t next = 0;
    for (std::int32_t k = 0; k < len; ++k) {
      const bool mat = next < inside.size() && inside[next] == lo + k;
      if (mat) ++next;
      ph.material.push_back(mat ? 1 : 0);
      ph.position.push_back(site_position(p, lo + k, j));
    }
    ph.cells += len;
  }
}

void Lattice::build_periodic(const geometry::SiloSection& s) {
  const double width = s.bbox_max().x() - s.bbox_min().x();
  const double depth = s.bbox_max().y() - s.bbox_min().y();
  period_i_ = static_cast<std::int32_t>(std::lround(width / d_));
  period_j_ = static_cast<std::int32_t>(std::lround(depth / (0.5 * sqrt3 * d_)));
  if (period_i_ < 3 || period_j_ < 3)
    throw InputError("ca.periodic: the rectangle must hold at least 3 x 3 lattice sites");
  origin_ = s.bbox_min();
  for (int p = 0; p < 3; ++p) {
    Rows& rw = rows_[p];
    Phase& ph = phase_[p];
    rw.j_min = 0;
    for (std::int32_t j = 0; j < period_j_; ++j) {
      rw.lo.push_back(0);
      rw.len.push_back(period_i_);
      rw.offset.push_back(ph.cells);
      for (std::int32_t i = 0; i < period_i_; ++i) {
        ph.material.push_back(1);
        ph.position.push_back(site_position(p, i, j));
      }
      ph.cells += period_i_;
    }
  }
  area_m2_ = period_i_ * period_j_ * 0.5 * sqrt3 * d_ * d_;
  perimeter_m_ = 0.0;
}

std::int32_t Lattice::cell_of(int p, std::int32_t i, std::int32_t j) const {
  const Rows& rw = rows_[p];
  if (periodic_) {
    i = ((i % period_i_) + period_i_) % period_i_;
    j = ((j % period_j_) + period_j_) % period_j_;
  }
  const std::int64_t row = static_cast<std::int64_t>(j) - rw.j_min;
  if (row < 0 || row >= static_cast<std::int64_t>(rw.lo.size())) return -1;
  const std::int32_t k = i - rw.lo[row];
  if (k < 0 || k >= rw.len[row]) return -1;
  const std::int32_t cell = rw.offset[row] + k;
  return phase_[p].material[cell] ? cell : -1;
}

Ring Lattice::ring_of(int p, std::int32_t cell) const {
  Ring ring;
  if (supports_ == 6) return ring;
  const Rows& rw = rows_[p];
  const auto row = static_cast<std::size_t>(std::upper_bound(rw.offset.begin(), rw.offset.end(), cell) -
                                            rw.offset.begin() - 1);
  const std::int32_t shift = p == 2 ? 1 : 0;
  const std::int32_t i = rw.lo[row] + (cell - rw.offset[row]) + shift;
  const std::int32_t j = rw.j_min + static_cast<std::int32_t>(row) + shift;
  for (int s = 3; s < 6; ++s) {
    const std::int32_t t = cell_of((p + 1) % 3, i + di[s], j + dj[s]);
    if (t < 0) continue;
    ring.stencil[ring.count] = s;
    ring.target[ring.count++] = t;
  }
  return ring;
}

std::int32_t Lattice::max_cells() const {
  return std::max({phase_[0].cells, phase_[1].cells, phase_[2].cells});
}

std::int64_t Lattice::material_sites(int p) const {
  std::int64_t n = 0;
  for (auto m : phase_[p].material) n += m;
  return n;
}

}  // namespace silo::ca
