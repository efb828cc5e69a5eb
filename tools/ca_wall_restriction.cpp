// Why the smooth wall is not made exact by restricting the splits above it
// (docs/ca.md, "Smooth wall"). A load can be carried within the friction
// limits at every site if every force a grain may send along contact j lies
// in the cone its receiver can carry. Narrowing each sender's tau interval
// to the values that satisfy this, layer by layer from the floor up (the
// phases repeat, so the intervals converge to the tightest ones any tall silo
// needs), shows how far the restriction reaches: printed per sweep, and the
// share of sites whose interval then excludes the frictionless tau = 0.
//
// usage: build/release/tools/bench/ca_wall_restriction [D_m=0.5] [d_m=0.02]
//        [shape: 0 circle | 1 square] [phi_deg=30] [phi_w_deg=20]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "silo/ca/lattice.hpp"
#include "silo/geometry/shapes.hpp"

using namespace silo;
using namespace silo::ca;

namespace {

struct Site {
  bool used = false;
  ContactSet c;
  std::array<std::int32_t, max_contacts> target{};
};

// The facets m (m . x >= 0 on the cone) of the cone spanned by a site's
// friction fans.
void cone_facets(const ContactSet& c, std::vector<Vec3>& out) {
  std::vector<Vec3> g;
  for (int k = 0; k < c.count; ++k) {
    g.push_back((c.n[k] + c.tau_lo[k] * c.t[k]).normalized());
    if (c.tau_hi[k] != c.tau_lo[k]) g.push_back((c.n[k] + c.tau_hi[k] * c.t[k]).normalized());
  }
  out.clear();
  for (std::size_t a = 0; a < g.size(); ++a)
    for (std::size_t b = a + 1; b < g.size(); ++b) {
      Vec3 m = g[a].cross(g[b]);
      if (m.norm() < 1e-12) continue;
      m.normalize();
      bool pos = true, neg = true;
      for (const Vec3& x : g) {
        pos &= m.dot(x) >= -1e-12;
        neg &= m.dot(x) <= 1e-12;
      }
      if (pos) out.push_back(m);
      if (neg) out.push_back(-m);
    }
}

}  // namespace

int main(int argc, char** argv) {
  const double D = argc > 1 ? std::atof(argv[1]) : 0.5, d = argc > 2 ? std::atof(argv[2]) : 0.02;
  const int shape = argc > 3 ? std::atoi(argv[3]) : 0;
  const double phi = argc > 4 ? std::atof(argv[4]) : 30, phi_w = argc > 5 ? std::atof(argv[5]) : 20;
  LatticeOptions o;
  o.grain_diameter_m = d;
  o.mu = std::tan(phi * pi / 180);
  o.mu_w = std::tan(phi_w * pi / 180);
  o.wall = WallMode::smooth;
  const Lattice lat(shape == 0 ? geometry::make_circle(D, 64) : geometry::make_rectangle(D, D), o);
  std::array<std::vector<Site>, 3> S;
  for (int p = 0; p < 3; ++p) {
    const Phase& ph = lat.phase(p);
    S[p].resize(ph.cells);
    for (const Run& r : ph.runs)
      for (std::int32_t c = r.begin; c < r.end; ++c) {
        Site& s = S[p][c];
        s.used = true;
        s.c = lat.interior_contacts();
        s.target = {r.sup0 + (c - r.begin), r.sup0 + (c - r.begin) - 1, r.sup2 + (c - r.begin)};
      }
    for (const BoundarySite& b : ph.boundary) S[p][b.cell] = {true, b.contacts, b.target};
  }
  std::vector<std::vector<Vec3>> facets;
  int p = 2;  // senders; their receivers are phase p + 1, one layer down
  for (int sweep = 0; sweep < 3000; ++sweep, p = (p + 2) % 3) {
    const int q = (p + 1) % 3;
    facets.assign(S[q].size(), {});
    for (std::size_t c = 0; c < S[q].size(); ++c)
      if (S[q][c].used) cone_facets(S[q][c].c, facets[c]);
    double change = 0.0;
    long sites = 0, restricted = 0, zero_excluded = 0, empty = 0;
    for (Site& s : S[p]) {
      if (!s.used) continue;
      ++sites;
      bool narrowed = false, excluded = false;
      for (int j = 0; j < s.c.count; ++j) {
        if (s.target[j] < 0) continue;  // a wall takes anything
        double lo = s.c.tau_lo[j], hi = s.c.tau_hi[j];
        for (const Vec3& m : facets[s.target[j]]) {
          const double c0 = m.dot(s.c.n[j]) + 1e-12, c1 = m.dot(s.c.t[j]);
          if (c1 > 0) lo = std::max(lo, -c0 / c1);
          if (c1 < 0) hi = std::min(hi, -c0 / c1);
          if (c1 == 0 && c0 < 0) hi = lo - 1;
        }
        if (lo > hi) {
          ++empty;
          lo = hi = 0.0;
        }
        change = std::max({change, lo - s.c.tau_lo[j], s.c.tau_hi[j] - hi});
        s.c.tau_lo[j] = lo;
        s.c.tau_hi[j] = hi;
        narrowed |= lo > -s.c.mu[j] + 1e-9 || hi < s.c.mu[j] - 1e-9;
        excluded |= lo > 0.0 || hi < 0.0;
      }
      restricted += narrowed;
      zero_excluded += excluded;
    }
    if (sweep % 100 == 0 || change == 0.0)
      std::printf(
          "sweep %4d (phase %d): largest change %.3g; narrowed %ld of %ld sites, tau = 0 excluded at %ld, "
          "empty intervals %ld\n",
          sweep, p, change, restricted, sites, zero_excluded, empty);
    if (change == 0.0 && sweep > 6) break;
  }
}
