// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The optimal boundary of a band of a mesh for a correspondence given as a vertex property map:
// here the source mapped by a similarity composed with a smooth bend.
// Usage: optimal_boundary_example [mesh.off [center_vertex [feature_radius roi_radius]]]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <CGAL/Poisson_mesh_merging/optimal_boundary.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(CGAL_DATA_DIR) + "/meshes/elephant.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << "\n";
    return 1;
  }
  const Mesh::Vertex_index center(argc > 2 ? std::atoi(argv[2]) : 97);
  std::vector<Mesh::Face_index> roi, feature;
  PMM::select_geodesic_disk(mesh, center, argc > 4 ? std::atof(argv[4]) : 0.15, std::back_inserter(roi));
  PMM::select_geodesic_disk(mesh, center, argc > 3 ? std::atof(argv[3]) : 0.07, std::back_inserter(feature));

  // the corresponding point of every vertex: a similarity composed with a bend
  auto q = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:q").first;
  for(auto v : vertices(mesh)) {
    const K::Point_3& p = mesh.point(v);
    q[v] = K::Point_3(1.2 * p.x() + 0.1 * std::sin(4 * p.y()) + 3, 1.1 * p.y() + 0.3 * p.x() * p.x(),
                      p.z() + 0.2 * std::cos(3 * p.x()));
  }
  const auto r = PMM::compute_optimal_boundary(mesh, roi, feature, q);
  std::cout << "boundary of " << r.vertices.size() << " vertices enclosing " << r.enclosed_faces.size()
            << " faces, energy " << r.energy << ", scale " << r.transform.scale() << "\nenergy history:";
  for(double e : r.energy_history) std::cout << " " << e;
  std::cout << "\n" << (r.converged ? "fixed point reached" : "no fixed point (best pair kept)") << "\n";
  return 0;
}
