#include "silo/deposit/analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace silo::deposit {
namespace {

double volume(double r) { return 4.0 / 3.0 * pi * r * r * r; }

// Volume of a sphere (centre height z, radius r) below height h: the cap
// pi t^2 (3r - t) / 3 with t = clamp(h - (z - r), 0, 2r).
double below(double z, double r, double h) {
  const double t = std::clamp(h - (z - r), 0.0, 2.0 * r);
  return pi * t * t * (3.0 * r - t) / 3.0;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

double grain_volume_m3(const Packing& pk) {
  double v = 0.0;
  for (std::size_t i = 0; i < pk.size(); ++i)
    if (pk.is_grain(i)) v += volume(pk.r[i]);
  return v;
}

double equivalent_surface_m(const Packing& pk, const geometry::SiloSection& section,
                            double packing_fraction) {
  return grain_volume_m3(pk) / (section.area_m2() * packing_fraction);
}

BulkStats bulk_stats(const Packing& pk, const ForceResult& f, const geometry::SiloSection& section,
                     double margin_m) {
  BulkStats b;
  b.margin_m = margin_m;
  const double scale = 1.0 - 2.0 * margin_m / section.inscribed_diameter_m();
  if (scale <= 0.0) return b;
  const auto inner = section.scaled(scale, section.inscribed_centre());
  // Plan columns of side margin_m wholly inside `inner`; in each, the region
  // runs from margin_m above the floor to margin_m below the column's highest
  // grain top, so a heap is measured under its own slope.
  const Vec2 lo = section.bbox_min();
  const int nx = std::max(1, static_cast<int>(std::ceil((section.bbox_max().x() - lo.x()) / margin_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil((section.bbox_max().y() - lo.y()) / margin_m)));
  auto column = [&](std::size_t i) {
    const int cx = std::clamp(static_cast<int>((pk.x[i] - lo.x()) / margin_m), 0, nx - 1);
    const int cy = std::clamp(static_cast<int>((pk.y[i] - lo.y()) / margin_m), 0, ny - 1);
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(cx);
  };
  std::vector<double> top(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0.0);
  std::vector<std::uint8_t> valid(top.size(), 0);
  for (int cy = 0; cy < ny; ++cy)
    for (int cx = 0; cx < nx; ++cx) {
      bool in = true;
      for (int k = 0; k < 4; ++k)
        in = in && inner.contains(lo + Vec2((cx + k % 2) * margin_m, (cy + k / 2) * margin_m));
      valid[static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(cx)] = in;
    }
  for (std::size_t i = 0; i < pk.size(); ++i)
    if (pk.is_grain(i)) top[column(i)] = std::max(top[column(i)], pk.z[i] + pk.r[i]);
  double region = 0.0;
  for (std::size_t c = 0; c < top.size(); ++c)
    if (valid[c]) region += margin_m * margin_m * std::max(0.0, top[c] - 2.0 * margin_m);
  double v = 0.0, coord = 0.0;
  for (std::size_t i = 0; i < pk.size(); ++i) {
    if (!pk.is_grain(i)) continue;
    const std::size_t c = column(i);
    if (!valid[c] || pk.z[i] < margin_m || pk.z[i] >= top[c] - margin_m) continue;
    v += volume(pk.r[i]);
    coord += pk.n_support[i] + f.carried[i];
    ++b.grains;
  }
  if (region > 0.0) b.packing_fraction = v / region;
  b.coordination = b.grains > 0 ? coord / static_cast<double>(b.grains) : 0.0;
  return b;
}

namespace {

// An axis-aligned rectangle: four vertices, every edge along x or y.
bool axis_rectangle(const geometry::SiloSection& s) {
  if (s.edges().size() != 4) return false;
  for (const auto& e : s.edges())
    if (std::abs(e.outward_normal.x()) != 1.0 && std::abs(e.outward_normal.y()) != 1.0) return false;
  return true;
}

// The stress distribution factor of a rectangular section (as the DEM's,
// dem/measure.hpp): D_wx, D_wy of sigma_11, 22, 33 per band. Each grain's
// Love-Weber moment from its contacts: a support contact of grain i on s
// with force f (from i on s, along the unit normal n from i to s) adds
// r_i (f_k n_k) to i and r_s (f_k n_k) to a grain s, compressive positive;
// a set's mean stress is its moments over its grains' volume.
template <class BandOf>
void add_distribution_factors(LayerProfile& prof, const Packing& pk, const ForceResult& f,
                              const geometry::SiloSection& section, int nb, const BandOf& band_of) {
  if (!axis_rectangle(section)) return;
  double d = 0.0;
  for (std::size_t i = 0; i < pk.size(); ++i)
    if (pk.is_grain(i)) d = std::max(d, 2.0 * pk.r[i]);
  const Vec2 lo = section.bbox_min() + Vec2(d, d), hi = section.bbox_max() - Vec2(d, d);
  const auto n = static_cast<std::size_t>(nb);
  std::vector<std::array<double, 3>> m(pk.size(), {0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < pk.size(); ++i) {
    if (!pk.is_grain(i)) continue;
    for (int j = 0; j < pk.n_support[i]; ++j) {
      const std::int32_t sup = pk.support[i][static_cast<std::size_t>(j)];
      const Vec3 nrm = contact_normal(pk, section, i, sup);
      const Vec3& fc = f.contact[i][static_cast<std::size_t>(j)];
      const bool grain = sup >= 0 && pk.is_grain(static_cast<std::size_t>(sup));
      for (int k = 0; k < 3; ++k) {
        m[i][static_cast<std::size_t>(k)] += pk.r[i] * fc[k] * nrm[k];
        if (grain)
          m[static_cast<std::size_t>(sup)][static_cast<std::size_t>(k)] +=
              pk.r[static_cast<std::size_t>(sup)] * fc[k] * nrm[k];
      }
    }
  }
  // [band][set][component], set 0 = all, 1 = next to the x-walls, 2 = the y-walls
  std::vector<std::array<std::array<double, 3>, 3>> sum(n, std::array<std::array<double, 3>, 3>{});
  std::vector<std::array<double, 3>> vol(n, {0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < pk.size(); ++i) {
    if (!pk.is_grain(i)) continue;
    const auto k = static_cast<std::size_t>(band_of(pk.z[i]));
    const bool in[3] = {true, pk.x[i] < lo.x() || pk.x[i] > hi.x(), pk.y[i] < lo.y() || pk.y[i] > hi.y()};
    for (std::size_t set = 0; set < 3; ++set) {
      if (!in[set]) continue;
      for (std::size_t c = 0; c < 3; ++c) sum[k][set][c] += m[i][c];
      vol[k][set] += volume(pk.r[i]);
    }
  }
  const char* comp[3] = {"11", "22", "33"};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t set = 1; set < 3; ++set) {
      std::vector<double> col(n);
      for (std::size_t k = 0; k < n; ++k) {
        const double all = vol[k][0] > 0 ? sum[k][0][c] / vol[k][0] : 0.0;
        col[k] = vol[k][set] > 0 && all != 0.0 ? (sum[k][set][c] / vol[k][set]) / all : std::nan("");
      }
      prof.add_column(std::string(set == 1 ? "D_wx_" : "D_wy_") + comp[c], std::move(col));
    }
}

}  // namespace

LayerProfile band_profile(const Packing& pk, const ForceResult& f, const geometry::SiloSection& section,
                          double band_m, double surface_m, double density_kg_m3, double gravity_m_s2) {
  const int nb = std::max(1, static_cast<int>(std::ceil(surface_m / band_m)));
  const double A = section.area_m2(), U = section.perimeter_m();
  auto band_of = [&](double z) {
    return std::clamp(static_cast<int>(std::floor((surface_m - z) / band_m)), 0, nb - 1);
  };
  auto lo = [&](int k) { return std::max(0.0, surface_m - (k + 1) * band_m); };
  // The top band ends at the equivalent surface: the grains above it (the
  // rough top, a heap's cone) would otherwise crowd a band's volume that is
  // not theirs (0.82-0.91 "packing" in the top band).
  auto hi = [&](int k) { return surface_m - k * band_m; };
  std::vector<double> fn(static_cast<std::size_t>(nb)), fv(fn), solid(fn), coord(fn), count(fn), bad(fn);
  for (std::size_t i = 0; i < pk.size(); ++i) {
    if (!pk.is_grain(i)) continue;
    const auto k = static_cast<std::size_t>(band_of(pk.z[i]));
    coord[k] += pk.n_support[i] + f.carried[i];
    bad[k] += f.infeasible_at[i];
    count[k] += 1.0;
    const int k0 = band_of(pk.z[i] + pk.r[i]), k1 = band_of(pk.z[i] - pk.r[i]);
    for (int kk = k0; kk <= k1; ++kk)
      solid[static_cast<std::size_t>(kk)] +=
          below(pk.z[i], pk.r[i], std::min(hi(kk), pk.z[i] + pk.r[i])) - below(pk.z[i], pk.r[i], lo(kk));
  }
  for (const auto& w : f.wall) {
    const auto k = static_cast<std::size_t>(band_of(w.z_m));
    fn[k] += w.f_n_N;
    fv[k] += w.f_v_N;
  }
  LayerProfile prof;
  std::vector<double> phi, cn, inf;
  for (int k = 0; k < nb; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const double h_lo = lo(k), h_hi = std::min(hi(k), surface_m), mid = 0.5 * (h_lo + h_hi);
    const double thick = std::max(h_hi - h_lo, 1e-300);
    prof.rows.push_back({k, surface_m - mid, 0.0, fn[ku] / (U * thick), fv[ku] / (U * thick)});
    phi.push_back(solid[ku] / (A * thick));
    cn.push_back(count[ku] > 0 ? coord[ku] / count[ku] : 0.0);
    inf.push_back(count[ku] > 0 ? bad[ku] / count[ku] : 0.0);
  }
  // p_v at each band centre: exact sums of weights / wall vertical loads above it
  std::vector<std::pair<double, double>> events;  // (height, +weight or -wall vertical)
  events.reserve(pk.size() + f.wall.size());
  for (std::size_t i = 0; i < pk.size(); ++i)
    if (pk.is_grain(i)) events.emplace_back(pk.z[i], density_kg_m3 * volume(pk.r[i]) * gravity_m_s2);
  for (const auto& w : f.wall) events.emplace_back(w.z_m, -w.f_v_N);
  std::sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::size_t e = 0;
  double above = 0.0;
  for (auto& row : prof.rows) {
    const double h = surface_m - row.z_m;
    while (e < events.size() && events[e].first > h) above += events[e++].second;
    row.p_v_Pa = above / A;
  }
  prof.add_column("packing_fraction", std::move(phi));
  prof.add_column("coordination", std::move(cn));
  prof.add_column("infeasible_fraction", std::move(inf));
  add_distribution_factors(prof, pk, f, section, nb, band_of);
  return prof;
}

std::string force_histogram_csv(const ForceResult& f, double width) {
  std::vector<double> mags;
  for (const auto& c : f.contact)
    for (const auto& v : c)
      if (!v.isZero(0.0)) mags.push_back(v.norm());
  std::string out = "f_over_mean_lo,f_over_mean_hi,count,pdf\n";
  if (mags.empty()) return out;
  double mean = 0.0;
  for (double m : mags) mean += m;
  mean /= static_cast<double>(mags.size());
  double mx = 0.0;
  for (double& m : mags) mx = std::max(mx, m /= mean);
  const auto nbins = static_cast<std::size_t>(std::floor(mx / width)) + 1;
  std::vector<std::int64_t> count(nbins, 0);
  for (double m : mags) ++count[std::min(nbins - 1, static_cast<std::size_t>(m / width))];
  for (std::size_t b = 0; b < nbins; ++b)
    out += num(width * static_cast<double>(b)) + "," + num(width * static_cast<double>(b + 1)) + "," +
           std::to_string(count[b]) + "," +
           num(static_cast<double>(count[b]) / (static_cast<double>(mags.size()) * width)) + "\n";
  return out;
}

std::string floor_csv(const ForceResult& f) {
  std::string out = "x_m,y_m,F_z_N\n";
  for (const auto& c : f.floor) out += num(c.x_m) + "," + num(c.y_m) + "," + num(c.f_z_N) + "\n";
  return out;
}

}  // namespace silo::deposit
