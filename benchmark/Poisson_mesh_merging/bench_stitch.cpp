// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seam's smallest angle against the snap tolerance of stitch_into_target() (the reference's
// "Snapping" paragraph, benchmark/README.md): test_stitch's flat case (a jittered 24 x 24 grid,
// a lifted disk whose border is a jittered circle of 12, 40 or 150 points), with the remeshed
// strip and with the exact embedding at snap tolerances 0 to 0.2, on 10 random loops each (seeds
// 20 to 29), without the seam relaxation (as test_stitch's tolerance_sweep, which checks each of
// these merges on 4 of the loops). One row per loop size and seam: the smallest seam angle on the
// target side and on the region side (degrees) over the loops, the seam faces, those below 1 and
// 5 degrees, and the mean time of one stitch (ms).
//
// Usage: bench_stitch [number_of_loops (default 10)]

#include <CGAL/Poisson_mesh_merging/stitch.h>

#include "../../test/Poisson_mesh_merging/pmm_test_stitch_flat.h"

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace PMM = CGAL::Poisson_mesh_merging;
using SM = CGAL::Surface_mesh<pmm_test::Point_3>;

int main(int argc, char** argv)
{
  const int loops = argc > 1 ? std::atoi(argv[1]) : 10;
  std::printf("%-6s %-22s %10s %10s %6s %6s %6s %8s\n", "loop", "seam", "min_tgt", "min_reg", "faces", "<1deg", "<5deg",
              "ms");
  for(int nloop : {12, 40, 150})
    for(double tol : {-1., 0., 1e-3, 1e-2, 0.05, 0.1, 0.2}) {
      pmm_test::Seam_quality w;
      double seconds = 0;
      for(unsigned seed = 20; seed < 20u + unsigned(loops); ++seed) {
        const pmm_test::Flat_case<SM> fc(nloop, seed);
        SM out;
        const auto t0 = std::chrono::steady_clock::now();
        const PMM::Stitch_result res =
          tol < 0 ? PMM::stitch_into_target(fc.disk, pmm_test::all_faces(fc.disk), get(CGAL::vertex_point, fc.disk),
                                            fc.loop, fc.chart, fc.target, fc.omega, pmm_test::xy_chart(fc.target), out,
                                            PMM::parameters::relax_seam(false))
                  : PMM::stitch_into_target(fc.disk, pmm_test::all_faces(fc.disk), get(CGAL::vertex_point, fc.disk),
                                            fc.loop, fc.chart, fc.target, fc.omega, pmm_test::xy_chart(fc.target), out,
                                            PMM::parameters::seam_triangulation(
                                              PMM::Seam_triangulation::EMBEDDED,
                                              PMM::parameters::snap_tolerance(tol, PMM::parameters::relax_seam(false))));
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const pmm_test::Seam_quality q = pmm_test::seam_quality(out, res);
        w.target_side = (std::min)(w.target_side, q.target_side);
        w.region_side = (std::min)(w.region_side, q.region_side);
        w.faces += q.faces;
        w.below_1deg += q.below_1deg;
        w.below_5deg += q.below_5deg;
      }
      const std::string seam = tol < 0 ? std::string("remeshed") : "embedded tol " + std::to_string(tol);
      std::printf("%-6d %-22s %10.3f %10.3f %6zu %6zu %6zu %8.2f\n", nloop, seam.c_str(), w.target_side, w.region_side,
                  w.faces, w.below_1deg, w.below_5deg, 1e3 * seconds / loops);
    }
  return 0;
}
