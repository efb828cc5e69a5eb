// split_cones: the full Coulomb cones of DESIGN §4's friction limit, for the
// few loads the vertical-plane rules cannot carry (a smooth-wall grain pushed
// along its wall). Each cone is replaced by its inscribed polygonal cone, so
// every combination of edge rays lies inside the true cone: a split found here
// satisfies the limit exactly, never approximately. It is an LP feasibility
// question (Phase I simplex, Bland's rule: finite, no cycling) followed by the
// least-squares choice among the feasible splits, which is unique and so
// respects every symmetry of the contacts.
#include <algorithm>
#include <cmath>

#include "silo/ca/split_rules.hpp"

namespace silo::ca {
namespace {

constexpr int kMaxRays = max_contacts * (cone_edges + 2);

struct Rays {
  int count = 0;
  std::array<Vec3, kMaxRays> g;  // edge ray n_j + (tangential part), g . n_j = 1
  std::array<std::int8_t, kMaxRays> contact{};
};

// The inscribed polygon of the disk |p| <= mu in the tangent plane (e1 = t_j,
// e2 = n_j x t_j), cut to tau_lo <= p . e1 <= tau_hi. The vertex angles are
// symmetric under p2 -> -p2, so a mirror image of the contacts has the mirror
// image of the rays.
void add_rays(const ContactSet& c, int j, Rays& r) {
  const Vec3 e1 = c.t[j], e2 = c.n[j].cross(c.t[j]);
  const double mu = c.mu[j], lo = c.tau_lo[j], hi = c.tau_hi[j];
  auto push = [&](double p1, double p2) {
    r.g[r.count] = c.n[j] + p1 * e1 + p2 * e2;
    r.contact[r.count] = static_cast<std::int8_t>(j);
    ++r.count;
  };
  if (mu == 0.0) {
    push(0.0, 0.0);
    return;
  }
  const double eps = 1e-12 * mu;
  for (int m = 0; m < cone_edges; ++m) {
    const double psi = 2.0 * pi * m / cone_edges;
    const double p1 = mu * std::cos(psi), p2 = mu * std::sin(psi);
    if (p1 >= lo - eps && p1 <= hi + eps) push(std::clamp(p1, lo, hi), p2);
  }
  // The cut's chord ends, unless a vertex is already there (tau_hi = 0 with
  // cone_edges divisible by 4).
  for (double x : {lo, hi}) {
    if (std::abs(x) >= mu) continue;
    const double y = std::sqrt(mu * mu - x * x);
    bool have = false;
    for (int m = 0; m < cone_edges; ++m)
      have |= std::abs(mu * std::cos(2.0 * pi * m / cone_edges) - x) <= eps;
    if (!have) {
      push(x, y);
      push(x, -y);
    }
  }
}

// Phase I of the simplex method: non-negative w with sum_k w_k g_k = b.
// Tableau rows are scaled so that b >= 0, artificial columns start as the
// basis; Bland's rule (smallest entering index, smallest leaving basis index
// among ties) cannot cycle. On success basis[] holds the columns of a
// vertex (an index >= count is an artificial left at zero).
bool phase_one(const Rays& r, const Vec3& b_in, int basis[3]) {
  const int K = r.count, cols = K + 3;
  const Vec3 b = b_in / b_in.norm();
  double T[3][kMaxRays + 4];
  double cost[kMaxRays + 4];
  for (int i = 0; i < 3; ++i) {
    const double s = b[i] < 0.0 ? -1.0 : 1.0;
    for (int k = 0; k < K; ++k) T[i][k] = s * r.g[k][i];
    for (int a = 0; a < 3; ++a) T[i][K + a] = a == i ? 1.0 : 0.0;
    T[i][cols] = s * b[i];
    basis[i] = K + i;
  }
  for (int k = 0; k <= cols; ++k) cost[k] = k < K || k == cols ? -(T[0][k] + T[1][k] + T[2][k]) : 0.0;
  const double eps = 1e-13;
  for (int iter = 0; iter < 50 * (K + 3); ++iter) {
    int e = -1;
    for (int k = 0; k < K && e < 0; ++k)  // artificials never re-enter
      if (cost[k] < -eps) e = k;
    if (e < 0) break;
    int l = -1;
    double best = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (T[i][e] <= eps) continue;
      const double ratio = T[i][cols] / T[i][e];
      if (l < 0 || ratio < best - 1e-15 || (ratio <= best + 1e-15 && basis[i] < basis[l])) {
        l = i;
        best = ratio;
      }
    }
    if (l < 0) break;  // unbounded: cannot happen in Phase I
    const double piv = T[l][e];
    for (int k = 0; k <= cols; ++k) T[l][k] /= piv;
    for (int i = 0; i < 3; ++i) {
      if (i == l) continue;
      const double f = T[i][e];
      if (f != 0.0)
        for (int k = 0; k <= cols; ++k) T[i][k] -= f * T[l][k];
    }
    const double f = cost[e];
    for (int k = 0; k <= cols; ++k) cost[k] -= f * T[l][k];
    basis[l] = e;
  }
  // -cost[cols] is the sum of the artificials left in the basis.
  return -cost[cols] <= 1e-12;
}

// The least-squares split min sum w_k^2 over w >= 0, G w = b: its dual is the
// smooth convex phi(l) = 1/2 sum max(0, g_k . l)^2 - l . b with w_k =
// max(0, g_k . l); Newton steps with backtracking on phi. Exact at the end:
// l solves the 3x3 system of the final active set, and the split is
// accepted only if it reproduces b to round-off.
bool least_squares(const Rays& r, const Vec3& b, double* w) {
  const int K = r.count;
  Eigen::Matrix3d all = Eigen::Matrix3d::Zero();
  for (int k = 0; k < K; ++k) all += r.g[k] * r.g[k].transpose();
  Vec3 l = all.ldlt().solve(b);
  auto phi = [&](const Vec3& x) {
    double s = 0.0;
    for (int k = 0; k < K; ++k) {
      const double v = std::max(0.0, r.g[k].dot(x));
      s += v * v;
    }
    return 0.5 * s - x.dot(b);
  };
  const double scale = b.norm();
  for (int iter = 0; iter < 60; ++iter) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Vec3 grad = -b;
    for (int k = 0; k < K; ++k) {
      const double v = r.g[k].dot(l);
      if (v <= 0.0) continue;
      H += r.g[k] * r.g[k].transpose();
      grad += v * r.g[k];
    }
    if (grad.norm() <= 1e-15 * scale) break;
    H += 1e-12 * (H.trace() + 1.0) * Eigen::Matrix3d::Identity();
    const Vec3 step = -H.ldlt().solve(grad);
    const double slope = grad.dot(step), f0 = phi(l);
    double t = 1.0;
    while (t > 1e-12 && phi(l + t * step) > f0 + 1e-4 * t * slope) t *= 0.5;
    const Vec3 next = l + t * step;
    if ((next - l).norm() <= 1e-16 * (l.norm() + 1e-300)) break;
    l = next;
  }
  // Polish: the active set's normal equations, solved exactly.
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int k = 0; k < K; ++k)
    if (r.g[k].dot(l) > 0.0) H += r.g[k] * r.g[k].transpose();
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(H);
  if (ldlt.info() != Eigen::Success || !(std::abs(H.determinant()) > 1e-14 * std::pow(H.trace(), 3)))
    return false;
  const Vec3 exact = ldlt.solve(b);
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < K; ++k) {
    w[k] = std::max(0.0, r.g[k].dot(exact));
    sum += w[k] * r.g[k];
  }
  return (sum - b).norm() <= 1e-13 * scale;
}

// The vertex Phase I found, solved again from its columns.
bool vertex(const Rays& r, const Vec3& b, const int basis[3], double* w) {
  int n = 0;
  int cols[3];
  for (int i = 0; i < 3; ++i)
    if (basis[i] < r.count) cols[n++] = basis[i];
  // A degenerate vertex (an artificial at zero) has fewer columns: b lies in
  // their span, solve in the least-squares sense.
  Eigen::Matrix<double, 3, Eigen::Dynamic> G(3, n);
  for (int i = 0; i < n; ++i) G.col(i) = r.g[cols[i]];
  const Eigen::VectorXd x = G.colPivHouseholderQr().solve(b);
  std::fill(w, w + r.count, 0.0);
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    w[cols[i]] = std::max(0.0, x[i]);
    sum += w[cols[i]] * r.g[cols[i]];
  }
  return (sum - b).norm() <= 1e-13 * b.norm();
}

}  // namespace

SplitResult split_cones(const Vec3& F, const ContactSet& c) {
  SplitResult out;
  Rays r;
  for (int j = 0; j < c.count; ++j) add_rays(c, j, r);
  out.ok = true;
  if (F.isZero(0.0)) return out;
  out.ok = false;
  int basis[3];
  if (!phase_one(r, F, basis)) return out;
  double w[kMaxRays];
  if (!least_squares(r, F, w) && !vertex(r, F, basis, w)) return out;
  for (int k = 0; k < r.count; ++k) out.f[r.contact[k]] += w[k] * r.g[k];
  out.ok = true;
  return out;
}

}  // namespace silo::ca
