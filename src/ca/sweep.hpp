#pragma once
// One run of the lattice automaton (run_ca): its mutable state and the
// layer sweep. The vectorised sweeps (`normal`'s runs, `random`'s blocks)
// are in sweep_vector.cpp, the rest in automaton.cpp. Private to the module.

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "block_rng.hpp"
#include "layer_window.hpp"
#include "rules.hpp"
#include "silo/ca/automaton.hpp"
#include "silo/common/rng.hpp"
#include "tripod_kernel.hpp"

namespace silo::ca::detail {

struct LayerSums {
  double vertical = 0.0, wall_normal = 0.0, wall_vertical = 0.0, weight = 0.0;
  std::int64_t sites = 0;
};

// The sum of v[0..n) in four interleaved partial sums, added at the end: a
// fixed order (the same bits with any instruction set) that vectorises and
// is not one chain of dependent additions.
inline double sum4(const double* v, std::int32_t n) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  std::int32_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (int l = 0; l < 4; ++l) s[l] += v[i + l];
  for (; i < n; ++i) s[0] += v[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// One run's mutable state: the two load layers, the RNG and the counters.
class Sweep {
 public:
  Sweep(const Lattice& lat, const CaParams& par, const CaRunOptions& opt)
      : lat_(lat),
        par_(par),
        opt_(opt),
        rng_(opt.seed),
        block_rng_(opt.seed),
        rule_(rule_kernel(par.rule)),
        kernel_(lat.interior_contacts()) {
    // x, y, z arrays of stride_ cells each, the stride a multiple of 8 so
    // that all three are equally aligned
    stride_ = (static_cast<std::ptrdiff_t>(lat.max_cells()) + 7) / 8 * 8;
    // Eight more cells: a block read in place may read up to seven beyond
    // the last one (TripodKernel::padded).
    cur_.assign(3 * static_cast<std::size_t>(stride_) + 8, 0.0);
    nxt_.assign(3 * static_cast<std::size_t>(stride_) + 8, 0.0);
    std::int32_t longest = 0;
    for (int p = 0; p < 3; ++p)
      for (const Run& r : lat.phase(p).runs) longest = std::max(longest, r.end - r.begin);
    for (auto& s : shares_) s.assign(static_cast<std::size_t>(longest) + 1, 0.0);
    if (par.surface == Surface::heap) build_heap();
    sort_boundary();
    if (interior() == Interior::frictionless_runs) plan_window(opt.next_layer);
    pulling_.reserve(64);
  }

  CaResult run() {
    CaResult res;
    for (const auto& [cell, f] : opt_.top_loads) add_to(cur_.data(), cell, f);
    for (int k = 0; k < par_.layers; ++k) res.layers.push_back(layer(k));
    finish(res);
    return res;
  }

 private:
  // A site, and where infeasible() put the far corners of its ring (count
  // 0: not used).
  struct SiteRing {
    int p;
    std::int32_t cell;
    Ring ring;
  };

  // A `normal` site whose shares pull, split alone after the runs, and its
  // supports t0 (t0 - 1 is the second) and t2.
  struct PullingSite {
    std::int32_t cell, t0, t2;
  };

  // One layer: observe, split every site's load onto the layer below, swap.
  CaLayerResult layer(int k);

  double weight_of(int k, int p, std::int32_t cell) const {
    if (par_.surface == Surface::heap && k < appear_[p][cell]) return 0.0;
    return par_.grain_weight_N;
  }

  // The next layer's cells are zeroed just before their first load, so that
  // a cell's line comes from memory once, is accumulated into in cache and
  // written back once; the layer just read is never written (clearing it on
  // read would write every line back twice as often). Cells are zeroed in
  // index order up to a watermark: every load so far went below it.
  void zero_next_through(std::int32_t cell) {
    const std::int32_t end = std::min(cell + 1, next_cells_);
    if (end <= next_zeroed_) return;
    for (int x = 0; x < 3; ++x)
      std::fill(nxt_.begin() + x * stride_ + next_zeroed_, nxt_.begin() + x * stride_ + end, 0.0);
    next_zeroed_ = end;
  }

  Vec3 load_at(const double* buf, std::int32_t cell) const { return LayerLoads{buf, stride_}(cell); }

  void add_to(double* buf, std::int32_t cell, const Vec3& f) const {
    buf[cell] += f.x();
    buf[stride_ + cell] += f.y();
    buf[2 * stride_ + cell] += f.z();
  }

  // Interior sites split one by one with rule R (Interior::site_by_site):
  // three material supports at constant offsets.
  template <class R>
  void sweep_runs(int k, const Phase& ph, LayerSums& sums);

  // ca.lateral_ratio: the layer's in-layer contacts' push on the walls at
  // ratio lambda (automaton.cpp).
  double bed_push(const Phase& ph, const LayerSums& sums, double lambda) const;

  // Interior sites, `normal`: per run, the frictionless shares of every site
  // (one vectorised loop, TripodKernel::frictionless_run), then the forces
  // c_j n_j added to the next layer (two more). Cell t0 - 1 of a site is
  // cell t0 of the site before, so one pass over the cells t0 - 1 adds both
  // of their forces. A site with a share that pulls has zero shares there and
  // is split alone (the rule's fallbacks), its forces added afterwards.
  void sweep_normal(int k, const Phase& ph, LayerSums& sums);

  // The `normal` sweep's next layer through a window when asked, or when
  // the two layers exceed 4 MiB (more than half the L3 of this machine), if
  // every phase's runs fit in a window of at most 2^17 cells (3 MiB):
  // sixteen times the widest span a run needs, so that write-outs, and the
  // moves of the cells they keep, are rare.
  void plan_window(NextLayer mode);

  // Interior sites, `random`: a block of sites is gathered (SoA), every
  // site's first draw made at once by a vectorised kernel, then scattered; a
  // site whose draw the kernel rejects is redrawn alone. The first draws'
  // uniforms come from the block streams (BlockRng), the redraws' from the
  // scalar one, each in site order, so a run is reproducible.
  void sweep_random(int k, const Phase& ph, LayerSums& sums);

  // A block's contact forces onto the next layer. Site c of a run loads
  // cells t0 = c - begin + sup0, t0 - 1 and t2; in a full block, cell t0
  // takes force 0 of site i and force 1 of site i + 1 in one update.
  void scatter(const Run& run, std::int32_t first, std::int32_t last, const TripodKernel::Block& b,
               int count);

  // Where the loads of the sites [first, last) of a run are read: in place
  // if every site weighs (so every site is loaded), else gathered into b
  // (SoA) without the empty sites (above a heap, or unloaded in a
  // weightless lattice). Counts the sites and fills b.cell. Locals, not
  // members, in the loops: the stores into b may not alias them.
  int gather(int k, std::int32_t first, std::int32_t last, TripodKernel::Block& b, LayerSums& sums,
             TripodKernel::Loads& in);

  // Every site's split in block b: three uniforms a site from the block
  // streams, the first draws at once, then the rejected ones alone.
  void draw_block(int k, const TripodKernel::Loads& in, TripodKernel::Block& b, int count);

  // An interior site whose first draw was rejected: the remaining draws,
  // then the deterministic friction split, then the relaxed one.
  void redraw(const Vec3& F, int p, std::int32_t cell, Vec3* f);

  // The load a site passes down (received + own weight); counts the site.
  // False for an empty site (above a heap, or unloaded and weightless).
  bool take_load(int k, int p, std::int32_t cell, const double* cur, LayerSums& sums, Vec3& F) const;

  // Interior sites of the six-support stencil.
  template <class R>
  void sweep_six(int k, const Phase& ph, LayerSums& sums);

  // Sites next to a wall (or across the periodic seam): explicit contacts.
  template <class R>
  void sweep_boundary(int k, const Phase& ph, LayerSums& sums);

  // `random`, the boundary sites whose contacts are the interior tripod's
  // (a rough wall's grains sit where the missing supports would): drawn in
  // blocks like the runs, since one draw alone is a latency-bound chain.
  void sweep_boundary_blocks(int k, const Phase& ph, LayerSums& sums);

  // Contact force j of boundary site b: onto its support, or onto the wall.
  void deliver(const BoundarySite& b, int j, const Vec3& f, LayerSums& sums);

  // Which boundary sites the `random` rule draws in blocks (tripod_boundary_)
  // and which are split one by one (own_split_boundary_): all of them for the
  // other rules.
  void sort_boundary();

  // The ring's forces (after a split's first `own` forces) onto the next
  // layer. A ring cell may lie past the zeroed cells (the row beyond the
  // supports'): zeroed first.
  void add_ring(const SiteRing& site, const SplitResult& s, int own);

  // Rule R's split of F over c, with infeasible()'s fallbacks (`site`: the
  // site, for its ring).
  template <class R>
  SplitResult split(const Vec3& F, const ContactSet& c, SiteRing* site) {
    SplitState state{rng_, par_.random_max_tries, counters_};
    const SplitResult r = R::split(F, c, state);
    return r.ok ? r : infeasible(F, c, site);
  }

  // Every site of layer k but the lateral push, with rule R (Sweep::layer
  // visits the rule once per layer).
  template <class R>
  void sweep_sites(int k, const Phase& ph, LayerSums& sums);

  Interior interior() const {
    return std::visit([](const auto& r) { return r.interior; }, rule_);
  }

  // Where the rule finds no split, in turn: the full Coulomb cones; the wall
  // friction both ways; the cones with the site's ring of base grains added,
  // frictionless there first (so that the ring's forces tilt least), then
  // with friction (site->ring is then set: the split's forces after c's are
  // the ring's); each within every friction limit. Only then a relaxed limit.
  SplitResult infeasible(const Vec3& F, const ContactSet& c, SiteRing* site);

  void finish(CaResult& res);

  // Heap: a site appears in the first layer below the cone through the apex.
  void build_heap();

  // Depth of the equivalent flat surface (EN 1991-4 §1.5): the missing grains
  // above the heap's slope, as layers of the fullest layer.
  double surface_offset(const CaResult& res) const;

  const Lattice& lat_;
  const CaParams& par_;
  const CaRunOptions& opt_;
  Rng rng_;
  BlockRng block_rng_;  // the first draws' uniforms
  RuleKernel rule_;     // ca.rule, visited once per layer
  TripodKernel kernel_;
  std::unique_ptr<TripodKernel::Block> block_ = std::make_unique<TripodKernel::Block>();
  CaCounters counters_;
  std::vector<double> cur_, nxt_;  // x, y, z arrays, stride_ apart (LayerLoads)
  std::ptrdiff_t stride_ = 0;
  std::array<std::vector<double>, 3> shares_;      // sweep_normal's shares of one run
  std::int32_t next_cells_ = 0, next_zeroed_ = 0;  // cells of the next layer, and how many are zeroed
  std::array<std::vector<std::int32_t>, 3> appear_;
  std::array<std::vector<std::int32_t>, 3> tripod_boundary_, own_split_boundary_;  // sort_boundary()
  std::unique_ptr<LayerWindow> window_;  // `normal` on a large section (plan_window)
  std::array<LayerWindow::Plan, 3> window_plans_;
  std::vector<PullingSite> pulling_;  // sweep_normal's sites split alone
};

}  // namespace silo::ca::detail
