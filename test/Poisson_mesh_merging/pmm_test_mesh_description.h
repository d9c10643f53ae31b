// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A halfedge mesh's connectivity and points as one array, to compare two meshes element by
// element: test_io's comparison of the reader's conversion with CGAL's, and the fuzz target's.

#ifndef PMM_TEST_MESH_DESCRIPTION_H
#define PMM_TEST_MESH_DESCRIPTION_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <vector>

namespace pmm_test {

/// the numbers of vertices, halfedges and faces, then by position in the iteration order: each
/// halfedge's next, opposite, target and face (-1 on the border), each vertex's halfedge (-1 if
/// none) and point, each face's halfedge
template <typename Mesh>
std::vector<double> mesh_description(const Mesh& m)
{
  const auto hi = CGAL::get_initialized_halfedge_index_map(m);
  const auto vi = CGAL::get_initialized_vertex_index_map(m);
  const auto fi = CGAL::get_initialized_face_index_map(m);
  const double none = -1.;
  std::vector<double> d = {double(num_vertices(m)), double(num_halfedges(m)), double(num_faces(m))};
  for(auto h : halfedges(m)) {
    d.push_back(double(get(hi, next(h, m))));
    d.push_back(double(get(hi, opposite(h, m))));
    d.push_back(double(get(vi, target(h, m))));
    d.push_back(is_border(h, m) ? none : double(get(fi, face(h, m))));
  }
  for(auto v : vertices(m)) {
    const auto h = halfedge(v, m);
    d.push_back(h == boost::graph_traits<Mesh>::null_halfedge() ? none : double(get(hi, h)));
    const auto& q = get(CGAL::vertex_point, m, v);
    d.insert(d.end(), {double(q.x()), double(q.y()), double(q.z())});
  }
  for(auto f : faces(m)) d.push_back(double(get(hi, halfedge(f, m))));
  return d;
}

} // namespace pmm_test

#endif // PMM_TEST_MESH_DESCRIPTION_H
