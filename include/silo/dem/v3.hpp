#pragma once
// Plain scalar 3-vectors for the DEM force loop.
//
// Each operation is the component-wise expression that Eigen evaluates for
// the same Vec3 expression, with the same operations in the same order
// (dot = (x x' + y y') + z z', cross as Eigen's OrthoMethods), so code moved
// from Vec3 to V3 computes the same bits. Why not Eigen here: for 3-vectors
// of doubles Eigen uses 2-lane SSE packets plus a scalar lane, and in the
// contact kernel the broadcasts and shuffles that needs cost more
// instructions than the arithmetic (callgrind, docs/dem.md).

#include "silo/common/vec.hpp"

namespace silo::dem {

struct V3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

[[gnu::always_inline]] inline V3 v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
[[gnu::always_inline]] inline Vec3 to_vec3(const V3& v) { return {v.x, v.y, v.z}; }
[[gnu::always_inline]] inline void store(Vec3& out, const V3& v) {
  out.x() = v.x;
  out.y() = v.y;
  out.z() = v.z;
}

[[gnu::always_inline]] inline V3 operator+(const V3& a, const V3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
[[gnu::always_inline]] inline V3 operator-(const V3& a, const V3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[gnu::always_inline]] inline V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
[[gnu::always_inline]] inline V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
[[gnu::always_inline]] inline V3 operator/(const V3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
[[gnu::always_inline]] inline V3& operator+=(V3& a, const V3& b) { return a = a + b; }
[[gnu::always_inline]] inline V3& operator-=(V3& a, const V3& b) { return a = a - b; }
[[gnu::always_inline]] inline double dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] inline double squared_norm(const V3& a) { return dot(a, a); }
[[gnu::always_inline]] inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
[[gnu::always_inline]] inline bool is_zero(const V3& a) { return a.x == 0.0 && a.y == 0.0 && a.z == 0.0; }

}  // namespace silo::dem
