#include "silo/ca/split_rules.hpp"

#include "random_split.hpp"
#include "rules.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "silo/common/error.hpp"
#include "silo/common/keywords.hpp"

namespace silo::ca {
namespace {

// Coefficients a with a0 d0 + a1 d1 + a2 d2 = F by Cramer's rule; false if
// the three directions are (nearly) coplanar.
bool solve3(const Vec3& d0, const Vec3& d1, const Vec3& d2, const Vec3& F, double a[3]) {
  const Vec3 c12 = d1.cross(d2);
  const double det = d0.dot(c12);
  const double scale = d0.norm() * d1.norm() * d2.norm();
  if (!(std::abs(det) > 1e-12 * scale)) return false;
  const double inv = 1.0 / det;
  a[0] = F.dot(c12) * inv;
  a[1] = F.dot(d2.cross(d0)) * inv;
  a[2] = F.dot(d0.cross(d1)) * inv;
  return true;
}

// Round-off allowance for "non-negative": a coefficient of -1e-14 |F| on a
// load that lies exactly on a cone face is a feasible solution, not tension.

}  // namespace

void ContactSet::add(const Vec3& normal, double friction) {
  const Vec3 ez(0, 0, 1);
  Vec3 tangent = ez - ez.dot(normal) * normal;
  const double len = tangent.norm();
  // A vertical normal has no vertical plane of its own: any horizontal
  // tangent would do; it never occurs for lattice or wall contacts.
  tangent = len > 1e-15 ? Vec3(tangent / len) : Vec3(1, 0, 0);
  n[count] = normal;
  t[count] = tangent;
  mu[count] = friction;
  tau_lo[count] = -friction;
  tau_hi[count] = friction;
  ++count;
  if (count == 3) {
    for (int j = 0; j < 3; ++j) {
      const int k = (j + 1) % 3, l = (j + 2) % 3;
      pair_cross[4 * j] = n[k].cross(n[l]);
      pair_cross[4 * j + 1] = t[k].cross(n[l]);
      pair_cross[4 * j + 2] = n[k].cross(t[l]);
      pair_cross[4 * j + 3] = t[k].cross(t[l]);
    }
    for (int m = 0; m < 4; ++m) {
      det_coef[m] = n[0].dot(pair_cross[m]);
      det_coef[4 + m] = t[0].dot(pair_cross[m]);
    }
    orientation = n[0].dot(n[1].cross(n[2])) > 0.0 ? 1.0 : -1.0;
  }
}

void ContactSet::add_wall(const Vec3& normal, double friction) {
  add(normal, friction);
  tau_hi[count - 1] = 0.0;
}

namespace {

// More than three contacts (the six-support stencil): the frictionless split
// is not unique; take the one of least sum of squared magnitudes weighted by
// 1/w_j, a = W N^T (N W N^T)^-1 F (w = 1: the minimum-norm split). Exact to
// round-off; ok only if every a_j >= 0 and none exceeds the amplification cap.
bool split_weighted(const Vec3& F, const ContactSet& c, const std::array<Vec3, max_contacts>& dir,
                    const double* w, double cap, SplitResult& r) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  for (int j = 0; j < c.count; ++j) G += w[j] * dir[j] * dir[j].transpose();
  if (!(std::abs(G.determinant()) > 1e-12)) return false;
  const Vec3 y = G.inverse() * F;
  const double tol = -negative_tolerance * F.norm();
  for (int j = 0; j < c.count; ++j) {
    const double a = w[j] * dir[j].dot(y);
    if (a < tol || a * dir[j].norm() > cap) return false;
    r.f[j] = a * dir[j];
  }
  r.ok = true;
  return true;
}

}  // namespace

SplitResult split_normal(const Vec3& F, const ContactSet& c) {
  SplitResult r;
  if (c.count > 3) {
    const double w[max_contacts] = {1, 1, 1, 1, 1, 1, 1};
    split_weighted(F, c, c.n, w, max_amplification * F.norm(), r);
    return r;
  }
  if (c.count != 3) return r;
  double a[3];
  if (!solve3(c.n[0], c.n[1], c.n[2], F, a)) return r;
  const double tol = -negative_tolerance * F.norm();
  if (a[0] < tol || a[1] < tol || a[2] < tol) return r;
  const double limit = max_amplification * F.norm();
  if (a[0] > limit || a[1] > limit || a[2] > limit) return r;
  for (int j = 0; j < 3; ++j) r.f[j] = a[j] * c.n[j];
  r.ok = true;
  return r;
}

namespace {

// The min-max choice among candidate splits: the smallest largest contact
// force wins; candidates within tie_tolerance of the best are ties. A tie is
// a symmetric situation (mirror-image candidates); any pick would break the
// symmetry, so the tied candidates are averaged, which keeps the split exact
// and admissible (the admissible set is convex).
class MinMaxSplit {
 public:
  MinMaxSplit(int contacts, double load) : count_(contacts), cap_(max_amplification * load) {}

  // A candidate exact split f (contacts beyond count_ zero); one above the
  // amplification cap is refused.
  void offer(const std::array<Vec3, max_contacts>& f) {
    double largest = 0.0;
    for (int j = 0; j < count_; ++j) largest = std::max(largest, f[j].norm());
    if (largest > cap_) return;
    if (largest < best_max_ * (1.0 - tie_tolerance)) {
      best_max_ = largest;
      best_.f = f;
      best_.ok = true;
      ties_ = 1;
    } else if (largest <= best_max_ * (1.0 + tie_tolerance)) {
      for (int j = 0; j < count_; ++j) best_.f[j] += f[j];  // averaged in result()
      ++ties_;
    }
  }
  SplitResult result() {
    if (ties_ > 1)
      for (int j = 0; j < count_; ++j) best_.f[j] /= ties_;
    return best_;
  }

 private:
  static constexpr double tie_tolerance = 1e-9;
  int count_;
  double cap_;
  double best_max_ = std::numeric_limits<double>::infinity();
  int ties_ = 0;
  SplitResult best_;
};

}  // namespace

SplitResult split_friction(const Vec3& F, const ContactSet& c) {
  const double Fn = F.norm();
  if (Fn == 0.0) {
    SplitResult zero;
    for (int j = 0; j < c.count; ++j) zero.f[j] = Vec3::Zero();
    zero.ok = true;
    return zero;
  }
  const int K = c.count;
  const double tol = -negative_tolerance * Fn;
  if (K == 3) {
    // The seed's rule read literally: one contact at the full friction angle
    // (either sense), the other two frictionless, their magnitudes following
    // from equilibrium: six candidates.
    MinMaxSplit seed(3, Fn);
    for (int j = 0; j < 3; ++j)
      for (double tau : {c.tau_lo[j], c.tau_hi[j]}) {
        if (tau == 0.0) continue;
        Vec3 d[3] = {c.n[0], c.n[1], c.n[2]};
        d[j] += tau * c.t[j];
        double a[3];
        if (!solve3(d[0], d[1], d[2], F, a) || a[0] < tol || a[1] < tol || a[2] < tol) continue;
        std::array<Vec3, max_contacts> f = SplitResult{}.f;
        for (int k = 0; k < 3; ++k) f[k] = a[k] * d[k];
        seed.offer(f);
      }
    const SplitResult r = seed.result();
    if (r.ok) return r;
  }
  // Every contact at either friction limit: the basic solutions on three of
  // the 2K generators of the friction fans.
  std::array<Vec3, 2 * max_contacts> g;
  std::array<int, 2 * max_contacts> owner{};
  for (int j = 0; j < K; ++j) {
    g[2 * j] = c.n[j] + c.tau_hi[j] * c.t[j];
    g[2 * j + 1] = c.n[j] + c.tau_lo[j] * c.t[j];
    owner[2 * j] = owner[2 * j + 1] = j;
  }
  const int G = 2 * K;
  MinMaxSplit basic(K, Fn);
  for (int p = 0; p < G; ++p)
    for (int q = p + 1; q < G; ++q)
      for (int s = q + 1; s < G; ++s) {
        double a[3];
        if (!solve3(g[p], g[q], g[s], F, a)) continue;
        if (a[0] < tol || a[1] < tol || a[2] < tol) continue;
        std::array<Vec3, max_contacts> f = SplitResult{}.f;
        f[owner[p]] += a[0] * g[p];
        f[owner[q]] += a[1] * g[q];
        f[owner[s]] += a[2] * g[s];
        basic.offer(f);
      }
  SplitResult best = basic.result();
  if (!best.ok && K == 1) {
    // One contact: feasible only if F lies in its fan, F = a+ g+ + a- g-.
    const Vec3& gp = g[0];
    const Vec3& gm = g[1];
    const Vec3 nrm = gp.cross(gm);
    if (std::abs(F.dot(nrm)) <= 1e-12 * Fn * nrm.norm()) {
      // Solve in the plane by least squares.
      const double a11 = gp.dot(gp), a12 = gp.dot(gm), a22 = gm.dot(gm);
      const double b1 = gp.dot(F), b2 = gm.dot(F);
      const double det = a11 * a22 - a12 * a12;
      const double ap = (b1 * a22 - b2 * a12) / det, am = (a11 * b2 - a12 * b1) / det;
      if (ap >= tol && am >= tol) {
        best.f[0] = F;  // the single contact carries the whole load exactly
        best.ok = true;
      }
    }
  }
  return best;
}

SplitResult split_random(const Vec3& F, const ContactSet& c, Rng& rng, int max_tries, bool& fell_back) {
  fell_back = false;
  SplitResult r;
  if (c.count > 3) {
    // Six supports: random mobilised friction and random weights w_j in
    // (0, 1]; the weighted least-squares split then picks an exact solution
    // among the many, accepted if no contact pulls.
    for (int attempt = 0; attempt < max_tries; ++attempt) {
      std::array<Vec3, max_contacts> dir;
      double w[max_contacts];
      for (int j = 0; j < c.count; ++j) {
        dir[j] = c.n[j] + rng.uniform(c.tau_lo[j], c.tau_hi[j]) * c.t[j];
        w[j] = 1.0 - rng.uniform();
      }
      if (split_weighted(F, c, dir, w, max_amplification * F.norm(), r)) return r;
    }
    fell_back = true;
    return split_friction(F, c);
  }
  if (c.count != 3) {
    fell_back = true;
    return split_friction(F, c);
  }
  Vec3 f[3];
  if (random_tripod_draws(F, c, rng, max_tries, f)) {
    std::copy(f, f + 3, r.f.begin());
    r.ok = true;
    return r;
  }
  fell_back = true;
  return split_friction(F, c);
}

SplitResult split_wall_reversed(const Vec3& F, const ContactSet& c) {
  ContactSet two_sided = c;
  bool widened = false;
  for (int j = 0; j < c.count; ++j)
    if (c.is_smooth_wall(j) && (c.tau_hi[j] < c.mu[j] || c.tau_lo[j] > -c.mu[j])) {
      two_sided.tau_lo[j] = -c.mu[j];
      two_sided.tau_hi[j] = c.mu[j];
      widened = true;
    }
  if (!widened) return SplitResult{};
  const SplitResult r = split_friction(F, two_sided);
  return r.ok ? r : split_cones(F, two_sided);
}

SplitResult split_relaxed(const Vec3& F, const ContactSet& c, double& factor) {
  for (double s : {1.25, 1.5, 2.0, 3.0}) {
    ContactSet wider = c;
    for (int j = 0; j < c.count; ++j) {
      wider.tau_lo[j] *= s;
      wider.tau_hi[j] *= s;
      wider.mu[j] *= s;
    }
    SplitResult r = split_friction(F, wider);
    if (r.ok) {
      factor = s;
      return r;
    }
  }
  factor = 0.0;
  SplitResult r;
  // A smooth-wall contact takes the whole load: the grain hangs on the wall.
  // Equilibrium stays exact and, unlike a split with tension, the error
  // cannot grow from layer to layer.
  for (int j = 0; j < c.count; ++j)
    if (c.is_smooth_wall(j)) {
      r.f[j] = F;
      return r;
    }
  Eigen::Matrix<double, 3, Eigen::Dynamic> N(3, c.count);
  for (int j = 0; j < c.count; ++j) N.col(j) = c.n[j];
  const Eigen::Matrix3d G = N * N.transpose();
  if (std::abs(G.determinant()) > 1e-12) {
    const Eigen::VectorXd a = N.transpose() * G.inverse() * F;
    for (int j = 0; j < c.count; ++j) r.f[j] = a[j] * c.n[j];
  } else {
    r.f[0] = F;  // degenerate contact set: the first contact carries all (equilibrium still exact)
  }
  return r;
}

void qmodel_fractions(Rng& rng, int n, double* q) {
  // spacings of n - 1 sorted uniforms: uniform on the simplex
  double u[max_contacts + 1];
  u[0] = 0.0;
  for (int i = 1; i < n; ++i) {
    const double x = rng.uniform();
    int k = i;
    while (k > 1 && u[k - 1] > x) {
      u[k] = u[k - 1];
      --k;
    }
    u[k] = x;
  }
  u[n] = 1.0;
  for (int i = 0; i < n; ++i) q[i] = u[i + 1] - u[i];
}

std::array<double, 3> qmodel_fractions(Rng& rng) {
  double u = rng.uniform(), v = rng.uniform();
  if (u > v) std::swap(u, v);
  return {u, v - u, 1.0 - v};
}

const std::vector<RuleInfo>& rule_table() {
  static const std::vector<RuleInfo> table = [] {
    std::vector<RuleInfo> t;
    detail::for_each_rule([&](auto r) {
      t.push_back(r.info);
      t.back().value = Rule{static_cast<int>(t.size()) - 1};
    });
    return t;
  }();
  return table;
}

Rule parse_rule(const std::string& word) { return from_word(rule_table(), word, "ca.rule", "rule"); }

const RuleInfo& info(Rule r) { return rule_table().at(static_cast<std::size_t>(r.index)); }

const char* to_string(Rule r) { return word_of(rule_table(), r); }

SplitCheck check_split(const Vec3& F, const ContactSet& c, const SplitResult& s) {
  SplitCheck out;
  const double scale = std::max(F.norm(), std::numeric_limits<double>::min());
  Vec3 sum = Vec3::Zero();
  for (int j = 0; j < c.count; ++j) {
    sum += s.f[j];
    const double fn = s.f[j].dot(c.n[j]);
    const double ft = (s.f[j] - fn * c.n[j]).norm();
    out.tension = std::max(out.tension, std::max(0.0, -fn) / scale);
    out.friction = std::max(out.friction, std::max(0.0, ft - c.mu[j] * fn) / scale);
    // one-sided wall friction: the grain may not drag the wall up
    const double tau_f = s.f[j].dot(c.t[j]);
    out.friction = std::max(out.friction, std::max(0.0, tau_f - c.tau_hi[j] * fn) / scale);
  }
  out.equilibrium = (sum - F).norm() / scale;
  return out;
}

}  // namespace silo::ca
