// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// How a merged mesh looks at its seam: the dihedral angles across the seam against those of the
// two regions it joins (a crease or a fold shows there), the smallest angle of the faces at the
// seam, and the self-intersections that the merge made (CGAL's
// Polygon_mesh_processing::self_intersections() on the faces within reach of the pasted region).

#ifndef CGAL_POISSON_MESH_MERGING_SEAM_QUALITY_H
#define CGAL_POISSON_MESH_MERGING_SEAM_QUALITY_H

#include <CGAL/Poisson_mesh_merging/stitch.h>
#include <CGAL/Poisson_mesh_merging/internal/geometry.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// The figures of the seam of a merged mesh, from `measure_seam()`. Angles are in degrees; a
/// dihedral angle is the angle between the normals of the two faces of an edge (0 where they are
/// coplanar, 180 for a complete fold).
struct Seam_statistics
{
  std::size_t number_of_seam_edges = 0;
  double median_dihedral = 0.;  ///< over the seam edges
  double p90_dihedral = 0.;     ///< 90th percentile over the seam edges
  double max_dihedral = 0.;     ///< over the seam edges
  /// over the edges of the pasted region that are not on the seam (its own shape, for reference)
  double pasted_region_median_dihedral = 0.;
  /// over the interior edges of the target region `Ω1` in the target mesh (for reference)
  double target_region_median_dihedral = 0.;
  /// the smallest angle of the faces with a vertex on the seam
  double smallest_angle = 0.;
  /// the pairs of intersecting output faces of which at least one is a face of the pasted region
  /// or of the seam (a face that is not a target face), but for those of
  /// `number_of_inherited_self_intersections`
  std::size_t number_of_self_intersections = 0;
  /// the pairs of intersecting output faces that are two source faces of which one is, or shares a
  /// vertex with, a source face that intersects the source already (a source mesh that intersects
  /// itself inside the region: the merge moves those faces a little; not counted above)
  std::size_t number_of_inherited_self_intersections = 0;
  /// the first of those pairs (output face indices, in the iteration order of `faces(out)`), at
  /// most 20
  std::vector<std::pair<std::size_t, std::size_t> > self_intersecting_faces;
  /// a point where the first pair intersects (the centroid of its first face); unset without pairs
  std::array<double, 3> self_intersection_location = {{0., 0., 0.}};

  /// `true` if the seam is a crease: its median dihedral angle is above twice the larger of the
  /// two regions' medians plus 5 degrees (the regions' own roughness does not count as a crease)
  bool is_creased() const
  {
    return median_dihedral > 2. * (std::max)(pasted_region_median_dihedral, target_region_median_dihedral) + 5.;
  }
};

#ifndef DOXYGEN_RUNNING
namespace internal {

/// the value at fraction `q` of the sorted values (nearest rank); 0 for none
inline double seam_quantile(std::vector<double> v, double q)
{
  if(v.empty()) return 0.;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * double(v.size()))) ;
  return v[(std::min)(v.size() - 1, i == 0 ? 0 : i - 1)];
}

/// the dihedral angles of the edges whose two faces are both in `in` (a predicate on faces), and
/// not excluded by `skip_edge(halfedge)`
template <typename Mesh, typename InFace, typename SkipEdge>
std::vector<double> dihedral_angles(const Mesh& m, const InFace& in, const SkipEdge& skip_edge)
{
  const auto vpm = get(CGAL::vertex_point, m);
  auto corners = [&](typename boost::graph_traits<Mesh>::face_descriptor f) {
    std::array<std::array<double, 3>, 3> t;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m)) t[i++] = to_vec3(get(vpm, v));
    return t;
  };
  std::vector<double> out;
  for(auto e : edges(m)) {
    const auto h = halfedge(e, m);
    if(is_border_edge(h, m)) continue;
    const auto f = face(h, m), g = face(opposite(h, m), m);
    if(!in(f) || !in(g) || skip_edge(h)) continue;
    out.push_back(normal_angle_degrees(corners(f), corners(g)));
  }
  return out;
}

} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
/// measures the seam of a merged mesh: `out` and `stitch` as written by `stitch_into_target()`
/// (or `merge_meshes()`), `tm` and `target_roi` its target mesh and target region `Ω1`.
///
/// The pasted region is the set of output faces reached from a face with a vertex of the region
/// that is not on the seam without crossing a seam edge; the target faces are the output faces
/// whose three vertices are those of a face of `target`; the faces that are neither (the seam's
/// strip, split target faces) count with the pasted region as new faces. Self-intersections are
/// searched, with `Polygon_mesh_processing::self_intersections()`, among the new faces and the
/// output faces whose bounding box meets the bounding box of all new faces; a pair counts if one
/// of its faces is new.
///
/// A pair of faces that are both faces of `sm` (their three vertices are the output vertices of a
/// source face) is counted apart, as inherited, if one of them is, or shares a vertex with, a face
/// of the pasted region that intersects `sm` already (`self_intersections()` on the source faces
/// of the region).
///
/// \tparam OutputMesh, SourceMesh, TargetMesh models of `FaceListGraph` (triangle meshes)
template <typename OutputMesh, typename SourceMesh, typename TargetMesh, typename FaceRange>
Seam_statistics measure_seam(const OutputMesh& out, const Stitch_result& stitch, const SourceMesh& sm,
                             const TargetMesh& tm, const FaceRange& target_roi)
{
  using out_face = typename boost::graph_traits<OutputMesh>::face_descriptor;
  using out_vertex = typename boost::graph_traits<OutputMesh>::vertex_descriptor;
  using out_halfedge = typename boost::graph_traits<OutputMesh>::halfedge_descriptor;
  Seam_statistics st;
  const std::vector<out_vertex> ov(vertices(out).begin(), vertices(out).end());
  std::unordered_map<out_vertex, std::size_t> vid;
  for(std::size_t i = 0; i < ov.size(); ++i) vid.emplace(ov[i], i);
  std::unordered_map<out_face, std::size_t> fid;
  {
    std::size_t i = 0;
    for(out_face f : faces(out)) fid.emplace(f, i++);
  }
  // seam edges, as sorted output index pairs
  std::set<std::pair<std::size_t, std::size_t> > seam_edges;
  std::vector<char> on_seam(ov.size(), 0);
  for(std::size_t i = 0; i < stitch.seam.size(); ++i) {
    const std::size_t a = stitch.seam[i], b = stitch.seam[(i + 1) % stitch.seam.size()];
    seam_edges.emplace((std::min)(a, b), (std::max)(a, b));
    on_seam[a] = 1;
  }
  auto is_seam = [&](out_halfedge h) {
    const std::size_t a = vid.at(source(h, out)), b = vid.at(target(h, out));
    return seam_edges.count({(std::min)(a, b), (std::max)(a, b)}) != 0;
  };
  // the target vertex of each output vertex that comes from the target; an output face is a
  // target face when its three vertices come from the target and span a face there
  const auto o2t = internal::output_origins(stitch.target_to_output, tm, ov.size());
  auto is_target_face = [&](out_face f) {
    std::array<typename boost::graph_traits<TargetMesh>::vertex_descriptor, 3> t;
    int k = 0;
    for(out_vertex v : vertices_around_face(halfedge(f, out), out)) t[k++] = o2t[vid.at(v)];
    typename boost::graph_traits<TargetMesh>::face_descriptor g;
    return internal::spans_face(tm, t[0], t[1], t[2], g) || internal::spans_face(tm, t[1], t[0], t[2], g); // either orientation
  };
  // the pasted region: flood fill from the faces at region vertices off the seam
  std::vector<char> region_vertex(ov.size(), 0);
  for(std::ptrdiff_t o : stitch.source_to_output)
    if(o >= 0 && !on_seam[std::size_t(o)]) region_vertex[std::size_t(o)] = 1;
  std::unordered_set<out_face> region;
  std::vector<out_face> stack;
  for(out_face f : faces(out))
    for(out_vertex v : vertices_around_face(halfedge(f, out), out))
      if(region_vertex[vid.at(v)] && region.insert(f).second) { stack.push_back(f); break; }
  while(!stack.empty()) {
    const out_face f = stack.back();
    stack.pop_back();
    for(out_halfedge h : halfedges_around_face(halfedge(f, out), out)) {
      if(is_seam(h) || is_border(opposite(h, out), out)) continue;
      const out_face g = face(opposite(h, out), out);
      if(region.insert(g).second) stack.push_back(g);
    }
  }
  std::unordered_set<out_face> is_new;
  for(out_face f : faces(out))
    if(region.count(f) || !is_target_face(f)) is_new.insert(f);

  const auto vpm = get(CGAL::vertex_point, out);
  auto corners = [&](out_face f) {
    std::array<std::array<double, 3>, 3> t;
    int i = 0;
    for(out_vertex v : vertices_around_face(halfedge(f, out), out)) t[i++] = internal::to_vec3(get(vpm, v));
    return t;
  };
  // the seam's dihedral angles, and the smallest angle of the faces at the seam
  std::vector<double> seam_angles;
  st.smallest_angle = 180.;
  for(auto e : edges(out)) {
    const out_halfedge h = halfedge(e, out);
    if(!is_seam(h) || is_border_edge(h, out)) continue;
    seam_angles.push_back(internal::normal_angle_degrees(corners(face(h, out)), corners(face(opposite(h, out), out))));
  }
  for(out_face f : faces(out)) {
    bool at_seam = false;
    for(out_vertex v : vertices_around_face(halfedge(f, out), out)) at_seam = at_seam || on_seam[vid.at(v)];
    if(at_seam) st.smallest_angle = (std::min)(st.smallest_angle, internal::smallest_angle_degrees(corners(f)));
  }
  st.number_of_seam_edges = seam_angles.size();
  st.median_dihedral = internal::seam_quantile(seam_angles, 0.5);
  st.p90_dihedral = internal::seam_quantile(seam_angles, 0.9);
  st.max_dihedral = seam_angles.empty() ? 0. : *std::max_element(seam_angles.begin(), seam_angles.end());
  st.pasted_region_median_dihedral = internal::seam_quantile(
    internal::dihedral_angles(out, [&](out_face f) { return region.count(f) != 0; }, is_seam), 0.5);
  {
    const std::unordered_set<typename boost::graph_traits<TargetMesh>::face_descriptor> roi(target_roi.begin(),
                                                                                          target_roi.end());
    st.target_region_median_dihedral = internal::seam_quantile(
      internal::dihedral_angles(tm, [&](auto f) { return roi.count(f) != 0; }, [](auto) { return false; }), 0.5);
  }

  // self-intersections near the new faces
  Bbox_3 box;
  for(out_face f : is_new)
    for(out_vertex v : vertices_around_face(halfedge(f, out), out)) box += get(vpm, v).bbox();
  std::vector<out_face> candidates;
  for(out_face f : faces(out)) {
    if(is_new.count(f)) { candidates.push_back(f); continue; }
    Bbox_3 b;
    for(out_vertex v : vertices_around_face(halfedge(f, out), out)) b += get(vpm, v).bbox();
    if(CGAL::do_overlap(b, box)) candidates.push_back(f);
  }
  std::vector<std::pair<out_face, out_face> > pairs;
  Polygon_mesh_processing::self_intersections(candidates, out, std::back_inserter(pairs));
  // the source face of an output face whose three vertices come from one
  using source_vertex = typename boost::graph_traits<SourceMesh>::vertex_descriptor;
  using source_face = typename boost::graph_traits<SourceMesh>::face_descriptor;
  const auto o2s = internal::output_origins(stitch.source_to_output, sm, ov.size());
  auto source_face_of = [&](out_face f, source_face& sf) {
    std::array<source_vertex, 3> t;
    int k = 0;
    for(out_vertex v : vertices_around_face(halfedge(f, out), out)) t[k++] = o2s[vid.at(v)];
    return internal::spans_face(sm, t[0], t[1], t[2], sf);
  };
  // The source's vertices at its own self-intersections inside the pasted region, as far as the
  // pairs of source faces in `pairs` ask: the source faces of the region whose box meets the box
  // of those faces and of their neighbours (the faces that share a vertex with them) are searched,
  // which finds every intersection of a neighbour with a region face. None are searched as long as
  // the output has no new self-intersection between source faces (a search of the whole region
  // costs as much as the search in the output: 0.3 s of a 0.9 s measure at a 126K-vertex region).
  std::unordered_set<source_vertex> near_source_intersection;
  {
    const auto spm = get(CGAL::vertex_point, sm);
    auto face_box = [&](source_face h) {
      Bbox_3 b;
      for(source_vertex v : vertices_around_face(halfedge(h, sm), sm)) b += get(spm, v).bbox();
      return b;
    };
    Bbox_3 asked;
    bool any = false;
    source_face sf, sg;
    for(const auto& p : pairs)
      if((is_new.count(p.first) || is_new.count(p.second)) && source_face_of(p.first, sf) && source_face_of(p.second, sg))
        for(source_face h : {sf, sg})
          for(source_vertex v : vertices_around_face(halfedge(h, sm), sm))
            for(source_face n : faces_around_target(halfedge(v, sm), sm))
              if(n != boost::graph_traits<SourceMesh>::null_face()) { asked += face_box(n); any = true; }
    if(any) {
      std::vector<source_face> searched;
      for(out_face f : region)
        if(source_face_of(f, sf) && CGAL::do_overlap(face_box(sf), asked)) searched.push_back(sf);
      std::vector<std::pair<source_face, source_face> > in_source;
      Polygon_mesh_processing::self_intersections(searched, sm, std::back_inserter(in_source));
      for(const auto& p : in_source)
        for(source_face g : {p.first, p.second})
          for(source_vertex v : vertices_around_face(halfedge(g, sm), sm)) near_source_intersection.insert(v);
    }
  }
  auto is_inherited = [&](out_face f, out_face g) {
    source_face sf, sg;
    if(near_source_intersection.empty() || !source_face_of(f, sf) || !source_face_of(g, sg)) return false;
    for(source_face h : {sf, sg})
      for(source_vertex v : vertices_around_face(halfedge(h, sm), sm))
        if(near_source_intersection.count(v)) return true;
    return false;
  };
  for(const auto& p : pairs) {
    if(!is_new.count(p.first) && !is_new.count(p.second)) continue; // the target's own
    if(is_inherited(p.first, p.second)) { ++st.number_of_inherited_self_intersections; continue; }
    if(st.number_of_self_intersections == 0) {
      const auto t = corners(p.first);
      for(int j = 0; j < 3; ++j) st.self_intersection_location[j] = (t[0][j] + t[1][j] + t[2][j]) / 3.;
    }
    if(st.self_intersecting_faces.size() < 20) st.self_intersecting_faces.emplace_back(fid.at(p.first), fid.at(p.second));
    ++st.number_of_self_intersections;
  }
  return st;
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_SEAM_QUALITY_H
