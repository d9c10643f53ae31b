// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// Last step of the pipeline: the deformed source region, whose border loop lands on points of the
// target region, replaces the part of the target enclosed by those points.

#ifndef CGAL_POISSON_MESH_MERGING_STITCH_H
#define CGAL_POISSON_MESH_MERGING_STITCH_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>
#include <CGAL/Poisson_mesh_merging/internal/geometry.h>
#include <CGAL/Poisson_mesh_merging/internal/polygon_soup.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_grid.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_triangulation.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_embed.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_relax.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_remesh.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_split_face.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// Where every input vertex went in the output of `stitch_into_target()`, and what was done.
/// Output indices are positions in the iteration order of `vertices(out)`.
struct Stitch_result
{
  /// per target vertex (in the iteration order of `vertices(target)`): its output index, or -1 if
  /// it was inside the removed part
  std::vector<std::ptrdiff_t> target_to_output;
  /// per source vertex (in the iteration order of `vertices(source)`): its output index, or -1 if
  /// it is not a vertex of the region. A loop vertex maps to its seam vertex.
  std::vector<std::ptrdiff_t> source_to_output;
  /// the closed seam, in loop order (output indices), starting at the seam vertex of loop point 0
  std::vector<std::size_t> seam;
  /// \name Counts of both seam triangulations
  /// @{
  std::size_t number_of_seam_vertices = 0; ///< `seam.size()`
  /// target faces (or pieces of them) removed on the region's side of the seam
  std::size_t number_of_removed_target_faces = 0;
  /// source border edges that received seam vertices
  std::size_t number_of_split_source_edges = 0;
  /// vertices added inside the region faces whose border edges received seam vertices (graded
  /// rows); the remeshed strip's own are `Remeshed_seam::number_of_steiner_vertices`
  std::size_t number_of_region_steiner_vertices = 0;
  /// @}

  /// What the remeshed strip did (`Seam_triangulation::REMESHED`; with `EMBEDDED` every count is 0
  /// and `quality_reached` is `true`).
  struct Remeshed_seam
  {
    /// target vertices outside the loop removed for being too close to it
    std::size_t number_of_removed_target_vertices = 0;
    /// points that the strip's refinement put on loop segments (they are seam vertices)
    std::size_t number_of_points_on_loop_segments = 0;
    /// points that the strip's refinement put on kept target edges (each one splits the kept
    /// face behind it, into coplanar pieces)
    std::size_t number_of_points_on_kept_edges = 0;
    /// Steiner points added inside the strip
    std::size_t number_of_steiner_vertices = 0;
    /// the strip's Steiner points moved on the target for better 3D angles
    std::size_t number_of_relaxed_steiner_vertices = 0;
    /// edges of the strip flipped for better 3D angles
    std::size_t number_of_flips = 0;
    /// `false` if the refinement hit its step cap (the output is still valid)
    bool quality_reached = true;
  };
  /// the remeshed strip's counts
  Remeshed_seam remeshed;

  /// What embedding the loop in the target did (`Seam_triangulation::EMBEDDED`; with `REMESHED`
  /// every count is 0 and `snap_tolerance_used` is 0).
  struct Embedded_seam
  {
    /// target faces split at a loop point inside them
    std::size_t number_of_split_target_faces = 0;
    /// target edge splits: where a loop segment crosses a target edge and where a loop point is
    /// on (or snapped to) a point of a target edge
    std::size_t number_of_split_target_edges = 0;
    /// loop points that are (or snapped to) a target vertex
    std::size_t number_of_loop_points_on_target_vertices = 0;
    /// loop points that are (or snapped to) a point of a target edge
    std::size_t number_of_loop_points_on_target_edges = 0;
    /// existing vertices that a chart segment goes through
    std::size_t number_of_vertices_passed_through = 0;
    /// points moved by the snap tolerance (not exactly degenerate)
    std::size_t number_of_snapped_points = 0;
    /// edges flipped for better 3D angles inside the split target faces (the surface is unchanged)
    std::size_t number_of_flips = 0;
    /// the snap tolerance applied: the requested one, or 0 if snapping made the loop touch itself
    /// and the embedding was redone exactly
    double snap_tolerance_used = 0;
  };
  /// the embedded loop's counts
  Embedded_seam embedded;

  /// What the seam relaxation on the region's side did (named parameter `relax_seam`; all 0
  /// without it).
  struct Region_seam_relaxation
  {
    /// region vertices next to the seam moved in their tangent plane
    std::size_t number_of_moved_vertices = 0;
    /// edges flipped between two region faces next to the seam
    std::size_t number_of_flips = 0;
  };
  /// the region's seam relaxation's counts
  Region_seam_relaxation region_relaxation;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The defaults of the named parameters of `stitch_into_target()`, shared by `merge_meshes()`.
struct Stitch_defaults
{
  /// `snap_tolerance`: a tenth of the local edge length
  static constexpr double snap_tolerance = 0.1;
  /// `relax_seam`
  static constexpr bool relax_seam = true;
  /// `seam_triangulation`
  static constexpr Seam_triangulation seam_triangulation = Seam_triangulation::REMESHED;
};

#ifndef DOXYGEN_RUNNING
namespace internal {

inline bool is_finite3(const std::array<double, 3>& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

/// per output index (`n` output vertices), the vertex of `m` it comes from, or `m`'s null vertex;
/// `to_output` is a map of `Stitch_result` (`source_to_output` or `target_to_output`) for `m`
template <typename Mesh>
std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>
output_origins(const std::vector<std::ptrdiff_t>& to_output, const Mesh& m, std::size_t n)
{
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> origin(n, boost::graph_traits<Mesh>::null_vertex());
  std::size_t i = 0;
  for(auto v : vertices(m)) {
    const std::ptrdiff_t o = to_output[i++];
    if(o >= 0) origin[std::size_t(o)] = v;
  }
  return origin;
}

/// the face of `m` whose vertices are `a`, `b`, `c` in this order around it, if any
template <typename Mesh, typename Vertex>
bool spans_face(const Mesh& m, Vertex a, Vertex b, Vertex c, typename boost::graph_traits<Mesh>::face_descriptor& f)
{
  const Vertex none = boost::graph_traits<Mesh>::null_vertex();
  if(a == none || b == none || c == none) return false;
  const auto h = halfedge(a, b, m);
  if(!h.second || is_border(h.first, m) || target(next(h.first, m), m) != c) return false;
  f = face(h.first, m);
  return true;
}

} // namespace internal
#endif

#ifndef DOXYGEN_RUNNING
namespace internal {

/// The steps of `stitch_into_target()`, in order (`run()`); the state that they share is in the
/// members. The target side of the seam is made by one of two strategies: `remesh_seam_strip()`
/// (internal/stitch_remesh.h) or `Seam_embedder` (internal/stitch_embed.h).
template <typename SourceMesh, typename DeformedPointMap, typename TargetMesh, typename TargetChartMap,
          typename OutputMesh, typename ConstrainedMap, typename SourcePointMap, typename TargetPointMap>
class Seam_stitcher
{
  using SGT = boost::graph_traits<SourceMesh>;
  using TGT = boost::graph_traits<TargetMesh>;
  using s_vertex = typename SGT::vertex_descriptor;
  using s_face = typename SGT::face_descriptor;
  using s_halfedge = typename SGT::halfedge_descriptor;
  using t_vertex = typename TGT::vertex_descriptor;
  using t_face = typename TGT::face_descriptor;
  using CT = Stitch_chart_triangulation;
  using Point_2 = CT::Point_2;
  using Out_point = typename boost::property_traits<
    typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type;
  using Error = Error_code;

  // REMESHED: target vertices closer to the loop than this fraction of their shortest chart edge
  // are removed (the strip's refinement would otherwise follow them down to tiny triangles)
  static constexpr double remesh_clearance = 0.5;
  // the seam relaxation repairs the region's triangles next to the seam with an angle below this
  static constexpr double relax_angle_bound_degrees = 20.;

public:
  Seam_stitcher(const SourceMesh& source_mesh, DeformedPointMap deformed_positions, const TargetMesh& target_mesh,
                TargetChartMap target_chart, ConstrainedMap constrained, SourcePointMap svpm, TargetPointMap tvpm,
                const double tol, const bool relax, const Seam_triangulation seam_mode)
    : source_mesh(source_mesh), deformed_positions(deformed_positions), target_mesh(target_mesh),
      target_chart(target_chart), constrained(constrained), svpm(svpm), tvpm(tvpm), tol(tol), relax(relax),
      seam_mode(seam_mode), region(source_mesh) {}

  template <typename RegionFaceRange, typename ChartPoint, typename TargetFaceRange>
  Stitch_result run(const RegionFaceRange& region_faces, const std::vector<s_vertex>& loop_vertices,
                    const std::vector<ChartPoint>& loop_chart_points, const TargetFaceRange& target_region_faces,
                    OutputMesh& out)
  {
    check_loop_sizes(loop_vertices.size(), loop_chart_points.size());
    const std::vector<s_halfedge> cycle = read_region(region_faces);
    read_loop(loop_vertices, loop_chart_points);
    orient_loop(cycle);
    check_distinct_chart_points();
    check_counterclockwise();
    copy_target_vertices();
    read_target_faces(target_region_faces);
    add_target_triangles();
    make_target_side();
    output_target_vertices();
    output_region_vertices();
    output_target_faces();
    output_seam();
    output_region_faces();
    relax_region_seam_faces();
    build(out);
    return result;
  }

private:
  static Out_point make_point(const std::array<double, 3>& p) { return Out_point(p[0], p[1], p[2]); }
  /// loop position in the caller's numbering (for error indices)
  std::size_t user_index(std::size_t i) const { return reversed ? n - 1 - i : i; }

  // ---- loop sizes ----
  void check_loop_sizes(const std::size_t n_vertices, const std::size_t n_chart_points)
  {
    n = n_vertices;
    if(n_chart_points != n)
      throw Invalid_input(Error::INVALID_PARAMETER, "loop_vertices has " + std::to_string(n) +
                          " entries but loop_chart_points has " + std::to_string(n_chart_points) +
                          ": give one chart point per loop vertex");
    if(n < 3)
      throw Invalid_input(Error::DEGENERATE_INPUT, "the loop needs at least 3 vertices");
  }

  // ---- source region ----
  /// fills `region`; returns its single border cycle
  template <typename RegionFaceRange>
  std::vector<s_halfedge> read_region(const RegionFaceRange& region_faces)
  {
    std::unordered_set<s_face> source_faces(faces(source_mesh).begin(), faces(source_mesh).end());
    {
      std::size_t i = 0;
      for(s_face f : region_faces) {
        if(!source_faces.count(f) || !region.insert(f))
          throw Invalid_input(Error::INVALID_FACE, "region face #" + std::to_string(i) +
                              " is not a face of the source or is repeated", i);
        if(!is_triangle(halfedge(f, source_mesh), source_mesh))
          throw Invalid_input(Error::NOT_A_TRIANGLE_MESH, "region face #" + std::to_string(i) +
                              " of the source is not a triangle", i);
        ++i;
      }
    }
    if(region.size() == 0) throw Invalid_input(Error::EMPTY_REGION, "the source region has no face");
    const std::vector<std::vector<s_halfedge> > cycles = region.border_cycles();
    if(cycles.size() != 1)
      throw Invalid_input(Error::REGION_NOT_A_DISK, "the source region has " + std::to_string(cycles.size()) +
                          " border cycles; it must have exactly one (a disk, possibly with handles)");
    return cycles.front();
  }

  template <typename ChartPoint>
  void read_loop(const std::vector<s_vertex>& loop_vertices, const std::vector<ChartPoint>& loop_chart_points)
  {
    loop = loop_vertices;
    cpt.resize(n);
    for(std::size_t i = 0; i < n; ++i) {
      cpt[i] = {CGAL::to_double(loop_chart_points[i].x()), CGAL::to_double(loop_chart_points[i].y())};
      if(!std::isfinite(cpt[i][0]) || !std::isfinite(cpt[i][1]))
        throw Invalid_input(Error::DEGENERATE_INPUT, "loop chart point " + std::to_string(i) + " is not finite", i);
    }
  }

  /// the loop, in the orientation with the region on its left
  void orient_loop(const std::vector<s_halfedge>& cyc)
  {
    std::unordered_map<s_vertex, std::size_t> pos;
    for(std::size_t i = 0; i < n; ++i)
      if(!pos.emplace(loop[i], i).second)
        throw Invalid_input(Error::INVALID_LOOP, "loop vertex " + std::to_string(i) + " is repeated", i);
    if(cyc.size() != n)
      throw Invalid_input(Error::INVALID_LOOP, "the region's border cycle has " + std::to_string(cyc.size()) +
                          " vertices but the loop has " + std::to_string(n) +
                          ": loop_vertices must be the border cycle of region_faces");
    auto it0 = pos.find(source(cyc[0], source_mesh));
    if(it0 == pos.end())
      throw Invalid_input(Error::INVALID_LOOP, "a border vertex of the region is not in loop_vertices: "
                          "loop_vertices must be the border cycle of region_faces");
    const std::size_t s0 = it0->second;
    bool forward = true, backward = true;
    for(std::size_t k = 0; k < n; ++k) {
      const s_vertex v = source(cyc[k], source_mesh);
      if(loop[(s0 + k) % n] != v) forward = false;
      if(loop[(s0 + n - k) % n] != v) backward = false;
    }
    if(!forward && !backward) {
      std::size_t bad = 0;
      for(std::size_t k = 0; k < n; ++k)
        if(loop[(s0 + k) % n] != source(cyc[k], source_mesh)) { bad = (s0 + k) % n; break; }
      throw Invalid_input(Error::INVALID_LOOP, "loop_vertices is not the ordered border cycle of the "
                          "region (first mismatch at loop position " + std::to_string(bad) + ")", bad);
    }
    if(!forward) {
      reversed = true;
      std::reverse(loop.begin(), loop.end());
      std::reverse(cpt.begin(), cpt.end());
    }
  }

  void check_distinct_chart_points() const
  {
    std::vector<std::size_t> order(n);
    for(std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cpt[a] < cpt[b] || (cpt[a] == cpt[b] && a < b); });
    for(std::size_t k = 0; k + 1 < n; ++k)
      if(cpt[order[k]] == cpt[order[k + 1]]) {
        const std::size_t i = reversed ? n - 1 - order[k] : order[k + 1];
        const std::size_t j = reversed ? n - 1 - order[k + 1] : order[k];
        throw Invalid_input(Error::DEGENERATE_INPUT, "loop chart points " + std::to_string(j) + " and " +
                            std::to_string(i) + " coincide: the seam would be degenerate", i);
      }
  }

  void check_counterclockwise() const
  {
    double area2 = 0;
    for(std::size_t i = 0; i < n; ++i) {
      const auto &a = cpt[i], &b = cpt[(i + 1) % n];
      area2 += a[0] * b[1] - a[1] * b[0];
    }
    if(!(area2 > 0))
      throw Invalid_input(Error::INVALID_LOOP, "the loop runs clockwise in the target chart (with the "
                          "region on its left it must run counterclockwise): is the source region "
                          "oriented like the target, and the chart orientation preserving?");
  }

  // ---- target copy ----
  void copy_target_vertices()
  {
    for(t_vertex v : vertices(target_mesh)) {
      Stitch_vertex sv;
      sv.p = to_vec3(get(tvpm, v));
      sv.target_index = static_cast<long>(tverts.size());
      tindex.emplace(v, ct.add_vertex(sv));
      tverts.push_back(v);
    }
  }

  /// `tfaces` (all the target's faces) and `in_omega` (those of Ω1)
  template <typename TargetFaceRange>
  void read_target_faces(const TargetFaceRange& target_region_faces)
  {
    for(t_face f : faces(target_mesh)) {
      if(!is_triangle(halfedge(f, target_mesh), target_mesh))
        throw Invalid_input(Error::NOT_A_TRIANGLE_MESH, "target face #" + std::to_string(tfaces.size()) +
                            " is not a triangle", tfaces.size());
      tface_index.emplace(f, static_cast<int>(tfaces.size()));
      tfaces.push_back(f);
    }
    in_omega.assign(tfaces.size(), 0);
    std::size_t i = 0;
    for(t_face f : target_region_faces) {
      auto it = tface_index.find(f);
      if(it == tface_index.end() || in_omega[it->second])
        throw Invalid_input(Error::INVALID_FACE, "target region face #" + std::to_string(i) +
                            " is not a face of the target or is repeated", i);
      in_omega[it->second] = 1;
      ++i;
    }
    if(i == 0) throw Invalid_input(Error::EMPTY_REGION, "the target region Ω1 has no face");
  }

  /// the chart point of a vertex of Ω1 (read once)
  void read_chart_point(Stitch_vertex& sv) const
  {
    if(sv.has_chart) return;
    const auto c = get(target_chart, tverts[sv.target_index]);
    const double x = CGAL::to_double(c.x()), y = CGAL::to_double(c.y());
    if(!std::isfinite(x) || !std::isfinite(y))
      throw Invalid_input(Error::PARAMETERIZATION_FAILED, "the target chart point of target vertex " +
                          std::to_string(sv.target_index) + " is not finite", sv.target_index);
    sv.uv = Point_2(x, y);
    sv.has_chart = true;
    sv.radius = std::numeric_limits<double>::infinity();
  }

  void add_target_triangles()
  {
    ct.ts.reserve(tfaces.size() + 16 * n);
    ct.edge_triangle.reserve(3 * tfaces.size() + 48 * n);
    ct.target_edges.reserve(3 * tfaces.size() / 2 + 16);
    for(std::size_t fi = 0; fi < tfaces.size(); ++fi) {
      std::array<int, 3> t;
      int k = 0;
      for(auto h : halfedges_around_face(halfedge(tfaces[fi], target_mesh), target_mesh)) t[k++] = tindex[target(h, target_mesh)];
      if(in_omega[fi])
        for(int j = 0; j < 3; ++j) read_chart_point(ct.vs[t[j]]);
      for(int j = 0; j < 3; ++j) ct.target_edges.insert(CT::ukey(t[j], t[(j + 1) % 3]));
      if(ct.add_triangle(t[0], t[1], t[2], in_omega[fi] != 0, static_cast<int>(fi)) < 0)
        throw Invalid_input(Error::DEGENERATE_INPUT, "the target is not an oriented 2-manifold near face #" +
                            std::to_string(fi), fi);
      if(in_omega[fi]) {
        if(CT::orient(ct.vs[t[0]].uv, ct.vs[t[1]].uv, ct.vs[t[2]].uv) <= 0)
          throw Invalid_input(Error::PARAMETERIZATION_FAILED, "target face #" + std::to_string(fi) +
                              " is flipped or flat in the target chart: the chart must be one-to-one and "
                              "orientation preserving", fi);
        for(int j = 0; j < 3; ++j) { // snapping radii: shortest incident chart edge
          const double l = std::sqrt(CGAL::squared_distance(ct.vs[t[j]].uv, ct.vs[t[(j + 1) % 3]].uv));
          for(int x : {t[j], t[(j + 1) % 3]}) ct.vs[x].radius = (std::min)(ct.vs[x].radius, l);
        }
      }
    }
    n_target_vertices = ct.vs.size();
  }

  // ---- the target side of the seam: one of the two strategies ----
  void make_target_side()
  {
    const Chart_face_grid grid(ct, tfaces.size()); // for locating the loop points
    loop_cv.resize(n);
    chains.resize(n);
    if(seam_mode == Seam_triangulation::REMESHED) remesh_strip(grid);
    else embed_loop(grid);
  }

  void remesh_strip(const Chart_face_grid& grid)
  {
    // the loop edges of region faces whose vertices are all constrained: not split, so that those
    // faces are output whole
    std::vector<char> keep_whole(n, 0);
    for(std::size_t i = 0; i < n; ++i) {
      const auto h = halfedge(loop[i], loop[(i + 1) % n], source_mesh);
      if(!h.second || !region.contains(face(h.first, source_mesh))) continue;
      bool all = true;
      for(s_vertex v : vertices_around_face(h.first, source_mesh)) all = all && get(constrained, v);
      keep_whole[i] = all;
    }
    const Remesh_counts rc = remesh_seam_strip(
      ct, tfaces.size(), n_target_vertices, grid, cpt, keep_whole, relax, remesh_clearance,
      [this](std::size_t i) { return user_index(i); }, loop_cv, chains, removed_vertex);
    result.number_of_removed_target_faces = rc.removed_faces;
    Stitch_result::Remeshed_seam& r = result.remeshed;
    r.number_of_removed_target_vertices = rc.removed_vertices_near_loop;
    r.number_of_steiner_vertices = rc.steiner_vertices;
    r.number_of_points_on_kept_edges = rc.kept_edge_splits;
    r.number_of_points_on_loop_segments = rc.loop_splits;
    r.quality_reached = rc.quality_reached;
    // (the strip is Delaunay in the chart; angles in 3D differ where the chart stretches, hence the
    // strip's flips and moved Steiner points)
    r.number_of_flips = rc.flips;
    r.number_of_relaxed_steiner_vertices = rc.relaxed_steiner_vertices;
  }

  void embed_loop(const Chart_face_grid& grid)
  {
    auto ui = [this](std::size_t i) { return user_index(i); };
    Seam_embedder<decltype(ui)> embedder(ct, grid, cpt, ui, loop_cv, chains);
    removed_vertex.assign(n_target_vertices, 0);
    const Embed_counts ec = embedder.run(tol, removed_vertex);
    result.number_of_removed_target_faces = ec.removed_faces;
    Stitch_result::Embedded_seam& e = result.embedded;
    e.number_of_loop_points_on_target_vertices = ec.loop_points_on_target_vertices;
    e.number_of_loop_points_on_target_edges = ec.loop_points_on_target_edges;
    e.number_of_snapped_points = ec.snapped_points + ct.number_of_tolerance_snaps;
    e.number_of_flips = ec.flips;
    e.snap_tolerance_used = ec.snap_tolerance_used;
    e.number_of_split_target_edges = ct.number_of_split_edges;
    e.number_of_split_target_faces = ct.number_of_split_faces;
    e.number_of_vertices_passed_through = ct.number_of_vertices_passed_through;
  }

  // ---- output: the vertices ----
  void output_target_vertices()
  {
    cv_out.assign(ct.vs.size(), -1);
    std::vector<char> in_kept(ct.vs.size(), 0);
    for(const auto& t : ct.ts)
      if(t.alive)
        for(int x : t.v) in_kept[x] = 1;
    // a vertex is removed iff no kept face uses it and, for a target vertex, the strategy removed it
    for(std::size_t x = 0; x < ct.vs.size(); ++x)
      if(in_kept[x] || ct.vs[x].on_chain || (x < n_target_vertices && !removed_vertex[x])) {
        cv_out[x] = static_cast<std::ptrdiff_t>(points.size());
        points.push_back(make_point(ct.vs[x].p));
      }
    result.target_to_output.assign(cv_out.begin(), cv_out.begin() + n_target_vertices);
  }

  void output_region_vertices()
  {
    for(std::size_t i = 0; i < n; ++i) loop_pos.emplace(loop[i], i);
    for(std::size_t i = 0; i < n; ++i) s_out[loop[i]] = static_cast<std::size_t>(cv_out[loop_cv[i]]);
    for(s_vertex v : region.vertices()) {
      if(loop_pos.count(v)) continue;
      const std::array<double, 3> p = to_vec3(get(deformed_positions, v));
      if(!is_finite3(p))
        throw Invalid_input(Error::DEGENERATE_INPUT, "the deformed position of a region vertex is not finite");
      s_out[v] = points.size();
      points.push_back(make_point(p));
    }
    for(s_vertex v : vertices(source_mesh)) {
      auto it = s_out.find(v);
      result.source_to_output.push_back(it == s_out.end() ? -1 : static_cast<std::ptrdiff_t>(it->second));
    }
  }

  // ---- output: the faces ----
  void output_target_faces()
  {
    for(std::size_t t = 0; t < ct.ts.size(); ++t) {
      if(!ct.ts[t].alive) continue;
      const auto& v = ct.ts[t].v;
      polygons.push_back({static_cast<std::size_t>(cv_out[v[0]]), static_cast<std::size_t>(cv_out[v[1]]),
                          static_cast<std::size_t>(cv_out[v[2]])});
    }
  }

  /// output indices of the seam vertices strictly inside segment i
  std::vector<std::size_t> inner(std::size_t i) const
  {
    std::vector<std::size_t> r;
    const auto& ch = chains[i];
    for(std::size_t k = 0; k + 1 < ch.size(); ++k) r.push_back(static_cast<std::size_t>(cv_out[ch[k].second]));
    return r;
  }

  void output_seam()
  {
    for(std::size_t i = 0; i < n; ++i) {
      result.seam.push_back(static_cast<std::size_t>(cv_out[loop_cv[i]]));
      for(std::size_t x : inner(i)) result.seam.push_back(x);
      if(chains[i].size() > 1) ++result.number_of_split_source_edges;
    }
    result.number_of_seam_vertices = result.seam.size();
  }

  void output_region_faces()
  {
    first_region_polygon = polygons.size();
    for(s_face f : region.faces()) {
      std::array<s_halfedge, 3> hs;
      int k = 0;
      for(s_halfedge h : halfedges_around_face(halfedge(f, source_mesh), source_mesh)) hs[k++] = h;
      std::array<std::vector<std::size_t>, 3> side_points; // the seam points inside edge j
      int n_split = 0;
      for(int j = 0; j < 3; ++j) {
        const s_halfedge h = hs[j];
        if(region.contains(face(opposite(h, source_mesh), source_mesh))) continue;
        const std::size_t i = loop_pos.at(source(h, source_mesh));
        side_points[j] = inner(i);
        if(!side_points[j].empty()) ++n_split;
      }
      std::array<std::size_t, 3> c;
      for(int j = 0; j < 3; ++j) c[j] = s_out.at(source(hs[j], source_mesh));
      if(n_split == 0) {
        polygons.push_back(c);
        std::array<std::array<double, 3>, 3> st;
        for(int j = 0; j < 3; ++j) st[j] = to_vec3(get(svpm, source(hs[j], source_mesh)));
        region_shape.push_back(st);
        region_has_shape.push_back(1);
      } else {
        result.number_of_region_steiner_vertices += triangulate_split_face(c, side_points, points, polygons);
        region_shape.resize(polygons.size() - first_region_polygon);
        region_has_shape.resize(polygons.size() - first_region_polygon, 0);
      }
    }
  }

  // ---- the region's faces at the seam: relaxation and flips (internal/stitch_relax.h) ----
  void relax_region_seam_faces()
  {
    if(!relax) return;
    std::vector<std::array<double, 3> > pos(points.size());
    for(std::size_t x = 0; x < points.size(); ++x) pos[x] = to_vec3(points[x]);
    std::vector<char> on_seam(points.size(), 0), fixed(points.size(), 0);
    for(std::size_t x : result.seam) on_seam[x] = 1;
    for(s_vertex v : region.vertices())
      if(get(constrained, v)) fixed[s_out.at(v)] = 1;
    const Seam_relaxation_counts rc =
      relax_region_seam(pos, polygons, first_region_polygon, on_seam, fixed, region_shape,
                        region_has_shape, relax_angle_bound_degrees * CGAL_PI / 180.);
    for(std::size_t x : rc.moved_vertices) points[x] = make_point(pos[x]);
    result.region_relaxation.number_of_moved_vertices = rc.moved_vertices.size();
    result.region_relaxation.number_of_flips = rc.flips;
  }

  // ---- the output mesh ----
  void build(OutputMesh& out) const
  {
    if(!is_oriented_manifold_polygon_soup(polygons))
      throw Internal_error("the merged faces do not form a 2-manifold oriented mesh");
    OutputMesh local;
    Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, local);
    out = std::move(local);
  }

  // inputs
  const SourceMesh& source_mesh;
  DeformedPointMap deformed_positions;
  const TargetMesh& target_mesh;
  TargetChartMap target_chart;
  ConstrainedMap constrained;
  SourcePointMap svpm;
  TargetPointMap tvpm;
  const double tol;
  const bool relax;
  const Seam_triangulation seam_mode;
  // the region and its loop (with the region on its left)
  Face_set<SourceMesh> region;
  std::size_t n = 0;
  std::vector<s_vertex> loop;
  std::vector<std::array<double, 2> > cpt;
  bool reversed = false;
  // the target and its chart triangulation
  CT ct;
  std::unordered_map<t_vertex, int> tindex;
  std::vector<t_vertex> tverts;
  std::unordered_map<t_face, int> tface_index;
  std::vector<t_face> tfaces;
  std::vector<char> in_omega;
  std::size_t n_target_vertices = 0;
  // the seam in ct
  std::vector<int> loop_cv; // chart vertex of each loop point
  std::vector<std::vector<std::pair<int, int> > > chains;
  std::vector<char> removed_vertex; // per target vertex: removed by the seam strategy
  // the output
  Stitch_result result;
  std::vector<Out_point> points;
  std::vector<std::ptrdiff_t> cv_out;
  std::unordered_map<s_vertex, std::size_t> loop_pos;
  std::unordered_map<s_vertex, std::size_t> s_out;
  std::vector<std::array<std::size_t, 3> > polygons;
  std::size_t first_region_polygon = 0;
  std::vector<std::array<std::array<double, 3>, 3> > region_shape; // per region polygon: its source triangle
  std::vector<char> region_has_shape;                                // (not for the pieces of split faces)
};

} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
///
/// stitches a deformed source region into a copy of the target, in place of the part of the target
/// region `Ω1` enclosed by the region's border, and writes the merged mesh to `out`.
///
/// The border loop `v_0 .. v_{n-1}` of the region has landed on target points whose chart
/// coordinates are `c_0 .. c_{n-1}` (`loop_chart_points`); the target side of the seam is made in
/// one of two ways (named parameter `seam_triangulation`).
///
/// <b>Remeshed strip (`Seam_triangulation::REMESHED`, the default).</b> The target faces whose
/// chart triangle meets the polygon `c_0 .. c_{n-1}` or its inside are removed, and so are the
/// faces around every target vertex closer to the polygon than half its shortest chart edge
/// (such a vertex would force a sliver) or inside the diametral circle of a loop segment and
/// connected to the removed faces (it would make the refinement split the segment, and with it
/// the region face behind it); vertices on the border of `Ω1` are never removed this way. The strip between the polygon and the kept faces is triangulated afresh in the chart:
/// CGAL's constrained Delaunay triangulation of the loop points and the kept border, refined with
/// CGAL's Mesh_2 (the algorithm of `CGAL::Delaunay_mesher_2`, encroachment seen from the strip
/// only) to angles of at least 20.7 degrees in the chart (Ruppert's algorithm; no size bound, so
/// the triangles grade from the loop's spacing to the target's, and only sharp corners of the loop
/// or of the kept border can keep a smaller angle). A point that
/// the refinement puts on a loop segment becomes a seam vertex on the straight 3D segment between
/// the two loop points; one put on a kept target edge splits that edge and the kept face behind it
/// (on the target edge: the kept face keeps its plane), unless the pieces would have an angle
/// below 20 degrees and below the kept face's own: that face then joins the strip, which is
/// triangulated again (three times at most); the others get the piecewise-linear image of
/// their chart point. The strip's edges are then flipped where that increases the smallest 3D
/// angle (the chart may stretch: mean value coordinates do), and with `relax_seam` its Steiner
/// points move on the target (see below). A loop segment that is an edge of a region face whose
/// three vertices are constrained (`vertex_is_constrained_map`: the feature's faces in
/// `merge_meshes()`) is never split, so that face is output whole: a refinement point that would
/// encroach such a segment, or lie behind it, is not inserted (the strip next to it may keep
/// triangles below 20.7 degrees). Loop points are never moved: `v_i`
/// is placed exactly at the target point of `c_i`, and no target vertex is shared with the seam.
/// The strip's triangles are chords of the target near the seam (their vertices are on the
/// target surface). On jittered grids `test_stitch` checks that the target side of the seam has
/// no angle below the smaller of 20.7 degrees and the target region's smallest; the benchmark
/// `bench_stitch` prints the smallest seam angles of both ways (benchmark/README.md).
///
/// <b>Exact embedding (`Seam_triangulation::EMBEDDED`).</b> The polyline `c_0 c_1 .. c_{n-1} c_0`
/// is embedded exactly in the chart triangulation of `Ω1`: each `c_i` becomes a vertex (a target
/// vertex if it is one, a split target edge if it lies on one, else a split target face), each
/// chart segment `c_i c_{i+1}` is traced through the triangulation with exact orientation
/// predicates and every target edge it crosses is split at the crossing (the 3D point is the
/// linear interpolation along the target edge; a loop point gets the piecewise-linear image of
/// its chart point). The target faces on the left of the polyline (the region's side) are removed
/// by a flood fill bounded by it. Every seam point is then on the target surface and every piece
/// in the plane of its target face, but a segment that crosses a target edge at a shallow angle
/// makes that angle on both sides.
///
/// Both ways, the region's faces are then added reusing the seam vertices (combinatorial zipping,
/// no geometric matching: the seam is shared exactly): a region face whose border edge
/// `(v_i, v_{i+1})` received seam points inside it is re-triangulated in its plane: graded rows of
/// Steiner vertices above the split edge (one per seam segment in the first row, at the apex of the
/// equilateral triangle on it, then one per two neighbours, so a long source edge that meets many
/// target edges does not become a fan of needles) and CGAL's constrained Delaunay triangulation of
/// the face with its corners and seam points. The face's corners and other edges are kept, so its
/// neighbours are untouched.
///
/// Snapping (exact embedding only). Every chart vertex `x` has a local length `ℓ(x)`: the
/// shortest chart edge of `Ω1` incident to it (for a new vertex: the edge or face it was put on). A loop point within
/// `snap_tolerance × min(ℓ(x), λ)` of a vertex `x` of its face *is* that vertex (`λ`: the shorter
/// chart loop edge at that point); otherwise one within `snap_tolerance × min(|e|, λ)` of an edge
/// `e` is put on the edge (the edge is split, not the face); a segment that passes within
/// `snap_tolerance × min(ℓ(x), |c_i c_{i+1}|)` of a vertex (strictly between its ends) goes
/// through it. So snapping moves the seam by at most that fraction of the local edge length of
/// either mesh, and removes the thinnest triangles (the smallest seam angle grows with the
/// tolerance: `bench_stitch`). A vertex that is already on
/// the loop is never snapped to (two loop points are never merged; a loop point close to a taken
/// vertex is inserted where it is). If snapping makes the polyline touch itself (a loop that
/// comes within the tolerance of itself), the embedding is redone without snapping
/// (`Stitch_result::Embedded_seam::snap_tolerance_used` is then 0). With `snap_tolerance = 0` only exact
/// degeneracies, decided by exact predicates, are handled this way. After the embedding, the new
/// edges inside each split target face are flipped to increase the smallest angle (Lawson flips;
/// the pieces of a target face are coplanar, so the surface does not change).
///
/// <b>Seam relaxation</b> (named parameter `relax_seam`, on by default). The deformation pins
/// the loop and the region's faces next to it follow; where two loop points land closer together
/// than their source edge, the region vertex between them can land almost on the loop segment (a
/// cap). The region's triangles at the seam with an angle below 20 degrees are then repaired on
/// the region's side only: their free vertices (not on the seam, not constrained by
/// `vertex_is_constrained_map`) move in their tangent plane towards the positions that make their
/// faces similar to their source triangles, a move kept only if it increases the smallest angle
/// of the vertex's faces without increasing their largest distortion `σ1/σ2` against the source
/// (a triangle that was thin in the source stays thin), and edges between two such region faces are
/// flipped where that increases the pair's smallest angle without folding (normals within 60
/// degrees). The seam, the target's kept faces and the constrained vertices and their faces do
/// not change. With the remeshed seam, the strip's Steiner points are moved too, on the target:
/// each towards the target point nearest the 3D centroid of its neighbours (its chart step through
/// the Jacobian of the lift) or towards their chart centroid, lifted back onto the target, a move
/// kept when it widens the smallest 3D angle of its triangles and keeps them counterclockwise in the
/// chart (where the chart stretches, a triangle of 20.7 degrees in the chart can be a cap in 3D).
///
/// The 3D points of the seam are the target's: a loop vertex `v_i` is placed at the target point
/// of `c_i` (embedded: the target vertex it snapped to, or its interpolation), not at
/// `get(deformed_positions, v_i)`; every other region vertex keeps its deformed position (but for
/// those the seam relaxation moves), and every kept target vertex its exact coordinates.
///
/// The output is closed, oriented and 2-manifold when both inputs are, with Euler characteristic
/// `χ(target) - 2g` if the region is a disk with `g` handles.
///
/// \tparam SourceMesh a model of `FaceListGraph` (triangle faces in the region)
/// \tparam RegionFaceRange a range of `boost::graph_traits<SourceMesh>::face_descriptor`
/// \tparam DeformedPointMap a model of `ReadablePropertyMap`, source vertex -> 3D point
/// \tparam TargetMesh a model of `FaceListGraph` (triangle mesh)
/// \tparam TargetFaceRange a range of `boost::graph_traits<TargetMesh>::face_descriptor`
/// \tparam TargetChartMap a model of `ReadablePropertyMap`, target vertex -> 2D point (`x()`, `y()`),
///         read only at the vertices of `target_region_faces`
/// \tparam ChartPoint a 2D point type with `x()` and `y()`
/// \tparam OutputMesh a model of `MutableFaceGraph` with an internal `vertex_point` property
///
/// \param source_mesh the source mesh (not modified)
/// \param region_faces the region `R` of the source to paste: a disk, possibly with handles,
///        whose single border cycle is `loop_vertices`
/// \param deformed_positions the new 3D positions of the region's vertices
/// \param loop_vertices the border cycle of `R`, ordered with `R` on its left (the reverse order
///        is accepted too: both arrays are then read backwards)
/// \param loop_chart_points `c_i`: the target chart coordinates where `loop_vertices[i]` lands;
///        the polyline must be simple and run counterclockwise in the chart
/// \param target_mesh the target mesh (not modified)
/// \param target_region_faces `Ω1`, the faces of `target_mesh` that the chart covers
/// \param target_chart the chart of `Ω1`: one-to-one and orientation preserving
/// \param out receives the merged mesh (vertices in this order: the kept target vertices in the
///        target's order, the new seam vertices (and, remeshed, the strip's other new vertices),
///        the region's other vertices in the source's order, then the Steiner vertices of split
///        region faces); its previous content is replaced on success and left untouched
///        on failure. Its points are built from three `double`s.
/// \param np1 an optional sequence of named parameters among the ones listed below
/// \param np2 an optional sequence of named parameters for `target_mesh` among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{seam_triangulation}  (in `np1`, `CGAL::Poisson_mesh_merging::parameters`)
///     \cgalParamDescription{how the target side of the seam is made, see above}
///     \cgalParamType{`CGAL::Poisson_mesh_merging::Seam_triangulation`}
///     \cgalParamDefault{`Seam_triangulation::REMESHED`}
///   \cgalParamNEnd
///   \cgalParamNBegin{snap_tolerance}  (in `np1`, `CGAL::Poisson_mesh_merging::parameters`)
///     \cgalParamDescription{the relative snapping distance of the exact embedding described above (0 disables snapping)}
///     \cgalParamType{double, `>= 0`}
///     \cgalParamDefault{`0.1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{relax_seam}  (in `np1`, `CGAL::Poisson_mesh_merging::parameters`)
///     \cgalParamDescription{whether the region's triangles at the seam are repaired as described above}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}  (in `np1`)
///     \cgalParamDescription{the region vertices that the seam relaxation may not move, nor change
///                           the faces of (`merge_meshes()` passes the feature's vertices); with
///                           the remeshed seam, a region face whose three vertices are constrained
///                           is also output whole (its loop edges are not split)}
///     \cgalParamType{a model of `ReadablePropertyMap`, source vertex -> `bool`}
///     \cgalParamDefault{no vertex is constrained}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}  (in `np1`)
///     \cgalParamDescription{the 3D points of the source's vertices (the source triangles of the seam relaxation)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `Point_3` values}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, source_mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}  (in `np2`)
///     \cgalParamDescription{the 3D points of the target's vertices}
///     \cgalParamType{a model of `ReadablePropertyMap` with `Point_3` values}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, target_mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns where each vertex went and counts of the operations, see `Stitch_result`
///
/// \throws Invalid_input with
///   - `INVALID_PARAMETER`: `loop_vertices` and `loop_chart_points` differ in size, or a negative tolerance;
///   - `DEGENERATE_INPUT`: fewer than 3 loop points; a non-finite point; two equal loop chart
///     points; a polyline that touches or crosses itself (decided without snapping); a target that
///     is not an oriented 2-manifold; a non-manifold result;
///   - `EMPTY_REGION`, `INVALID_FACE`, `NOT_A_TRIANGLE_MESH`: bad face ranges or meshes;
///   - `REGION_NOT_A_DISK`: the region does not have exactly one border cycle;
///   - `INVALID_LOOP`: `loop_vertices` is not that border cycle, or the chart polyline runs clockwise;
///   - `PARAMETERIZATION_FAILED`: a face of `Ω1` is flipped or flat in the chart;
///   - `OUTSIDE_TARGET_REGION`: a loop point outside `Ω1`, a segment crossing the border of `Ω1`,
///     or a removed face that is not in `Ω1`.
///   Inputs are never modified.
template <typename SourceMesh, typename RegionFaceRange, typename DeformedPointMap,
          typename TargetMesh, typename TargetFaceRange, typename TargetChartMap,
          typename ChartPoint, typename OutputMesh,
          typename NamedParameters1 = CGAL::parameters::Default_named_parameters,
          typename NamedParameters2 = CGAL::parameters::Default_named_parameters>
Stitch_result stitch_into_target(
  const SourceMesh& source_mesh, const RegionFaceRange& region_faces, DeformedPointMap deformed_positions,
  const std::vector<typename boost::graph_traits<SourceMesh>::vertex_descriptor>& loop_vertices,
  const std::vector<ChartPoint>& loop_chart_points,
  const TargetMesh& target_mesh, const TargetFaceRange& target_region_faces, TargetChartMap target_chart,
  OutputMesh& out,
  const NamedParameters1& np1 = CGAL::parameters::default_values(),
  const NamedParameters2& np2 = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using s_vertex = typename boost::graph_traits<SourceMesh>::vertex_descriptor;

  const double tol = choose_parameter(get_parameter(np1, internal_np::snap_tolerance), Stitch_defaults::snap_tolerance);
  const bool relax = choose_parameter(get_parameter(np1, internal_np::relax_seam), Stitch_defaults::relax_seam);
  auto constrained = choose_parameter(get_parameter(np1, CGAL::internal_np::vertex_is_constrained),
                                      CGAL::Static_boolean_property_map<s_vertex, false>());
  if(!(tol >= 0) || !std::isfinite(tol))
    throw Invalid_input(Error_code::INVALID_PARAMETER, "snap_tolerance must be a finite number >= 0");
  auto svpm = choose_parameter(get_parameter(np1, CGAL::internal_np::vertex_point),
                               get_const_property_map(CGAL::vertex_point, source_mesh));
  auto tvpm = choose_parameter(get_parameter(np2, CGAL::internal_np::vertex_point),
                               get_const_property_map(CGAL::vertex_point, target_mesh));
  const Seam_triangulation seam_mode =
    choose_parameter(get_parameter(np1, internal_np::seam_triangulation), Stitch_defaults::seam_triangulation);
  internal::Seam_stitcher<SourceMesh, DeformedPointMap, TargetMesh, TargetChartMap, OutputMesh,
                          decltype(constrained), decltype(svpm), decltype(tvpm)>
    stitcher(source_mesh, deformed_positions, target_mesh, target_chart, constrained, svpm, tvpm, tol, relax,
             seam_mode);
  return stitcher.run(region_faces, loop_vertices, loop_chart_points, target_region_faces, out);
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_STITCH_H
