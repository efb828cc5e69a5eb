#include "silo/ca/automaton.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sweep.hpp"

namespace silo::ca {
namespace detail {

CaLayerResult Sweep::layer(int k) {
  const Phase& ph = lat_.phase(k % 3);
  if (opt_.observer) opt_.observer(k, ph, LayerLoads{cur_.data(), stride_});
  LayerSums sums;
  next_cells_ = lat_.phase((k + 1) % 3).cells;
  next_zeroed_ = 0;
  std::visit([&]<class R>(R) { sweep_sites<R>(k, ph, sums); }, rule_);
  if (par_.any_lateral()) sums.wall_normal += bed_push(ph, sums, par_.lateral_at((k + 0.5) * lat_.h()));
  const double lateral_unit_N = ph.has_in_layer ? bed_push(ph, sums, 1.0) : 0.0;
  std::swap(cur_, nxt_);
  counters_.site_updates += sums.sites;
  CaLayerResult out;
  out.z_m = (k + 1) * lat_.h();
  out.vertical_load_N = sums.vertical;
  out.wall_normal_N = sums.wall_normal;
  out.wall_vertical_N = sums.wall_vertical;
  out.weight_N = sums.weight;
  out.sites = sums.sites;
  out.lateral_unit_N = lateral_unit_N;
  return out;
}

template <class R>
void Sweep::sweep_sites(int k, const Phase& ph, LayerSums& sums) {
  if constexpr (R::interior == Interior::frictionless_runs)
    sweep_normal(k, ph, sums);
  else if constexpr (R::interior == Interior::random_blocks)
    sweep_random(k, ph, sums);
  else
    sweep_runs<R>(k, ph, sums);
  zero_next_through(next_cells_ - 1);  // the cells the sites below take from alone
  sweep_six<R>(k, ph, sums);
  sweep_boundary<R>(k, ph, sums);
}

// The in-layer contacts of the FCC layer (six per grain), which the
// tripod splits leave out, carry the bed's lateral stress sigma_h = lambda
// p_v, p_v the layer's mean vertical load (its weight included): each
// contact pushes its two grains apart with c = lambda V h / (1.5 d), V the
// mean vertical load of a grain (Love-Weber over a cell: sigma_h = 1.5 c d /
// (A_cell h)). A grain inside is pushed evenly from all six sides; a grain
// beside the wall is pushed toward it from the inside and back by the wall.
// So no grain's load changes (the splits, their friction limits and the
// vertical balance are untouched) and the field closes on the walls: each
// takes c per missing neighbour, along its normal (Phase::wall_push_total).
// Over a closed section the pushes sum to zero horizontally. The layer's
// mean, not each grain's own load, sets c, as a lateral stress of the bed.
double Sweep::bed_push(const Phase& ph, const LayerSums& sums, double lambda) const {
  if (sums.sites == 0 || !(sums.vertical > 0.0)) return 0.0;
  const double c = lambda * (sums.vertical / double(sums.sites)) * lat_.h() / (1.5 * lat_.d());
  return c * ph.wall_push_total;
}

template <class R>
void Sweep::sweep_runs(int k, const Phase& ph, LayerSums& sums) {
  const int p = k % 3;
  const double* cur = cur_.data();
  double* nxt = nxt_.data();
  const ContactSet& contacts = lat_.interior_contacts();
  zero_next_through(next_cells_ - 1);
  for (const Run& run : ph.runs) {
    for (std::int32_t c = run.begin; c < run.end; ++c) {
      Vec3 F;
      if (!take_load(k, p, c, cur, sums, F)) continue;
      const std::int32_t t0 = run.sup0 + (c - run.begin), t2 = run.sup2 + (c - run.begin);
      SiteRing ring{p, c, {}};
      const SplitResult s = split<R>(F, contacts, &ring);
      add_ring(ring, s, 3);
      add_to(nxt, t0, s.f[0]);
      add_to(nxt, t0 - 1, s.f[1]);
      add_to(nxt, t2, s.f[2]);
    }
  }
}

bool Sweep::take_load(int k, int p, std::int32_t cell, const double* cur, LayerSums& sums, Vec3& F) const {
  const double w = weight_of(k, p, cell);
  F = load_at(cur, cell) - Vec3(0, 0, w);
  if (w == 0.0 && F.isZero(0.0)) return false;
  sums.weight += w;
  sums.vertical -= F.z();
  ++sums.sites;
  return true;
}

template <class R>
void Sweep::sweep_six(int k, const Phase& ph, LayerSums& sums) {
  const int p = k % 3;
  const double* cur = cur_.data();
  double* nxt = nxt_.data();
  const ContactSet& contacts = lat_.interior_six_contacts();
  for (const SixSite& six : ph.six) {
    Vec3 F;
    if (!take_load(k, p, six.cell, cur, sums, F)) continue;
    const SplitResult s = split<R>(F, contacts, nullptr);  // the ring is in the stencil
    for (int j = 0; j < 6; ++j) add_to(nxt, six.target[j], s.f[j]);
  }
}

template <class R>
void Sweep::sweep_boundary(int k, const Phase& ph, LayerSums& sums) {
  const int p = k % 3;
  const double* cur = cur_.data();
  if constexpr (R::interior == Interior::random_blocks) sweep_boundary_blocks(k, ph, sums);
  // The wall friction mobilised at this layer's depth (CaParams::
  // wall_mobilisation_m, _surface): the smooth-wall contacts' limits scaled,
  // their range mirrored where it is negative (the wall pulls the grain down).
  // Where the ramp is complete (below z_m, or no ramp at all) the full limit
  // exactly, whatever the surface fraction: s0 + (1 - s0) need not be 1.
  const double s0 = par_.wall_mobilisation_surface;
  const double ramp =
      par_.wall_mobilisation_m > 0.0 ? std::min(1.0, (k + 0.5) * lat_.h() / par_.wall_mobilisation_m) : 1.0;
  const double mobilised = s0 == 0.0 || ramp == 1.0 ? ramp : s0 + (1.0 - s0) * ramp;
  ContactSet scaled;
  for (const std::int32_t index : own_split_boundary_[p]) {
    const BoundarySite& b = ph.boundary[index];
    Vec3 F;
    if (!take_load(k, p, b.cell, cur, sums, F)) continue;
    SiteRing ring{p, b.cell, {}};
    const ContactSet* contacts = &b.contacts;
    if (mobilised < 1.0) {
      scaled = b.contacts;
      for (int j = 0; j < scaled.count; ++j)
        if (scaled.is_smooth_wall(j)) {
          const double lo = mobilised * scaled.tau_lo[j], hi = mobilised * scaled.tau_hi[j];
          scaled.mu[j] *= std::abs(mobilised);
          scaled.tau_lo[j] = std::min(lo, hi);
          scaled.tau_hi[j] = std::max(lo, hi);
        }
      contacts = &scaled;
    }
    const SplitResult s = split<R>(F, *contacts, &ring);
    add_ring(ring, s, b.contacts.count);
    for (int j = 0; j < b.contacts.count; ++j) deliver(b, j, s.f[j], sums);
  }
}

void Sweep::deliver(const BoundarySite& b, int j, const Vec3& f, LayerSums& sums) {
  if (b.target[j] >= 0) {
    add_to(nxt_.data(), b.target[j], f);
  } else {
    sums.wall_normal += f.x() * b.wall_normal[j].x() + f.y() * b.wall_normal[j].y();
    sums.wall_vertical -= f.z();
  }
}

void Sweep::sort_boundary() {
  const ContactSet& in = lat_.interior_contacts();
  const auto is_interior_tripod = [&in](const ContactSet& c) {
    if (c.count != 3) return false;
    for (int j = 0; j < 3; ++j)
      if (c.n[j] != in.n[j] || c.t[j] != in.t[j] || c.tau_lo[j] != in.tau_lo[j] ||
          c.tau_hi[j] != in.tau_hi[j])
        return false;
    return true;
  };
  for (int p = 0; p < 3; ++p) {
    const std::vector<BoundarySite>& sites = lat_.phase(p).boundary;
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(sites.size()); ++i) {
      const bool blocks = interior() == Interior::random_blocks && is_interior_tripod(sites[i].contacts);
      (blocks ? tripod_boundary_ : own_split_boundary_)[p].push_back(i);
    }
  }
}

void Sweep::add_ring(const SiteRing& site, const SplitResult& s, int own) {
  for (int r = 0; r < site.ring.count; ++r) {
    zero_next_through(site.ring.target[r]);
    add_to(nxt_.data(), site.ring.target[r], s.f[own + r]);
  }
}

SplitResult Sweep::infeasible(const Vec3& F, const ContactSet& c, SiteRing* site) {
  const SplitResult cone = split_cones(F, c);
  if (cone.ok) {
    ++counters_.lateral_friction;
    return cone;
  }
  SplitResult w = split_wall_reversed(F, c);
  if (w.ok) {
    ++counters_.wall_reversed;
    return w;
  }
  const Ring ring = site != nullptr ? lat_.ring_of(site->p, site->cell) : Ring{};
  if (ring.count > 0 && c.count + ring.count <= max_contacts) {
    const auto cones_with_ring = [&](double ring_mu) {
      ContactSet with_ring = c;
      for (int r = 0; r < ring.count; ++r) with_ring.add(lat_.six_normals()[ring.stencil[r]], ring_mu);
      return split_cones(F, with_ring);
    };
    SplitResult on = cones_with_ring(0.0);
    if (!on.ok) on = cones_with_ring(lat_.interior_contacts().mu[0]);
    if (on.ok) {
      ++counters_.ring_supports;
      site->ring = ring;
      return on;
    }
  }
  double factor = 0.0;
  SplitResult r = split_relaxed(F, c, factor);
  ++counters_.relaxed;
  if (factor == 0.0) ++counters_.infeasible;
  counters_.max_relax_factor = std::max(counters_.max_relax_factor, factor);
  return r;
}

void Sweep::finish(CaResult& res) {
  // After the last layer nxt (now swapped into cur_) holds the floor loads.
  const Phase& floor = lat_.phase(par_.layers % 3);
  for (std::int32_t c = 0; c < floor.cells; ++c) {
    const Vec3 f = load_at(cur_.data(), c);
    if (f.isZero(0.0)) continue;
    res.floor_N -= f.z();
    if (opt_.keep_floor) res.floor.push_back({floor.position[c], f});
  }
  // Every split is exact and within its friction cones, yet contacts
  // steeper than the friction's complement (the ring's, 54.7 deg off the
  // vertical, for phi > 35.3 deg) can push their supports up, and strongly
  // leaning loads can feed on that into a self-stressed state whose loads
  // grow layer by layer without bound while the walls hold them. A layer's
  // vertical load then leaves [0, W_above] far: below zero, or above twice
  // the weight above (walls that hold the bed down add to it, but not a
  // second weight).
  for (const auto& l : res.layers) {
    res.weight_N += l.weight_N;
    res.wall_vertical_N += l.wall_vertical_N;
    if (!(l.vertical_load_N >= -1e-9 * res.weight_N && l.vertical_load_N <= 2.0 * res.weight_N))
      ++counters_.unphysical_layers;
  }
  res.counters = counters_;
  if (par_.surface == Surface::heap) res.surface_offset_m = surface_offset(res);
  for (auto& l : res.layers) l.z_m -= res.surface_offset_m;
}

void Sweep::build_heap() {
  const double slope = std::tan(par_.repose_angle_deg * 3.14159265358979323846 / 180.0);
  for (int p = 0; p < 3; ++p) {
    const Phase& ph = lat_.phase(p);
    appear_[p].resize(ph.cells);
    for (std::int32_t c = 0; c < ph.cells; ++c) {
      const double drop = (ph.position[c] - par_.heap_apex).norm() * slope;
      appear_[p][c] = static_cast<std::int32_t>(std::ceil(drop / lat_.h() - 1e-9));
    }
  }
}

double Sweep::surface_offset(const CaResult& res) const {
  std::int64_t full = 0;
  for (const auto& l : res.layers) full = std::max(full, l.sites);
  double missing = 0.0;
  for (const auto& l : res.layers) missing += static_cast<double>(full - l.sites);
  return full > 0 ? missing / static_cast<double>(full) * lat_.h() : 0.0;
}

}  // namespace detail

double CaResult::balance_residual() const {
  return weight_N > 0.0 ? (weight_N - wall_vertical_N - floor_N) / weight_N : 0.0;
}

CaResult run_ca(const Lattice& lattice, const CaParams& params, const CaRunOptions& options) {
  if (params.any_lateral() && !lattice.phase(0).has_in_layer)
    throw std::invalid_argument("ca.lateral_ratio > 0 needs a lattice built with in_layer_contacts");
  return detail::Sweep(lattice, params, options).run();
}

}  // namespace silo::ca
