#include "silo/dem/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "silo/common/error.hpp"

namespace silo::dem {
namespace {

constexpr double kSlabPacking = 0.15;  // solid fraction of a batch in its slab
constexpr int kTries = 200;            // draws per grain before it waits for the next batch

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

void InsertState::save(ByteWriter& out) const {
  out.put(rng);
  out.put(inserted);
  out.put(deferred);
  out.put(last_insert_s);
}

void InsertState::load(ByteReader& in) {
  in.get(rng);
  in.get(inserted);
  in.get(deferred);
  in.get(last_insert_s);
}

Inserter::Inserter(const geometry::SiloSection& section, double height_m, double d_m, double rho_kg_m3,
                   double dt_s, const DemParams& p)
    : section_(section),
      point_(p.insert == "point"),
      sizes_(grain_sizes(p, d_m)),
      r_m_(sizes_.max_radius_m()),
      rho_(rho_kg_m3),
      total_(p.grains),
      v0_(p.insert_speed_m_s) {
  // One size: the volume of the diameter d as always; else the distribution's mean.
  const double v_grain =
      sizes_.one_size() ? pi * (2 * r_m_) * (2 * r_m_) * (2 * r_m_) / 6.0 : sizes_.mean_volume_m3();
  rate_ = p.rate_grains_s ? *p.rate_grains_s : *p.mass_rate_kg_s / (rho_kg_m3 * v_grain);
  const Vec2 c = section.central_point();
  centre_ = Vec2(p.fill_x_m.value_or(c.x()), p.fill_y_m.value_or(c.y()));
  inlet_r_m_ = 0.5 * p.inlet_diameter_m.value_or(6.0 * d_m);
  double area = section.area_m2();
  if (point_) {
    if (!section.contains(centre_) || section.distance_to_wall_m(centre_) < r_m_)
      throw InputError("dem.fill_x = " + num(centre_.x()) + ", dem.fill_y = " + num(centre_.y()) +
                       ": the inlet centre must lie inside the section, a grain radius off the walls");
    area = std::min(area, pi * inlet_r_m_ * inlet_r_m_);
  }
  area_m2_ = area;
  grain_kg_ = rho_kg_m3 * v_grain;
  z_top_m_ = p.insert_height_m.value_or(height_m - r_m_);
  if (z_top_m_ < 3 * d_m || z_top_m_ > height_m + 10 * d_m)
    throw InputError("dem.insert_height = " + num(z_top_m_) + " m: must be in [3 d, silo.height + 10 d] = [" +
                     num(3 * d_m) + ", " + num(height_m + 10 * d_m) + "] m");
  // The smallest batch period of the header comment.
  const double g = gravity_m_s2;
  const double lowest = 2.0 * d_m;  // the slab must stay above this
  for (std::uint64_t k = 1;; ++k) {
    const double t = double(k) * dt_s;
    const double h = v0_ * t + 0.5 * g * t * t;
    if (z_top_m_ - h < lowest) {
      const double h_max = z_top_m_ - lowest;
      const double t_max = (-v0_ + std::sqrt(v0_ * v0_ + 2 * g * h_max)) / g;
      throw InputError((p.rate_grains_s ? "dem.rate = " + num(rate_) + " grains/s"
                                        : "dem.mass_rate = " + num(*p.mass_rate_kg_s) + " kg/s") +
                       ": more than the " + (point_ ? "inlet" : "section") + " (" + num(area) +
                       " m^2) can take from dem.insert_height = " + num(z_top_m_) +
                       " m without overlaps; at most " +
                       num(kSlabPacking * area * h_max / (v_grain * t_max)) + " grains/s");
    }
    if (h >= 2 * r_m_ && rate_ * t * v_grain <= kSlabPacking * area * h) {
      batch_steps_ = k;
      slab_m_ = h;
      break;
    }
  }
}

double Inserter::impact_pressure_Pa(double surface_z_m) const {
  const double drop_m = std::max(0.0, z_top_m_ - 0.5 * slab_m_ - surface_z_m);
  const double v_m_s = std::sqrt(v0_ * v0_ + 2.0 * gravity_m_s2 * drop_m);
  return rate_ * grain_kg_ / area_m2_ * v_m_s;
}

InsertState Inserter::start(std::uint64_t seed) const {
  InsertState s;
  // A stream of its own: other users of the seed do not shift the rain's draws.
  s.rng = Rng(seed ^ 0x7261696e2d64656dULL).state();  // "rain-dem"
  return s;
}

bool Inserter::allowed(const Vec2& xy) const {
  if (point_ && (xy - centre_).squaredNorm() > inlet_r_m_ * inlet_r_m_) return false;
  return section_.contains(xy) && section_.distance_to_wall_m(xy) >= r_m_;
}

Vec2 Inserter::draw_plan(Rng& rng) const {
  if (point_) {
    // Uniform in the disc: radius sqrt(u) R.
    const double rad = inlet_r_m_ * std::sqrt(rng.uniform());
    const double phi = 2.0 * pi * rng.uniform();
    return centre_ + rad * Vec2(std::cos(phi), std::sin(phi));
  }
  const Vec2 lo = section_.bbox_min(), hi = section_.bbox_max();
  const double x = rng.uniform(lo.x(), hi.x());
  return Vec2(x, rng.uniform(lo.y(), hi.y()));
}

void Inserter::before_step(Engine& e, InsertState& s) const {
  if (done(s) || e.steps() % batch_steps_ != 0) return;
  const double t = e.time_s();
  const auto due_total = std::min<std::uint64_t>(total_, static_cast<std::uint64_t>(std::llround(rate_ * t)));
  if (due_total <= s.inserted) return;
  // Grains that a new one could touch: those reaching into the slab.
  const Particles& p = e.grains();
  std::vector<std::pair<Vec3, double>> near;  // centre, radius
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.pos[i].z() + p.radius[i] > z_top_m_ - slab_m_ - r_m_) near.emplace_back(p.pos[i], p.radius[i]);
  Rng rng(0);
  rng.set_state(s.rng);
  for (std::uint64_t n = s.inserted; n < due_total; ++n) {
    bool placed = false;
    const double r = sizes_.draw(rng);  // one size: no draw, the stream as it always was
    for (int k = 0; k < kTries && !placed; ++k) {
      const Vec2 xy = draw_plan(rng);
      const Vec3 c(xy.x(), xy.y(), rng.uniform(z_top_m_ - slab_m_, z_top_m_));
      if (!allowed(xy)) continue;
      placed = true;
      for (const auto& [q, rq] : near)
        if ((q - c).squaredNorm() < (rq + r) * (rq + r)) {
          placed = false;
          break;
        }
      if (placed) {
        e.add_grain(c, Vec3(0, 0, -v0_), r, rho_);
        near.emplace_back(c, r);
      }
    }
    if (!placed) {
      s.deferred += due_total - n;
      break;
    }
    ++s.inserted;
  }
  s.rng = rng.state();
  s.last_insert_s = t;
}

}  // namespace silo::dem
