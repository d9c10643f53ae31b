// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes the tests make themselves, and access to CGAL's example meshes (libcgal-demo).

#ifndef PMM_TEST_MESHES_H
#define PMM_TEST_MESHES_H

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pmm_test {

template <typename Mesh>
using vertex_t = typename boost::graph_traits<Mesh>::vertex_descriptor;
template <typename Mesh>
using halfedge_t = typename boost::graph_traits<Mesh>::halfedge_descriptor;
template <typename Mesh>
using face_t = typename boost::graph_traits<Mesh>::face_descriptor;

/// all the faces of `m`, as a vector
template <typename Mesh>
std::vector<face_t<Mesh> > all_faces(const Mesh& m)
{
  return std::vector<face_t<Mesh> >(faces(m).begin(), faces(m).end());
}

/// face `f` of `m` as the sorted triple of `index(v)` of its vertices (e.g. their output indices)
template <typename Mesh, typename Index>
std::array<std::ptrdiff_t, 3> face_triple(const Mesh& m, face_t<Mesh> f, const Index& index)
{
  std::array<std::ptrdiff_t, 3> t;
  int k = 0;
  for(auto v : vertices_around_face(halfedge(f, m), m)) t[k++] = index(v);
  std::sort(t.begin(), t.end());
  return t;
}

/// the faces of `m` as sorted triples of their vertices' indices
template <typename Mesh>
std::set<std::array<std::ptrdiff_t, 3> > face_triples(const Mesh& m)
{
  std::set<std::array<std::ptrdiff_t, 3> > r;
  for(auto f : faces(m)) r.insert(face_triple(m, f, [](vertex_t<Mesh> v) { return std::ptrdiff_t(v); }));
  return r;
}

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

/// appends the points and index triples of a `Surface_mesh` (its vertex indices) to a soup
template <typename Mesh, typename Point>
void mesh_to_soup(const Mesh& m, std::vector<Point>& pts, std::vector<std::array<int, 3> >& tris)
{
  for(auto v : vertices(m)) pts.push_back(get(CGAL::vertex_point, m, v));
  for(auto f : faces(m)) {
    std::array<int, 3> t;
    int k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) t[k++] = static_cast<int>(target(h, m));
    tris.push_back(t);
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

/// the triangles of a UV sphere between its latitude rings 1 .. n_lat-1 (vertex `id(ring, j)`,
/// `j` taken modulo n_lon) and the fan of its south pole `south`
template <typename Id>
void add_uv_sphere_bands(int n_lat, int n_lon, int south, const Id& id, std::vector<std::array<int, 3> >& tris)
{
  for(int i = 1; i + 1 < n_lat; ++i)
    for(int j = 0; j < n_lon; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for(int j = 0; j < n_lon; ++j) tris.push_back({south, id(n_lat - 1, j + 1), id(n_lat - 1, j)});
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
  add_uv_sphere_bands(n_lat, n_lon, south, id, tris);
  Mesh m;
  build_mesh(pts, tris, m);
  return m;
}

/// a UV sphere of radius r (n_lat >= 3 bands, n_lon >= 3 sectors) without its north cap (the
/// pole and its fan): a disk whose border is the first ring, a closed polyline of n_lon edges.
/// The first ring is made wavy: radius * (1 + wave * cos(5 phi)), z + wave * r * sin(7 phi).
template <typename Mesh>
Mesh make_open_wavy_sphere(double r, int n_lat, int n_lon, double wave = 0.1)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  const double pi = std::acos(-1.);
  std::vector<Point> pts;
  for(int i = 1; i < n_lat; ++i) {
    const double th = pi * i / n_lat;
    for(int j = 0; j < n_lon; ++j) {
      const double ph = 2 * pi * j / n_lon;
      const double rr = (i == 1) ? r * (1 + wave * std::cos(5 * ph)) : r;
      const double dz = (i == 1) ? wave * r * std::sin(7 * ph) : 0.;
      pts.emplace_back(rr * std::sin(th) * std::cos(ph), rr * std::sin(th) * std::sin(ph),
                       r * std::cos(th) + dz);
    }
  }
  const int south = static_cast<int>(pts.size());
  pts.emplace_back(0., 0., -r);
  auto id = [n_lon](int ring, int j) { return (ring - 1) * n_lon + (j % n_lon); };
  std::vector<std::array<int, 3> > tris;
  add_uv_sphere_bands(n_lat, n_lon, south, id, tris);
  Mesh m;
  build_mesh(pts, tris, m);
  return m;
}

/// a closed torus around the z axis: major radius R, minor radius r, nu x nv quads split in two
template <typename Mesh>
Mesh make_torus(double R, double r, int nu, int nv)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  const double pi = std::acos(-1.);
  std::vector<Point> pts;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      pts.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                       r * std::sin(v));
    }
  auto id = [nu, nv](int i, int j) { return ((i + nu) % nu) * nv + ((j + nv) % nv); };
  std::vector<std::array<int, 3> > tris;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  Mesh m;
  build_mesh(pts, tris, m);
  return m;
}

/// the flat grid [0,12]x[0,12] (unit cells, z = 0) with the 2x2-cell holes [3,5]x[5,7] and
/// [7,9]x[5,7] joined by a tube arching above the plane (`n_rings` >= 2 segments): an open
/// surface of genus 1. The plane's faces come first, the tube's faces (z > 0 except on the hole
/// borders) last; vertices are numbered in the order faces first use them.
template <typename Mesh>
Mesh make_plane_with_handle(int n_rings = 6)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  const int n = 12;
  const double pi = std::acos(-1.);
  auto gid = [n](int i, int j) { return j * (n + 1) + i; };
  std::vector<Point> pts;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) pts.emplace_back(i, j, 0.);
  auto in_hole = [](int i, int j) { return j >= 5 && j < 7 && ((i >= 3 && i < 5) || (i >= 7 && i < 9)); };
  std::vector<std::array<int, 3> > tris;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      if(in_hole(i, j)) continue;
      tris.push_back({gid(i, j), gid(i + 1, j), gid(i + 1, j + 1)});
      tris.push_back({gid(i, j), gid(i + 1, j + 1), gid(i, j + 1)});
    }
  // counterclockwise offsets of the hole border around the hole centre
  const int off[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}};
  const double ax = 4, bx = 8, cy = 6, half = (bx - ax) / 2;
  std::vector<std::vector<int> > ring(n_rings + 1, std::vector<int>(8));
  for(int k = 0; k <= n_rings; ++k)
    for(int i = 0; i < 8; ++i) {
      if(k == 0) { ring[k][i] = gid(int(ax) + off[i][0], int(cy) + off[i][1]); continue; }
      // the ring turns about the y axis along the arch; at the end it is the mirrored hole B
      if(k == n_rings) { ring[k][i] = gid(int(bx) - off[i][0], int(cy) + off[i][1]); continue; }
      const double t = double(k) / n_rings, c = std::cos(pi * t), s = std::sin(pi * t);
      const double mx = (ax + bx) / 2 - half * c, mz = half * s;
      ring[k][i] = static_cast<int>(pts.size());
      pts.emplace_back(mx + off[i][0] * c, cy + off[i][1], mz - off[i][0] * s);
    }
  for(int k = 0; k < n_rings; ++k)
    for(int i = 0; i < 8; ++i) {
      const int i1 = (i + 1) % 8;
      tris.push_back({ring[k][i], ring[k][i1], ring[k + 1][i1]});
      tris.push_back({ring[k][i], ring[k + 1][i1], ring[k + 1][i]});
    }
  // drop the two grid points at the hole centres (no face uses them)
  std::vector<int> new_id(pts.size(), -1);
  std::vector<Point> used;
  for(auto& t : tris)
    for(int& v : t) {
      if(new_id[v] < 0) { new_id[v] = static_cast<int>(used.size()); used.push_back(pts[v]); }
      v = new_id[v];
    }
  Mesh m;
  build_mesh(used, tris, m);
  return m;
}

} // namespace pmm_test

#endif // PMM_TEST_MESHES_H
