// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Uses the installed package (test_install.cmake): a disk of a jittered flat grid merged into
// another flat grid. The merge of a planar configuration is planar, every face keeps its
// orientation and the seam has no crease; exit code 0 when all of that holds.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <CGAL/Poisson_mesh_merging/merge_meshes.h>

#include <cmath>
#include <cstddef>
#include <iostream>
#include <iterator>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

// an n x n triangulated grid of side `size` in the plane z = 0, its interior vertices moved by up
// to a fifth of a cell (a fixed pseudo-random pattern)
Mesh flat_grid(unsigned n, double size)
{
  Mesh m;
  const double cell = size / n;
  CGAL::make_grid(n, n, m, [n, cell](unsigned i, unsigned j) {
    double x = i * cell, y = j * cell;
    if(i > 0 && i < n && j > 0 && j < n) {
      const unsigned h = (i * 73856093u) ^ (j * 19349663u);
      x += 0.2 * cell * (double(h % 1000) / 500. - 1.);
      y += 0.2 * cell * (double((h / 1000) % 1000) / 500. - 1.);
    }
    return K::Point_3(x, y, 0.);
  }, true);
  return m;
}

std::vector<Mesh::Face_index> disk(const Mesh& m, double x, double y, double radius)
{
  Mesh::Vertex_index centre;
  double best = 1e300;
  for(auto v : vertices(m)) {
    const double d = CGAL::squared_distance(m.point(v), K::Point_3(x, y, 0.));
    if(d < best) { best = d; centre = v; }
  }
  std::vector<Mesh::Face_index> out;
  PMM::select_geodesic_disk(m, centre, radius, std::back_inserter(out));
  return out;
}

int main()
{
#if defined(PMM_EXPECT_SUITESPARSE)
#if defined(CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE)
  const bool suitesparse = true;
#else
  const bool suitesparse = false;
#endif
  if(suitesparse != bool(PMM_EXPECT_SUITESPARSE)) {
    std::cerr << "CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE is " << (suitesparse ? "" : "not ")
              << "defined, against the package's configuration\n";
    return 1;
  }
#endif
  const Mesh source = flat_grid(24, 1.), target = flat_grid(30, 1.5);
  const auto roi = disk(source, 0.5, 0.5, 0.35), feature = disk(source, 0.5, 0.5, 0.15);
  const auto target_roi = disk(target, 0.75, 0.75, 0.6);
  Mesh out;
  const auto r = PMM::merge_meshes(source, roi, feature, target, target_roi, out,
                                   PMM::parameters::boundary(PMM::Boundary_choice::UNOPTIMIZED));
  double largest_z = 0.;
  for(auto v : vertices(out)) largest_z = (std::max)(largest_z, std::abs(out.point(v).z()));
  std::size_t turned = 0;
  for(auto f : faces(out)) turned += CGAL::Polygon_mesh_processing::compute_face_normal(f, out).z() <= 0.;
  std::cout << "merged: " << num_vertices(out) << " vertices, " << num_faces(out) << " faces, boundary of "
            << r.boundary.vertices.size() << " vertices, feature distortion " << r.feature_distortion.mean_conformal
            << ", largest |z| " << largest_z << ", turned faces " << turned << ", seam max dihedral "
            << r.seam.max_dihedral << "\n";
  const bool ok = CGAL::is_valid_polygon_mesh(out) && num_faces(out) > num_faces(target) / 2 &&
                  r.boundary.vertices.size() >= 3 && largest_z < 1e-9 && turned == 0 &&
                  r.seam.max_dihedral < 1e-4 && r.feature_distortion.mean_conformal >= 1. &&
                  r.feature_distortion.mean_conformal < 1.1;
  if(!ok) std::cerr << "the merge of two flat grids is not the expected flat mesh\n";
  return ok ? 0 : 1;
}
