// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage timings of merge_meshes() on a bumpy sphere pasted onto a larger sphere, for regions of
// increasing size (about 3K, 27K, 100K, 400K and 1M vertices in Ω0), optimal and unoptimized, with
// the ratio of the whole merge (charts included) to one Laplace solve of Ω0 in the same run
// (laplace_baseline.h) and the process's peak memory per input vertex (source + target).
// Usage: bench_merge_meshes [max_roi_vertices (default 150000)] [threads (default 0: all cores)]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Poisson_mesh_merging/merge_meshes.h>

#include "../../test/Poisson_mesh_merging/pmm_test_meshes.h"
#include "laplace_baseline.h"
#include "../../examples/Poisson_mesh_merging/cli/solver_threads.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv)
{
  pmm_cli::limit_openmp_threads(argv); // as poisson_mesh_merge does
  pmm_cli::use_single_threaded_blas();
  pmm_cli::keep_freed_memory();
  const double max_roi = argc > 1 ? std::atof(argv[1]) : 150000;
  const unsigned threads = argc > 2 ? unsigned(std::atoi(argv[2])) : 0u;
  std::printf("%8s %9s %9s %-12s %8s %9s %9s %9s %9s %9s %9s %10s %9s %8s %9s\n", "roi_vtx", "band_vtx", "loop",
              "boundary", "charts_s", "locate_s", "bound_s", "deform_s", "stitch_s", "total_s",
              "def_iter", "feat_conf", "laplace_s", "ratio", "B_per_vtx");
  for(int n : {100, 320, 610, 1220, 1930}) {
    const int n_lat = n, n_lon = (3 * n) / 2;
    // Ω0 (geodesic radius 1) covers about (1 - cos 1) / 2 = 23% of the sphere
    if(0.23 * n_lat * n_lon > max_roi) break;
    Mesh source = pmm_test::make_uv_sphere<Mesh>(1., n_lat, n_lon);
    for(auto v : vertices(source)) { // a bump around the north pole
      const K::Point_3 p = source.point(v);
      const double z = CGAL::to_double(p.z());
      const double b = z > 0.93 ? 0.6 * std::pow((z - 0.93) / 0.07, 2) : 0.;
      source.point(v) = K::Point_3(p.x() * (1 + b), p.y() * (1 + b), p.z() * (1 + b));
    }
    const Mesh target = pmm_test::make_uv_sphere<Mesh>(2., n_lat, n_lon + 7);
    std::vector<Mesh::Face_index> roi, feature, target_roi;
    PMM::select_geodesic_disk(source, Mesh::Vertex_index(0), 1.0, std::back_inserter(roi));
    PMM::select_geodesic_disk(source, Mesh::Vertex_index(0), 0.45, std::back_inserter(feature));
    PMM::select_geodesic_disk(target, Mesh::Vertex_index(1 + (n_lat / 2) * (n_lon + 7)), 2.4,
                              std::back_inserter(target_roi));
    PMM::Mesh_merger<Mesh, Mesh> merger(source, roi, feature, target, target_roi);
    const PMM::Band<Mesh> band = PMM::extract_band(source, roi, feature);
    std::size_t roi_vertices = 0;
    {
      CGAL::Poisson_mesh_merging::internal::Face_set<Mesh> fs(source, roi);
      roi_vertices = fs.vertices().size();
    }
    const double laplace = pmm_bench::laplace_solve_seconds(source, roi);
    for(auto choice : {PMM::Boundary_choice::UNOPTIMIZED, PMM::Boundary_choice::OPTIMAL}) {
      Mesh out;
      const auto r = merger.merge(out, PMM::parameters::boundary(choice, PMM::parameters::number_of_threads(threads)));
      const auto& t = r.timings_ms;
      rusage usage;
      getrusage(RUSAGE_SELF, &usage);
      const double bytes_per_vertex = 1024. * double(usage.ru_maxrss) / double(num_vertices(source) + num_vertices(target));
      std::printf("%8zu %9zu %9zu %-12s %8.2f %9.3f %9.3f %9.3f %9.3f %9.2f %9zu %10.4f %9.3f %8.1f %9.0f\n", roi_vertices,
                  band.vertices.size(), r.boundary.vertices.size(),
                  choice == PMM::Boundary_choice::OPTIMAL ? "optimal" : "unoptimized", t.charts / 1e3,
                  t.correspondence / 1e3, t.boundary / 1e3, t.deformation / 1e3, t.stitching / 1e3,
                  t.total() / 1e3,
                  r.deformation.number_of_iterations, r.feature_distortion.mean_conformal, laplace,
                  t.total() / 1e3 / laplace, bytes_per_vertex);
      std::fflush(stdout);
    }
  }
  return 0;
}
