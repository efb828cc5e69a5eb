#include "silo/ca/automaton.hpp"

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

inline Vec3 load_at(const double* buf, std::int32_t cell) {
  return Vec3(buf[3 * cell], buf[3 * cell + 1], buf[3 * cell + 2]);
}
inline void add_to(double* buf, std::int32_t cell, const Vec3& f) {
  buf[3 * cell] += f.x();
  buf[3 * cell + 1] += f.y();
  buf[3 * cell + 2] += f.z();
}
inline void clear(double* buf, std::int32_t cell) {
  buf[3 * cell] = buf[3 * cell + 1] = buf[3 * cell + 2] = 0.0;
}

// One run's mutable state: the two load layers, the RNG and the counters.
class Sweep {
 public:
  Sweep(const Lattice& lat, const CaParams& par, const CaRunOptions& opt)
      : lat_(lat),
        par_(par),
        opt_(opt),
        rng_(opt.seed),
        kernel_(lat.interior_contacts(), lat.normal_inverse()) {
    const std::size_t n = 3 * static_cast<std::size_t>(lat.max_cells());
    cur_.assign(n, 0.0);
    nxt_.assign(n, 0.0);
    if (par.surface == Surface::heap) build_heap();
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
    if (opt_.observer) opt_.observer(k, ph, cur_.data());
    LayerSums sums;
    switch (par_.rule) {
      case Rule::normal:
        sweep_blocks<Rule::normal>(k, ph, sums);
        break;
      case Rule::friction:
      case Rule::qmodel:
        sweep_runs(k, ph, sums);
        break;
      case Rule::random:
        sweep_blocks<Rule::random>(k, ph, sums);
        break;
    }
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

  // Interior sites, `friction` and `qmodel`: three material supports at
  // constant offsets.
  void sweep_runs(int k, const Phase& ph, LayerSums& sums) {
    const int p = k % 3;
    double* cur = cur_.data();
    double* nxt = nxt_.data();
    const ContactSet& contacts = lat_.interior_contacts();
    for (const Run& run : ph.runs) {
      for (std::int32_t c = run.begin; c < run.end; ++c) {
        Vec3 F;
        if (!take_load(k, p, c, cur, sums, F)) continue;
        const std::int32_t t0 = run.sup0 + (c - run.begin), t2 = run.sup2 + (c - run.begin);
        const SplitResult s = split(F, contacts);
        add_to(nxt, t0, s.f[0]);
        add_to(nxt, t0 - 1, s.f[1]);
        add_to(nxt, t2, s.f[2]);
      }
    }
  }

  // Interior sites, `normal` and `random`: a block of sites is gathered
  // (SoA), split at once by a vectorised kernel (the frictionless shares, or
  // every site's first random draw), then scattered; a site the kernel
  // rejects is split alone. Random numbers are drawn in site order, so a run
  // is reproducible.
  template <Rule R>
  void sweep_blocks(int k, const Phase& ph, LayerSums& sums) {
    static_assert(R == Rule::normal || R == Rule::random);
    TripodKernel::Block& b = *block_;
    for (const Run& run : ph.runs) {
      for (std::int32_t first = run.begin; first < run.end; first += TripodKernel::block_size) {
        const std::int32_t last = std::min(run.end, first + TripodKernel::block_size);
        const int count = gather<R == Rule::random>(k, first, last, b, sums);
        if constexpr (R == Rule::random)
          kernel_.first_draws(b, count);
        else
          kernel_.frictionless_shares(b, count);
        for (int i = 0; i < count; ++i)
          if (b.accepted[i] == 0.0) split_alone<R>(b, i);
        scatter(run, first, last, b, count);
      }
    }
  }

  // A block entry the kernel rejected: the remaining random draws, or the
  // rule's fallbacks, into b.f.
  template <Rule R>
  void split_alone(TripodKernel::Block& b, int i) {
    const Vec3 F(b.fx[i], b.fy[i], b.fz[i]);
    Vec3 f[3];
    if constexpr (R == Rule::random) {
      redraw(F, f);
    } else {
      const SplitResult s = split(F, lat_.interior_contacts());
      for (int m = 0; m < 3; ++m) f[m] = s.f[m];
    }
    for (int m = 0; m < 3; ++m)
      for (int x = 0; x < 3; ++x) b.f[m][x][i] = f[m][x];
  }

  // A block's contact forces onto the next layer. Site c of a run loads
  // cells t0 = c - begin + sup0, t0 - 1 and t2; in a full block, cell t0
  // takes force 0 of site i and force 1 of site i + 1 in one update.
  void scatter(const Run& run, std::int32_t first, std::int32_t last, const TripodKernel::Block& b,
               int count) {
    double* nxt = nxt_.data();
    const auto add = [nxt](std::int32_t cell, int x, double v) {
      nxt[3 * static_cast<std::ptrdiff_t>(cell) + x] += v;
    };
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
  // three uniforms if `draw`; clears the cells, skips the empty sites above
  // a heap and counts the rest. Locals, not members, in the loop: the stores
  // into b and cur may not alias them.
  template <bool draw>
  int gather(int k, std::int32_t first, std::int32_t last, TripodKernel::Block& b, LayerSums& sums) {
    double* cur = cur_.data();
    const double w_full = par_.grain_weight_N;
    const std::int32_t* appear = par_.surface == Surface::heap ? appear_[k % 3].data() : nullptr;
    Rng rng = rng_;
    double weight = 0.0, vertical = 0.0;
    int count = 0;
    for (std::int32_t c = first; c < last; ++c) {
      const double w = appear != nullptr && k < appear[c] ? 0.0 : w_full;
      double* load = cur + 3 * static_cast<std::ptrdiff_t>(c);
      const double fx = load[0], fy = load[1], fz = load[2] - w;
      load[0] = load[1] = load[2] = 0.0;
      if (w == 0.0 && fx == 0.0 && fy == 0.0 && fz == 0.0) continue;
      weight += w;
      vertical -= fz;
      b.cell[count] = c;
      b.fx[count] = fx;
      b.fy[count] = fy;
      b.fz[count] = fz;
      if constexpr (draw) {
        const std::uint64_t bits = rng.next();
        for (int m = 0; m < 3; ++m) b.r[m][count] = unit21(bits, m);
      }
      ++count;
    }
    rng_ = rng;
    sums.weight += weight;
    sums.vertical += vertical;
    sums.sites += count;
    return count;
  }

  // An interior site whose first draw was rejected: the remaining draws,
  // then the deterministic friction split, then the relaxed one.
  void redraw(const Vec3& F, Vec3* f) {
    if (kernel_.random(F, rng_, par_.random_max_tries - 1, f)) return;
    ++counters_.random_fallbacks;
    const ContactSet& contacts = lat_.interior_contacts();
    SplitResult s = split_friction(F, contacts);
    if (!s.ok) s = infeasible(F, contacts);
    for (int j = 0; j < 3; ++j) f[j] = s.f[j];
  }

  // The load a site passes down (received + own weight); clears the cell for
  // reuse as the next-next layer and counts the site. False for an empty
  // site above a heap.
  bool take_load(int k, int p, std::int32_t cell, double* cur, LayerSums& sums, Vec3& F) const {
    const double w = weight_of(k, p, cell);
    F = load_at(cur, cell) - Vec3(0, 0, w);
    clear(cur, cell);
    if (w == 0.0 && F.isZero(0.0)) return false;
    sums.weight += w;
    sums.vertical -= F.z();
    ++sums.sites;
    return true;
  }

  // Interior sites of the six-support stencil.
  void sweep_six(int k, const Phase& ph, LayerSums& sums) {
    const int p = k % 3;
    double* cur = cur_.data();
    double* nxt = nxt_.data();
    const ContactSet& contacts = lat_.interior_six_contacts();
    for (const SixSite& six : ph.six) {
      Vec3 F;
      if (!take_load(k, p, six.cell, cur, sums, F)) continue;
      const SplitResult s = split(F, contacts);
      for (int j = 0; j < 6; ++j) add_to(nxt, six.target[j], s.f[j]);
    }
  }

  // Sites next to a wall (or across the periodic seam): explicit contacts.
  void sweep_boundary(int k, const Phase& ph, LayerSums& sums) {
    const int p = k % 3;
    double* cur = cur_.data();
    double* nxt = nxt_.data();
    for (const BoundarySite& b : ph.boundary) {
      Vec3 F;
      if (!take_load(k, p, b.cell, cur, sums, F)) continue;
      const SplitResult s = split(F, b.contacts);
      for (int j = 0; j < b.contacts.count; ++j) {
        if (b.target[j] >= 0) {
          add_to(nxt, b.target[j], s.f[j]);
        } else {
          sums.wall_normal += s.f[j].x() * b.wall_normal[j].x() + s.f[j].y() * b.wall_normal[j].y();
          sums.wall_vertical -= s.f[j].z();
        }
      }
    }
  }

  SplitResult split(const Vec3& F, const ContactSet& c) {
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
    return infeasible(F, c);
  }

  SplitResult infeasible(const Vec3& F, const ContactSet& c) {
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
  TripodKernel kernel_;
  std::unique_ptr<TripodKernel::Block> block_ = std::make_unique<TripodKernel::Block>();
  CaCounters counters_;
  std::vector<double> cur_, nxt_;
  std::array<std::vector<std::int32_t>, 3> appear_;
};

}  // namespace

double CaResult::balance_residual() const {
  return weight_N > 0.0 ? (weight_N - wall_vertical_N - floor_N) / weight_N : 0.0;
}

CaResult run_ca(const Lattice& lattice, const CaParams& params, const CaRunOptions& options) {
  return Sweep(lattice, params, options).run();
}

}  // namespace silo::ca
