// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of min_area_hole_filling.h:
//  1. the Barequet-Sharir dynamic program on wavy closed polylines of several sizes;
//  2. triangulate_hole_min_area() on one thread and on all cores (`number_of_threads(0)`), against
//     CGAL's Polygon_mesh_processing::triangulate_hole() on the same hole (a wavy open sphere),
//     time and total area of each.
//
// Usage: bench_min_area_hole_filling [--sizes 100,300,1000,2000] [--hole 1000] [--exhaustive]
//   --exhaustive also runs CGAL's triangulate_hole with use_delaunay_triangulation(false)
//   (CGAL's full O(n^3) search; about 10 s or more for 1000 edges).

#include <CGAL/Poisson_mesh_merging/min_area_hole_filling.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include "../../test/Poisson_mesh_merging/pmm_test_meshes.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
namespace PMP = CGAL::Polygon_mesh_processing;

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;

static double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the process (less sensitive than wall time to other jobs on a shared machine)
static double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

static std::vector<Point> wavy_polyline(int n)
{
  const double pi = std::acos(-1.);
  std::vector<Point> P;
  for(int i = 0; i < n; ++i) {
    const double ph = 2 * pi * i / n;
    const double r = 1 + 0.1 * std::cos(5 * ph);
    P.emplace_back(r * std::cos(ph), r * std::sin(ph), 0.1 * std::sin(7 * ph));
  }
  return P;
}

static double faces_area(const std::vector<face_descriptor>& faces, const Mesh& m)
{
  double a = 0.;
  for(face_descriptor f : faces) a += PMP::face_area(f, m);
  return a;
}

int main(int argc, char** argv)
{
  std::vector<int> sizes = {100, 300, 1000, 2000};
  int hole = 1000;
  bool exhaustive = false;
  for(int a = 1; a < argc; ++a) {
    if(!std::strcmp(argv[a], "--sizes") && a + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++a]);
      std::string item;
      while(std::getline(ss, item, ',')) sizes.push_back(std::atoi(item.c_str()));
    }
    else if(!std::strcmp(argv[a], "--hole") && a + 1 < argc) hole = std::atoi(argv[++a]);
    else if(!std::strcmp(argv[a], "--exhaustive")) exhaustive = true;
    else {
      std::fprintf(stderr, "usage: %s [--sizes 100,300,1000,2000] [--hole 1000] [--exhaustive]\n",
                   argv[0]);
      return 1;
    }
  }

  std::printf("Minimum-area triangulation of a wavy closed polyline (DP only)\n");
  std::printf("| points | wall (s) | CPU (s) | total area | triangles |\n|---:|---:|---:|---:|---:|\n");
  for(int n : sizes) {
    const std::vector<Point> P = wavy_polyline(n);
    std::vector<std::array<int, 3> > T;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    PMM::triangulate_hole_polyline_min_area(P, std::back_inserter(T));
    const double t = seconds_since(t0), c = cpu_seconds() - c0;
    double area = 0.;
    for(const auto& tr : T) area += std::sqrt(CGAL::squared_area(P[tr[0]], P[tr[1]], P[tr[2]]));
    std::printf("| %d | %.3f | %.3f | %.6f | %zu |\n", n, t, c, area, T.size());
  }

  std::printf("\nFilling a %d-edge hole of a wavy open sphere (Surface_mesh)\n", hole);
  const Mesh base = pmm_test::make_open_wavy_sphere<Mesh>(1., 5, hole, 0.1);
  std::printf("| method | wall (s) | CPU (s) | faces | total area | area / ours | CPU / ours | wall / ours |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|\n");
  double ours_t = 0., ours_a = 0., ours_w = 0.;
  for(int method = 0; method < (exhaustive ? 4 : 3); ++method) {
    Mesh m = base;
    std::vector<halfedge_descriptor> cycles;
    PMP::extract_boundary_cycles(m, std::back_inserter(cycles));
    std::vector<face_descriptor> faces;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const char* name = "";
    if(method == 0) {
      name = "PMM::triangulate_hole_min_area";
      PMM::triangulate_hole_min_area(m, cycles[0], std::back_inserter(faces));
    }
    else if(method == 1) {
      name = "PMM::triangulate_hole_min_area, all cores";
      PMM::triangulate_hole_min_area(m, cycles[0], std::back_inserter(faces), PMM::parameters::number_of_threads(0u));
    }
    else if(method == 2) {
      name = "PMP::triangulate_hole (default)";
      PMP::triangulate_hole(m, cycles[0], std::back_inserter(faces));
    }
    else {
      name = "PMP::triangulate_hole (no Delaunay)";
      PMP::triangulate_hole(m, cycles[0], std::back_inserter(faces),
                            CGAL::parameters::use_delaunay_triangulation(false));
    }
    const double t = seconds_since(t0), c = cpu_seconds() - c0;
    const double a = faces_area(faces, m);
    if(method == 0) { ours_t = c; ours_a = a; ours_w = t; }
    std::printf("| %s | %.3f | %.3f | %zu | %.6f | %.4f | %.2f | %.2f |%s\n", name, t, c, faces.size(),
                a, a / ours_a, c / ours_t, t / ours_w, CGAL::is_valid_polygon_mesh(m) ? "" : " INVALID MESH");
  }
  return 0;
}
