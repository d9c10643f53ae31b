// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Pastes a patch around vertex 97 of CGAL's elephant onto the region around its vertex 2000, and
// compares the feature's distortion with the one of the unoptimized boundary.
// Usage: merge_meshes_example [out.off]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <CGAL/Poisson_mesh_merging/merge_meshes.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv)
{
  Mesh source, target;
  if(!CGAL::IO::read_polygon_mesh(std::string(CGAL_DATA_DIR) + "/meshes/elephant.off", source) ||
     !CGAL::IO::read_polygon_mesh(std::string(CGAL_DATA_DIR) + "/meshes/elephant.off", target)) {
    std::cerr << "cannot read elephant.off under " << CGAL_DATA_DIR << "\n";
    return 1;
  }
  // Ω0 and Ωf: geodesic disks around vertex 97; Ω1 around vertex 2000
  std::vector<Mesh::Face_index> roi, feature, target_roi;
  PMM::select_geodesic_disk(source, Mesh::Vertex_index(97), 0.15, std::back_inserter(roi));
  PMM::select_geodesic_disk(source, Mesh::Vertex_index(97), 0.07, std::back_inserter(feature));
  PMM::select_geodesic_disk(target, Mesh::Vertex_index(2000), 0.3, std::back_inserter(target_roi));

  // the charts are computed once; each merge only locates, searches, deforms and stitches
  PMM::Mesh_merger<Mesh, Mesh> merger(source, roi, feature, target, target_roi);
  for(auto choice : {PMM::Boundary_choice::UNOPTIMIZED, PMM::Boundary_choice::OPTIMAL}) {
    Mesh out;
    auto r = merger.merge(out, PMM::parameters::boundary(choice));
    std::cout << (choice == PMM::Boundary_choice::OPTIMAL ? "optimal    " : "unoptimized")
              << ": boundary of " << r.boundary.vertices.size() << " vertices, energy "
              << r.boundary.energy << ", feature distortion (mean sigma1/sigma2) "
              << r.feature_distortion.mean_conformal << ", output " << num_vertices(out)
              << " vertices\n";
    if(choice == PMM::Boundary_choice::OPTIMAL && argc > 1) CGAL::IO::write_polygon_mesh(argv[1], out);
  }
  return 0;
}
