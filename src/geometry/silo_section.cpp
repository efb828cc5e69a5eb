// SiloSection: validation, the cached derived quantities and the point
// queries. The only translation unit that includes CGAL (the inscribed circle,
// in inscribed_circle.cpp, works on the cached edges).

#include "silo/geometry/silo_section.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "inscribed_circle.hpp"
#include "silo/common/error.hpp"
#include "silo/common/text.hpp"

namespace silo::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;
using Polygon = CGAL::Polygon_2<Kernel>;

Point to_point(const Vec2& v) { return {v.x(), v.y()}; }

std::string edge_text(std::size_t i, std::size_t n) {
  return "edge " + std::to_string(i) + " (v" + std::to_string(i) + "->v" + std::to_string((i + 1) % n) + ")";
}

// Where two segments that are known to meet do so (for the message only, so
// the inexact construction is fine): an endpoint lying on the other segment,
// else the crossing of the two lines.
Vec2 meeting_point(const Segment& s, const Segment& t) {
  for (const Point& p : {t.source(), t.target()})
    if (s.has_on(p)) return {p.x(), p.y()};
  for (const Point& p : {s.source(), s.target()})
    if (t.has_on(p)) return {p.x(), p.y()};
  const Vec2 a(s.source().x(), s.source().y()), r(s.target().x() - a.x(), s.target().y() - a.y());
  const Vec2 b(t.source().x(), t.source().y()), q(t.target().x() - b.x(), t.target().y() - b.y());
  const double cross = r.x() * q.y() - r.y() * q.x();
  const Vec2 ab = b - a;
  return a + r * ((ab.x() * q.y() - ab.y() * q.x()) / cross);
}

// Throws for the first pair of edges, in lexicographic order of their indices,
// that meet other than at a shared vertex (O(n^2), exact predicates).
// Adjacent edges share a vertex and are only at fault when they fold back
// along one line; any other pair must not meet at all.
void name_first_intersection(const std::vector<Point>& p, const std::string& what) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Segment ei(p[i], p[(i + 1) % n]);
    for (std::size_t j = i + 1; j < n; ++j) {
      const Segment ej(p[j], p[(j + 1) % n]);
      const bool next = j == i + 1;
      if (next || (i == 0 && j == n - 1)) {
        const Point& a = next ? p[i] : p[n - 1];
        const Point& b = next ? p[j] : p[0];
        const Point& c = next ? p[(j + 1) % n] : p[1];
        if (CGAL::collinear(a, b, c) && !CGAL::collinear_are_strictly_ordered_along_line(a, b, c))
          throw InputError(what + ": polygon is not simple: " + edge_text(i, n) + " folds back over " +
                           edge_text(j, n) + " at " + point_text({b.x(), b.y()}));
        continue;
      }
      if (!CGAL::do_intersect(ei, ej)) continue;
      const auto side = [](const Segment& s, const Point& q) {
        return CGAL::orientation(s.source(), s.target(), q);
      };
      const bool proper = side(ei, ej.source()) * side(ei, ej.target()) < 0 &&
                          side(ej, ei.source()) * side(ej, ei.target()) < 0;
      throw InputError(what + ": polygon is not simple: " + edge_text(i, n) +
                       (proper ? " crosses " : " touches ") + edge_text(j, n) + " at " +
                       point_text(meeting_point(ei, ej)));
    }
  }
}

// CGAL's sweep (O(n log n)) settles the common, simple case; only a polygon
// that fails it pays for the quadratic search that names the offending edges.
void check_simple(const std::vector<Point>& p, const std::string& what) {
  if (CGAL::is_simple_2(p.begin(), p.end(), Kernel())) return;
  name_first_intersection(p, what);
  throw InputError(what + ": polygon is not simple");  // the search above finds what CGAL found
}

// All checks of from_vertices() that do not need the orientation. Drops one
// closing vertex that repeats the first (a common way of writing a polygon).
void check_vertices(std::vector<Vec2>& v, const std::string& what) {
  // Far beyond any silo, squares and products of coordinates overflow (the
  // area, distances, the inscribed circle's grid): refused, not computed as inf.
  constexpr double max_coordinate_m = 1e9;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i].x()) || !std::isfinite(v[i].y()))
      throw InputError(what + ": vertex " + std::to_string(i) + " " + point_text(v[i]) + " is not finite");
    if (std::abs(v[i].x()) > max_coordinate_m || std::abs(v[i].y()) > max_coordinate_m)
      throw InputError(what + ": vertex " + std::to_string(i) + " " + point_text(v[i]) +
                       " lies more than 1e9 m from the origin");
  }
  if (v.size() >= 2 && v.front() == v.back()) v.pop_back();
  const std::size_t n = v.size();
  if (n < 3)
    throw InputError(what + ": a polygon needs at least 3 distinct vertices, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    if (v[i] == v[(i + 1) % n])
      throw InputError(what + ": vertex " + std::to_string((i + 1) % n) + " repeats vertex " +
                       std::to_string(i) + " " + point_text(v[i]) + "; consecutive vertices must differ");
  std::vector<Point> p;
  p.reserve(n);
  for (const Vec2& x : v) p.push_back(to_point(x));
  if (std::all_of(p.begin() + 2, p.end(), [&](const Point& q) { return CGAL::collinear(p[0], p[1], q); }))
    throw InputError(what + ": all " + std::to_string(n) +
                     " vertices are collinear, so the polygon has zero area");
  check_simple(p, what);
}

// Distance from p to segment e, and the nearest point on it.
std::pair<double, Vec2> segment_distance(const Edge& e, const Vec2& p) {
  const Vec2 q = e.nearest_point(p);
  return {(p - q).norm(), q};
}

}  // namespace

// The CGAL polygon behind the plain interface. Being a member of SiloSection,
// its static helper may fill the section's private caches.
struct SiloSection::Exact {
  Polygon polygon;

  // Caches everything but the inscribed circle. `v` is validated and CCW.
  static SiloSection build(std::vector<Vec2> v) {
    SiloSection s;
    auto exact = std::make_shared<Exact>();
    for (const Vec2& x : v) exact->polygon.push_back(to_point(x));
    s.convex_ = exact->polygon.is_convex();
    const std::size_t n = v.size();
    s.bbox_min_ = s.bbox_max_ = v[0];
    double twice_area = 0.0;
    Vec2 moment(0, 0);  // sum of cross * (p + q): centroid - v[0] = moment / (3 * twice_area)
    for (std::size_t i = 0; i < n; ++i) {
      Edge e;
      e.a = v[i];
      e.b = v[(i + 1) % n];
      e.length_m = (e.b - e.a).norm();
      e.tangent = (e.b - e.a) / e.length_m;
      e.outward_normal = Vec2(e.tangent.y(), -e.tangent.x());  // right of a->b: outward for CCW
      s.edges_.push_back(e);
      s.perimeter_m_ += e.length_m;
      s.bbox_min_ = s.bbox_min_.cwiseMin(v[i]);
      s.bbox_max_ = s.bbox_max_.cwiseMax(v[i]);
      // Shoelace relative to v[0], which keeps the round-off small far from the origin.
      const Vec2 p = e.a - v[0], q = e.b - v[0];
      const double cross = p.x() * q.y() - q.x() * p.y();
      twice_area += cross;
      moment += cross * (p + q);
    }
    s.area_m2_ = 0.5 * twice_area;
    s.centroid_ = v[0] + moment / (3.0 * twice_area);
    s.wall_tol_m_ = 1e-9 * (s.bbox_max_ - s.bbox_min_).norm();
    s.vertices_ = std::move(v);
    s.exact_ = std::move(exact);
    return s;
  }
};

SiloSection SiloSection::from_vertices(std::vector<Vec2> vertices, const std::string& what) {
  check_vertices(vertices, what);
  Polygon poly;
  for (const Vec2& v : vertices) poly.push_back(to_point(v));
  // Clockwise input is reversed keeping vertex 0 first (as CGAL's reverse_orientation does).
  if (poly.orientation() == CGAL::CLOCKWISE) std::reverse(vertices.begin() + 1, vertices.end());
  SiloSection s = Exact::build(std::move(vertices));
  if (!(s.area_m2_ > 0.0) || !std::isfinite(s.area_m2_))
    throw InputError(what + ": polygon area is " + number_text(s.area_m2_) +
                     " m^2; it must be positive and finite");
  const detail::Circle c = detail::largest_inscribed_circle(s.edges_);
  s.inscribed_centre_ = c.centre;
  s.inscribed_diameter_m_ = 2.0 * c.radius;
  return s;
}

Side SiloSection::classify(const Vec2& p) const {
  if (distance_to_wall_m(p) <= wall_tol_m_) return Side::on_wall;
  return exact_->polygon.bounded_side(to_point(p)) == CGAL::ON_BOUNDED_SIDE ? Side::inside : Side::outside;
}

WallPoint SiloSection::nearest_wall(const Vec2& p) const {
  WallPoint w;
  w.distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const auto [d, q] = segment_distance(edges_[i], p);
    if (d < w.distance_m) w = {d, i, q};  // strict: a tie (a vertex) goes to the lower edge index
  }
  return w;
}

SiloSection SiloSection::scaled(double factor, const Vec2& centre) const {
  const std::string what = "section scaled by " + number_text(factor) + " about " + point_text(centre);
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw InputError(what + ": the factor must be positive and finite");
  std::vector<Vec2> v;
  v.reserve(vertices_.size());
  for (const Vec2& x : vertices_) v.push_back(centre + factor * (x - centre));
  // A similarity keeps the polygon simple and CCW; the check guards against
  // round-off merging vertices at extreme factors.
  check_vertices(v, what);
  SiloSection s = Exact::build(std::move(v));
  if (!(s.area_m2_ > 0.0)) throw InputError(what + ": the scaled polygon has no area");
  s.inscribed_centre_ = centre + factor * (inscribed_centre_ - centre);
  s.inscribed_diameter_m_ = factor * inscribed_diameter_m_;
  return s;
}

}  // namespace silo::geometry
