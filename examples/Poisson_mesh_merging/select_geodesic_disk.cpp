// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Selects a geodesic disk on a mesh and writes it as a CGAL selection file, the input format of
// the regions Omega0 and Omega_f (a region of interest and a smaller feature disk around the
// same vertex make a valid band).
// Usage: select_geodesic_disk [mesh.off [center_vertex [radius_fraction [out.selection.txt]]]]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <CGAL/Poisson_mesh_merging/regions.h>
#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMM = CGAL::Poisson_mesh_merging;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : std::string(CGAL_DATA_DIR) + "/meshes/elephant.off";
  // elephant.off has genus 3: around vertex 0 a ball of this radius wraps a handle (refused)
  const std::size_t center_index = argc > 2 ? std::stoul(argv[2]) : 97;
  const double fraction = argc > 3 ? std::stod(argv[3]) : 0.1; // radius / bounding box diagonal
  const std::string output = argc > 4 ? argv[4] : "disk.selection.txt";

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "Invalid input " << filename << std::endl;
    return 1;
  }
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double radius = fraction * std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) +
                                             CGAL::square(bb.ymax() - bb.ymin()) +
                                             CGAL::square(bb.zmax() - bb.zmin()));
  try {
    const Mesh::Vertex_index center = PMM::IO::vertices_from_indices(mesh, {center_index}).front();
    std::vector<Mesh::Face_index> disk; // the faces within geodesic distance `radius`, holes filled
    PMM::select_geodesic_disk(mesh, center, radius, std::back_inserter(disk));
    std::cout << disk.size() << " of " << num_faces(mesh) << " faces within geodesic distance "
              << radius << " of vertex " << center_index << "; topological disk: "
              << std::boolalpha << PMM::is_topological_disk(mesh, disk) << std::endl;

    PMM::IO::Selection selection;
    selection.faces = PMM::IO::face_indices(mesh, disk); // file-order indices
    PMM::IO::write_selection_file(output, selection);
    std::cout << "written to " << output << std::endl;
  } catch(const PMM::Invalid_input& e) { // e.g. the ball wraps around a handle of the mesh
    std::cerr << e.what() << std::endl;
    return 1;
  }
  return 0;
}
