// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// Whether a polygon soup is a consistently oriented 2-manifold polygon mesh, as
// `Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()` decides it, in flat arrays. Written
// by hand because CGAL 5.5's builds a `std::set` of every oriented edge and an edge map per vertex:
// about 1.3 s of each 2.5 s stitch of a 126K-vertex region into a 178K-vertex target (the stitch
// checks its soup before building the output mesh).

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_POLYGON_SOUP_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_POLYGON_SOUP_H

#include <boost/range/begin.hpp>
#include <boost/range/end.hpp>
#include <boost/range/size.hpp>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// true if `polygons` (ranges of point indices) describe a consistently oriented 2-manifold
/// polygon mesh, with or without border: every polygon has at least three distinct vertices, no
/// oriented edge is used twice, and the polygons around every vertex form a single fan, open or
/// closed (`Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()`'s definition; the result is
/// the same, `test_stitch` compares the two on mutated soups). Points used by no polygon are not
/// looked at. O(c) for c corners, plus O(k^2) at a vertex of k polygons.
template <typename PolygonRange>
bool is_oriented_manifold_polygon_soup(const PolygonRange& polygons)
{
  // the corners, grouped by vertex (compressed rows): (previous vertex, next vertex) of each
  std::size_t max_id = 0, n_corners = 0;
  for(const auto& p : polygons) {
    if(boost::size(p) < 3) return false;
    for(auto id : p) max_id = (std::max)(max_id, std::size_t(id));
    n_corners += std::size_t(boost::size(p));
  }
  if(n_corners == 0) return true;
  std::vector<std::size_t> first(max_id + 2, 0);
  for(const auto& p : polygons)
    for(auto id : p) ++first[std::size_t(id) + 1];
  for(std::size_t v = 0; v <= max_id; ++v) first[v + 1] += first[v];
  std::vector<std::pair<std::size_t, std::size_t> > corner(n_corners); // (in, out) at the vertex
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  std::vector<std::size_t> ids;
  for(const auto& p : polygons) {
    ids.assign(boost::begin(p), boost::end(p));
    const std::size_t k = ids.size();
    for(std::size_t i = 0; i < k; ++i)
      for(std::size_t j = i + 1; j < k; ++j)
        if(ids[i] == ids[j]) return false; // a vertex twice in one polygon
    for(std::size_t i = 0; i < k; ++i)
      corner[fill[ids[i]]++] = std::make_pair(ids[(i + k - 1) % k], ids[(i + 1) % k]);
  }
  // at each vertex: every outgoing edge (v, out) once (then every oriented edge is used once, and
  // each corner has at most one successor, the corner across its outgoing edge: in == out); the
  // corners must then form one chain (exactly one without predecessor) or one cycle (none)
  std::vector<char> seen;
  for(std::size_t v = 0; v <= max_id; ++v) {
    const std::size_t b = first[v], e = first[v + 1], k = e - b;
    if(k == 0) continue;
    std::size_t start = b, starts = 0;
    for(std::size_t i = b; i < e; ++i) {
      bool has_predecessor = false;
      for(std::size_t j = b; j < e; ++j) {
        if(j != i && corner[j].second == corner[i].second) return false; // (v, out) twice
        has_predecessor = has_predecessor || corner[j].second == corner[i].first;
      }
      if(!has_predecessor) { start = i; ++starts; }
    }
    if(starts > 1) return false;
    seen.assign(k, 0);
    std::size_t visited = 0;
    for(std::size_t i = start; i != e && !seen[i - b];) {
      seen[i - b] = 1;
      ++visited;
      std::size_t next = e;
      for(std::size_t j = b; j < e; ++j)
        if(corner[j].first == corner[i].second) { next = j; break; }
      i = next;
    }
    if(visited != k) return false; // more than one fan around v
  }
  return true;
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_POLYGON_SOUP_H
