// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Geometry the tests measure with their own code (never the library's helpers, so that a test
// can catch a wrong helper): Euler characteristic, triangle areas and smallest angles.

#ifndef PMM_TEST_GEOMETRY_H
#define PMM_TEST_GEOMETRY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace pmm_test {

/// V - E + F of a halfedge mesh
template <typename Mesh>
long euler(const Mesh& m)
{
  return static_cast<long>(num_vertices(m)) - static_cast<long>(num_edges(m)) + static_cast<long>(num_faces(m));
}

/// a point of any kernel as three doubles
template <typename P>
std::array<double, 3> d3(const P& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

/// area of triangle abc
inline double tri_area(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c)
{
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

/// smallest angle of triangle abc, in degrees (from the dot products at its corners)
inline double min_angle_deg(const std::array<double, 3>& a, const std::array<double, 3>& b,
                            const std::array<double, 3>& c)
{
  const double pi = std::acos(-1.);
  auto ang = [pi](const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r) {
    double u[3], v[3], uu = 0, vv = 0, uv = 0;
    for(int i = 0; i < 3; ++i) { u[i] = q[i] - p[i]; v[i] = r[i] - p[i]; uu += u[i] * u[i]; vv += v[i] * v[i]; uv += u[i] * v[i]; }
    return std::acos((std::max)(-1., (std::min)(1., uv / std::sqrt(uu * vv)))) * 180 / pi;
  };
  return (std::min)({ang(a, b, c), ang(b, c, a), ang(c, a, b)});
}

/// smallest angle, in degrees, of triangle face `f` of `m`
template <typename Mesh>
double min_angle_deg(const Mesh& m, typename boost::graph_traits<Mesh>::face_descriptor f)
{
  std::vector<std::array<double, 3> > p;
  for(auto v : vertices_around_face(halfedge(f, m), m)) p.push_back(d3(get(CGAL::vertex_point, m, v)));
  return min_angle_deg(p[0], p[1], p[2]);
}

} // namespace pmm_test

#endif // PMM_TEST_GEOMETRY_H
