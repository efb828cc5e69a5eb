#pragma once
// SiloSection: the silo's horizontal cross-section, one validated value type.
//
// Built once from a vertex list (validated: >= 3 vertices, finite, no repeated
// consecutive vertex, simple, area > 0; re-oriented counter-clockwise). A last
// vertex equal to the first (a closed ring, as many tools write polygons) is
// dropped silently. Clockwise input is reversed keeping vertex 0 first, so
// vertex i of the input becomes vertex n - i. Vertex and edge indices in
// messages count from 0 in the order given; edge i runs from vertex i to i + 1
// (mod n). CGAL (exact predicates, inexact constructions) stays inside
// silo_section.cpp; this header is plain C++/Eigen so that models compile
// without CGAL. The derived quantities are cached at construction and the
// hot-path queries use the cached edges.
//
// On-wall rule (decided once): a point whose distance to the boundary is at
// most `wall_tolerance_m()` (1e-9 of the bounding-box diagonal) is `on_wall`;
// otherwise CGAL's exact bounded_side() decides inside / outside. `contains()`
// counts on-wall points as inside (closed set).

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "silo/common/vec.hpp"

namespace silo::geometry {

enum class Side { inside, on_wall, outside };

struct Edge {
  Vec2 a;               // start vertex (CCW order), m
  Vec2 b;               // end vertex, m
  Vec2 tangent;         // unit vector a -> b
  Vec2 outward_normal;  // unit, pointing out of the section (right of a->b for CCW)
  double length_m = 0.0;
  // The point of the segment nearest to p.
  Vec2 nearest_point(const Vec2& p) const {
    return a + std::clamp((p - a).dot(tangent), 0.0, length_m) * tangent;
  }
};

struct WallPoint {
  double distance_m = 0.0;  // Euclidean distance to the boundary, >= 0
  std::size_t edge = 0;     // index into edges() of the nearest edge
  Vec2 nearest;             // nearest boundary point, m
};

class SiloSection {
 public:
  // Throws InputError naming `what` (e.g. "silo.vertices") and the defect;
  // a self-intersection names two crossing edges by their vertex indices.
  static SiloSection from_vertices(std::vector<Vec2> vertices, const std::string& what = "polygon");

  double area_m2() const { return area_m2_; }
  double perimeter_m() const { return perimeter_m_; }
  double hydraulic_radius_m() const { return area_m2_ / perimeter_m_; }  // A/U
  const std::vector<Vec2>& vertices() const { return vertices_; }        // CCW
  const std::vector<Edge>& edges() const { return edges_; }
  Vec2 bbox_min() const { return bbox_min_; }
  Vec2 bbox_max() const { return bbox_max_; }
  Vec2 centroid() const { return centroid_; }
  bool is_convex() const { return convex_; }
  // Diameter of the largest inscribed circle: EN 1991-4's characteristic
  // inner dimension d_c (the diameter of a circle, the short side of a
  // rectangle). Computed once, to 1e-6 relative or better (a grid search
  // refined by a monotone ascent; approached from below), for convex and
  // non-convex sections alike.
  double inscribed_diameter_m() const { return inscribed_diameter_m_; }
  Vec2 inscribed_centre() const { return inscribed_centre_; }
  double wall_tolerance_m() const { return wall_tol_m_; }

  Side classify(const Vec2& p) const;
  bool contains(const Vec2& p) const { return classify(p) != Side::outside; }
  // The centroid, or the inscribed circle's centre where the centroid lies
  // outside (an L-shaped section): the default fill point and outlet centre.
  Vec2 central_point() const { return contains(centroid_) ? centroid_ : inscribed_centre_; }
  // Ties (a point nearest to a vertex) go to the lower edge index.
  WallPoint nearest_wall(const Vec2& p) const;
  double distance_to_wall_m(const Vec2& p) const { return nearest_wall(p).distance_m; }

  // The section scaled by `factor` > 0 about `centre` (used for hopper levels):
  // vertices centre + factor (v - centre), re-validated; the inscribed circle
  // is scaled rather than searched again.
  SiloSection scaled(double factor, const Vec2& centre) const;

 private:
  struct Exact;  // the CGAL polygon, defined in silo_section.cpp
  SiloSection() = default;

  std::shared_ptr<const Exact> exact_;
  std::vector<Vec2> vertices_;
  std::vector<Edge> edges_;
  double area_m2_ = 0.0;
  double perimeter_m_ = 0.0;
  Vec2 bbox_min_{0, 0};
  Vec2 bbox_max_{0, 0};
  Vec2 centroid_{0, 0};
  bool convex_ = false;
  double inscribed_diameter_m_ = 0.0;
  Vec2 inscribed_centre_{0, 0};
  double wall_tol_m_ = 0.0;
};

}  // namespace silo::geometry
