// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// Correspondence between the band Ω0 \ Ωf of the source and the region Ω1 of the target
// (step 2 of the paper): the band's inner hole ∂Ωf is filled with a minimal-area triangulation,
// band ∪ filled and Ω1 are LSCM-parameterized, both charts are put in a canonical frame, a 2D
// similarity aligns them, and each band vertex is located in the target chart.

#ifndef CGAL_POISSON_MESH_MERGING_CORRESPONDENCE_H
#define CGAL_POISSON_MESH_MERGING_CORRESPONDENCE_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>
#include <CGAL/Poisson_mesh_merging/internal/chart.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>
#include <CGAL/Poisson_mesh_merging/min_area_hole_filling.h>
#include <CGAL/Poisson_mesh_merging/regions.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// The correspondence of one band vertex: where it lands on the target.
template <typename SourceMesh, typename TargetMesh, typename TargetPoint_3, typename TargetPoint_2>
struct Vertex_correspondence
{
  typename boost::graph_traits<SourceMesh>::vertex_descriptor source_vertex;
  /// the face of Ω1 that contains the point
  typename boost::graph_traits<TargetMesh>::face_descriptor target_face;
  /// barycentric coordinates in `target_face`, in the order `source(h)`, `target(h)`,
  /// `target(next(h))` with `h = halfedge(target_face)` (as `Polygon_mesh_processing::locate`)
  std::array<double, 3> barycentric;
  /// the 3D point on the target
  TargetPoint_3 point;
  /// the aligned source chart point, in target chart coordinates
  TargetPoint_2 chart_point;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The result of `compute_correspondence()` and of `Correspondence::locate()`.
template <typename SourceMesh, typename TargetMesh, typename SourcePoint_2, typename TargetPoint_3,
          typename TargetPoint_2>
struct Correspondence_result
{
  using Source_vertex = typename boost::graph_traits<SourceMesh>::vertex_descriptor;
  using Target_vertex = typename boost::graph_traits<TargetMesh>::vertex_descriptor;
  using Entry = Vertex_correspondence<SourceMesh, TargetMesh, TargetPoint_3, TargetPoint_2>;

  /// one entry per band vertex (the vertices of Ω0 \ Ωf, including ∂Ω0 and ∂Ωf)
  std::vector<Entry> vertices;
  /// the alignment that was used (the resolved one when the requested one was automatic)
  Chart_alignment alignment;
  /// the canonical source chart of band ∪ filled hole (its vertices are the band vertices)
  std::unordered_map<Source_vertex, SourcePoint_2> source_chart;
  /// the canonical target chart of Ω1
  std::unordered_map<Target_vertex, TargetPoint_2> target_chart;
  /// the triangles of the minimal-area filling of ∂Ωf, as source vertex triples
  std::vector<std::array<Source_vertex, 3> > filled_triangles;
  /// the parameterization each chart was made with: `"LSCM"`, or the fallback taken when no LSCM
  /// chart was one-to-one (`"LSCM with MVC post-processing"`, `"mean value coordinates"`,
  /// `"Tutte barycentric mapping"`, in that order of preference)
  std::string source_parameterization, target_parameterization;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The correspondence between the band `Ω0 \ Ωf` of a source mesh and a region `Ω1` of a target
/// mesh, keeping the two canonical LSCM charts and the AABB tree of the target chart so that the
/// alignment can be changed and the band located again cheaply (`locate()`), as an interactive
/// tool does. The constructor does the copy, hole filling, parameterizations and canonical frames.
///
/// Objects of this class are neither copyable nor movable (the AABB tree refers to the chart).
///
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph` (triangle meshes)
/// \tparam SourceVertexPointMap, TargetVertexPointMap models of `ReadablePropertyMap` from vertices
///         to points; `CGAL::Default` for the internal `vertex_point` maps
/// \tparam SourceGeomTraits, TargetGeomTraits kernels; `CGAL::Default` for the kernel of the points
template <typename SourceMesh, typename TargetMesh,
          typename SourceVertexPointMap = Default, typename TargetVertexPointMap = Default,
          typename SourceGeomTraits = Default, typename TargetGeomTraits = Default>
class Correspondence
{
public:
  using Source_vpm = typename Default::Get<
    SourceVertexPointMap, typename boost::property_map<SourceMesh, CGAL::vertex_point_t>::const_type>::type;
  using Target_vpm = typename Default::Get<
    TargetVertexPointMap, typename boost::property_map<TargetMesh, CGAL::vertex_point_t>::const_type>::type;
  using Source_traits = typename Default::Get<
    SourceGeomTraits, typename Kernel_traits<typename boost::property_traits<Source_vpm>::value_type>::Kernel>::type;
  using Target_traits = typename Default::Get<
    TargetGeomTraits, typename Kernel_traits<typename boost::property_traits<Target_vpm>::value_type>::Kernel>::type;
  using Source_point_2 = typename Source_traits::Point_2;
  using Target_point_2 = typename Target_traits::Point_2;
  using Target_point_3 = typename boost::property_traits<Target_vpm>::value_type;
  using Source_vertex = typename boost::graph_traits<SourceMesh>::vertex_descriptor;
  using Source_face = typename boost::graph_traits<SourceMesh>::face_descriptor;
  using Target_vertex = typename boost::graph_traits<TargetMesh>::vertex_descriptor;
  using Target_face = typename boost::graph_traits<TargetMesh>::face_descriptor;
  using Result = Correspondence_result<SourceMesh, TargetMesh, Source_point_2, Target_point_3, Target_point_2>;

  using Source_chart = internal::Chart<SourceMesh, Source_traits>;
  using Target_chart = internal::Chart<TargetMesh, Target_traits>;

private:
  using Chart_mesh_2 = typename Target_chart::Mesh;
  using Chart_vertex_2 = typename boost::graph_traits<Chart_mesh_2>::vertex_descriptor;
  using Chart_face_2 = typename boost::graph_traits<Chart_mesh_2>::face_descriptor;
  using UV3_map = typename Chart_mesh_2::template Property_map<Chart_vertex_2, typename Target_traits::Point_3>;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Chart_mesh_2, UV3_map>;
  using AABB_tree = CGAL::AABB_tree<CGAL::AABB_traits<Target_traits, Primitive> >;

public:
  /// builds both canonical charts and the AABB tree of the target chart.
  ///
  /// \param source the source mesh
  /// \param roi_faces the faces of `Ω0` (a `FaceRange` of `source`)
  /// \param feature_faces the faces of `Ωf ⊂ Ω0`; `Ω0 \ Ωf` must be an annulus
  /// \param target the target mesh
  /// \param target_roi_faces the faces of `Ω1`, a topological disk
  /// \param vpm1, vpm2 the vertex point maps of `source` and `target`
  ///
  /// \throws Invalid_input `BAND_NOT_ANNULUS`, `FEATURE_NOT_INSIDE_ROI`, ... from `extract_band()`;
  ///         `REGION_NOT_A_DISK` (index: a face of Ω1, in `faces(target)` order) when Ω1 is not a
  ///         disk; `EMPTY_REGION`, `INVALID_FACE` for a bad `target_roi_faces`;
  ///         `PARAMETERIZATION_FAILED` (index: the smallest number of flipped faces seen) when no
  ///         LSCM chart is one-to-one; `DEGENERATE_INPUT` for zero-area regions or charts.
  template <typename FaceRange1, typename FaceRange2, typename FaceRange3>
  Correspondence(const SourceMesh& source, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
                 const TargetMesh& target, const FaceRange3& target_roi_faces,
                 Source_vpm vpm1, Target_vpm vpm2)
    : m_source(source), m_target(target), m_vpm1(vpm1), m_vpm2(vpm2)
  {
    build(roi_faces, feature_faces, target_roi_faces);
  }

  /// same as above with the internal vertex point maps
  template <typename FaceRange1, typename FaceRange2, typename FaceRange3>
  Correspondence(const SourceMesh& source, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
                 const TargetMesh& target, const FaceRange3& target_roi_faces)
    : m_source(source), m_target(target),
      m_vpm1(get(CGAL::vertex_point, source)), m_vpm2(get(CGAL::vertex_point, target))
  {
    build(roi_faces, feature_faces, target_roi_faces);
  }

  Correspondence(const Correspondence&) = delete;
  Correspondence& operator=(const Correspondence&) = delete;

  /// returns the alignment used for `alignment`: itself if not automatic, else
  /// `automatic_alignment()`.
  Chart_alignment resolve_alignment(const Chart_alignment& alignment) const
  {
    if(!alignment.automatic) return alignment;
    return automatic_alignment();
  }

  /// returns the automatic alignment of the two canonical charts: the identity (the charts are in
  /// the regions' own 3D units, centred on the feature and on Ω1) if the source chart lies inside
  /// the target chart; otherwise the source chart shrunk about the feature's centre to 0.95 of
  /// the largest scale at which its border `∂Ω0` lies inside the target chart (bisection). The
  /// border decides: the source chart is one-to-one, so the band lies inside its border's image.
  /// The rotation is the canonical frames' (no search).
  Chart_alignment automatic_alignment() const { return Chart_alignment::fixed(0., 0., 0., m_automatic_scale); }

  /// locates every band vertex in the target chart under `alignment` and evaluates its 3D point
  /// on the target.
  /// \throws Invalid_input `OUTSIDE_TARGET_REGION` (index: the source vertex, in `vertices(source)`
  ///         order) when a band vertex falls outside Ω1; `INVALID_PARAMETER` for an alignment out of
  ///         the ranges of `check_alignment()`.
  Result locate(const Chart_alignment& requested) const
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    const Chart_alignment al = resolve_alignment(requested);
    if(requested.automatic && al.scale < internal::min_correspondence_scale)
      throw Invalid_input(Error_code::OUTSIDE_TARGET_REGION,
                          "the band fits in the target region only when shrunk to " +
                            internal::number_to_string(al.scale) + " of its size; enlarge the target region");
    check_alignment(al);
    const double pi = std::acos(-1.);
    internal::Similarity_2 sim;
    sim.c = al.scale * std::cos(al.angle_degrees * pi / 180.);
    sim.s = al.scale * std::sin(al.angle_degrees * pi / 180.);
    sim.tx = al.tx;
    sim.ty = al.ty;

    Result r;
    r.alignment = al;
    r.source_chart = m_source_chart_map;
    r.source_parameterization = m_src.method;
    r.target_parameterization = m_tgt.method;
    r.target_chart = m_target_chart_map;
    r.filled_triangles = m_filled_triangles;
    r.vertices.reserve(num_vertices(m_src.mesh));
    const auto& cm = m_tgt.mesh;
    const auto uv3_params = CGAL::parameters::vertex_point_map(m_uv3);
    for(auto cv : vertices(m_src.mesh)) {
      const Source_vertex sv = m_src.to_input_vertex[static_cast<std::size_t>(cv)];
      const auto& p = get(m_src.uv, cv);
      const std::array<double, 2> x = sim(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      if(!(std::abs(x[0]) <= internal::max_abs_coordinate && std::abs(x[1]) <= internal::max_abs_coordinate))
        throw Invalid_input(Error_code::INVALID_PARAMETER,
                            "the alignment puts source vertex " + std::to_string(source_index(sv)) + " at (" +
                              internal::number_to_string(x[0]) + ", " + internal::number_to_string(x[1]) +
                              ") in the target chart, beyond the accepted coordinates; use a smaller TX, TY or SCALE",
                            source_index(sv));
      const typename Target_traits::Point_3 q(x[0], x[1], 0);
      const auto loc = PMP::locate_with_AABB_tree(q, m_tree, cm, uv3_params);
      const double d = distance_to_target_chart(q, loc);
      if(!(d <= m_inside_tolerance))
        throw Invalid_input(Error_code::OUTSIDE_TARGET_REGION,
                            "source vertex " + std::to_string(source_index(sv)) +
                              " maps outside the target region (distance " + std::to_string(d) +
                              " in the target chart); enlarge the target region or change the alignment",
                            source_index(sv));
      // from the chart copy's face and vertex order to the target's
      const Chart_face_2 cf = loc.first;
      const Target_face tf = m_tgt.to_input_face[static_cast<std::size_t>(cf)];
      const auto cvs = m_tgt.face_vertices(cf);
      const auto th = halfedge(tf, m_target);
      const Target_vertex tv[3] = {source(th, m_target), target(th, m_target),
                                   target(next(th, m_target), m_target)};
      std::array<typename Target_traits::FT, 3> b = {{0, 0, 0}};
      for(int i = 0; i < 3; ++i) {
        const Target_vertex w = m_tgt.to_input_vertex[static_cast<std::size_t>(cvs[i])];
        for(int j = 0; j < 3; ++j)
          if(tv[j] == w) b[j] = loc.second[i];
      }
      typename Result::Entry e;
      e.source_vertex = sv;
      e.target_face = tf;
      e.barycentric = {{CGAL::to_double(b[0]), CGAL::to_double(b[1]), CGAL::to_double(b[2])}};
      e.point = PMP::construct_point(std::make_pair(tf, b), m_target, CGAL::parameters::vertex_point_map(m_vpm2));
      e.chart_point = Target_point_2(x[0], x[1]);
      r.vertices.push_back(e);
    }
    return r;
  }

  /// \throws Invalid_input with `INVALID_PARAMETER` unless TX, TY are finite within 1e50, ANGLE_DEG
  ///         within [-360, 360] and SCALE within [1e-6, 1e6] (beyond, the band's chart would be a
  ///         million times smaller or larger than its region)
  static void check_alignment(const Chart_alignment& al)
  {
    auto in = [](double x, double lo, double hi) { return x >= lo && x <= hi; }; // false for NaN
    const double m = internal::max_abs_coordinate;
    if(!in(al.tx, -m, m) || !in(al.ty, -m, m))
      throw Invalid_input(Error_code::INVALID_PARAMETER, "the alignment's TX and TY must be finite numbers within " +
                          internal::number_to_string(m) + ", not " + internal::number_to_string(al.tx) + ", " +
                          internal::number_to_string(al.ty));
    if(!in(al.angle_degrees, -360., 360.))
      throw Invalid_input(Error_code::INVALID_PARAMETER, "the alignment's ANGLE_DEG must be from -360 to 360, not " +
                          internal::number_to_string(al.angle_degrees));
    if(!in(al.scale, internal::min_correspondence_scale, internal::max_correspondence_scale))
      throw Invalid_input(Error_code::INVALID_PARAMETER, "the alignment's SCALE must be from " +
                          internal::number_to_string(internal::min_correspondence_scale) + " to " +
                          internal::number_to_string(internal::max_correspondence_scale) + ", not " +
                          internal::number_to_string(al.scale));
  }

  // the scale of automatic_alignment(), see there
  double largest_fitting_scale() const
  {
    auto fits = [&](double scale) {
      for(auto h : halfedges(m_src.mesh)) {
        if(!is_border(h, m_src.mesh)) continue;
        const auto& p = get(m_src.uv, target(h, m_src.mesh));
        const typename Target_traits::Point_3 q(scale * CGAL::to_double(p.x()), scale * CGAL::to_double(p.y()), 0);
        if(!inside_target_chart(q)) return false;
      }
      return true;
    };
    if(fits(1.)) return 1.;
    double lo = 0., hi = 1.;
    for(int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fits(mid) ? lo : hi) = mid;
    }
    return lo > 0. ? 0.95 * lo : 1.; // nothing fits (the feature's centre is outside): locate() reports it
  }

  /// the distance in the chart plane from `q` to its location `loc` in the target chart
  template <typename Location>
  double distance_to_target_chart(const typename Target_traits::Point_3& q, const Location& loc) const
  {
    const auto located = Polygon_mesh_processing::construct_point(loc, m_tgt.mesh, CGAL::parameters::vertex_point_map(m_uv3));
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(q, located)));
  }
  bool inside_target_chart(const typename Target_traits::Point_3& q) const
  {
    const auto loc = Polygon_mesh_processing::locate_with_AABB_tree(q, m_tree, m_tgt.mesh,
                                                                    CGAL::parameters::vertex_point_map(m_uv3));
    return distance_to_target_chart(q, loc) <= m_inside_tolerance;
  }

  /// the canonical source chart (band ∪ filled hole) and its maps back to the source
  const Source_chart& source_chart() const { return m_src; }
  /// the canonical target chart (Ω1) and its maps back to the target
  const Target_chart& target_chart() const { return m_tgt; }
  /// the index of `v` in `vertices(source)` order (file order for meshes read from a file)
  std::size_t source_index(Source_vertex v) const { return m_source_index.at(v); }

  /// timings of the construction in seconds: copy + hole filling, source LSCM, target LSCM
  /// (including the copy of Ω1), canonical frames, AABB tree
  struct Timings { double copy_and_fill = 0, source_lscm = 0, target_lscm = 0, frames = 0, aabb = 0; };
  const Timings& timings() const { return m_timings; }

private:
  template <typename FaceRange1, typename FaceRange2, typename FaceRange3>
  void build(const FaceRange1& roi_faces, const FaceRange2& feature_faces, const FaceRange3& target_roi_faces)
  {
    using clock = std::chrono::steady_clock;
    auto seconds = [](clock::time_point a, clock::time_point b) {
      return std::chrono::duration<double>(b - a).count();
    };
    {
      std::size_t i = 0;
      for(Source_vertex v : vertices(m_source)) m_source_index.emplace(v, i++);
    }
    const std::vector<Target_face> troi = validate_target_region(target_roi_faces);

    // band, copied, with its inner hole filled
    auto t0 = clock::now();
    const auto band = extract_band(m_source, roi_faces, feature_faces,
                                   CGAL::parameters::vertex_point_map(m_vpm1));
    m_src.copy_region(m_source, band.faces, m_vpm1, Error_code::BAND_NOT_ANNULUS, "the band (region of interest minus feature)");
    std::size_t n_border = 0;
    for(auto h : halfedges(m_src.mesh))
      if(is_border(h, m_src.mesh)) ++n_border;
    if(!band.inner_border.empty()) {
      auto it = m_src.from_input_halfedge.find(band.inner_border.front());
      CGAL_assertion(it != m_src.from_input_halfedge.end());
      const auto bh = opposite(it->second, m_src.mesh);
      CGAL_assertion(is_border(bh, m_src.mesh));
      std::vector<typename Source_chart::face_descriptor> filled;
      triangulate_hole_min_area(m_src.mesh, bh, std::back_inserter(filled), CGAL::parameters::default_values());
      m_src.add_filled_faces(filled);
      for(auto f : filled) {
        const auto v = m_src.face_vertices(f);
        m_filled_triangles.push_back({{m_src.to_input_vertex[static_cast<std::size_t>(v[0])],
                                       m_src.to_input_vertex[static_cast<std::size_t>(v[1])],
                                       m_src.to_input_vertex[static_cast<std::size_t>(v[2])]}});
      }
    }
    std::size_t n_border_after = 0;
    for(auto h : halfedges(m_src.mesh))
      if(is_border(h, m_src.mesh)) ++n_border_after;
    if(n_border_after != band.outer_border.size() || n_border != band.outer_border.size() + band.inner_border.size())
      throw Invalid_input(Error_code::BAND_NOT_ANNULUS,
                          "the band's copy does not have the expected borders (pinched band?); "
                          "select a region of interest whose band around the feature is a clean annulus");
    auto t1 = clock::now();
    m_timings.copy_and_fill = seconds(t0, t1);

    m_src.compute_frame_basis("the source band with its filled hole");
    m_src.parameterize("the source band with its filled hole", false);
    auto t2 = clock::now();
    m_timings.source_lscm = seconds(t1, t2);

    m_tgt.copy_region(m_target, troi, m_vpm2, Error_code::REGION_NOT_A_DISK, "the target region");
    m_tgt.compute_frame_basis("the target region");
    m_tgt.parameterize("the target region", true);
    auto t3 = clock::now();
    m_timings.target_lscm = seconds(t2, t3);

    m_src.canonicalize(true, "the source band with its filled hole");
    m_tgt.canonicalize(false, "the target region");
    for(auto v : vertices(m_src.mesh))
      m_source_chart_map.emplace(m_src.to_input_vertex[static_cast<std::size_t>(v)], get(m_src.uv, v));
    for(auto v : vertices(m_tgt.mesh))
      m_target_chart_map.emplace(m_tgt.to_input_vertex[static_cast<std::size_t>(v)], get(m_tgt.uv, v));
    auto t4 = clock::now();
    m_timings.frames = seconds(t3, t4);

    // the target chart as (u, v, 0) points, and its AABB tree
    m_uv3 = m_tgt.mesh.template add_property_map<Chart_vertex_2, typename Target_traits::Point_3>(
                        "v:pmm_uv3", typename Target_traits::Point_3(0, 0, 0)).first;
    for(auto v : vertices(m_tgt.mesh)) {
      const auto& p = get(m_tgt.uv, v);
      put(m_uv3, v, typename Target_traits::Point_3(p.x(), p.y(), 0));
    }
    Polygon_mesh_processing::build_AABB_tree(m_tgt.mesh, m_tree, CGAL::parameters::vertex_point_map(m_uv3));
    m_inside_tolerance = 1e-9 * std::sqrt(m_tgt.area_3);
    m_timings.aabb = seconds(t4, clock::now());
    m_automatic_scale = largest_fitting_scale();
  }

  template <typename FaceRange>
  std::vector<Target_face> validate_target_region(const FaceRange& faces_range) const
  {
    internal::Face_set<TargetMesh> fs(m_target);
    std::unordered_map<Target_face, std::size_t> index;
    {
      std::size_t i = 0;
      for(Target_face f : faces(m_target)) index.emplace(f, i++);
    }
    for(Target_face f : faces_range) {
      if(!index.count(f))
        throw Invalid_input(Error_code::INVALID_FACE, "a face of the target region is not a face of the target mesh");
      if(!fs.insert(f))
        throw Invalid_input(Error_code::INVALID_FACE,
                            "face " + std::to_string(index[f]) + " appears twice in the target region", index[f]);
    }
    if(fs.size() == 0)
      throw Invalid_input(Error_code::EMPTY_REGION, "the target region is empty; select faces of the target");
    for(Target_face f : fs.faces())
      if(!is_triangle(halfedge(f, m_target), m_target))
        throw Invalid_input(Error_code::NOT_A_TRIANGLE_MESH,
                            "face " + std::to_string(index[f]) + " of the target region is not a triangle", index[f]);
    if(!is_topological_disk(m_target, fs.faces())) {
      const std::size_t nc = fs.number_of_edge_connected_components();
      const std::size_t nb = fs.border_cycles().size();
      const long chi = fs.euler_characteristic();
      throw Invalid_input(Error_code::REGION_NOT_A_DISK,
                          "the target region (Omega1) has " + std::to_string(nc) +
                            " component(s), " + std::to_string(nb) + " border cycle(s) and Euler characteristic " +
                            std::to_string(chi) + " instead of 1, 1 and 1; select one disk-like patch without holes or handles",
                          index[fs.faces().front()]);
    }
    std::unordered_map<Target_vertex, std::size_t> vertex_index;
    {
      std::size_t i = 0;
      for(Target_vertex v : vertices(m_target)) vertex_index.emplace(v, i++);
    }
    internal::check_vertex_points(fs.vertices(), m_vpm2, [&](Target_vertex v) { return vertex_index.at(v); },
                                  "the target region Omega1", Error_code::INVALID_MESH);
    return fs.faces();
  }

  const SourceMesh& m_source;
  const TargetMesh& m_target;
  Source_vpm m_vpm1;
  Target_vpm m_vpm2;
  std::unordered_map<Source_vertex, std::size_t> m_source_index;
  Source_chart m_src;
  Target_chart m_tgt;
  std::unordered_map<Source_vertex, Source_point_2> m_source_chart_map;
  std::unordered_map<Target_vertex, Target_point_2> m_target_chart_map;
  std::vector<std::array<Source_vertex, 3> > m_filled_triangles;
  UV3_map m_uv3;
  AABB_tree m_tree;
  double m_inside_tolerance = 0.;
  double m_automatic_scale = 1.; // see automatic_alignment()
  Timings m_timings;
};

/// \ingroup PkgPoissonMeshMergingRef
/// computes, for every vertex of the band `Ω0 \ Ωf` of `source`, its corresponding point on the
/// region `Ω1` of `target` (step 2 of the paper): the hole `∂Ωf` of the band is filled by a
/// minimal-area triangulation (so `Ωf`, of any topology, never enters the chart), band ∪ filled
/// and `Ω1` are parameterized by LSCM (`Surface_mesh_parameterization::LSCM_parameterizer_3`,
/// other pins retried if a chart is not one-to-one), both charts are put in the canonical frame
/// of the user manual, the source chart is mapped into the target chart by the alignment
/// `x -> SCALE R(ANGLE) x + (TX, TY)`, and each band vertex is located in the target chart (AABB
/// tree) and evaluated on the target by barycentric interpolation. The inputs are not modified.
///
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph` (triangle meshes)
/// \tparam FaceRange1, FaceRange2, FaceRange3 ranges of face descriptors
/// \tparam CorrespondenceMap a model of `WritablePropertyMap` with the source vertex descriptor
///         as key and the target point type as value
///
/// \param source the source mesh
/// \param roi_faces the faces of the region of interest `Ω0` of `source`
/// \param feature_faces the faces of the feature `Ωf ⊂ Ω0`; `Ω0 \ Ωf` must be an annulus
/// \param target the target mesh
/// \param target_roi_faces the faces of `Ω1`, a topological disk
/// \param correspondence_map receives, for every band vertex, its point on the target
/// \param np1 an optional sequence of named parameters for the source among the ones below
/// \param np2 an optional sequence of named parameters for the target among the ones below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices (np1: source, np2: target)}
///     \cgalParamType{a class model of `ReadablePropertyMap` with the vertex descriptor as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class (its type is used)}
///     \cgalParamType{a class model of `Kernel`}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{parameterization_alignment (np1 only)}
///     \cgalParamDescription{the 2D similarity from source chart to target chart coordinates,
///       `PMM::parameters::parameterization_alignment(a)`}
///     \cgalParamType{`Chart_alignment`}
///     \cgalParamDefault{`Chart_alignment()`, automatic (for now the identity)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the per-vertex correspondence (target face, barycentric coordinates, 3D point, chart
///          point), the alignment used, both canonical charts and the filled triangles.
///
/// \throws Invalid_input as `Correspondence`'s constructor and `Correspondence::locate()`:
///         `BAND_NOT_ANNULUS` (and the other region errors of `extract_band()`),
///         `REGION_NOT_A_DISK`, `PARAMETERIZATION_FAILED`, `DEGENERATE_INPUT`,
///         `OUTSIDE_TARGET_REGION` (index: the source vertex), `INVALID_PARAMETER`.
///         `correspondence_map` is written only on success.
///
/// \sa `Correspondence`
template <typename SourceMesh, typename FaceRange1, typename FaceRange2, typename TargetMesh,
          typename FaceRange3, typename CorrespondenceMap,
          typename NamedParameters1 = parameters::Default_named_parameters,
          typename NamedParameters2 = parameters::Default_named_parameters>
typename Correspondence<SourceMesh, TargetMesh,
                        typename GetVertexPointMap<SourceMesh, NamedParameters1>::const_type,
                        typename GetVertexPointMap<TargetMesh, NamedParameters2>::const_type,
                        typename GetGeomTraits<SourceMesh, NamedParameters1>::type,
                        typename GetGeomTraits<TargetMesh, NamedParameters2>::type>::Result
compute_correspondence(const SourceMesh& source, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
                       const TargetMesh& target, const FaceRange3& target_roi_faces,
                       CorrespondenceMap correspondence_map,
                       const NamedParameters1& np1 = CGAL::parameters::default_values(),
                       const NamedParameters2& np2 = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using VPM1 = typename GetVertexPointMap<SourceMesh, NamedParameters1>::const_type;
  using VPM2 = typename GetVertexPointMap<TargetMesh, NamedParameters2>::const_type;
  using C = Correspondence<SourceMesh, TargetMesh, VPM1, VPM2,
                           typename GetGeomTraits<SourceMesh, NamedParameters1>::type,
                           typename GetGeomTraits<TargetMesh, NamedParameters2>::type>;
  VPM1 vpm1 = choose_parameter(get_parameter(np1, CGAL::internal_np::vertex_point),
                               get_const_property_map(CGAL::vertex_point, source));
  VPM2 vpm2 = choose_parameter(get_parameter(np2, CGAL::internal_np::vertex_point),
                               get_const_property_map(CGAL::vertex_point, target));
  const Chart_alignment alignment =
    choose_parameter(get_parameter(np1, internal_np::parameterization_alignment), Chart_alignment());

  C c(source, roi_faces, feature_faces, target, target_roi_faces, vpm1, vpm2);
  typename C::Result r = c.locate(alignment);
  for(const auto& e : r.vertices) put(correspondence_map, e.source_vertex, e.point);
  return r;
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_CORRESPONDENCE_H
