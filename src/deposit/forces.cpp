#include "silo/deposit/forces.hpp"

#include <algorithm>
#include <cmath>

#include "silo/deposit/split.hpp"

namespace silo::deposit {

Vec3 contact_normal(const Packing& pk, const geometry::SiloSection& section, std::size_t i, std::int32_t s) {
  if (s == kFloor) return {0.0, 0.0, -1.0};
  if (is_plane(s)) {
    const Vec2 m = section.edges()[plane_edge(s)].outward_normal;
    return {m.x(), m.y(), 0.0};
  }
  return (pk.centre(static_cast<std::size_t>(s)) - pk.centre(i)).normalized();
}

std::size_t ForceResult::bytes() const {
  return load.capacity() * sizeof(Vec3) + contact.capacity() * sizeof(contact[0]) + carried.capacity() +
         infeasible_at.capacity() + wall.capacity() * sizeof(WallLoad) + floor.capacity() * sizeof(FloorLoad);
}

namespace {

// The split of one grain on three supports (forces.hpp): the rule of `p`,
// split_proportional where it has no answer. `infeasible`: the load lies
// outside the rule's admissible cone (friction: no split; frictionless: c_j < 0).
Triple split_grain(const Vec3& F, const Triple& n, const std::array<double, 3>& mu, const ForceParams& p,
                   bool& infeasible, ForceResult& out) {
  infeasible = false;
  if (p.friction) {
    if (auto f = split_friction(F, n, mu, p.no_lift)) return *f;
    infeasible = true;
  } else if (const auto c = split_normal(F, n)) {
    infeasible = std::min({(*c)[0], (*c)[1], (*c)[2]}) < -1e-12 * F.norm();
    return Triple{(*c)[0] * n[0], (*c)[1] * n[1], (*c)[2] * n[2]};
  } else {
    ++out.singular;
    infeasible = true;
  }
  return split_proportional(F, n);
}

// Counts the contact laws that f breaks (tolerance 1e-12 |F|: round-off of the 3x3 solves).
void count_violations(const Vec3& F, const Triple& n, const std::array<double, 3>& mu, const Triple& f,
                      bool friction, ForceResult& out) {
  const double tol = 1e-12 * F.norm();
  for (std::size_t j = 0; j < 3; ++j) {
    const double fn = f[j].dot(n[j]);
    if (fn < -tol) ++out.tensile;
    if (friction && (f[j] - fn * n[j]).norm() > mu[j] * fn + tol) ++out.over_friction;
    if (f[j].z() > tol) ++out.lifting;
    if (n[j].z() > 0.0) ++out.upward;
  }
}

}  // namespace

ForceResult back_propagate(const Packing& pk, const geometry::SiloSection& section, const ForceParams& p) {
  ForceResult out;
  const std::size_t n = pk.size();
  out.load.assign(n, Vec3::Zero());
  out.contact.assign(n, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  out.carried.assign(n, 0);
  out.infeasible_at.assign(n, 0);
  auto record_wall = [&](const Vec3& at, const Vec3& f) {
    const auto w = section.nearest_wall(Vec2(at.x(), at.y()));
    const Vec2 m = section.edges()[w.edge].outward_normal;
    out.wall.push_back({at.z(), f.x() * m.x() + f.y() * m.y(), -f.z(), static_cast<std::uint32_t>(w.edge)});
    out.wall_vertical_N += -f.z();
  };
  for (std::size_t i = n; i-- > 0;) {
    if (!pk.is_grain(i)) continue;
    const double ri = pk.r[i];
    const double weight = p.density_kg_m3 * 4.0 / 3.0 * pi * ri * ri * ri * p.gravity_m_s2;
    out.weight_N += weight;
    const Vec3 F = out.load[i] + Vec3(0.0, 0.0, -weight);
    out.load[i] = F;
    const auto& sup = pk.support[i];
    if (pk.n_support[i] != 3) {  // on the floor: a rough base takes the whole load
      out.floor.push_back({pk.x[i], pk.y[i], -F.z()});
      out.floor_N += -F.z();
      out.contact[i][0] = F;
      ++out.contacts;
      continue;
    }
    Triple nrm;
    std::array<double, 3> mu{};
    for (std::size_t j = 0; j < 3; ++j) {
      nrm[j] = contact_normal(pk, section, i, sup[j]);
      mu[j] = sup[j] >= 0 && pk.is_grain(static_cast<std::size_t>(sup[j])) ? p.mu : p.mu_w;
    }
    bool infeasible = false;
    const Triple f = split_grain(F, nrm, mu, p, infeasible, out);
    out.infeasible_at[i] = infeasible ? 1 : 0;
    out.infeasible += infeasible ? 1 : 0;
    count_violations(F, nrm, mu, f, p.friction, out);
    for (std::size_t j = 0; j < 3; ++j) {
      out.contact[i][j] = f[j];
      out.max_contact_N = std::max(out.max_contact_N, f[j].norm());
      ++out.contacts;
      const std::int32_t s = sup[j];
      if (s >= 0 && pk.is_grain(static_cast<std::size_t>(s))) {
        out.load[static_cast<std::size_t>(s)] += f[j];
        ++out.carried[static_cast<std::size_t>(s)];
      } else if (s >= 0) {
        out.load[static_cast<std::size_t>(s)] += f[j];
        record_wall(pk.centre(i) + ri * nrm[j], f[j]);
      } else if (is_plane(s)) {
        record_wall(pk.centre(i) + ri * nrm[j], f[j]);
      } else {
        out.floor.push_back({pk.x[i], pk.y[i], -f[j].z()});
        out.floor_N += -f[j].z();
      }
    }
  }
  return out;
}

}  // namespace silo::deposit
