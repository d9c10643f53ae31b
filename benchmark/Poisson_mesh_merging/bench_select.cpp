// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of select_geodesic_disk(): on bumpy grids of about 100K, 1M, 4M (and, if asked, 10M)
// vertices, a disk of a fixed size (about 50K vertices) around the middle. Per size: the time of
// one pass over the mesh (the nearest vertex to a point, as the CLI's --point does: the baseline),
// the time of the selection and its ratio to the baseline, the peak memory of the process before
// and after the selection and the growth per input vertex; up to a given size, also the heat
// method on the whole mesh (the alternative to the ball around the center that the selection uses).
// Each size runs in a child process, so that each peak is its own.
//
// Usage: bench_select [max_vertices (default 4200000)] [max_vertices_of_the_whole_mesh_heat
//        (default 1100000)] [disk_vertices (default 50000)]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Poisson_mesh_merging/regions.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// the processor time of the process (user and system), which other processes on the machine do not
// inflate as they do the wall-clock time
double cpu()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_rss_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.;
}

// an n x n bumpy grid over the unit square, diagonals alternating
Mesh make_grid(int n)
{
  Mesh m;
  m.reserve((n + 1) * (n + 1), 3 * n * n + 2 * n, 2 * n * n);
  std::vector<Mesh::Vertex_index> v;
  v.reserve((n + 1) * (n + 1));
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      v.push_back(m.add_vertex(K::Point_3(x, y, 0.05 * std::sin(9 * x) * std::cos(7 * y))));
    }
  auto id = [&](int i, int j) { return v[j * (n + 1) + i]; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      if((i + j) % 2 == 0) {
        m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        m.add_face(id(i, j), id(i + 1, j), id(i, j + 1));
        m.add_face(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      }
  return m;
}

void run(int n, bool whole_mesh_heat, double disk_vertices)
{
  const Mesh m = make_grid(n);
  const double nv = double(num_vertices(m));
  const double radius = std::sqrt(disk_vertices / CGAL_PI) / n; // the grid has n^2 vertices per unit area
  const double peak_mesh = peak_rss_mb();

  // the baseline: one pass over the vertices (the nearest one to the middle)
  double t = now(), c = cpu();
  Mesh::Vertex_index center;
  double best = std::numeric_limits<double>::infinity();
  for(Mesh::Vertex_index v : vertices(m)) {
    const K::Point_3& p = m.point(v);
    const double d = CGAL::square(p.x() - 0.5) + CGAL::square(p.y() - 0.5);
    if(d < best) { best = d; center = v; }
  }
  const double t_pass = now() - t, c_pass = cpu() - c;

  t = now();
  c = cpu();
  std::vector<Mesh::Face_index> sel;
  PMM::select_geodesic_disk(m, center, radius, std::back_inserter(sel));
  const double t_select = now() - t, c_select = cpu() - c;
  const double peak_select = peak_rss_mb();
  std::printf("%9.0f vertices: pass %.4f s (%.4f s cpu); select %.3f s (%.3f s cpu, %zu faces; per input vertex"
              " %.2f us cpu and %.1f bytes of peak growth; %.0f times the pass in cpu); peak %.0f MB with the"
              " mesh, %.0f MB after select\n",
              nv, t_pass, c_pass, t_select, c_select, sel.size(), 1e6 * c_select / nv,
              (peak_select - peak_mesh) * 1024. * 1024. / nv, c_select / (std::max)(c_pass, 1e-6), peak_mesh,
              peak_select);
  std::fflush(stdout);

  if(whole_mesh_heat) {
    Mesh copy = m;
    auto dist = copy.add_property_map<Mesh::Vertex_index, double>("v:d", 0.).first;
    t = now();
    c = cpu();
    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay> heat(copy);
    heat.add_source(center);
    heat.estimate_geodesic_distances(dist);
    std::size_t within = 0;
    for(Mesh::Face_index f : faces(copy)) {
      bool in = true;
      for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, copy), copy)) in = in && get(dist, v) <= radius;
      within += in;
    }
    const double t_heat = now() - t, c_heat = cpu() - c;
    std::printf("%9.0f vertices: heat method on the whole mesh %.3f s (%.3f s cpu, %zu faces within the radius,"
                " %.1f times the new select in cpu); peak %.0f MB\n",
                nv, t_heat, c_heat, within, c_heat / c_select, peak_rss_mb());
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv)
{
  const double max_vertices = argc > 1 ? std::atof(argv[1]) : 4.2e6;
  const double max_whole = argc > 2 ? std::atof(argv[2]) : 1.1e6;
  const double disk_vertices = argc > 3 ? std::atof(argv[3]) : 5e4;
  for(int n : {316, 1000, 2000, 3162}) {
    const double nv = double(n + 1) * (n + 1);
    if(nv > max_vertices) break;
    const pid_t child = fork();
    if(child == 0) {
      run(n, nv <= max_whole, disk_vertices);
      std::_Exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if(!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::printf("size %d: the child failed\n", n);
      return 1;
    }
  }
  return 0;
}
