#include "box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "silo/common/rng.hpp"
#include "silo/dem/filling.hpp"

namespace silo::element {
namespace {

const Vec3 kInward[kFaces] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

std::size_t axis_of(std::size_t f) { return f / 2; }
std::size_t opposite(std::size_t f) { return f ^ 1u; }

dem::Engine make_engine(const dem::DemParams& p, double d_m, double rho, std::uint64_t grains, double mu,
                        double& t_contact_s, double& solid_m3) {
  dem::DemParams q = p;
  q.grains = grains;
  dem::EngineSetup s = dem::make_engine_setup(d_m, rho, q, t_contact_s);
  s.gravity = Vec3::Zero();
  const RadiusDistribution sizes = dem::grain_sizes(q, d_m);
  const double r_max = sizes.max_radius_m();
  // Sites 1.5 largest diameters apart, each jittered by less than the gap:
  // no grain starts overlapping another, and the lattice is broken up.
  const double a = 3.0 * r_max, jitter = 0.45 * (a - 2.0 * r_max);
  const auto n = static_cast<std::uint64_t>(std::ceil(std::cbrt(double(grains))));
  const std::uint64_t nz = (grains + n * n - 1) / (n * n);
  Rng rng(q.seed ^ 0x656c656d656e7473ULL);  // "elements"
  dem::Particles g;
  for (std::uint64_t k = 0, placed = 0; k < nz; ++k)
    for (std::uint64_t j = 0; j < n; ++j)
      for (std::uint64_t i = 0; i < n && placed < grains; ++i, ++placed) {
        const Vec3 x((double(i) + 0.5) * a + rng.uniform(-jitter, jitter),
                     (double(j) + 0.5) * a + rng.uniform(-jitter, jitter),
                     (double(k) + 0.5) * a + rng.uniform(-jitter, jitter));
        const double v0 = q.initial_speed_m_s;
        const Vec3 v(rng.uniform(-v0, v0), rng.uniform(-v0, v0), rng.uniform(-v0, v0));
        const double r = sizes.draw(rng);
        g.add(x, v, r, rho);
        solid_m3 += 4.0 / 3.0 * pi * r * r * r;
      }
  const Vec3 hi(double(n) * a, double(n) * a, double(nz) * a);
  s.walls.floor = false;
  for (std::size_t f = 0; f < kFaces; ++f) {
    dem::PlaneWall w;
    w.inward_normal = kInward[f];
    w.offset_m = f % 2 == 0 ? 0.0 : -hi[static_cast<Eigen::Index>(axis_of(f))];
    s.walls.planes.push_back(w);
  }
  s.domain_min = Vec3::Constant(-a);
  s.domain_max = hi + Vec3::Constant(a);
  dem::Engine e(std::move(s), std::move(g));
  e.set_friction(mu, 0.0);
  return e;
}

}  // namespace

Box::Box(const dem::DemParams& p, double d_m, double rho_kg_m3, std::uint64_t grains, double mu)
    : engine_(make_engine(p, d_m, rho_kg_m3, grains, mu, t_contact_s_, solid_volume_m3_)),
      d_m_(d_m),
      rho_(rho_kg_m3) {}

std::array<double, 3> Box::lengths_m() const {
  const auto& pl = engine_.setup().walls.planes;
  return {-pl[x_hi].offset_m - pl[x_lo].offset_m, -pl[y_hi].offset_m - pl[y_lo].offset_m,
          -pl[z_hi].offset_m - pl[z_lo].offset_m};
}

std::array<double, kFaces> Box::face_stress_Pa() const {
  const auto l = lengths_m();
  const std::vector<Vec3> f = engine_.facet_forces();
  const std::size_t first = engine_.setup().walls.first_plane();
  std::array<double, kFaces> s{};
  for (std::size_t k = 0; k < kFaces; ++k) {
    const std::size_t ax = axis_of(k);
    const double area = l[(ax + 1) % 3] * l[(ax + 2) % 3];
    s[k] = f[first + k].dot(kInward[k]) / area;
  }
  return s;
}

BoxMeasure Box::measure() const {
  BoxMeasure m;
  const dem::Engine& e = engine_;
  m.time_s = e.time_s();
  m.face_Pa = face_stress_Pa();
  m.length_m = lengths_m();
  const double volume = m.length_m[0] * m.length_m[1] * m.length_m[2];
  m.packing = solid_volume_m3_ / volume;
  m.unbalanced = e.unbalanced_force_ratio();
  const dem::Particles& g = e.grains();
  const dem::GrainRecord& rec = e.record();
  std::array<double, 6> sum{};
  std::uint64_t contacts = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3& v = g.vel[i];
    const double mv[6] = {v.x() * v.x(), v.y() * v.y(), v.z() * v.z(),
                          v.x() * v.y(), v.x() * v.z(), v.y() * v.z()};
    for (int k = 0; k < 6; ++k)
      sum[k] += g.mass[i] * mv[k] + (i < rec.moment.size() ? rec.moment[i][k] : 0.0);
    if (i < rec.contacts.size()) contacts += rec.contacts[i];
  }
  for (int k = 0; k < 6; ++k) m.love_weber_Pa[k] = sum[k] / volume;
  m.coordination = double(contacts) / double(std::max<std::size_t>(1, g.size()));
  // Mean overlap of the touching grain pairs, and the antisymmetric part of
  // sum_c f_c (x_c - x_p)^T: a pair adds f (x_j - x_i)^T whatever its
  // contact point, a wall contact f (x_c - x_i)^T; it is the sum of the
  // contact torques, zero when every grain is in moment balance.
  const dem::NeighbourLists& l = e.lists();
  double overlap = 0.0;
  std::uint64_t touching = 0;
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i + 1 < l.offset.size(); ++i) {
    for (std::uint32_t k = l.offset[i]; k < l.offset[i + 1]; ++k) {
      const std::size_t j = l.partner[k];
      const double delta = g.radius[i] + g.radius[j] - (g.pos[i] - g.pos[j]).norm();
      if (delta > 0.0) overlap += delta, ++touching;
      if (l.touching[k] == dem::Touch::yes) moment += l.force[k] * (g.pos[j] - g.pos[i]).transpose();
    }
    for (std::uint32_t k = l.wall_offset[i]; k < l.wall_offset[i + 1]; ++k)
      moment += l.wall_force[k] * (l.wall_point[k] - g.pos[i]).transpose();
  }
  m.overlap_d = touching ? overlap / double(touching) / d_m_ : 0.0;
  const Eigen::Matrix3d anti = 0.5 * (moment - moment.transpose()) / volume;
  m.asymmetry_Pa = anti.cwiseAbs().maxCoeff();
  return m;
}

void Box::drive(const Drives& drives, double eps_cap_1_s) {
  const auto l = lengths_m();
  const auto stress = face_stress_Pa();
  for (std::size_t f = 0; f < kFaces; ++f) {
    const Drive& d = drives[f];
    const double share = drives[opposite(f)].mode == Drive::fixed ? 1.0 : 0.5;
    double rate = 0.0;
    if (d.mode == Drive::stress)
      rate = eps_cap_1_s * std::clamp(gain_ * (d.value - stress[f]) / d.value, -1.0, 1.0);
    if (d.mode == Drive::strain_rate) rate = d.value;
    engine_.set_plane_speed(f, share * rate * l[axis_of(f)]);
  }
}

bool Box::run(const Drives& drives, double eps_cap_1_s, double max_time_s,
              const std::function<bool()>& check_next, const std::function<bool(const BoxMeasure&)>& done) {
  const double end_s = engine_.time_s() + max_time_s;
  while (engine_.time_s() < end_s) {
    drive(drives, eps_cap_1_s);
    const bool check = check_next();
    engine_.step(check);
    if (check && done(measure())) {
      stop_planes();
      return true;
    }
  }
  stop_planes();
  return false;
}

void Box::stop_planes() {
  for (std::size_t f = 0; f < kFaces; ++f) engine_.set_plane_speed(f, 0.0);
}

bool Box::at_rest(const Drives& drives, const BoxMeasure& m, double tolerance, double unbalanced) {
  for (std::size_t f = 0; f < kFaces; ++f)
    if (drives[f].mode == Drive::stress &&
        !(std::abs(m.face_Pa[f] - drives[f].value) <= tolerance * drives[f].value))
      return false;
  return m.unbalanced < unbalanced;
}

bool rest_isotropic(Box& box, double stress_Pa, double cap_1_s, const ElementParams& e, double unbalanced) {
  Drives all;
  for (auto& d : all) d = {Drive::stress, stress_Pa};
  return box.run(all, cap_1_s, e.max_time_s, box.every(100),
                 [&](const BoxMeasure& m) { return Box::at_rest(all, m, e.tolerance, unbalanced); });
}

Preparation prepare(Box& box, double stress_Pa, const dem::DemParams& p, const ElementParams& e) {
  const double mu_prep = e.prep_friction.value_or(p.friction), mu_test = p.friction;
  const double unbalanced = p.settle_unbalanced;
  Preparation out;
  out.stress_Pa = stress_Pa;
  out.friction = mu_prep;
  const double cap = strain_rate_at(e.prep_inertial_number, box.d_m(), box.rho_kg_m3(), stress_Pa);
  const std::uint64_t start = box.engine().steps();
  box.set_gain(kPreparationGain);
  out.converged = rest_isotropic(box, stress_Pa, cap, e, unbalanced);
  box.engine().set_friction(mu_test, 0.0);
  box.set_gain(kLoadingGain);
  if (mu_test != mu_prep && out.converged) {
    // At the test's friction the contacts' springs are capped anew: let the
    // sample come to rest again under the same stress, at the loading cap.
    const double slow = strain_rate_at(e.inertial_number, box.d_m(), box.rho_kg_m3(), stress_Pa);
    out.converged = rest_isotropic(box, stress_Pa, slow, e, unbalanced);
  }
  out.steps = box.engine().steps() - start;
  out.at_end = box.measure();
  return out;
}

}  // namespace silo::element
