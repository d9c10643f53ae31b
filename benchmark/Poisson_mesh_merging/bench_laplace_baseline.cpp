// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The unit the whole merge is measured against: one Laplace solve of the source region, the least
// work any mesh-merging method does (read both meshes, build the cotangent Laplacian of Ω0 with its
// border fixed, one Eigen SimplicialLDLT factorisation, three solves for x, y, z).
//
// Usage: bench_laplace_baseline solve SOURCE TARGET ROI.sel   prints "laplace_baseline_s <seconds>"
//        bench_laplace_baseline subdivide IN OUT N            Loop-subdivides IN N times into OUT
//                                                             (the large inputs of scale_cli.sh)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <CGAL/Poisson_mesh_merging/IO/mesh_file.h>
#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>

#include "laplace_baseline.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

Mesh read(const char* file)
{
  Mesh m;
  PMM::IO::read_triangle_mesh(file, m);
  return m;
}

int solve(const char* source_file, const char* target_file, const char* roi_file)
{
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh source = read(source_file);
  const Mesh target = read(target_file);
  const auto roi = PMM::IO::faces_from_indices(source, PMM::IO::read_selection_file(roi_file).faces);
  std::size_t n = 0;
  pmm_bench::laplace_solve_seconds(source, roi, &n);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("laplace_baseline_s %.3f (source %zu vertices, target %zu, region %zu free vertices)\n", seconds,
              std::size_t(num_vertices(source)), std::size_t(num_vertices(target)), n);
  return 0;
}

int subdivide(const char* in, const char* out, int times)
{
  Mesh m = read(in);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(times));
  if(!CGAL::IO::write_polygon_mesh(out, m, CGAL::parameters::stream_precision(17))) return 1;
  std::printf("%s: %zu vertices\n", out, std::size_t(num_vertices(m)));
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try {
    if(argc == 5 && !std::strcmp(argv[1], "solve")) return solve(argv[2], argv[3], argv[4]);
    if(argc == 5 && !std::strcmp(argv[1], "subdivide")) return subdivide(argv[2], argv[3], std::atoi(argv[4]));
  } catch(const std::exception& e) {
    std::fprintf(stderr, "bench_laplace_baseline: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: bench_laplace_baseline solve SOURCE TARGET ROI.sel\n"
                       "       bench_laplace_baseline subdivide IN OUT N\n");
  return 2;
}
