// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `poisson_mesh_merge select --mesh S --center VERTEX --radius R -o SEL`: writes the geodesic disk
// of radius R around vertex VERTEX (file-order index) of mesh S as a CGAL selection file
// (line 1: the vertices of the selected faces, line 2: the faces, line 3: empty).

#ifndef PMM_CLI_SELECT_H
#define PMM_CLI_SELECT_H

#include "common.h"

#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>
#include <CGAL/Poisson_mesh_merging/regions.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace pmm_cli {

inline const char* select_usage()
{
  return "poisson_mesh_merge select --mesh S --center VERTEX --radius R -o SEL\n"
         "  writes the faces within geodesic distance R (mesh units) of vertex VERTEX (0-based\n"
         "  file-order index) of mesh S, holes filled, as a CGAL selection file SEL\n"
         "  (line 1: vertices of the faces, line 2: faces, line 3: empty)";
}

/// runs `select`; returns 0 on success; throws `Usage_error` or `Invalid_input` (exit 2 or 1)
inline int run_select(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  args.check_known({"--mesh", "--center", "--radius", "-o"});
  const std::string mesh_file = args.get("--mesh");
  const std::string output = args.get("-o");
  if(!args.has("--center")) throw Usage_error("missing required option --center");
  if(!args.has("--radius")) throw Usage_error("missing required option --radius");
  const long center_index = args.get_integer("--center", 0, 0, std::numeric_limits<long>::max());
  const double radius = args.get_number("--radius", 0., 0., max_option_magnitude, true);
  Output_files files({{"--mesh", mesh_file}}, {{"-o", output}});

  {
    const Mesh mesh = read_mesh(mesh_file);
    if(static_cast<std::size_t>(center_index) >= num_vertices(mesh))
      throw PMM::Invalid_input(PMM::Error_code::INVALID_PARAMETER,
                               "--center " + std::to_string(center_index) + ": mesh '" + mesh_file +
                                 "' has " + std::to_string(num_vertices(mesh)) +
                                 " vertices (indices 0 to " +
                                 std::to_string(num_vertices(mesh) - 1) + ")",
                               static_cast<std::size_t>(center_index));
    const Mesh::Vertex_index center =
      PMM::IO::vertices_from_indices(mesh, {static_cast<std::size_t>(center_index)}).front();

    std::vector<Mesh::Face_index> selected;
    PMM::select_geodesic_disk(mesh, center, radius, std::back_inserter(selected));

    PMM::IO::Selection selection;
    selection.faces = PMM::IO::face_indices(mesh, selected);
    std::set<Mesh::Vertex_index> vertex_set;
    std::set<Mesh::Face_index> face_set(selected.begin(), selected.end());
    double border_length = 0.;
    std::size_t border_edges = 0;
    for(Mesh::Face_index f : selected)
      for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, mesh), mesh)) {
        vertex_set.insert(target(h, mesh));
        const Mesh::Face_index g = face(opposite(h, mesh), mesh);
        if(g == Mesh::null_face() || !face_set.count(g)) {
          ++border_edges;
          border_length += std::sqrt(CGAL::to_double(
            CGAL::squared_distance(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)))));
        }
      }
    selection.vertices = PMM::IO::vertex_indices(mesh, vertex_set);
    std::sort(selection.vertices.begin(), selection.vertices.end());
    PMM::IO::write_selection_file(files.temporary(output), selection);
    files.commit();

    std::cerr << "select: " << selection.faces.size() << " faces, " << selection.vertices.size()
              << " vertices within geodesic distance " << radius << " of vertex " << center_index
              << " (a topological disk); border: " << border_edges << " edges, length "
              << border_length << "; written to " << output << std::endl;
    return 0;
  }
}

} // namespace pmm_cli

#endif // PMM_CLI_SELECT_H
