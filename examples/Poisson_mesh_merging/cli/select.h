// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `poisson_mesh_merge select --mesh S (--center VERTEX | --point X,Y,Z) --radius R -o SEL`: writes
// the geodesic disk of radius R around vertex VERTEX (file-order index), or around the vertex
// nearest the point X,Y,Z, of mesh S as a CGAL selection file
// (line 1: the vertices of the selected faces, line 2: the faces, line 3: empty).

#ifndef PMM_CLI_SELECT_H
#define PMM_CLI_SELECT_H

#include "common.h"

#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>
#include <CGAL/Poisson_mesh_merging/regions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace pmm_cli {

inline const char* select_usage()
{
  return "poisson_mesh_merge select --mesh S (--center VERTEX | --point X,Y,Z) --radius R -o SEL\n"
         "  writes the faces within geodesic distance R (mesh units) of vertex VERTEX (0-based\n"
         "  file-order index) of mesh S, or of the vertex nearest the point X,Y,Z (coordinates as a\n"
         "  viewer shows them), holes filled, as a CGAL selection file SEL\n"
         "  (line 1: vertices of the faces, line 2: faces, line 3: empty)";
}

/// runs `select`; returns 0 on success; throws `Usage_error` or `Invalid_input` (exit 2 or 1)
inline int run_select(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  args.check_known({"--mesh", "--center", "--point", "--radius", "-o"});
  const std::string mesh_file = args.get("--mesh");
  const std::string output = args.get("-o");
  if(args.has("--center") == args.has("--point"))
    throw Usage_error("give the centre of the disk with --center VERTEX or with --point X,Y,Z (one of them)");
  if(!args.has("--radius")) throw Usage_error("missing required option --radius");
  long center_index = args.has("--center") ? args.get_integer("--center", 0, 0, std::numeric_limits<long>::max()) : 0;
  std::array<double, 3> point = {{0., 0., 0.}};
  if(args.has("--point")) {
    const std::string p = args.get("--point");
    const std::vector<std::string> items = split_commas(p);
    if(items.size() != 3) throw Usage_error("--point needs X,Y,Z (three numbers), not '" + p + "'");
    for(int i = 0; i < 3; ++i)
      point[i] = Arguments::parse_number(items[i], std::string("--point's ") + "XYZ"[i], -max_option_magnitude,
                                         max_option_magnitude);
  }
  const double radius = args.get_number("--radius", 0., 0., max_option_magnitude, true);
  Output_files files({{"--mesh", mesh_file}}, {{"-o", output}});

  {
    const Mesh mesh = read_mesh(mesh_file);
    if(args.has("--point")) { // the nearest vertex, by a scan (once, linear in the mesh)
      double best = std::numeric_limits<double>::infinity();
      long i = 0;
      for(Mesh::Vertex_index v : vertices(mesh)) {
        const auto& q = mesh.point(v);
        const double d = CGAL::square(q.x() - point[0]) + CGAL::square(q.y() - point[1]) + CGAL::square(q.z() - point[2]);
        if(d < best) { best = d; center_index = i; }
        ++i;
      }
      if(!std::isfinite(best))
        throw PMM::Invalid_input(PMM::Error_code::INVALID_PARAMETER, "--point: mesh '" + mesh_file + "' has no vertex");
      std::cerr << "select: vertex " << center_index << " is the nearest to " << point[0] << "," << point[1] << ","
                << point[2] << " (at distance " << std::sqrt(best) << ")\n";
    }
    if(static_cast<std::size_t>(center_index) >= num_vertices(mesh))
      throw PMM::Invalid_input(PMM::Error_code::INVALID_PARAMETER,
                               "--center " + std::to_string(center_index) + ": mesh '" + mesh_file +
                                 "' has " + std::to_string(num_vertices(mesh)) +
                                 " vertices (indices 0 to " +
                                 std::to_string(num_vertices(mesh) - 1) + ")",
                               static_cast<std::size_t>(center_index));
    // (the Surface_mesh index is the file-order index: see below)
    const Mesh::Vertex_index center(static_cast<Mesh::size_type>(center_index));

    std::vector<Mesh::Face_index> selected;
    PMM::select_geodesic_disk(mesh, center, radius, std::back_inserter(selected));

    PMM::IO::Selection selection;
    // File-order indices: a mesh just read has no removed element, so they are the Surface_mesh
    // indices (PMM::IO::face_indices() and vertex_indices() would hash the whole mesh: a second
    // copy of its connectivity in memory, for a selection that may be a small part of it)
    CGAL_assertion(!mesh.has_garbage());
    for(Mesh::Face_index f : selected) selection.faces.push_back(static_cast<std::size_t>(f));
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
    for(Mesh::Vertex_index v : vertex_set) selection.vertices.push_back(static_cast<std::size_t>(v));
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
