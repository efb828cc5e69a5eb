// A LIGGGHTS snapshot as silo dem's measurement sees a bed (liggghts.hpp).
// LIGGGHTS 3.8 takes every mesh wall into one wall fix, so its store_force
// is a grain's total wall force; silo's bands want it per facet. Most wall
// grains touch one facet and take it whole. A grain on several (a corner, a
// wall and the floor) has each facet's normal force from the contact law at
// that facet's overlap (the law LIGGGHTS ran, with silo's constants), and
// the tangential rest T shared as T_k = P_k lambda, (sum_k P_k) lambda = T,
// P_k = I - n_k n_k^T: the least-squares split with each T_k in its facet's
// plane. For a wall and the floor at a right angle it gives the floor the
// horizontal part normal to the wall and the wall the vertical part.

#include <Eigen/Dense>
#include <cmath>
#include <variant>

#include "silo/peer/liggghts.hpp"

namespace silo::peer {
namespace {

// The law's normal force on a grain (r, m, velocity v) from a wall at
// overlap delta along n (wall to grain).
double wall_normal_N(const dem::ContactLaw& law, double r, double m, double delta, const Vec3& v,
                     const Vec3& n) {
  return std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        const dem::PairConstants pc = dem::pair_with_wall(l, r, m);
        const auto co = Law::at(pc, delta);
        return co.f_elastic - co.gamma_n * v.dot(n) - pc.k_cohesion * delta;
      },
      law);
}

struct Touch {
  std::uint32_t facet;
  Vec3 point, normal;  // contact point; unit normal from the wall into the grain
  double delta_m;
};

// The wall force f of a grain on several facets, per facet (header comment).
void split_over_facets(ImportedBed& b, const std::vector<Touch>& touch, const Vec3& f,
                       const dem::ContactLaw& law, double r, double m, const Vec3& v) {
  Vec3 rest = f;
  std::vector<double> normal_N;
  Eigen::Matrix3d sum_p = Eigen::Matrix3d::Zero();
  for (const Touch& t : touch) {
    normal_N.push_back(wall_normal_N(law, r, m, t.delta_m, v, t.normal));
    rest -= normal_N.back() * t.normal;
    sum_p += Eigen::Matrix3d::Identity() - t.normal * t.normal.transpose();
  }
  // Facets of one plane (P_k equal) make sum_p singular along their normal:
  // the pseudo-inverse gives the least-squares lambda then.
  const Vec3 lambda = sum_p.completeOrthogonalDecomposition().solve(rest);
  for (std::size_t k = 0; k < touch.size(); ++k) {
    const Vec3& nk = touch[k].normal;
    b.wall_facet.push_back(touch[k].facet);
    b.wall_force.push_back(normal_N[k] * nk + lambda - nk.dot(lambda) * nk);
    b.wall_point.push_back(touch[k].point);
  }
}

}  // namespace

ImportedBed import_bed(const Snapshot& s, const dem::EngineSetup& setup) {
  const dem::Particles& p = s.grains;
  const dem::Walls& walls = setup.walls;
  ImportedBed b;
  b.moment = s.pair_moment;
  b.wall_offset.push_back(0);
  std::vector<Touch> touch;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& f = s.wall_force[i];
    if (f.squaredNorm() > 0) {
      touch.clear();
      for (std::uint32_t k = 0; k < walls.facet_count(); ++k) {
        const double dist = walls.distance(k, p.pos[i]);
        if (dist >= p.radius[i] || dist <= 0) continue;
        const dem::WallPoint3 w = walls.nearest(k, p.pos[i]);
        touch.push_back({k, w.point, (p.pos[i] - w.point) / dist, p.radius[i] - dist});
      }
      if (touch.empty()) ++b.unplaced;
      if (touch.size() == 1) {
        b.wall_facet.push_back(touch[0].facet);
        b.wall_force.push_back(f);
        b.wall_point.push_back(touch[0].point);
      } else if (touch.size() > 1) {
        ++b.split_grains;
        split_over_facets(b, touch, f, setup.law, p.radius[i], p.mass[i], p.vel[i]);
      }
    }
    for (std::uint32_t e = b.wall_offset.back(); e < b.wall_facet.size(); ++e)
      dem::add_contact_moment(b.moment[i], b.wall_force[e], b.wall_point[e] - p.pos[i]);
    b.wall_offset.push_back(static_cast<std::uint32_t>(b.wall_facet.size()));
  }
  return b;
}

dem::BedSample ImportedBed::view(const Snapshot& s, const dem::Walls& walls, double g) const {
  return {s.grains, moment, wall_offset, wall_facet, wall_force, wall_point, walls, g};
}

}  // namespace silo::peer
