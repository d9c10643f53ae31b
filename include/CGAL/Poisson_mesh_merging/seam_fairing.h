// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The blend of a merged mesh across its seam: the pasted region between the feature and the
// target (the band), the seam and the seam's strip are replaced by the smoothest surface that
// meets the target and the feature with their tangent planes, CGAL's
// Polygon_mesh_processing::fair() (a discrete bi-Laplacian with cotangent weights, C1 at the
// fixed vertices). The feature and every target vertex stay where they are.

#ifndef CGAL_POISSON_MESH_MERGING_SEAM_FAIRING_H
#define CGAL_POISSON_MESH_MERGING_SEAM_FAIRING_H

#include <CGAL/Poisson_mesh_merging/parameters.h>
#include <CGAL/Poisson_mesh_merging/stitch.h>

#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// how many rings of the target region's vertices around the seam `fair_seam()` moves with
/// `Seam_fairing::ACROSS_SEAM`
constexpr int seam_fairing_target_rings = 2;

/// \ingroup PkgPoissonMeshMergingRef
/// What `fair_seam()` did.
struct Seam_fairing_result
{
  /// `false` if nothing was faired: `Seam_fairing::NONE`, no free vertex, or the solver failed
  /// (then no vertex moved)
  bool faired = false;
  std::size_t number_of_faired_vertices = 0; ///< the vertices that moved
  std::size_t number_of_faired_target_vertices = 0; ///< of those, the target's (in `Ω1`)
  /// the largest move of a seam vertex, relative to the mean length of the seam's edges (0 with
  /// `Seam_fairing::REGION_SIDE`: the seam stays on its target points)
  double max_seam_displacement = 0.;
};

/// \ingroup PkgPoissonMeshMergingRef
/// fairs the seam of a merged mesh: `out` and `stitch` as written by `stitch_into_target()` for
/// a region of `source` pasted onto the region `target_roi` (`Ω1`) of `target`.
///
/// The vertices that move are
/// - the output vertices that are neither target vertices (`stitch.target_to_output`) nor the
///   source vertices for which `is_fixed(v)` is `true` (the feature's, in `merge_meshes()`): the
///   pasted region's band, the seam's strip (its Steiner points) and the seam; with
///   `Seam_fairing::REGION_SIDE` not the seam (`stitch.seam`);
/// - with `Seam_fairing::ACROSS_SEAM`, also the target vertices of `Ω1` (all their faces in
///   `target_roi`) within `seam_fairing_target_rings` edges of those: the target then turns
///   towards the region where the band is too thin to turn alone; the target outside `Ω1` and
///   `Ω1`'s border never move.
///
/// They are moved by `Polygon_mesh_processing::fair()` with `fairing_continuity` 1: the faired
/// surface meets the fixed vertices with their tangent planes (it needs the fixed vertices'
/// one-ring on both sides, the target's and the feature's). Nothing moves with
/// `Seam_fairing::NONE`, when there is no free vertex or when the solver fails.
///
/// \tparam OutputMesh a model of `MutableFaceGraph` (triangle mesh) with internal vertex points
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph`
/// \tparam IsFixed a unary predicate on `boost::graph_traits<SourceMesh>::vertex_descriptor`
template <typename OutputMesh, typename SourceMesh, typename TargetMesh, typename FaceRange, typename IsFixed>
Seam_fairing_result fair_seam(OutputMesh& out, const Stitch_result& stitch, const SourceMesh& source,
                              const TargetMesh& target, const FaceRange& target_roi, const IsFixed& is_fixed,
                              Seam_fairing mode = Seam_fairing::ACROSS_SEAM)
{
  using out_vertex = typename boost::graph_traits<OutputMesh>::vertex_descriptor;
  using target_face = typename boost::graph_traits<TargetMesh>::face_descriptor;
  Seam_fairing_result result;
  if(mode == Seam_fairing::NONE) return result;
  const std::vector<out_vertex> ov(vertices(out).begin(), vertices(out).end());
  std::unordered_map<out_vertex, std::size_t> vid;
  for(std::size_t i = 0; i < ov.size(); ++i) vid.emplace(ov[i], i);
  // 0: free, 1: fixed; `movable`: a target vertex inside Ω1
  std::vector<char> fixed(ov.size(), 0), movable(ov.size(), 0);
  {
    const std::unordered_set<target_face> roi(std::begin(target_roi), std::end(target_roi));
    std::size_t i = 0;
    for(auto v : vertices(target)) {
      const std::ptrdiff_t o = stitch.target_to_output[i++];
      if(o < 0) continue;
      fixed[std::size_t(o)] = 1;
      bool inside = true;
      for(target_face f : faces_around_target(halfedge(v, target), target))
        inside = inside && f != boost::graph_traits<TargetMesh>::null_face() && roi.count(f) != 0;
      movable[std::size_t(o)] = inside;
    }
  }
  {
    std::size_t i = 0;
    for(auto v : vertices(source)) {
      const std::ptrdiff_t o = stitch.source_to_output[i++];
      if(o >= 0 && is_fixed(v)) fixed[std::size_t(o)] = 1;
    }
  }
  if(mode == Seam_fairing::REGION_SIDE)
    for(std::size_t o : stitch.seam) fixed[o] = 1;
  if(mode == Seam_fairing::ACROSS_SEAM) // the rings of Ω1 around the free vertices
    for(int ring = 0; ring < seam_fairing_target_rings; ++ring) {
      std::vector<std::size_t> next;
      for(std::size_t i = 0; i < ov.size(); ++i) {
        if(!fixed[i] || !movable[i]) continue;
        for(out_vertex w : vertices_around_target(halfedge(ov[i], out), out))
          if(!fixed[vid.at(w)]) { next.push_back(i); break; }
      }
      for(std::size_t i : next) fixed[i] = 0;
    }
  std::vector<out_vertex> free_vertices;
  std::size_t free_target_vertices = 0;
  for(std::size_t i = 0; i < ov.size(); ++i)
    if(!fixed[i]) {
      free_vertices.push_back(ov[i]);
      free_target_vertices += movable[i];
    }
  if(free_vertices.empty()) return result;

  const auto vpm = get(CGAL::vertex_point, out);
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  std::vector<Point> seam_before;
  for(std::size_t o : stitch.seam) seam_before.push_back(get(vpm, ov[o]));
  if(!Polygon_mesh_processing::fair(out, free_vertices)) return result;
  result.faired = true;
  result.number_of_faired_vertices = free_vertices.size();
  result.number_of_faired_target_vertices = free_target_vertices;
  double length = 0.;
  const std::size_t n = stitch.seam.size();
  for(std::size_t i = 0; i < n; ++i)
    length += std::sqrt(CGAL::to_double(CGAL::squared_distance(seam_before[i], seam_before[(i + 1) % n])));
  if(n > 0 && length > 0.)
    for(std::size_t i = 0; i < n; ++i)
      result.max_seam_displacement = (std::max)(result.max_seam_displacement,
        std::sqrt(CGAL::to_double(CGAL::squared_distance(seam_before[i], get(vpm, ov[stitch.seam[i]])))) /
          (length / double(n)));
  return result;
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_SEAM_FAIRING_H
