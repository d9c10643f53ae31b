// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The small geometry in doubles that the package's steps share: 3D vectors as `std::array`, the
// point conversion, 2D orientation determinants, barycentric coordinates and the parameter of a
// projection on a segment, triangle angles, and the conformal distortion `σ1/σ2` of the linear
// map between two triangles. Written here because these are a few lines each on plain arrays
// (the polygon soups and charts of the seam), where going through a CGAL kernel would mean
// constructing points; `distortion.h` reports the same `σ1`, `σ2` that the seam relaxation
// compares.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_GEOMETRY_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_GEOMETRY_H

#include <CGAL/number_type_config.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

using Vec3 = std::array<double, 3>;

/// the coordinates of a 3D point of any CGAL kernel, as doubles
template <typename Point_3>
Vec3 to_vec3(const Point_3& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

/// twice the signed area of the 2D triangle `abc` (positive when counterclockwise); `Point_2` has
/// `x()` and `y()` in doubles
template <typename Point_2>
double orientation_determinant(const Point_2& a, const Point_2& b, const Point_2& c)
{
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// the barycentric coordinates of `p` in the 2D triangle `abc` (not degenerate)
template <typename Point_2>
std::array<double, 3> barycentric_coordinates(const Point_2& p, const Point_2& a, const Point_2& b, const Point_2& c)
{
  const double area = orientation_determinant(a, b, c);
  const double u = orientation_determinant(p, b, c) / area, v = orientation_determinant(a, p, c) / area;
  return {{u, v, 1 - u - v}};
}

/// the parameter `t` of the orthogonal projection `a + t (b - a)` of `p` on the line `ab` (2D,
/// `a != b`)
template <typename Point_2>
double segment_parameter(const Point_2& p, const Point_2& a, const Point_2& b)
{
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  return ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / (dx * dx + dy * dy);
}

/// the parameter of the orthogonal projection of `p` on the line `ab` (3D, `a != b`)
inline double segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 e = sub(b, a);
  return dot(sub(p, a), e) / dot(e, e);
}

/// the largest cosine of the three angles of triangle `abc` (the cosine of its smallest angle);
/// 1 for a corner with a zero-length edge
inline double largest_angle_cosine(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const std::array<const Vec3*, 3> p = {{&a, &b, &c}};
  double largest = -1;
  for(int i = 0; i < 3; ++i) {
    const Vec3 u = sub(*p[(i + 1) % 3], *p[i]), v = sub(*p[(i + 2) % 3], *p[i]);
    const double l = std::sqrt(dot(u, u) * dot(v, v));
    largest = (std::max)(largest, l > 0 ? dot(u, v) / l : 1.);
  }
  return largest;
}

/// the smallest angle (radians) of triangle `abc`; 0 if degenerate
inline double smallest_angle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return std::acos((std::min)(1., largest_angle_cosine(a, b, c)));
}

inline double to_degrees(double radians) { return radians * 180. / CGAL_PI; }

/// the smallest angle (degrees) of a triangle; 0 if degenerate
inline double smallest_angle_degrees(const std::array<Vec3, 3>& t)
{
  return to_degrees(smallest_angle(t[0], t[1], t[2]));
}

/// the angle (degrees) between the normals of two triangles; 0 if one is degenerate
inline double normal_angle_degrees(const std::array<Vec3, 3>& s, const std::array<Vec3, 3>& t)
{
  const Vec3 n = cross(sub(s[1], s[0]), sub(s[2], s[0])), m = cross(sub(t[1], t[0]), sub(t[2], t[0]));
  const double l = std::sqrt(dot(n, n) * dot(m, m));
  if(!(l > 0.)) return 0.;
  return to_degrees(std::acos((std::max)(-1., (std::min)(1., dot(n, m) / l))));
}

/// Below this ratio of twice its area to its longest squared edge a triangle has no reliable 2D
/// frame (its angles are below about 1e-10 degrees): treated as degenerate.
constexpr double degenerate_triangle_ratio = 1e-12;

/// the triangle (p0, p1, p2) in its own orthonormal 2D frame (e1 along p0p1, e2 = n x e1): the
/// upper-triangular matrix [[a, b], [0, d]] whose columns are p1 - p0 and p2 - p0, d > 0; false
/// if degenerate (`degenerate_triangle_ratio`)
inline bool triangle_frame(const Vec3& p0, const Vec3& p1, const Vec3& p2, double& a, double& b, double& d)
{
  const Vec3 u = sub(p1, p0), v = sub(p2, p0);
  const double lu2 = dot(u, u), lv2 = dot(v, v), lw2 = dot(sub(v, u), sub(v, u));
  const double twice_area = norm(cross(u, v));
  const double lmax2 = (std::max)({lu2, lv2, lw2});
  a = std::sqrt(lu2);
  if(!(twice_area > degenerate_triangle_ratio * lmax2) || !(a > 0.)) { b = d = 0.; return false; }
  b = dot(u, v) / a;  // e1 . v
  d = twice_area / a; // e2 . v  (> 0: e2 = n x e1 points to the side of p2)
  return true;
}

/// the singular values `s1 >= s2` of the 2x2 matrix [[a, b], [c, d]] (closed form: Q +- R)
inline void singular_values(double a, double b, double c, double d, double& s1, double& s2)
{
  const double E = (a + d) / 2., F = (a - d) / 2., G = (c + b) / 2., H = (c - b) / 2.;
  const double Q = std::sqrt(E * E + H * H), R = std::sqrt(F * F + G * G);
  s1 = Q + R;
  s2 = std::abs(Q - R);
}

/// the singular values of the linear map from the triangle whose frame is [[a, b], [0, d]]
/// (`triangle_frame()`) to the non-degenerate triangle with frame [[A, B], [0, D]]:
/// J = [[A, B], [0, D]] * inverse([[a, b], [0, d]]) = [[A/a, (B - A b/a)/d], [0, D/d]]
inline void frame_map_singular_values(double a, double b, double d, double A, double B, double D, double& s1,
                                      double& s2)
{
  singular_values(A / a, (B - A * b / a) / d, 0., D / d, s1, s2);
}

/// `σ1/σ2` of the linear map from triangle `s` to triangle `t` (each in its own plane, so never a
/// reflection); infinity if either is degenerate (`triangle_frame()`)
inline double conformal_distortion(const std::array<Vec3, 3>& s, const std::array<Vec3, 3>& t)
{
  double a, b, d, A, B, D, s1, s2;
  if(!triangle_frame(s[0], s[1], s[2], a, b, d) || !triangle_frame(t[0], t[1], t[2], A, B, D))
    return std::numeric_limits<double>::infinity();
  frame_map_singular_values(a, b, d, A, B, D, s1, s2);
  return s2 > 0. ? s1 / s2 : std::numeric_limits<double>::infinity();
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_GEOMETRY_H
