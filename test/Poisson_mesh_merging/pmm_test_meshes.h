// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes the tests make themselves, and access to CGAL's example meshes (libcgal-demo).

#ifndef PMM_TEST_MESHES_H
#define PMM_TEST_MESHES_H

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace pmm_test {

/// path of a mesh of CGAL's data set, e.g. `cgal_mesh_path("elephant.off")`
inline std::string cgal_mesh_path(const std::string& name)
{
  return std::string(CGAL_DATA_DIR) + "/meshes/" + name;
}

template <typename Mesh>
Mesh read_cgal_mesh(const std::string& name)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(cgal_mesh_path(name), m) || !CGAL::is_triangle_mesh(m))
    throw std::runtime_error("cannot read CGAL mesh " + cgal_mesh_path(name));
  return m;
}

/// adds a triangle soup (points, index triples) to an empty mesh
template <typename Mesh, typename Point>
void build_mesh(const std::vector<Point>& pts, const std::vector<std::array<int, 3> >& tris, Mesh& m)
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  std::vector<vertex_descriptor> vs;
  for(const Point& p : pts) {
    vertex_descriptor v = add_vertex(m);
    put(get(CGAL::vertex_point, m), v, p);
    vs.push_back(v);
  }
  for(const auto& t : tris) {
    std::vector<vertex_descriptor> f = {vs[t[0]], vs[t[1]], vs[t[2]]};
    if(CGAL::Euler::add_face(f, m) == boost::graph_traits<Mesh>::null_face())
      throw std::runtime_error("build_mesh: non-manifold triangle");
  }
}

/// a planar (nx+1)x(ny+1) grid in [0,sx]x[0,sy], z = height(x,y), diagonals alternating;
/// `jitter` moves interior vertices in the plane by up to jitter * cell size (seeded)
template <typename Mesh, typename HeightFunction>
Mesh make_grid(int nx, int ny, double sx, double sy, HeightFunction height, double jitter = 0.,
               unsigned seed = 1)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Point> pts;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) {
      double x = sx * i / nx, y = sy * j / ny;
      if(i > 0 && i < nx && j > 0 && j < ny && jitter > 0) {
        x += jitter * sx / nx * u(rng);
        y += jitter * sy / ny * u(rng);
      }
      pts.emplace_back(x, y, height(x, y));
    }
  std::vector<std::array<int, 3> > tris;
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      if((i + j) % 2 == 0) {
        tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        tris.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        tris.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  Mesh m;
  build_mesh(pts, tris, m);
  return m;
}

template <typename Mesh>
Mesh make_flat_grid(int nx, int ny, double sx, double sy, double jitter = 0., unsigned seed = 1)
{
  return make_grid<Mesh>(nx, ny, sx, sy, [](double, double) { return 0.; }, jitter, seed);
}

/// a closed UV sphere of radius r centred at c (n_lat >= 2 bands, n_lon >= 3 sectors)
template <typename Mesh>
Mesh make_uv_sphere(double r, int n_lat, int n_lon, double cx = 0, double cy = 0, double cz = 0)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  const double pi = std::acos(-1.);
  std::vector<Point> pts;
  pts.emplace_back(cx, cy, cz + r); // north pole: 0
  for(int i = 1; i < n_lat; ++i) {
    double th = pi * i / n_lat;
    for(int j = 0; j < n_lon; ++j) {
      double ph = 2 * pi * j / n_lon;
      pts.emplace_back(cx + r * std::sin(th) * std::cos(ph), cy + r * std::sin(th) * std::sin(ph),
                       cz + r * std::cos(th));
    }
  }
  const int south = static_cast<int>(pts.size());
  pts.emplace_back(cx, cy, cz - r);
  auto id = [n_lon](int ring, int j) { return 1 + (ring - 1) * n_lon + (j % n_lon); };
  std::vector<std::array<int, 3> > tris;
  for(int j = 0; j < n_lon; ++j) tris.push_back({0, id(1, j), id(1, j + 1)});
  for(int i = 1; i + 1 < n_lat; ++i)
    for(int j = 0; j < n_lon; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for(int j = 0; j < n_lon; ++j) tris.push_back({south, id(n_lat - 1, j + 1), id(n_lat - 1, j)});
  Mesh m;
  build_mesh(pts, tris, m);
  return m;
}

} // namespace pmm_test

#endif // PMM_TEST_MESHES_H
