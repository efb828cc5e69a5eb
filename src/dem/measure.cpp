#include "silo/dem/measure.hpp"

#include <algorithm>
#include <cmath>

namespace silo::dem {
namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * pi * r * r * r; }

}  // namespace

double BandGeometry::scale_at(double z_m) const {
  if (z_m >= 0.0 || hopper_height_m <= 0.0) return 1.0;
  const double t = std::clamp(-z_m / hopper_height_m, 0.0, 1.0);
  return 1.0 - (1.0 - bottom_scale) * t;
}

double BandGeometry::volume_below(double z_m) const {
  // frustum of the scale s(z), linear in z: integral of A s^2 dz
  const auto frustum = [&](double za, double zb) {
    const double sa = scale_at(za), sb = scale_at(zb);
    return area_m2 * (zb - za) * (sa * sa + sa * sb + sb * sb) / 3.0;
  };
  const double z_floor = -hopper_height_m;
  if (z_m <= z_floor) return 0.0;
  if (z_m <= 0.0) return frustum(z_floor, z_m);
  return frustum(z_floor, 0.0) + area_m2 * z_m;
}

double BandGeometry::wall_area_between(double z0_m, double z1_m) const {
  double a = 0.0;
  const double top = std::max(z0_m, 0.0);
  if (z1_m > top) a += perimeter_m * (z1_m - top);
  const double lo = std::max(z0_m, -hopper_height_m), hi = std::min(z1_m, 0.0);
  if (hi > lo) a += hopper_slant_perimeter_m * (hi - lo) * 0.5 * (scale_at(lo) + scale_at(hi));
  return a;
}

BandGeometry band_geometry(double area_m2, const Walls& walls) {
  BandGeometry g;
  g.area_m2 = area_m2;
  for (const SideFacet& f : walls.sides) g.perimeter_m += f.length_m;
  g.rectangle = walls.sides.size() == 4;
  if (!walls.sides.empty()) g.rect_lo = g.rect_hi = walls.sides.front().a;
  for (const SideFacet& f : walls.sides) {
    const Vec2 n = f.outward_normal;
    g.rectangle = g.rectangle && (std::abs(n.x()) == 1.0 || std::abs(n.y()) == 1.0);
    g.rect_lo = g.rect_lo.cwiseMin(f.a);
    g.rect_hi = g.rect_hi.cwiseMax(f.a);
  }
  if (walls.hopper.empty()) return g;
  g.hopper_height_m = -walls.floor_z_m;
  const HopperFacet& h0 = walls.hopper.front();
  g.bottom_scale = (h0.bottom[1] - h0.bottom[0]).norm() / (h0.top[1] - h0.top[0]).norm();
  for (const HopperFacet& h : walls.hopper) {
    const double top_len = (h.top[1] - h.top[0]).norm();
    const double nz = h.inward_normal.z();
    g.hopper_slant_perimeter_m += top_len / std::sqrt(1.0 - nz * nz);
  }
  return g;
}

double BandLayout::height_of(int k) const {
  if (k < bands - 1) return band_m;
  return surface_z_m - floor_z_m - band_m * (bands - 1);
}

double BandLayout::depth_of(int k) const { return band_m * k + 0.5 * height_of(k); }

int BandLayout::band_of(double z_m) const {
  const double k = std::floor((surface_z_m - z_m) / band_m);
  if (!(k >= 0.0)) return 0;
  return std::min(static_cast<int>(k), bands - 1);
}

double equivalent_surface_m(const BandGeometry& g, double top_z_m, double solid_m3, double packing) {
  if (!(packing > 0.05)) return top_z_m;
  const double v = solid_m3 / packing;
  double lo = -g.hopper_height_m, hi = top_z_m;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * (1.0 + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (g.volume_below(mid) < v ? lo : hi) = mid;
  }
  return std::min(top_z_m, 0.5 * (lo + hi));
}

BedVolume bed_volume(const Particles& p, double floor_z_m) {
  BedVolume v{floor_z_m, 0.0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    v.top_z_m = std::max(v.top_z_m, p.pos[i].z() + p.radius[i]);
    v.solid_m3 += sphere_volume(p.radius[i]);
  }
  return v;
}

BandLayout make_bands(const Particles& p, const BandGeometry& g, double band_m) {
  BandLayout b;
  b.band_m = band_m;
  b.floor_z_m = -g.hopper_height_m;
  const auto [top, solid] = bed_volume(p, b.floor_z_m);
  // The bulk slab: 0.2 .. 0.8 of the fill height above the floor.
  const double z_lo = b.floor_z_m + 0.2 * (top - b.floor_z_m), z_hi = b.floor_z_m + 0.8 * (top - b.floor_z_m);
  double slab = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.pos[i].z() >= z_lo && p.pos[i].z() < z_hi) slab += sphere_volume(p.radius[i]);
  const double slab_m3 = g.volume_below(z_hi) - g.volume_below(z_lo);
  b.packing_bulk = slab_m3 > 0.0 ? slab / slab_m3 : 0.0;
  // A bed thinner than a few grains has no bulk slab: fall back to the top.
  // Otherwise the level at which the silo's volume below holds V_solid / phi.
  b.surface_z_m = equivalent_surface_m(g, top, solid, b.packing_bulk);
  // Whole bands from the surface down; the remainder (< h) joins the last band,
  // so no band is thinner than h (a sliver at the floor would hold no centres).
  if (g.rectangle) {
    double d = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) d = std::max(d, 2.0 * p.radius[i]);
    b.wall_zones = true;
    b.zone_lo = g.rect_lo + Vec2(d, d);
    b.zone_hi = g.rect_hi - Vec2(d, d);
  }
  b.bands = std::max(1, static_cast<int>(std::floor((b.surface_z_m - b.floor_z_m) / band_m + 1e-9)));
  for (int k = 0; k < b.bands; ++k) {
    const double z1 = b.surface_z_m - band_m * k, z0 = z1 - b.height_of(k);
    b.volume_m3.push_back(g.volume_below(z1) - g.volume_below(z0));
    b.wall_area_m2.push_back(g.wall_area_between(z0, z1));
  }
  return b;
}

BedSample bed_sample(const Engine& engine) {
  const NeighbourLists& l = engine.lists();
  return {engine.grains(), engine.record().moment, l.wall_offset,        l.wall_facet,
          l.wall_force,    l.wall_point,           engine.setup().walls, engine.setup().gravity.norm()};
}

void add_sample(BandSums& s, const BedSample& bed, const BandLayout& layout) {
  const auto nb = static_cast<std::size_t>(layout.bands);
  if (s.samples == 0) {
    for (auto* v :
         {&s.wall_normal_N, &s.wall_vertical_N, &s.solid_m3, &s.s_xx, &s.s_yy, &s.s_zz, &s.v_wx, &s.v_wy})
      v->assign(nb, 0.0);
    s.s_wx.assign(nb, {0.0, 0.0, 0.0});
    s.s_wy.assign(nb, {0.0, 0.0, 0.0});
  }
  const Particles& p = bed.grains;
  const auto& moment = bed.moment;
  const Walls& walls = bed.walls;
  const double g = bed.gravity_m_s2;
  double weight = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    weight += p.mass[i] * g;
    const auto k = static_cast<std::size_t>(layout.band_of(p.pos[i].z()));
    const Vec3& v = p.vel[i];
    s.s_xx[k] += moment[i][0] + p.mass[i] * v.x() * v.x();
    s.s_yy[k] += moment[i][1] + p.mass[i] * v.y() * v.y();
    s.s_zz[k] += moment[i][2] + p.mass[i] * v.z() * v.z();
    s.solid_m3[k] += sphere_volume(p.radius[i]);
    if (layout.wall_zones) {
      const double m[3] = {moment[i][0] + p.mass[i] * v.x() * v.x(), moment[i][1] + p.mass[i] * v.y() * v.y(),
                           moment[i][2] + p.mass[i] * v.z() * v.z()};
      const Vec3& x = p.pos[i];
      auto add = [&](std::array<double, 3>& sum, double& vol) {
        for (int c = 0; c < 3; ++c) sum[c] += m[c];
        vol += sphere_volume(p.radius[i]);
      };
      if (x.x() < layout.zone_lo.x() || x.x() > layout.zone_hi.x()) add(s.s_wx[k], s.v_wx[k]);
      if (x.y() < layout.zone_lo.y() || x.y() > layout.zone_hi.y()) add(s.s_wy[k], s.v_wy[k]);
    }
    for (std::uint32_t e = bed.wall_offset[i]; e < bed.wall_offset[i + 1]; ++e) {
      const Vec3& f = bed.wall_force[e];  // on the grain
      const std::size_t facet = bed.wall_facet[e];
      if (walls.is_floor(facet)) {
        s.floor_N += f.z();
        continue;
      }
      const Vec3 n = walls.outward_normal(facet);
      const double normal = -f.dot(n);  // force on the wall, outward
      // the frictional traction: vertical on a side wall, down the slope on a hopper facet
      Vec3 down = Vec3(0, 0, -1) - n.z() * n;
      down /= down.norm();
      const double traction = -(f + normal * n).dot(down);
      const auto kw = static_cast<std::size_t>(layout.band_of(bed.wall_point[e].z()));
      s.wall_normal_N[kw] += normal;
      s.wall_vertical_N[kw] += traction;
      s.wall_normal_N_total += normal;
      s.wall_vertical_N_total += f.z();
    }
  }
  s.weight_N = weight;
  ++s.samples;
}

LayerProfile band_profile(const BandSums& s, const BandLayout& layout) {
  LayerProfile out;
  const double ns = std::max(1, s.samples);
  std::vector<double> sigma_h, k_stress, k_wall, packing;
  for (int k = 0; k < layout.bands; ++k) {
    const auto u = static_cast<std::size_t>(k);
    const double vol = layout.volume_m3[u], wall = layout.wall_area_m2[u];
    LayerRow r;
    r.layer = k;
    r.z_m = layout.depth_of(k);
    r.p_v_Pa = s.s_zz[u] / (ns * vol);
    r.p_h_Pa = wall > 0.0 ? s.wall_normal_N[u] / (ns * wall) : 0.0;
    r.p_w_Pa = wall > 0.0 ? s.wall_vertical_N[u] / (ns * wall) : 0.0;
    out.rows.push_back(r);
    sigma_h.push_back(0.5 * (s.s_xx[u] + s.s_yy[u]) / (ns * vol));
    k_stress.push_back(r.p_v_Pa > 0 ? sigma_h.back() / r.p_v_Pa : 0.0);
    k_wall.push_back(r.p_v_Pa > 0 ? r.p_h_Pa / r.p_v_Pa : 0.0);
    packing.push_back(s.solid_m3[u] / (ns * vol));
  }
  out.add_column("sigma_h_Pa", sigma_h);
  out.add_column("K_stress", k_stress);
  out.add_column("K_wall", k_wall);
  out.add_column("packing", packing);
  if (!layout.wall_zones) return out;
  const char* comp[3] = {"11", "22", "33"};
  for (int c = 0; c < 3; ++c) {
    std::vector<double> dx, dy;
    for (int k = 0; k < layout.bands; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const double all = (c == 0 ? s.s_xx[u] : c == 1 ? s.s_yy[u] : s.s_zz[u]) / s.solid_m3[u];
      auto factor = [&](const std::array<double, 3>& m, double v) {
        return v > 0.0 && all != 0.0 && std::isfinite(all) ? (m[c] / v) / all : std::nan("");
      };
      dx.push_back(factor(s.s_wx[u], s.v_wx[u]));
      dy.push_back(factor(s.s_wy[u], s.v_wy[u]));
    }
    out.add_column(std::string("D_wx_") + comp[c], dx);
    out.add_column(std::string("D_wy_") + comp[c], dy);
  }
  return out;
}

}  // namespace silo::dem
