// Sequential deposition: the driver (entry, settle loop, placement, wall
// spheres). The closed-form motion stages are in motion.cpp.

#include "silo/deposit/depositor.hpp"

#include <algorithm>
#include <cmath>

#include "cell_grid.hpp"
#include "silo/common/error.hpp"

namespace silo::deposit {
namespace {

constexpr int kEntryTries = 1000;  // rain: rejection bound for an admissible entry point

Vec2 grid_lo(const geometry::SiloSection& s, double margin) { return s.bbox_min() - Vec2(margin, margin); }
Vec2 grid_hi(const geometry::SiloSection& s, double margin) { return s.bbox_max() + Vec2(margin, margin); }

}  // namespace

void Depositor::Contacts::remove(std::int32_t s) {
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (id[static_cast<std::size_t>(i)] != s)
      id[static_cast<std::size_t>(k++)] = id[static_cast<std::size_t>(i)];
  for (int i = k; i < 3; ++i) id[static_cast<std::size_t>(i)] = kNone;
  n = k;
}

Depositor::Depositor(const geometry::SiloSection& section, const DepositParams& params, std::uint64_t seed)
    : section_(section),
      params_(params),
      rng_(seed),
      grid_(std::make_unique<CellGrid>(grid_lo(section, 4.0 * params.max_radius_m()),
                                       grid_hi(section, 4.0 * params.max_radius_m()),
                                       2.0 * params.max_radius_m())) {
  validate(params_, section_);
  wall_r_ = params_.mean_radius_m();
  r_reach_ = std::max(params_.max_radius_m(), wall_r_);
  if (params_.wall == WallModel::spheres) {
    // Wall spheres of diameter d_w = 2 wall_r_, centres on the boundary pushed
    // outward by wall_r_ (their inner surface touches the wall plane), n =
    // ceil(L / d_w) per edge from its start vertex, so neighbours touch or
    // overlap slightly and no grain of radius > 0.42 wall_r_ passes between.
    for (const auto& e : section_.edges()) {
      const int n = std::max(1, static_cast<int>(std::ceil(e.length_m / (2.0 * wall_r_))));
      for (int i = 0; i < n; ++i)
        wall_ring_.push_back(e.a + e.tangent * (e.length_m * i / n) + e.outward_normal * wall_r_);
    }
  }
  const auto n = static_cast<std::size_t>(std::max<std::int64_t>(params_.grains, 0));
  pk_.reserve(n + n / 8 + 1024);
  grid_->reserve(n + n / 8 + 1024, 1);
}

Depositor::Depositor(Depositor&&) noexcept = default;
Depositor::~Depositor() = default;

std::size_t Depositor::bytes() const { return pk_.bytes() + grid_->bytes(); }

// Wall sphere layers stacked straight up from the floor at spacing d_w, added
// as the packing rises, so there are always layers above any falling grain.
void Depositor::build_walls_to(double z_m) {
  if (params_.wall != WallModel::spheres) return;
  while (walls_to_m_ < z_m) {
    const double z = wall_r_ * (1.0 + 2.0 * wall_layers_);
    for (const auto& w : wall_ring_) {
      const Vec3 c(w.x(), w.y(), z);
      grid_->insert(static_cast<std::int32_t>(pk_.size()), c);
      pk_.push(c, wall_r_, true, {kNone, kNone, kNone}, 0);
      ++stats_.wall_spheres;
    }
    ++wall_layers_;
    walls_to_m_ = z + wall_r_;
  }
}

double Depositor::draw_radius() { return params_.draw(rng_); }

std::optional<std::size_t> Depositor::drop_next() {
  const double r = draw_radius();
  if (params_.fill == Fill::point) return drop(params_.fill_point, r);
  // Rain: uniform over the part of the section where a grain of radius r
  // clears every wall (rejection sampling in the bounding box).
  const Vec2 lo = section_.bbox_min(), hi = section_.bbox_max();
  for (int t = 0; t < kEntryTries; ++t) {
    const double u = rng_.uniform(lo.x(), hi.x());
    const double v = rng_.uniform(lo.y(), hi.y());
    const Vec2 xy(u, v);
    if (section_.contains(xy) && section_.distance_to_wall_m(xy) >= r) return drop(xy, r);
  }
  ++stats_.attempted;
  ++stats_.failed_no_entry;
  return std::nullopt;
}

// One grain: enter above the packing, settle, place (STYLE §1).
std::optional<std::size_t> Depositor::drop(const Vec2& xy, double r) {
  ++stats_.attempted;
  build_walls_to(stats_.top_m + 4.0 * r_reach_);
  Vec3 p(xy.x(), xy.y(), stats_.top_m + r);
  const auto rest = settle(p, r);
  if (!rest) {
    ++stats_.failed_no_rest;
    return std::nullopt;
  }
  if (!section_.contains(Vec2(p.x(), p.y()))) {
    ++stats_.failed_escaped;
    return std::nullopt;
  }
  place(p, r, *rest);
  return pk_.size() - 1;
}

// The stage loop: the number of supports decides the next move.
std::optional<Depositor::Contacts> Depositor::settle(Vec3& p, double r) {
  Contacts c;
  std::int32_t exclude = kNone;  // released contact, ignored by the next fall (tangent, receding)
  for (int step = 0; step < params_.max_roll_steps; ++step) {
    ++stats_.stages;
    Move m{p};
    if (c.n == 0) {
      m = fall(p, r, exclude);
    } else if (c.n == 1) {
      if (is_plane(c.id[0]))
        m.lost = c.id[0];  // on a vertical plane alone: slide down = fall
      else
        m = roll_one(p, r, c.id[0]);
    } else if (c.n == 2) {
      if (is_plane(c.id[0]) && is_plane(c.id[1]))
        m.lost = c.id[0];  // a wall corner: fall along it
      else
        m = roll_two(p, r, c);
    } else {
      m.lost = unstable_of_three(p, c);
      if (m.lost == kNone) return c;
    }
    p = m.p;
    if (m.hit == kFloor) {
      Contacts floor;
      floor.add(kFloor);
      return floor;
    }
    if (m.lost != kNone) {
      c.remove(m.lost);
      exclude = m.lost;
    }
    if (m.hit != kNone) {
      c.add(m.hit);
      exclude = kNone;
    }
  }
  return std::nullopt;
}

void Depositor::place(const Vec3& p, double r, const Contacts& c) {
  grid_->insert(static_cast<std::int32_t>(pk_.size()), p);
  pk_.push(p, r, false, c.id, c.n);
  ++stats_.placed;
  stats_.top_m = std::max(stats_.top_m, p.z() + r);
}

void validate(const DepositParams& p, const geometry::SiloSection& section) {
  if (p.grains <= 0) throw InputError("deposit.grains must be positive");
  if (p.radii.empty()) {
    if (!(p.r_min_m > 0.0) || !(p.r_max_m >= p.r_min_m))
      throw InputError("deposit.r_min, deposit.r_max: need 0 < r_min <= r_max");
  } else {
    for (const auto& c : p.radii)
      if (!(c.radius_m > 0.0) || !(c.weight > 0.0))
        throw InputError("deposit.radii: every radius and weight must be positive");
  }
  if (p.max_roll_steps < 4) throw InputError("deposit.max_roll_steps must be at least 4");
  if (2.0 * p.max_radius_m() >= section.inscribed_diameter_m())
    throw InputError("deposit: the largest grain does not fit in the section");
  if (p.fill == Fill::point &&
      (!section.contains(p.fill_point) || section.distance_to_wall_m(p.fill_point) < p.max_radius_m()))
    throw InputError(
        "deposit.fill_x, deposit.fill_y: the inlet must lie inside the section, at least r_max from the "
        "wall");
}

}  // namespace silo::deposit
