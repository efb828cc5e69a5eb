#include "silo/ca/automaton.hpp"

#include "silo/ca/block_rng.hpp"
#include "silo/ca/layer_window.hpp"
#include "silo/ca/tripod_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace silo::ca {
namespace {

struct LayerSums {
  double vertical = 0.0, wall_normal = 0.0, wall_vertical = 0.0, weight = 0.0;
  std::int64_t sites = 0;
};

// The sum of v[0..n) in four interleaved partial sums, added at the end: a
// fixed order (the same bits with any instruction set) that vectorises and
// is not one chain of dependent additions.
double sum4(const double* v, std::int32_t n) {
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
        kernel_(lat.interior_contacts(), lat.normal_inverse()) {
    // x, y, z arrays of stride_ cells each, the stride a multiple of 8 so
    // that all three are equally aligned
    stride_ = (static_cast<std::ptrdiff_t>(lat.max_cells()) + 7) / 8 * 8;
    cur_.assign(3 * static_cast<std::size_t>(stride_), 0.0);
    nxt_.assign(3 * static_cast<std::size_t>(stride_), 0.0);
    std::int32_t longest = 0;
    for (int p = 0; p < 3; ++p)
      for (const Run& r : lat.phase(p).runs) longest = std::max(longest, r.end - r.begin);
    for (auto& s : shares_) s.assign(static_cast<std::size_t>(longest) + 1, 0.0);
    if (par.surface == Surface::heap) build_heap();
    sort_boundary();
    if (par.rule == Rule::normal) plan_window(opt.next_layer);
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
  // One layer: observe, split every site's load onto the layer below, swap.
  CaLayerResult layer(int k) {
    const Phase& ph = lat_.phase(k % 3);
    if (opt_.observer) opt_.observer(k, ph, LayerLoads{cur_.data(), stride_});
    LayerSums sums;
    next_cells_ = lat_.phase((k + 1) % 3).cells;
    next_zeroed_ = 0;
    switch (par_.rule) {
      case Rule::normal:
        sweep_normal(k, ph, sums);
        break;
      case Rule::friction:
      case Rule::qmodel:
        sweep_runs(k, ph, sums);
        break;
      case Rule::random:
        sweep_random(k, ph, sums);
        break;
    }
    zero_next_through(next_cells_ - 1);  // the cells the sites below take from alone
    sweep_six(k, ph, sums);
    sweep_boundary(k, ph, sums);
    std::swap(cur_, nxt_);
    counters_.site_updates += sums.sites;
    CaLayerResult out;
    out.z_m = (k + 1) * lat_.h();
    out.vertical_load_N = sums.vertical;
    out.wall_normal_N = sums.wall_normal;
    out.wall_vertical_N = sums.wall_vertical;
    out.weight_N = sums.weight;
    out.sites = sums.sites;
    return out;
  }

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

  // Interior sites, `friction` and `qmodel`: three material supports at
  // constant offsets.
  void sweep_runs(int k, const Phase& ph, LayerSums& sums) {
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
        const SplitResult s = split(F, contacts, &ring);
        add_ring(ring, s, 3);
        add_to(nxt, t0, s.f[0]);
        add_to(nxt, t0 - 1, s.f[1]);
        add_to(nxt, t2, s.f[2]);
      }
    }
  }

  // Interior sites, `normal`: per run, the frictionless shares of every site
  // (one vectorised loop, TripodKernel::frictionless_run), then the forces
  // c_j n_j added to the next layer (two more). Cell t0 - 1 of a site is
  // cell t0 of the site before, so one pass over the cells t0 - 1 adds both
  // of their forces. A site with a share that pulls has zero shares there and
  // is split alone (the rule's fallbacks), its forces added afterwards.
  void sweep_normal(int k, const Phase& ph, LayerSums& sums) {
    const double* cur = cur_.data();
    double* nxt = nxt_.data();
    const std::int32_t* appear = par_.surface == Surface::heap ? appear_[k % 3].data() : nullptr;
    const double w_full = par_.grain_weight_N;
    double n[3][3];  // local: the stores into nxt may not alias it
    for (int j = 0; j < 3; ++j)
      for (int x = 0; x < 3; ++x) n[j][x] = lat_.support_normals()[j][x];
    double* __restrict s0 = shares_[0].data();
    double* __restrict s1 = shares_[1].data();
    double* __restrict s2 = shares_[2].data();
    const LayerWindow::Plan* plan = window_ ? &window_plans_[k % 3] : nullptr;
    if (plan != nullptr) window_->begin(nxt, stride_);
    pulling_.clear();
    for (std::size_t r = 0; r < ph.runs.size(); ++r) {
      const Run& run = ph.runs[r];
      const std::int32_t len = run.end - run.begin;
      double* t01 = nxt + run.sup0 - 1;  // x of cell t0 - 1 of site 0
      double* t2 = nxt + run.sup2;       // x of cell t2 of site 0
      std::ptrdiff_t ts = stride_;       // y, z are ts, 2 ts further
      if (plan != nullptr) {
        window_->make_room(*plan, r);
        t01 = window_->at(run.sup0 - 1);
        t2 = window_->at(run.sup2);
        ts = window_->stride();
      } else {
        zero_next_through(std::max(run.sup0, run.sup2) + len - 1);
      }
      const TripodKernel::RunCounts rc = kernel_.frictionless_run(
          cur + run.begin, cur + stride_ + run.begin, cur + 2 * stride_ + run.begin,
          appear != nullptr ? appear + run.begin : nullptr, k, w_full, len, s0, s1, s2);
      s0[0] = 0.0;
      s1[len] = 0.0;
      {
        double* __restrict tx = t01;
        double* __restrict ty = tx + ts;
        double* __restrict tz = ty + ts;
        for (std::int32_t i = 0; i <= len; ++i) {
          tx[i] += n[0][0] * s0[i] + n[1][0] * s1[i];
          ty[i] += n[0][1] * s0[i] + n[1][1] * s1[i];
          tz[i] += n[0][2] * s0[i] + n[1][2] * s1[i];
        }
      }
      {
        double* __restrict tx = t2;
        double* __restrict ty = tx + ts;
        double* __restrict tz = ty + ts;
        for (std::int32_t i = 0; i < len; ++i) {
          tx[i] += n[2][0] * s2[i];
          ty[i] += n[2][1] * s2[i];
          tz[i] += n[2][2] * s2[i];
        }
      }
      const double weight = w_full * static_cast<double>(rc.weighted);
      sums.weight += weight;
      sums.vertical += weight - sum4(cur + 2 * stride_ + run.begin, len);
      sums.sites += rc.loaded;
      // A pulling site is a loaded one whose shares were all set to zero (N
      // is invertible: no other loaded site has three zero shares).
      for (std::int32_t i = 0; rc.pulling > 0 && i < len; ++i)
        if (s0[i + 1] == 0.0 && s1[i] == 0.0 && s2[i] == 0.0)
          pulling_.push_back({run.begin + i, run.sup0 + i, run.sup2 + i});
    }
    if (plan != nullptr) {
      window_->finish(next_cells_);
      next_zeroed_ = next_cells_;
    }
    // After the runs, so that their forces go straight to the layer either way.
    for (const PullingSite& site : pulling_) {
      const Vec3 F = load_at(cur, site.cell) - Vec3(0, 0, weight_of(k, k % 3, site.cell));
      if (F.isZero(0.0)) continue;
      SiteRing ring{k % 3, site.cell, {}};
      const SplitResult r = split(F, lat_.interior_contacts(), &ring);
      add_ring(ring, r, 3);
      add_to(nxt, site.t0, r.f[0]);
      add_to(nxt, site.t0 - 1, r.f[1]);
      add_to(nxt, site.t2, r.f[2]);
    }
  }

  // The `normal` sweep's next layer through a window when asked, or when
  // the two layers exceed 4 MiB (more than half the L3 of this machine), if
  // every phase's runs fit in a window of at most 2^17 cells (3 MiB). Twice
  // the widest run's span, so that most runs need no write-out.
  void plan_window(NextLayer mode) {
    const bool large = 2.0 * 3.0 * sizeof(double) * static_cast<double>(stride_) > 4.0 * 1024 * 1024;
    if (mode == NextLayer::direct || lat_.supports() != 3 || (mode == NextLayer::automatic && !large)) return;
    constexpr std::int32_t max_capacity = 1 << 17;
    std::int32_t widest = 0;
    for (int p = 0; p < 3; ++p) {
      window_plans_[p] = LayerWindow::plan(lat_.phase(p).runs, max_capacity);
      if (!window_plans_[p].fits) return;
      for (std::size_t r = 0; r < window_plans_[p].high.size(); ++r)
        widest = std::max(widest, window_plans_[p].high[r] + 1 - window_plans_[p].final_below[r]);
    }
    const std::int32_t capacity = std::min(max_capacity, (16 * widest + 7) / 8 * 8);
    for (int p = 0; p < 3; ++p) window_plans_[p] = LayerWindow::plan(lat_.phase(p).runs, capacity);
    window_ = std::make_unique<LayerWindow>(capacity);
  }

  // Interior sites, `random`: a block of sites is gathered (SoA), every
  // site's first draw made at once by a vectorised kernel, then scattered; a
  // site whose draw the kernel rejects is redrawn alone. The first draws'
  // uniforms come from the block streams (BlockRng), the redraws' from the
  // scalar one, each in site order, so a run is reproducible.
  void sweep_random(int k, const Phase& ph, LayerSums& sums) {
    TripodKernel::Block& b = *block_;
    for (const Run& run : ph.runs) {
      for (std::int32_t first = run.begin; first < run.end; first += TripodKernel::block_size) {
        const std::int32_t last = std::min(run.end, first + TripodKernel::block_size);
        const int count = gather(k, first, last, b, sums);
        draw_block(k, b, count);
        zero_next_through(std::max(run.sup0, run.sup2) + (last - 1 - run.begin));
        scatter(run, first, last, b, count);
      }
    }
  }

  // A block's contact forces onto the next layer. Site c of a run loads
  // cells t0 = c - begin + sup0, t0 - 1 and t2; in a full block, cell t0
  // takes force 0 of site i and force 1 of site i + 1 in one update.
  void scatter(const Run& run, std::int32_t first, std::int32_t last, const TripodKernel::Block& b,
               int count) {
    double* nxt = nxt_.data();
    const std::ptrdiff_t stride = stride_;
    const auto add = [nxt, stride](std::int32_t cell, int x, double v) { nxt[x * stride + cell] += v; };
    if (count < last - first) {  // sites skipped (above a heap): one by one
      for (int i = 0; i < count; ++i) {
        const std::int32_t t0 = run.sup0 + (b.cell[i] - run.begin), t2 = run.sup2 + (b.cell[i] - run.begin);
        for (int x = 0; x < 3; ++x) {
          add(t0, x, b.f[0][x][i]);
          add(t0 - 1, x, b.f[1][x][i]);
          add(t2, x, b.f[2][x][i]);
        }
      }
      return;
    }
    const std::int32_t t0 = run.sup0 + (first - run.begin), t2 = run.sup2 + (first - run.begin);
    for (int x = 0; x < 3; ++x) add(t0 - 1, x, b.f[1][x][0]);
    for (int i = 0; i + 1 < count; ++i)
      for (int x = 0; x < 3; ++x) add(t0 + i, x, b.f[0][x][i] + b.f[1][x][i + 1]);
    for (int x = 0; x < 3; ++x) add(t0 + count - 1, x, b.f[0][x][count - 1]);
    for (int i = 0; i < count; ++i)
      for (int x = 0; x < 3; ++x) add(t2 + i, x, b.f[2][x][i]);
  }

  // The loads of the sites [first, last) of a run into b (SoA), each with
  // three uniforms; skips the empty sites (above a heap, or unloaded in a
  // weightless lattice) and counts the rest. Locals, not members, in the
  // loops: the stores into b may not alias them.
  int gather(int k, std::int32_t first, std::int32_t last, TripodKernel::Block& b, LayerSums& sums) {
    const double* cur = cur_.data();
    const double w_full = par_.grain_weight_N;
    const std::int32_t* appear = par_.surface == Surface::heap ? appear_[k % 3].data() : nullptr;
    const std::ptrdiff_t stride = stride_;
    int count = 0;
    if (appear == nullptr && w_full != 0.0) {  // every site weighs, so every site is loaded
      count = last - first;
      for (int i = 0; i < count; ++i) {
        b.cell[i] = first + i;
        b.fx[i] = cur[first + i];
        b.fy[i] = cur[stride + first + i];
        b.fz[i] = cur[2 * stride + first + i] - w_full;
      }
      const double weight = w_full * static_cast<double>(count);
      sums.weight += weight;
      sums.vertical += weight - sum4(cur + 2 * stride + first, count);
    } else {
      double weight = 0.0, vertical = 0.0;
      for (std::int32_t c = first; c < last; ++c) {
        const double w = appear != nullptr && k < appear[c] ? 0.0 : w_full;
        const double fx = cur[c], fy = cur[stride + c], fz = cur[2 * stride + c] - w;
        if (w == 0.0 && fx == 0.0 && fy == 0.0 && fz == 0.0) continue;
        weight += w;
        vertical -= fz;
        b.cell[count] = c;
        b.fx[count] = fx;
        b.fy[count] = fy;
        b.fz[count] = fz;
        ++count;
      }
      sums.weight += weight;
      sums.vertical += vertical;
    }
    block_rng_.fill(b.r[0], b.r[1], b.r[2], count);
    sums.sites += count;
    return count;
  }

  // Every site's split in block b: the first draws at once, then the
  // rejected ones alone.
  void draw_block(int k, TripodKernel::Block& b, int count) {
    const int rejected = kernel_.first_draws(b, count);
    for (int i = 0; rejected > 0 && i < count; ++i) {
      if (b.accepted[i] != 0.0) continue;
      Vec3 f[3];
      redraw(Vec3(b.fx[i], b.fy[i], b.fz[i]), k % 3, b.cell[i], f);
      for (int m = 0; m < 3; ++m)
        for (int x = 0; x < 3; ++x) b.f[m][x][i] = f[m][x];
    }
  }

  // An interior site whose first draw was rejected: the remaining draws,
  // then the deterministic friction split, then the relaxed one.
  void redraw(const Vec3& F, int p, std::int32_t cell, Vec3* f) {
    if (kernel_.random(F, rng_, par_.random_max_tries - 1, f)) return;
    ++counters_.random_fallbacks;
    const ContactSet& contacts = lat_.interior_contacts();
    SplitResult s = split_friction(F, contacts);
    SiteRing ring{p, cell, {}};
    if (!s.ok) s = infeasible(F, contacts, &ring);
    add_ring(ring, s, 3);
    for (int j = 0; j < 3; ++j) f[j] = s.f[j];
  }

  // The load a site passes down (received + own weight); counts the site.
  // False for an empty site (above a heap, or unloaded and weightless).
  bool take_load(int k, int p, std::int32_t cell, const double* cur, LayerSums& sums, Vec3& F) const {
    const double w = weight_of(k, p, cell);
    F = load_at(cur, cell) - Vec3(0, 0, w);
    if (w == 0.0 && F.isZero(0.0)) return false;
    sums.weight += w;
    sums.vertical -= F.z();
    ++sums.sites;
    return true;
  }

  // Interior sites of the six-support stencil.
  void sweep_six(int k, const Phase& ph, LayerSums& sums) {
    const int p = k % 3;
    const double* cur = cur_.data();
    double* nxt = nxt_.data();
    const ContactSet& contacts = lat_.interior_six_contacts();
    for (const SixSite& six : ph.six) {
      Vec3 F;
      if (!take_load(k, p, six.cell, cur, sums, F)) continue;
      const SplitResult s = split(F, contacts, nullptr);  // the ring is in the stencil
      for (int j = 0; j < 6; ++j) add_to(nxt, six.target[j], s.f[j]);
    }
  }

  // Sites next to a wall (or across the periodic seam): explicit contacts.
  void sweep_boundary(int k, const Phase& ph, LayerSums& sums) {
    const int p = k % 3;
    const double* cur = cur_.data();
    if (par_.rule == Rule::random) sweep_boundary_blocks(k, ph, sums);
    for (const std::int32_t index : own_split_boundary_[p]) {
      const BoundarySite& b = ph.boundary[index];
      Vec3 F;
      if (!take_load(k, p, b.cell, cur, sums, F)) continue;
      SiteRing ring{p, b.cell, {}};
      const SplitResult s = split(F, b.contacts, &ring);
      add_ring(ring, s, b.contacts.count);
      for (int j = 0; j < b.contacts.count; ++j) deliver(b, j, s.f[j], sums);
    }
  }

  // `random`, the boundary sites whose contacts are the interior tripod's
  // (a rough wall's grains sit where the missing supports would): drawn in
  // blocks like the runs, since one draw alone is a latency-bound chain.
  void sweep_boundary_blocks(int k, const Phase& ph, LayerSums& sums) {
    const int p = k % 3;
    const double* cur = cur_.data();
    const std::vector<std::int32_t>& sites = tripod_boundary_[p];
    TripodKernel::Block& b = *block_;
    std::int32_t index[TripodKernel::block_size];  // entry i is ph.boundary[index[i]]
    for (std::size_t first = 0; first < sites.size(); first += TripodKernel::block_size) {
      const std::size_t last = std::min(sites.size(), first + TripodKernel::block_size);
      int count = 0;
      for (std::size_t s = first; s < last; ++s) {
        Vec3 F;
        if (!take_load(k, p, ph.boundary[sites[s]].cell, cur, sums, F)) continue;
        index[count] = sites[s];
        b.cell[count] = ph.boundary[sites[s]].cell;
        b.fx[count] = F.x();
        b.fy[count] = F.y();
        b.fz[count] = F.z();
        ++count;
      }
      block_rng_.fill(b.r[0], b.r[1], b.r[2], count);
      draw_block(k, b, count);
      for (int i = 0; i < count; ++i)
        for (int m = 0; m < 3; ++m)
          deliver(ph.boundary[index[i]], m, Vec3(b.f[m][0][i], b.f[m][1][i], b.f[m][2][i]), sums);
    }
  }

  // Contact force j of boundary site b: onto its support, or onto the wall.
  void deliver(const BoundarySite& b, int j, const Vec3& f, LayerSums& sums) {
    if (b.target[j] >= 0) {
      add_to(nxt_.data(), b.target[j], f);
    } else {
      sums.wall_normal += f.x() * b.wall_normal[j].x() + f.y() * b.wall_normal[j].y();
      sums.wall_vertical -= f.z();
    }
  }

  // Which boundary sites the `random` rule draws in blocks (tripod_boundary_)
  // and which are split one by one (own_split_boundary_): all of them for the
  // other rules.
  void sort_boundary() {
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
        const bool blocks = par_.rule == Rule::random && is_interior_tripod(sites[i].contacts);
        (blocks ? tripod_boundary_ : own_split_boundary_)[p].push_back(i);
      }
    }
  }

  // A site, and where infeasible() put the far corners of its ring (count
  // 0: not used).
  struct SiteRing {
    int p;
    std::int32_t cell;
    Ring ring;
  };

  // The ring's forces (after a split's first `own` forces) onto the next
  // layer. A ring cell may lie past the zeroed cells (the row beyond the
  // supports'): zeroed first.
  void add_ring(const SiteRing& site, const SplitResult& s, int own) {
    for (int r = 0; r < site.ring.count; ++r) {
      zero_next_through(site.ring.target[r]);
      add_to(nxt_.data(), site.ring.target[r], s.f[own + r]);
    }
  }

  // The rule's split of F over c, with infeasible()'s fallbacks (`site`: the
  // site, for its ring).
  SplitResult split(const Vec3& F, const ContactSet& c, SiteRing* site) {
    SplitResult r;
    switch (par_.rule) {
      case Rule::normal:
        r = split_normal(F, c);
        if (r.ok) return r;
        ++counters_.friction_fallbacks;
        r = split_friction(F, c);
        break;
      case Rule::friction:
        r = split_friction(F, c);
        break;
      case Rule::random: {
        bool fell_back = false;
        r = split_random(F, c, rng_, par_.random_max_tries, fell_back);
        if (fell_back) ++counters_.random_fallbacks;
        break;
      }
      case Rule::qmodel: {
        double q[max_contacts];
        if (c.count == 3) {
          const auto q3 = qmodel_fractions(rng_);
          std::copy(q3.begin(), q3.end(), q);
        } else {
          qmodel_fractions(rng_, c.count, q);
        }
        for (int j = 0; j < c.count; ++j) r.f[j] = q[j] * F;
        return r;
      }
    }
    if (r.ok) return r;
    return infeasible(F, c, site);
  }

  // Where the rule finds no split, in turn: the full Coulomb cones; the wall
  // friction both ways; the cones with the site's ring of base grains added,
  // frictionless there first (so that the ring's forces tilt least), then
  // with friction (site->ring is then set: the split's forces after c's are
  // the ring's); each within every friction limit. Only then a relaxed limit.
  SplitResult infeasible(const Vec3& F, const ContactSet& c, SiteRing* site) {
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

  void finish(CaResult& res) {
    // After the last layer nxt (now swapped into cur_) holds the floor loads.
    const Phase& floor = lat_.phase(par_.layers % 3);
    for (std::int32_t c = 0; c < floor.cells; ++c) {
      const Vec3 f = load_at(cur_.data(), c);
      if (f.isZero(0.0)) continue;
      res.floor_N -= f.z();
      if (opt_.keep_floor) res.floor.push_back({floor.position[c], f});
    }
    for (const auto& l : res.layers) {
      res.weight_N += l.weight_N;
      res.wall_vertical_N += l.wall_vertical_N;
    }
    res.counters = counters_;
    if (par_.surface == Surface::heap) res.surface_offset_m = surface_offset(res);
    for (auto& l : res.layers) l.z_m -= res.surface_offset_m;
  }

  // Heap: a site appears in the first layer below the cone through the apex.
  void build_heap() {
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

  // Depth of the equivalent flat surface (EN 1991-4 §1.5): the missing grains
  // above the heap's slope, as layers of the fullest layer.
  double surface_offset(const CaResult& res) const {
    std::int64_t full = 0;
    for (const auto& l : res.layers) full = std::max(full, l.sites);
    double missing = 0.0;
    for (const auto& l : res.layers) missing += static_cast<double>(full - l.sites);
    return full > 0 ? missing / static_cast<double>(full) * lat_.h() : 0.0;
  }

  const Lattice& lat_;
  const CaParams& par_;
  const CaRunOptions& opt_;
  Rng rng_;
  BlockRng block_rng_;  // the first draws' uniforms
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
  struct PullingSite {
    std::int32_t cell, t0, t2;
  };
  std::vector<PullingSite> pulling_;  // sweep_normal's sites split alone
};

}  // namespace

double CaResult::balance_residual() const {
  return weight_N > 0.0 ? (weight_N - wall_vertical_N - floor_N) / weight_N : 0.0;
}

CaResult run_ca(const Lattice& lattice, const CaParams& params, const CaRunOptions& options) {
  return Sweep(lattice, params, options).run();
}

}  // namespace silo::ca
