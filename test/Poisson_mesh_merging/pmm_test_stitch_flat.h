// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat stitching case of test_stitch, shared with benchmark/Poisson_mesh_merging/bench_stitch:
// a jittered grid as the target, a region of it around (0.5, 0.5), and a lifted disk whose border
// is a jittered circle of `nloop` points (the loop); and the measures of the seam's quality.

#ifndef PMM_TEST_STITCH_FLAT_H
#define PMM_TEST_STITCH_FLAT_H

#include <CGAL/Poisson_mesh_merging/stitch.h>

#include "pmm_test_geometry.h"
#include "pmm_test_meshes.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace pmm_test {

using Flat_K = CGAL::Simple_cartesian<double>;
using Point_3 = Flat_K::Point_3;
using Point_2 = Flat_K::Point_2;

/// the vertices of `m`, in order
template <typename Mesh>
std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> vertex_list(const Mesh& m)
{
  return std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>(vertices(m).begin(), vertices(m).end());
}

/// a disk from a closed border polygon (ccw seen from +z), star-shaped around `c`:
/// rings k/R of the way from c, lifted by lift(k/R); the border ring is exactly `border`
template <typename Mesh>
Mesh make_disk(const std::vector<Point_3>& border, const Point_3& c, int R, double lift_height)
{
  using P = typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  const int N = static_cast<int>(border.size());
  std::vector<P> pts;
  pts.emplace_back(c.x(), c.y(), c.z() + lift_height);
  for(int k = 1; k <= R; ++k)
    for(int j = 0; j < N; ++j) {
      const double s = double(k) / R;
      if(k == R) { pts.emplace_back(border[j].x(), border[j].y(), border[j].z()); continue; }
      const double lift = lift_height * (1 - s * s);
      pts.emplace_back(c.x() + s * (border[j].x() - c.x()), c.y() + s * (border[j].y() - c.y()),
                       c.z() + s * (border[j].z() - c.z()) + lift);
    }
  auto id = [N](int k, int j) { return k == 0 ? 0 : 1 + (k - 1) * N + ((j % N) + N) % N; };
  std::vector<std::array<int, 3> > tris;
  for(int j = 0; j < N; ++j) tris.push_back({0, id(1, j), id(1, j + 1)});
  for(int k = 1; k < R; ++k)
    for(int j = 0; j < N; ++j) {
      tris.push_back({id(k, j), id(k + 1, j), id(k + 1, j + 1)});
      tris.push_back({id(k, j), id(k + 1, j + 1), id(k, j + 1)});
    }
  Mesh m;
  pmm_test::build_mesh(pts, tris, m);
  return m;
}

/// the border ring of make_disk, in order
template <typename Mesh>
std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> disk_border(const Mesh& m, int N, int R)
{
  auto vl = vertex_list(m);
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> b;
  for(int j = 0; j < N; ++j) b.push_back(vl[1 + (R - 1) * N + j]);
  return b;
}

/// the faces of `m` whose centroid (x, y, z) satisfies `pred`
template <typename Mesh, typename Pred>
std::vector<typename boost::graph_traits<Mesh>::face_descriptor> faces_where(const Mesh& m, Pred pred)
{
  std::vector<typename boost::graph_traits<Mesh>::face_descriptor> out;
  for(auto f : faces(m)) {
    double x = 0, y = 0, z = 0;
    for(auto h : halfedges_around_face(halfedge(f, m), m)) {
      auto p = get(CGAL::vertex_point, m, target(h, m));
      x += CGAL::to_double(p.x()) / 3; y += CGAL::to_double(p.y()) / 3; z += CGAL::to_double(p.z()) / 3;
    }
    if(pred(x, y, z)) out.push_back(f);
  }
  return out;
}

/// chart (x, y) of a target
template <typename Mesh>
auto xy_chart(const Mesh& m)
{
  auto vpm = get(CGAL::vertex_point, m);
  return boost::make_function_property_map<typename boost::graph_traits<Mesh>::vertex_descriptor>(
    [vpm](typename boost::graph_traits<Mesh>::vertex_descriptor v) {
      auto p = get(vpm, v);
      return Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    });
}

struct Seam_quality
{
  double target_side = 1e300, region_side = 1e300, target_area = 1e300, region_area = 1e300;
  std::size_t faces = 0, below_1deg = 0, below_5deg = 0;
};

/// min angle (degrees) and area of the output faces touching the seam, separately for the faces that
/// come from the target (all vertices from the target copy) and from the region
template <typename Mesh>
Seam_quality seam_quality(const Mesh& out, const CGAL::Poisson_mesh_merging::Stitch_result& r)
{
  auto vl = vertex_list(out);
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> idx;
  for(std::size_t i = 0; i < vl.size(); ++i) idx[vl[i]] = i;
  // output order: the target copy (kept vertices, seam, points of the remeshed strip), then the
  // region's other vertices, then the Steiner vertices of split region faces
  std::set<std::size_t> seam(r.seam.begin(), r.seam.end());
  std::size_t first_region = vl.size();
  for(auto x : r.source_to_output)
    if(x >= 0 && !seam.count(static_cast<std::size_t>(x))) first_region = (std::min)(first_region, static_cast<std::size_t>(x));
  Seam_quality q;
  for(auto f : faces(out)) {
    std::vector<std::array<double, 3> > p;
    bool touch = false, target_side = true;
    for(auto h : halfedges_around_face(halfedge(f, out), out)) {
      const std::size_t i = idx[target(h, out)];
      p.push_back(d3(get(CGAL::vertex_point, out, target(h, out))));
      touch = touch || seam.count(i);
      target_side = target_side && i < first_region;
    }
    if(!touch) continue;
    const double a = min_angle_deg(p[0], p[1], p[2]), ar = tri_area(p[0], p[1], p[2]);
    ++q.faces;
    if(a < 1) ++q.below_1deg;
    if(a < 5) ++q.below_5deg;
    if(target_side) { q.target_side = (std::min)(q.target_side, a); q.target_area = (std::min)(q.target_area, ar); }
    else { q.region_side = (std::min)(q.region_side, a); q.region_area = (std::min)(q.region_area, ar); }
  }
  return q;
}

/// the flat case: a 24 x 24 jittered unit grid (jitter 0.2: no flipped triangle), Ω1 = its faces
/// within 0.42 of (0.5, 0.5), and a disk of R = 6 rings lifted by 0.2 whose border is `nloop`
/// points on the circle of radius 0.27 around (0.5, 0.5), each jittered by up to 0.3 of its step
template <typename Mesh>
struct Flat_case
{
  static constexpr double cx = 0.5, cy = 0.5, r = 0.27;
  static constexpr int R = 6;
  Mesh target, disk;
  std::vector<typename boost::graph_traits<Mesh>::face_descriptor> omega;
  std::vector<Point_3> border;
  std::vector<Point_2> chart;
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> loop;

  Flat_case(int nloop, unsigned seed)
  {
    const double pi = std::acos(-1.);
    target = make_flat_grid<Mesh>(24, 24, 1., 1., 0.2, seed);
    omega = faces_where(target, [&](double x, double y, double) { return std::hypot(x - cx, y - cy) < 0.42; });
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for(int j = 0; j < nloop; ++j) {
      const double a = 2 * pi * (j + u(rng)) / nloop;
      border.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a), 0.);
      chart.emplace_back(border.back().x(), border.back().y());
    }
    disk = make_disk<Mesh>(border, Point_3(cx, cy, 0), R, 0.2);
    loop = disk_border(disk, nloop, R);
  }
};

} // namespace pmm_test

#endif // PMM_TEST_STITCH_FLAT_H
