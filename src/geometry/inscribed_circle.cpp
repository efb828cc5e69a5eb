// Largest inscribed circle: max over interior points p of f(p), the distance
// from p to the wall. The centre of EN 1991-4's d_c; any simple polygon.
//
// Method: sample f on a grid over the bounding box, then run a monotone
// ascent (below) from the few best local maxima of the grid and keep the best.
// The grid has about 4096 points inside the section (at most 512 x 512 over
// the box), so every basin that matters has a start within one cell of its top.

#include "inscribed_circle.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace silo::geometry::detail {

namespace {

// The edges as plain arrays: f is evaluated ~10^4 n times per section, and
// this keeps the loop free of temporaries even in a Debug build.
struct Walls {
  std::vector<double> ax, ay, bx, by, tx, ty, len;

  explicit Walls(const std::vector<Edge>& edges) {
    for (const Edge& e : edges) {
      ax.push_back(e.a.x());
      ay.push_back(e.a.y());
      bx.push_back(e.b.x());
      by.push_back(e.b.y());
      tx.push_back(e.tangent.x());
      ty.push_back(e.tangent.y());
      len.push_back(e.length_m);
    }
  }
  std::size_t size() const { return ax.size(); }

  // Vector from the nearest point of edge i to (px, py).
  void offset(std::size_t i, double px, double py, double& ox, double& oy) const {
    const double rx = px - ax[i], ry = py - ay[i];
    const double t = std::clamp(rx * tx[i] + ry * ty[i], 0.0, len[i]);
    ox = rx - t * tx[i];
    oy = ry - t * ty[i];
  }

  double distance(double px, double py) const {
    double d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < size(); ++i) {
      double ox, oy;
      offset(i, px, py, ox, oy);
      d2 = std::min(d2, ox * ox + oy * oy);
    }
    return std::sqrt(d2);
  }

  // Even-odd rule. Only ever asked about points well off the wall (grid
  // points and ascent steps that keep f > 0), where round-off cannot flip it.
  bool inside(double px, double py) const {
    bool in = false;
    for (std::size_t i = 0; i < size(); ++i) {
      if ((ay[i] > py) == (by[i] > py)) continue;
      const double x = ax[i] + (py - ay[i]) / (by[i] - ay[i]) * (bx[i] - ax[i]);
      if (x > px) in = !in;
    }
    return in;
  }
};

// One ascent of f from an interior point p with initial step h.
//
// f is the minimum of the edges' distance functions d_i, each convex, so
// d_i(p + s) >= d_i(p) + g_i . s with g_i the unit vector from the nearest
// point of edge i to p. Take as active the edges with d_i <= f + h; the
// steepest ascent direction of their minimum is the least-norm point u of the
// convex hull of their g_i. For unit vectors that is zero when they do not fit
// in an open half-plane (largest angular gap <= pi), else the midpoint of the
// chord across the largest gap. A step of length h along u raises every active
// d_i by at least h|u| and lowers no inactive one below f, so every step
// improves f and stays inside; when none can (h-stationary), h is halved.
// Unlike a compass search this cannot stall on a ridge that no fixed direction
// follows (a sharp corner, the bisector of two nearly parallel walls).
Circle ascend(const Walls& w, Vec2 p, double h, double h_min) {
  double f = w.distance(p.x(), p.y());
  std::vector<double> angles;
  for (int iteration = 0; iteration < 100000 && h > h_min; ++iteration) {
    angles.clear();
    for (std::size_t i = 0; i < w.size(); ++i) {
      double ox, oy;
      w.offset(i, p.x(), p.y(), ox, oy);
      if (std::sqrt(ox * ox + oy * oy) <= f + h) angles.push_back(std::atan2(oy, ox));
    }
    std::sort(angles.begin(), angles.end());
    double gap = angles.front() + 2.0 * pi - angles.back();
    std::size_t after_gap = 0;  // the active gradient at the gap's counter-clockwise end
    for (std::size_t k = 1; k < angles.size(); ++k)
      if (angles[k] - angles[k - 1] > gap) gap = angles[k] - angles[k - 1], after_gap = k;
    if (gap <= pi) {
      h *= 0.5;
      continue;
    }
    const double a1 = angles[after_gap];
    const double a0 = angles[(after_gap + angles.size() - 1) % angles.size()];
    const Vec2 trial = p + h * Vec2(std::cos(a0) + std::cos(a1), std::sin(a0) + std::sin(a1)).normalized();
    const double ft = w.distance(trial.x(), trial.y());
    if (ft > f && w.inside(trial.x(), trial.y())) {
      p = trial;
      f = ft;
    } else {  // only round-off can get here; a smaller step settles it
      h *= 0.5;
    }
  }
  return {p, f};
}

}  // namespace

Circle largest_inscribed_circle(const std::vector<Edge>& edges) {
  const Walls w(edges);
  Vec2 lo = edges.front().a, hi = edges.front().a;
  double twice_area = 0.0;
  for (const Edge& e : edges) {
    lo = lo.cwiseMin(e.a);
    hi = hi.cwiseMax(e.a);
    twice_area += (e.a.x() - lo.x()) * (e.b.y() - e.a.y()) - (e.a.y() - lo.y()) * (e.b.x() - e.a.x());
  }
  const Vec2 size = hi - lo;
  // The last term bounds the points along one axis of a sliver far thinner
  // than wide (a count beyond int, undefined, at an aspect ratio of 1e300).
  const double cell = std::max({std::sqrt(0.5 * std::abs(twice_area) / 4096.0),
                                std::sqrt(size.prod() / 262144.0), size.maxCoeff() / 262144.0});
  const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / cell)));
  const double dx = size.x() / nx, dy = size.y() / ny;
  const auto grid_point = [&](int i, int j) {
    return Vec2(lo.x() + (i + 0.5) * dx, lo.y() + (j + 0.5) * dy);
  };
  std::vector<double> value(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny),
                            -1.0);  // -1: outside
  const auto at = [&](int i, int j) { return value[static_cast<std::size_t>(j) * nx + i]; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 g = grid_point(i, j);
      if (w.inside(g.x(), g.y())) value[static_cast<std::size_t>(j) * nx + i] = w.distance(g.x(), g.y());
    }

  std::vector<std::pair<double, Vec2>> seeds;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (at(i, j) <= 0.0) continue;
      bool local_max = true;
      for (int b = std::max(0, j - 1); b <= std::min(ny - 1, j + 1); ++b)
        for (int a = std::max(0, i - 1); a <= std::min(nx - 1, i + 1); ++a)
          local_max = local_max && at(a, b) <= at(i, j);
      if (local_max) seeds.emplace_back(at(i, j), grid_point(i, j));
    }
  // A sliver thinner than a grid cell: start just inside each edge instead.
  if (seeds.empty())
    for (const Edge& e : edges)
      for (double offset = 1e-2; offset > 1e-9; offset *= 0.1) {
        const Vec2 q = 0.5 * (e.a + e.b) - offset * e.length_m * e.outward_normal;
        if (!w.inside(q.x(), q.y())) continue;
        seeds.emplace_back(w.distance(q.x(), q.y()), q);
        break;
      }
  // Plateaus (a rectangle's mid-line) give many equal maxima; any one will do.
  std::stable_sort(seeds.begin(), seeds.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  if (seeds.size() > 8) seeds.resize(8);

  Circle best{seeds.empty() ? Vec2(0.5 * (lo + hi)) : seeds.front().second, 0.0};
  for (const auto& seed : seeds) {
    const Circle c = ascend(w, seed.second, cell, 1e-10 * size.norm());
    if (c.radius > best.radius) best = c;
  }
  return best;
}

}  // namespace silo::geometry::detail
