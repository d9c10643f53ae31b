// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The blend of a merged mesh across its seam: the pasted region between the feature and the
// target (the band), the seam and the seam's strip are replaced by the smoothest surface that
// meets the target and the feature with their tangent planes: the system of CGAL's
// Polygon_mesh_processing::fair() (a discrete bi-Laplacian with cotangent weights, C1 at the
// fixed vertices), solved as the symmetric system it is (internal/bilaplacian_fairing.h). The
// feature and every target vertex stay where they are.

#ifndef CGAL_POISSON_MESH_MERGING_SEAM_FAIRING_H
#define CGAL_POISSON_MESH_MERGING_SEAM_FAIRING_H

#include <CGAL/Poisson_mesh_merging/parameters.h>
#include <CGAL/Poisson_mesh_merging/stitch.h>
#include <CGAL/Poisson_mesh_merging/internal/bilaplacian_fairing.h>
#include <CGAL/Poisson_mesh_merging/internal/geometry.h>

#include <CGAL/Weights/cotangent_weights.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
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
/// The weights of the bi-Laplacian of `fair_seam()`.
enum class Seam_fairing_weights
{
  /// cotangent weights of the undeformed shape: a face that is a source face has its source
  /// triangle's angles and area (scaled), the others their output triangle's (default)
  SOURCE,
  /// CGAL's cotangent weights of the output as it is (`Polygon_mesh_processing::fair()`'s default)
  OUTPUT,
  /// uniform weights (the umbrella operator): the fallback when the others throw the surface out
  UNIFORM
};

#ifndef DOXYGEN_RUNNING
namespace internal {
/// the uniform weights of `Polygon_mesh_processing::fair()` (the umbrella operator), written here
/// because CGAL 5.5 has them only in a deprecated internal header
template <typename Mesh>
struct Uniform_fairing_weights
{
  double w_ij(typename boost::graph_traits<Mesh>::halfedge_descriptor) const { return 1.; }
  double w_i(typename boost::graph_traits<Mesh>::vertex_descriptor) const { return 1.; }
};

/// cotangent weights of `Polygon_mesh_processing::fair()` taken on a reference shape: an output
/// face that is a source face has the source's triangle (scaled by `scale`: angles and areas as
/// the undeformed region's), the others their output triangle. The deformation can crumple a
/// wide band before it is faired; the cotangents of its folded triangles would throw the faired
/// surface out (blades), the source's do not. Cotangents are clamped to [0, 1e3] (CGAL's
/// secure cotangent weights clamp them too); `w_i` is the inverse of a third of the reference
/// area around the vertex. Written here because CGAL's weights read the mesh's own points.
template <typename OutputMesh, typename SourceMesh>
struct Reference_cotangent_weights
{
  using out_vertex = typename boost::graph_traits<OutputMesh>::vertex_descriptor;
  using out_halfedge = typename boost::graph_traits<OutputMesh>::halfedge_descriptor;
  using source_vertex = typename boost::graph_traits<SourceMesh>::vertex_descriptor;
  const OutputMesh* out;
  const SourceMesh* source;
  const std::unordered_map<out_vertex, source_vertex>* to_source; // output vertices of source vertices
  double scale;

  std::array<double, 3> point(out_halfedge h, bool from_source) const
  {
    const out_vertex v = target(h, *out);
    if(from_source) {
      const Vec3 p = to_vec3(get(CGAL::vertex_point, *source, to_source->at(v)));
      return {{scale * p[0], scale * p[1], scale * p[2]}};
    }
    return to_vec3(get(CGAL::vertex_point, *out, v));
  }
  // the corners of the face of `h` (h's target, then the next two), in the reference shape
  std::array<std::array<double, 3>, 3> corners(out_halfedge h) const
  {
    const out_halfedge hs[3] = {h, next(h, *out), next(next(h, *out), *out)};
    source_vertex sv[3];
    for(int k = 0; k < 3; ++k) {
      const auto it = to_source->find(target(hs[k], *out));
      sv[k] = it == to_source->end() ? boost::graph_traits<SourceMesh>::null_vertex() : it->second;
    }
    typename boost::graph_traits<SourceMesh>::face_descriptor f;
    const bool from_source = spans_face(*source, sv[0], sv[1], sv[2], f);
    return {{point(hs[0], from_source), point(hs[1], from_source), point(hs[2], from_source)}};
  }

  double w_ij(out_halfedge h) const
  {
    double w = 0.;
    for(out_halfedge k : {h, opposite(h, *out)}) {
      if(is_border(k, *out)) continue;
      // the corner opposite to k's edge: target(next(k)), between k's source and target
      const auto c = corners(next(k, *out)); // c[0]: the opposite corner, c[1]: k's source, c[2]: k's target
      const Vec3 a = sub(c[1], c[0]), b = sub(c[2], c[0]);
      const double sine = norm(cross(a, b)), cosine = dot(a, b);
      w += sine > 0. ? (std::min)(1e3, (std::max)(0., cosine / sine)) : 1e3;
    }
    return w;
  }
  double w_i(out_vertex v) const
  {
    double area = 0.;
    for(out_halfedge h : halfedges_around_target(halfedge(v, *out), *out)) {
      if(is_border(h, *out)) continue;
      const auto c = corners(h);
      area += 0.5 * norm(cross(sub(c[1], c[0]), sub(c[2], c[0]))) / 3.;
    }
    return area > 0. ? 1. / area : 1.;
  }
};
} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
/// What `fair_seam()` did.
struct Seam_fairing_result
{
  /// `false` if nothing was faired: `Seam_fairing::NONE`, no free vertex, or the solver failed
  /// (then no vertex moved)
  bool faired = false;
  std::size_t number_of_faired_vertices = 0; ///< the vertices that moved
  std::size_t number_of_faired_target_vertices = 0; ///< of those, the target's (in `Ω1`)
  /// the weights used: those asked for, or `Seam_fairing_weights::UNIFORM` if theirs gave a result
  /// out of the faired zone's envelope (a vertex beyond its box grown by half its diagonal, or the
  /// zone's area more than doubled)
  Seam_fairing_weights weights = Seam_fairing_weights::SOURCE;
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
/// They are moved as `Polygon_mesh_processing::fair()` with `fairing_continuity` 1 moves them (its
/// system, solved by Cholesky: the result is `fair()`'s to rounding, 2.3 times faster on a
/// 126K-vertex region), with the cotangent weights `weights` (or, if their result is out of the
/// faired zone's envelope, uniform weights, `Seam_fairing_result::weights`; if those fail too,
/// nothing moves): the faired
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
                              Seam_fairing mode = Seam_fairing::ACROSS_SEAM, double source_scale = 1.,
                              Seam_fairing_weights weights = Seam_fairing_weights::SOURCE)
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
  decltype(vid)().swap(vid); // not read below: one hash node per output vertex, freed before the fairing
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
  std::vector<Point> seam_before, before;
  for(std::size_t o : stitch.seam) seam_before.push_back(get(vpm, ov[o]));
  for(out_vertex v : free_vertices) before.push_back(get(vpm, v));
  // the envelope of a sound result: the box of the free vertices and their neighbours, grown by
  // half its diagonal on each side, and the area of their faces at most doubled
  Bbox_3 box;
  std::vector<typename boost::graph_traits<OutputMesh>::face_descriptor> zone;
  {
    std::unordered_set<typename boost::graph_traits<OutputMesh>::face_descriptor> seen;
    for(out_vertex v : free_vertices)
      for(auto f : faces_around_target(halfedge(v, out), out))
        if(f != boost::graph_traits<OutputMesh>::null_face() && seen.insert(f).second) zone.push_back(f);
    for(auto f : zone)
      for(out_vertex w : vertices_around_face(halfedge(f, out), out)) box += get(vpm, w).bbox();
  }
  auto zone_area = [&]() {
    double a = 0.;
    for(auto f : zone) a += CGAL::to_double(Polygon_mesh_processing::face_area(f, out));
    return a;
  };
  const double area_before = zone_area();
  const double grow = 0.5 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
  const Bbox_3 envelope(box.xmin() - grow, box.ymin() - grow, box.zmin() - grow,
                        box.xmax() + grow, box.ymax() + grow, box.zmax() + grow);
  // fairs with `fair_with()`; on a solver failure or a result out of the envelope, puts the
  // vertices back and returns false
  auto attempt = [&](auto fair_with) {
    bool sound = fair_with();
    for(std::size_t i = 0; sound && i < free_vertices.size(); ++i)
      sound = CGAL::do_overlap(get(vpm, free_vertices[i]).bbox(), envelope);
    sound = sound && zone_area() <= 2. * area_before;
    if(!sound)
      for(std::size_t i = 0; i < free_vertices.size(); ++i) put(vpm, free_vertices[i], before[i]);
    return sound;
  };
  std::unordered_map<out_vertex, typename boost::graph_traits<SourceMesh>::vertex_descriptor> to_source;
  {
    std::size_t i = 0;
    for(auto v : vertices(source)) {
      const std::ptrdiff_t o = stitch.source_to_output[i++];
      if(o >= 0) to_source.emplace(ov[std::size_t(o)], v);
    }
  }
  const internal::Reference_cotangent_weights<OutputMesh, SourceMesh> reference{&out, &source, &to_source, source_scale};
  result.weights = weights;
  if(!attempt([&] {
       return weights == Seam_fairing_weights::SOURCE
                ? internal::fair_bilaplacian(out, free_vertices, reference)
                : internal::fair_bilaplacian(out, free_vertices,
                                             CGAL::Weights::Secure_cotangent_weight_with_voronoi_area<OutputMesh, decltype(vpm)>(out, vpm));
     })) {
    // the cotangent weights of folded or needle triangles (a source that intersects itself in
    // the band) can throw the faired surface far out; the uniform (umbrella) weights cannot
    if(!attempt([&] { return internal::fair_bilaplacian(out, free_vertices, internal::Uniform_fairing_weights<OutputMesh>()); }))
      return result;
    result.weights = Seam_fairing_weights::UNIFORM;
  }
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
