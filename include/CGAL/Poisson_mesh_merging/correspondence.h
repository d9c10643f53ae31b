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
#include <CGAL/Poisson_mesh_merging/internal/parallel.h>
#include <CGAL/Poisson_mesh_merging/min_area_hole_filling.h>
#include <CGAL/Poisson_mesh_merging/optimal_boundary.h>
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
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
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
  /// the alignment that was used, every part resolved (`Correspondence::search_alignment()`)
  Chart_alignment alignment;
  /// the angles the automatic rotation tried (empty when the angle was given)
  std::vector<Alignment_trial> alignment_trials;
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
  /// \param threads with two or more (0: all cores), the source's chart and the target's are built
  ///        at the same time, and each chart's mean value coordinates (its fallback) meanwhile
  ///        with its LSCM pin choices; the charts do not depend on it
  ///
  /// \throws Invalid_input `BAND_NOT_ANNULUS`, `FEATURE_NOT_INSIDE_ROI`, ... from `extract_band()`;
  ///         `REGION_NOT_A_DISK` (index: a face of Ω1, in `faces(target)` order) when Ω1 is not a
  ///         disk; `EMPTY_REGION`, `INVALID_FACE` for a bad `target_roi_faces`;
  ///         `PARAMETERIZATION_FAILED` (index: the smallest number of flipped faces seen) when no
  ///         LSCM chart is one-to-one; `DEGENERATE_INPUT` for zero-area regions or charts.
  template <typename FaceRange1, typename FaceRange2, typename FaceRange3>
  Correspondence(const SourceMesh& source, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
                 const TargetMesh& target, const FaceRange3& target_roi_faces,
                 Source_vpm vpm1, Target_vpm vpm2, unsigned threads = 0)
    : m_source(source), m_target(target), m_vpm1(vpm1), m_vpm2(vpm2),
      m_source_vim(CGAL::get_initialized_vertex_index_map(source))
  {
    build(roi_faces, feature_faces, target_roi_faces, threads);
  }

  /// same as above with the internal vertex point maps
  template <typename FaceRange1, typename FaceRange2, typename FaceRange3>
  Correspondence(const SourceMesh& source, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
                 const TargetMesh& target, const FaceRange3& target_roi_faces, unsigned threads = 0)
    : m_source(source), m_target(target),
      m_vpm1(get(CGAL::vertex_point, source)), m_vpm2(get(CGAL::vertex_point, target)),
      m_source_vim(CGAL::get_initialized_vertex_index_map(source))
  {
    build(roi_faces, feature_faces, target_roi_faces, threads);
  }

  Correspondence(const Correspondence&) = delete;
  Correspondence& operator=(const Correspondence&) = delete;

  /// The result of `search_alignment()`: the alignment resolved (every part set, `chart_scale`
  /// too, the `automatic_*` flags as requested) and the angles tried.
  struct Alignment_search
  {
    Chart_alignment alignment;
    /// every angle tried, in the order tried (empty when the angle was given)
    std::vector<Alignment_trial> trials;
  };

  /// the margin kept between `∂Ω0`'s image and `∂Ω1` by the automatic scale and angle, in rings
  /// of Ω1's faces: `∂Ω0`'s image must lie in faces none of whose vertices is closer than this
  /// many edges to `∂Ω1` (the seam's strip and the fairing take a few rings of Ω1 outside the
  /// loop; a topological margin, since the chart's distortion varies); fewer when Ω1 has no
  /// such face around its centre
  static constexpr int fill_margin_rings = 2;
  /// the step of the automatic rotation's coarse sweep, and the finest step of its refinement,
  /// in degrees
  static constexpr double sweep_step_degrees = 30., finest_step_degrees = 1.;
  /// two angles closer than this (degrees) are the same trial: far below the finest step, far
  /// above the rounding of sums of steps
  static constexpr double same_angle_degrees = 1e-9;
  /// the automatic 3D scale is reached when the band's measured scale is within this fraction of
  /// the one asked for (the figures print 4 digits), else after this many updates of the chart scale
  static constexpr double scale_tolerance = 1e-6;
  static constexpr int max_scale_updates = 20;
  /// a point of the target chart this close to a face (relative to the square root of Ω1's
  /// area) is on it: rounding of the location, far below any face size
  static constexpr double inside_tolerance = 1e-9;

  /// resolves the automatic parts of `requested` (a chart similarity,
  /// `Chart_alignment::chart_similarity()`, is returned as it is):
  /// - translation: the feature's centre on Ω1's centre (`tx = ty = 0`);
  /// - scale: `Ω0` fills `Ω1`: the chart scale is the smaller of the largest at which `∂Ω0`'s
  ///   image fits inside Ω1's chart with a margin (`fill_margin_rings`; bisection at each angle;
  ///   the source chart is one-to-one, so the band lies inside its border's image) and the ratio
  ///   `sqrt(area(Ω1) / area(Ω0))` (band and filled hole); a given 3D scale is turned into the
  ///   chart scale that gives it (fixed-point iteration on the band's length ratio, to 1e-6);
  /// - angle: a sweep every `sweep_step_degrees` from the angle that aligns the charts'
  ///   principal axes (area-weighted second moments; so that the angles tried, and the result,
  ///   do not depend on how the meshes sit in space), then a pattern search around the best
  ///   angle with steps halved from half the sweep step down to `finest_step_degrees`. Each
  ///   angle is scored by the energy of its optimal boundary (`compute_optimal_boundary()`, the
  ///   paper's alternation, `feature_proximity` 0), divided by the scale of its similarity so
  ///   that angles at different scales compare (the energy of a single loop search would be
  ///   cheaper but ranks the angles differently: `bench_alignment_search` compares the two);
  ///   angles at which `∂Ω0` does not fit in
  ///   Ω1 with the margin (for a given scale) are skipped.
  ///
  /// The angles of the sweep, and the two of each refinement step, are placed on up to `threads`
  /// threads (0: all cores); the result does not depend on their number. `progress(done, total)`,
  /// if given, is called after each of them with the number of angles placed and expected.
  ///
  /// \throws Invalid_input `INVALID_PARAMETER` for values out of the ranges of
  ///         `check_alignment()`; `OUTSIDE_TARGET_REGION` when the band fits at no angle tried,
  ///         saying how much larger Ω1's radius would have to be.
  Alignment_search search_alignment(const Chart_alignment& requested, unsigned threads = 0,
                                    const std::function<void(std::size_t, std::size_t)>& progress = {}) const
  {
    check_alignment(requested);
    Chart_alignment al = requested;
    if(al.automatic_translation) al.tx = al.ty = 0.;
    Alignment_search out;
    out.alignment = al;
    if(!al.is_automatic() && al.chart_scale > 0.) return out; // the chart similarity itself
    double best_energy = (std::numeric_limits<double>::infinity)();
    double worst_fit = (std::numeric_limits<double>::infinity)(); // smallest radius factor needed
    Placement best;
    std::size_t expected = 1; // angles: the sweep's and two per refinement step
    if(al.automatic_angle) {
      expected = 0;
      for(double a = 0.; a < 360. - same_angle_degrees; a += sweep_step_degrees) ++expected;
      for(double h = sweep_step_degrees / 2.; h >= finest_step_degrees - same_angle_degrees; h /= 2.) expected += 2;
    }
    // the band's loop searcher, built once for the optimal boundaries of all the angles
    std::optional<internal::Annulus_loop_searcher<SourceMesh> > searcher;
    if(al.automatic_angle) searcher.emplace(internal::band_loop_searcher(m_source, m_band));
    // the placements at `angles` (on up to `threads` threads), recorded in their order
    auto consider = [&](const std::vector<double>& angles) {
      std::vector<double> todo;
      auto seen = [&](double angle) {
        for(const auto& t : out.trials)
          if(std::abs(std::remainder(t.angle_degrees - angle, 360.)) < same_angle_degrees) return true;
        for(double a : todo)
          if(std::abs(std::remainder(a - angle, 360.)) < same_angle_degrees) return true;
        return false;
      };
      for(double angle : angles)
        if(!seen(std::remainder(angle, 360.))) todo.push_back(std::remainder(angle, 360.));
      std::vector<Placement> placed(todo.size());
      internal::rethrow_first(internal::run_jobs(todo.size(), threads, [&](std::size_t i) {
        placed[i] = place(al, todo[i], al.automatic_angle, searcher ? &*searcher : nullptr);
      }));
      if(progress) progress(out.trials.size() + placed.size(), expected);
      for(const Placement& p : placed) {
        Alignment_trial t;
        t.angle_degrees = p.angle_degrees;
        t.chart_scale = p.chart_scale;
        t.scale = p.scale;
        t.fits = p.fits;
        t.energy = p.fits ? p.energy : (std::numeric_limits<double>::infinity)();
        if(al.automatic_angle) out.trials.push_back(t);
        if(!p.fits) worst_fit = (std::min)(worst_fit, p.radius_factor);
        else if(!(best.fits) || t.energy < best_energy) { best = p; best_energy = t.energy; }
      }
    };
    if(!al.automatic_angle) consider({al.angle_degrees});
    else {
      const double base = m_target_axis_degrees - m_source_axis_degrees;
      std::vector<double> sweep;
      for(double a = 0.; a < 360. - same_angle_degrees; a += sweep_step_degrees) sweep.push_back(base + a);
      consider(sweep);
      for(double h = sweep_step_degrees / 2.; best.fits && h >= finest_step_degrees - same_angle_degrees; h /= 2.) {
        const double centre = best.angle_degrees;
        consider({centre - h, centre + h});
      }
    }
    if(!best.fits) {
      if(al.automatic_scale || !std::isfinite(worst_fit))
        throw Invalid_input(Error_code::OUTSIDE_TARGET_REGION,
                            "the feature's centre does not fall inside the target region (Omega1) in its chart; "
                            "select a target region around the place where the feature should go");
      throw Invalid_input(Error_code::OUTSIDE_TARGET_REGION,
                          "the band does not fit in the target region at this scale (" +
                            internal::number_to_string(al.scale) + (al.automatic_angle ? ") at any angle tried" : ")") +
                            ": Omega1 would need a radius about " + internal::number_to_string(std::ceil(100. * worst_fit) / 100.) +
                            "x larger; enlarge the target region or give a smaller SCALE (or 'auto')");
    }
    al.angle_degrees = best.angle_degrees;
    al.chart_scale = best.chart_scale;
    al.scale = best.scale;
    out.alignment = al;
    return out;
  }

  /// the margin of the automatic placement in rings (`fill_margin_rings` or fewer, see there)
  int fill_margin() const { return m_fill_margin; }

  /// `search_alignment(requested).alignment`
  Chart_alignment resolve_alignment(const Chart_alignment& requested) const
  {
    return search_alignment(requested).alignment;
  }

  /// the fully automatic alignment, `resolve_alignment(Chart_alignment::automatic())`
  Chart_alignment automatic_alignment() const { return resolve_alignment(Chart_alignment::automatic()); }

  /// locates every band vertex in the target chart under `requested` (resolved by
  /// `search_alignment()` on up to `threads` threads) and evaluates its 3D point on the target.
  /// \throws Invalid_input `OUTSIDE_TARGET_REGION` (index: the source vertex, in `vertices(source)`
  ///         order) when a band vertex falls outside Ω1; `INVALID_PARAMETER` for an alignment out of
  ///         the ranges of `check_alignment()`; as `search_alignment()`.
  Result locate(const Chart_alignment& requested, unsigned threads = 0,
                const std::function<void(std::size_t, std::size_t)>& progress = {}) const
  {
    Alignment_search search = search_alignment(requested, threads, progress);
    Result r;
    const Chart_alignment& al = search.alignment;
    std::size_t bad = 0;
    double distance = 0.;
    if(!locate_band(similarity(al, al.chart_scale), r.vertices, bad, distance)) {
      if(!std::isfinite(distance))
        throw Invalid_input(Error_code::INVALID_PARAMETER,
                            "the alignment puts source vertex " + std::to_string(bad) +
                              " beyond the accepted coordinates in the target chart; use a smaller TX, TY or SCALE", bad);
      throw Invalid_input(Error_code::OUTSIDE_TARGET_REGION,
                          "source vertex " + std::to_string(bad) + " maps outside the target region (distance " +
                            std::to_string(distance) +
                            " in the target chart); enlarge the target region or change the alignment", bad);
    }
    r.alignment = al;
    r.alignment.scale = band_scale(r.vertices);
    r.alignment_trials = std::move(search.trials);
    r.source_chart = m_source_chart_map;
    r.source_parameterization = m_src.method;
    r.target_parameterization = m_tgt.method;
    r.target_chart = m_target_chart_map;
    r.filled_triangles = m_filled_triangles;
    return r;
  }

  /// \throws Invalid_input with `INVALID_PARAMETER` unless TX, TY are finite within 1e50, ANGLE_DEG
  ///         within [-360, 360], and SCALE (and `chart_scale` when positive) within [1e-6, 1e6]
  ///         (beyond, the band's chart would be a million times smaller or larger than its region)
  static void check_alignment(const Chart_alignment& al)
  {
    auto in = [](double x, double lo, double hi) { return x >= lo && x <= hi; }; // false for NaN
    const double m = internal::max_abs_coordinate;
    if(!al.automatic_translation && (!in(al.tx, -m, m) || !in(al.ty, -m, m)))
      throw Invalid_input(Error_code::INVALID_PARAMETER, "the alignment's TX and TY must be finite numbers within " +
                          internal::number_to_string(m) + ", not " + internal::number_to_string(al.tx) + ", " +
                          internal::number_to_string(al.ty));
    if(!al.automatic_angle && !in(al.angle_degrees, -360., 360.))
      throw Invalid_input(Error_code::INVALID_PARAMETER, "the alignment's ANGLE_DEG must be from -360 to 360, not " +
                          internal::number_to_string(al.angle_degrees));
    auto check_scale = [&](double s) {
      if(!in(s, internal::min_correspondence_scale, internal::max_correspondence_scale))
        throw Invalid_input(Error_code::INVALID_PARAMETER, "the alignment's SCALE must be from " +
                            internal::number_to_string(internal::min_correspondence_scale) + " to " +
                            internal::number_to_string(internal::max_correspondence_scale) + ", not " +
                            internal::number_to_string(s));
    };
    if(al.automatic_scale) return;
    check_scale(al.scale);
    if(al.chart_scale != 0.) check_scale(al.chart_scale); // 0: derived from `scale`
  }

private:
  // the chart similarity of `al` with chart scale `c`
  static internal::Similarity_2 similarity(const Chart_alignment& al, double c)
  {
    const double pi = std::acos(-1.);
    internal::Similarity_2 sim;
    sim.c = c * std::cos(al.angle_degrees * pi / 180.);
    sim.s = c * std::sin(al.angle_degrees * pi / 180.);
    sim.tx = al.tx;
    sim.ty = al.ty;
    return sim;
  }

  // locates every band vertex (chart vertex order) under `sim` into `entries`; false if one falls
  // outside Ω1's chart (`bad`: the first such in chart vertex order, its index in
  // `vertices(source)`; `distance`: how far, infinite when its image is beyond the accepted
  // coordinates). The vertices are taken in `m_walk_order` (breadth-first over the band), each
  // found by a walk in the target chart from the face of its parent (`walk_to()`), by the AABB
  // tree for the first one and when the walk stops at the chart's border
  bool locate_band(const internal::Similarity_2& sim, std::vector<typename Result::Entry>& entries,
                   std::size_t& bad, double& distance) const
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    const auto& cm = m_tgt.mesh;
    const auto uv3_params = CGAL::parameters::vertex_point_map(m_uv3);
    const std::size_t n = num_vertices(m_src.mesh);
    entries.assign(n, typename Result::Entry());
    std::vector<Chart_face_2> found(n, boost::graph_traits<Chart_mesh_2>::null_face());
    std::size_t first_bad = n;
    double bad_distance = 0.;
    for(const auto& vp : m_walk_order) {
      const std::size_t i = vp.first;
      const auto& p = get(m_src.uv, typename Source_chart::vertex_descriptor(static_cast<std::uint32_t>(i)));
      const std::array<double, 2> x = sim(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      if(!(std::abs(x[0]) <= internal::max_abs_coordinate && std::abs(x[1]) <= internal::max_abs_coordinate)) {
        if(i < first_bad) { first_bad = i; bad_distance = (std::numeric_limits<double>::infinity)(); }
        continue;
      }
      const typename Target_traits::Point_3 q(x[0], x[1], 0);
      Chart_face_2 cf = vp.second != n ? found[vp.second] : boost::graph_traits<Chart_mesh_2>::null_face();
      if(cf != boost::graph_traits<Chart_mesh_2>::null_face()) cf = walk_to(x, cf);
      std::pair<Chart_face_2, std::array<typename Target_traits::FT, 3> > loc;
      if(cf != boost::graph_traits<Chart_mesh_2>::null_face()) loc = PMP::locate_in_face(q, cf, cm, uv3_params);
      else {
        loc = PMP::locate_with_AABB_tree(q, m_tree, cm, uv3_params);
        const double d = distance_to_target_chart(q, loc);
        if(!(d <= m_inside_tolerance)) {
          if(i < first_bad) { first_bad = i; bad_distance = d; }
          continue;
        }
      }
      found[i] = loc.first;
      // from the chart copy's face and vertex order to the target's
      const Target_face tf = m_tgt.to_input_face[static_cast<std::size_t>(loc.first)];
      const auto cvs = m_tgt.face_vertices(loc.first);
      const auto th = halfedge(tf, m_target);
      const Target_vertex tv[3] = {source(th, m_target), target(th, m_target),
                                   target(next(th, m_target), m_target)};
      std::array<typename Target_traits::FT, 3> b = {{0, 0, 0}};
      for(int k = 0; k < 3; ++k) {
        const Target_vertex w = m_tgt.to_input_vertex[static_cast<std::size_t>(cvs[k])];
        for(int j = 0; j < 3; ++j)
          if(tv[j] == w) b[j] = loc.second[k];
      }
      typename Result::Entry& e = entries[i];
      e.source_vertex = m_src.to_input_vertex[i];
      e.target_face = tf;
      e.barycentric = {{CGAL::to_double(b[0]), CGAL::to_double(b[1]), CGAL::to_double(b[2])}};
      e.point = PMP::construct_point(std::make_pair(tf, b), m_target, CGAL::parameters::vertex_point_map(m_vpm2));
      e.chart_point = Target_point_2(x[0], x[1]);
    }
    if(first_bad < n) {
      bad = source_index(m_src.to_input_vertex[first_bad]);
      distance = bad_distance;
      entries.clear();
      return false;
    }
    return true;
  }

  // the face of the target chart that contains the point `x`, found by a straight walk from face
  // `f` (across the edge that has `x` strictly on its outer side, while there is one; exact
  // orientations with a filtered kernel); null when the walk reaches the chart's border or takes
  // more than `max_walk_steps` steps (a point outside the chart, or a chart so bent that the
  // straight walk leaves it: the AABB tree decides). Written by hand: CGAL's walks are for its
  // triangulations, not for a face graph.
  Chart_face_2 walk_to(const std::array<double, 2>& x, Chart_face_2 f) const
  {
    const auto& cm = m_tgt.mesh;
    const Target_point_2 q(x[0], x[1]);
    const CGAL::Orientation outer = m_chart_orientation == CGAL::POSITIVE ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN;
    for(std::size_t step = 0; step < max_walk_steps; ++step) {
      auto h = halfedge(f, cm);
      bool moved = false;
      for(int k = 0; k < 3 && !moved; ++k, h = next(h, cm))
        if(CGAL::orientation(get(m_tgt.uv, source(h, cm)), get(m_tgt.uv, target(h, cm)), q) == outer) {
          const auto o = opposite(h, cm);
          if(is_border(o, cm)) return boost::graph_traits<Chart_mesh_2>::null_face();
          f = face(o, cm);
          moved = true;
        }
      if(!moved) return f;
    }
    return boost::graph_traits<Chart_mesh_2>::null_face();
  }
  static constexpr std::size_t max_walk_steps = 64;

  // the 3D scale of a location (see `Chart_alignment::scale`): the length of the band's edges'
  // images over their length
  double band_scale(const std::vector<typename Result::Entry>& entries) const
  {
    double l = 0.;
    for(const auto& e : m_band_edges)
      l += std::sqrt(CGAL::to_double(CGAL::squared_distance(entries[e.first].point, entries[e.second].point)));
    return l / m_band_length;
  }

  // true if the image of `∂Ω0` under `sim` lies in the inner faces of Ω1's chart (see
  // `fill_margin_rings`). `m_outer_border` runs along the border's cycles, so each vertex is found
  // by a walk from the face of the one before it (`inner()`); `witness` (`m_outer_border`'s size
  // for none) is the index of a vertex that was outside at a scale tried before, checked first:
  // in a bisection, a scale that does not fit mostly fails at the same vertex, at once.
  bool border_fits(const internal::Similarity_2& sim, std::size_t& witness) const
  {
    auto image = [&](std::size_t i) {
      const auto& p = get(m_src.uv, m_outer_border[i]);
      return sim(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    };
    Chart_face_2 f = boost::graph_traits<Chart_mesh_2>::null_face();
    if(witness < m_outer_border.size() && !inner(image(witness), f)) return false;
    f = boost::graph_traits<Chart_mesh_2>::null_face();
    for(std::size_t i = 0; i < m_outer_border.size(); ++i)
      if(!inner(image(i), f)) {
        witness = i;
        return false;
      }
    return true;
  }

  // true if the chart point `x` is within the tolerance of Ω1's chart and its closest face is an
  // inner one. `f`: null, or a face to walk from (`walk_to()`); it receives the face found. The
  // AABB tree decides when there is no face to walk from, when the walk stops at the chart's
  // border and when `x` ends on an edge of the face the walk found (where the tree's closest face
  // could be the one across it)
  bool inner(const std::array<double, 2>& x, Chart_face_2& f) const
  {
    if(f != boost::graph_traits<Chart_mesh_2>::null_face()) {
      f = walk_to(x, f);
      if(f != boost::graph_traits<Chart_mesh_2>::null_face() && strictly_inside(x, f))
        return m_inner_face[static_cast<std::size_t>(f)];
    }
    const typename Target_traits::Point_3 q(x[0], x[1], 0);
    const auto loc = Polygon_mesh_processing::locate_with_AABB_tree(q, m_tree, m_tgt.mesh,
                                                                    CGAL::parameters::vertex_point_map(m_uv3));
    f = loc.first;
    return distance_to_target_chart(q, loc) <= m_inside_tolerance && m_inner_face[static_cast<std::size_t>(loc.first)];
  }

  // true if `x` is inside the chart face `f`, on none of its edges
  bool strictly_inside(const std::array<double, 2>& x, Chart_face_2 f) const
  {
    const auto& cm = m_tgt.mesh;
    const Target_point_2 q(x[0], x[1]);
    const CGAL::Orientation inside = m_chart_orientation == CGAL::POSITIVE ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
    for(auto h : halfedges_around_face(halfedge(f, cm), cm))
      if(CGAL::orientation(get(m_tgt.uv, source(h, cm)), get(m_tgt.uv, target(h, cm)), q) != inside) return false;
    return true;
  }

  // the largest chart scale up to `hi` at which `∂Ω0`'s image fits with the margin (bisection
  // to 1e-6 of `hi`; 0 if none does: the feature's centre maps outside or near the border)
  double largest_fitting_chart_scale(const Chart_alignment& al, double hi) const
  {
    std::size_t witness = m_outer_border.size();
    if(border_fits(similarity(al, hi), witness)) return hi;
    double lo = 0.;
    for(int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (border_fits(similarity(al, mid), witness) ? lo : hi) = mid;
    }
    return lo;
  }

  // the chart scale, 3D scale and (when `searching` the angle) energy of `al` at the angle
  // `angle`; or `fits = false` with the factor by which Ω1's radius falls short
  struct Placement
  {
    double angle_degrees = 0., chart_scale = 0., scale = 0., energy = 0., radius_factor = 0.;
    bool fits = false;
  };
  Placement place(Chart_alignment al, double angle, bool searching,
                  const internal::Annulus_loop_searcher<SourceMesh>* searcher) const
  {
    Placement p;
    al.angle_degrees = p.angle_degrees = angle;
    std::vector<typename Result::Entry> entries;
    std::size_t bad;
    double distance;
    auto located = [&](double c) { return locate_band(similarity(al, c), entries, bad, distance); };
    // not placed: the factor by which Ω1's radius falls short, the 3D scale asked for over the
    // one that fits (infinite if none does)
    auto short_by = [&](double c) {
      const double fit = largest_fitting_chart_scale(al, c);
      p.radius_factor = (fit > 0. && located(fit)) ? (std::max)(al.scale / band_scale(entries), 1.01)
                                                   : (std::numeric_limits<double>::infinity)();
      return p;
    };
    if(al.automatic_scale) {
      p.chart_scale = largest_fitting_chart_scale(al, std::sqrt(m_tgt.area_3 / m_src.area_3));
      if(!(p.chart_scale > 0.) || !located(p.chart_scale)) {
        p.radius_factor = (std::numeric_limits<double>::infinity)();
        return p;
      }
    } else if(al.chart_scale > 0.) {
      p.chart_scale = al.chart_scale;
      if(!located(p.chart_scale)) {
        const double fit = largest_fitting_chart_scale(al, p.chart_scale);
        p.radius_factor = fit > 0. ? p.chart_scale / fit : (std::numeric_limits<double>::infinity)();
        return p;
      }
    } else {
      // the chart scale c whose 3D scale is al.scale: c <- c * scale / band_scale(c), from the
      // ratio of the charts' normalisations (1: both charts are in 3D units); when searching the
      // angle, `∂Ω0` must also fit with the margin
      double c = al.scale;
      std::size_t witness = m_outer_border.size();
      for(int i = 0;; ++i) {
        if(!located(c) || (searching && !border_fits(similarity(al, c), witness))) return short_by(c);
        const double ratio = al.scale / band_scale(entries);
        if(std::abs(ratio - 1.) <= scale_tolerance || i == max_scale_updates) break;
        c *= ratio;
      }
      p.chart_scale = c;
    }
    p.fits = true;
    p.scale = band_scale(entries);
    if(searching) {
      // each band vertex's point: its entry, found by its source chart vertex
      const auto q = boost::make_function_property_map<Source_vertex>(
        [&](Source_vertex v) -> const Target_point_3& { return entries[m_chart_vertex[get(m_source_vim, v)]].point; });
      const auto b = internal::compute_optimal_boundary_of_band(
        m_source, m_band, m_roi, m_feature, q, CGAL::parameters::vertex_point_map(m_vpm1), searcher, false);
      p.energy = b.energy / b.transform.scale();
    }
    return p;
  }

public:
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
  /// the band `Ω0 \ Ωf` (`extract_band()`)
  const Band<SourceMesh>& band() const { return m_band; }

  /// the index of `v` in `vertices(source)` order (file order for meshes read from a file); a
  /// walk over the vertices (only the error messages ask for it)
  std::size_t source_index(Source_vertex v) const
  {
    std::size_t i = 0;
    for(Source_vertex w : vertices(m_source)) {
      if(w == v) return i;
      ++i;
    }
    throw std::out_of_range("source_index: not a vertex of the source");
  }

  /// timings of the construction in seconds: copy + hole filling, source LSCM, target LSCM
  /// (including the copy of Ω1), canonical frames, AABB tree (the source's steps and the target's
  /// run at the same time when the constructor has two threads or more)
  struct Timings { double copy_and_fill = 0, source_lscm = 0, target_lscm = 0, frames = 0, aabb = 0; };
  const Timings& timings() const { return m_timings; }

private:
  template <typename FaceRange1, typename FaceRange2, typename FaceRange3>
  void build(const FaceRange1& roi_faces, const FaceRange2& feature_faces, const FaceRange3& target_roi_faces,
             unsigned threads)
  {
    using clock = std::chrono::steady_clock;
    auto seconds = [](clock::time_point a, clock::time_point b) {
      return std::chrono::duration<double>(b - a).count();
    };
    const std::vector<Target_face> troi = validate_target_region(target_roi_faces);
    m_roi.assign(std::begin(roi_faces), std::end(roi_faces));
    m_feature.assign(std::begin(feature_faces), std::end(feature_faces));

    // the source's chart (the band, copied, with its inner hole filled) and the target's are
    // independent: built on two threads when there are two (an error of the source's first, as
    // in the sequential order)
    auto source_chart = [&]() {
      // band, copied, with its inner hole filled
      auto t0 = clock::now();
      m_band = extract_band(m_source, roi_faces, feature_faces, CGAL::parameters::vertex_point_map(m_vpm1));
      const Band<SourceMesh>& band = m_band;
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
        triangulate_hole_min_area(m_src.mesh, bh, std::back_inserter(filled), parameters::number_of_threads(threads));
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
      m_src.parameterize("the source band with its filled hole", false, threads);
      m_timings.source_lscm = seconds(t1, clock::now());
    };
    auto target_chart = [&]() {
      const auto t2 = clock::now();
      m_tgt.copy_region(m_target, troi, m_vpm2, Error_code::REGION_NOT_A_DISK, "the target region");
      m_tgt.compute_frame_basis("the target region");
      m_tgt.parameterize("the target region", true, threads);
      m_timings.target_lscm = seconds(t2, clock::now());
    };
    if(internal::resolve_threads(threads) >= 2)
      internal::rethrow_first(internal::run_jobs(2, 2, [&](std::size_t j) { j == 0 ? source_chart() : target_chart(); }));
    else {
      source_chart();
      target_chart();
    }
    auto t3 = clock::now();

    m_src.canonicalize(true, "the source band with its filled hole");
    m_tgt.canonicalize(false, "the target region");
    for(auto v : vertices(m_src.mesh))
      m_source_chart_map.emplace(m_src.to_input_vertex[static_cast<std::size_t>(v)], get(m_src.uv, v));
    {
      std::size_t size = 0;
      for(Source_vertex v : vertices(m_source)) size = (std::max)(size, std::size_t(get(m_source_vim, v)) + 1);
      m_chart_vertex.assign(size, 0);
      for(std::size_t i = 0; i < m_src.to_input_vertex.size(); ++i)
        m_chart_vertex[std::size_t(get(m_source_vim, m_src.to_input_vertex[i]))] = i;
    }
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
    m_inside_tolerance = inside_tolerance * std::sqrt(m_tgt.area_3);
    { // for locate_band(): the orientation of the target chart's faces (all the same: it is
      // one-to-one), and the source chart's vertices breadth-first
      double area = 0.;
      for(auto f : faces(m_tgt.mesh)) area += m_tgt.signed_uv_area(f);
      m_chart_orientation = area < 0. ? CGAL::NEGATIVE : CGAL::POSITIVE;
      const std::size_t n = num_vertices(m_src.mesh);
      std::vector<bool> seen(n, false);
      m_walk_order.reserve(n);
      for(auto root : vertices(m_src.mesh)) {
        if(seen[static_cast<std::size_t>(root)]) continue;
        seen[static_cast<std::size_t>(root)] = true;
        // the order is the queue (every chart vertex is on a face: none is isolated)
        std::size_t k = m_walk_order.size();
        m_walk_order.emplace_back(static_cast<std::size_t>(root), n);
        for(; k < m_walk_order.size(); ++k) {
          const std::size_t u = m_walk_order[k].first;
          const typename Source_chart::vertex_descriptor v(static_cast<std::uint32_t>(u));
          for(auto w : vertices_around_target(halfedge(v, m_src.mesh), m_src.mesh))
            if(!seen[static_cast<std::size_t>(w)]) {
              seen[static_cast<std::size_t>(w)] = true;
              m_walk_order.emplace_back(static_cast<std::size_t>(w), u);
            }
        }
      }
    }
    m_timings.aabb = seconds(t4, clock::now());

    // what the alignment search needs: ∂Ω0 and the band's edges in the chart, the principal axes
    {
      std::vector<bool> taken(num_halfedges(m_src.mesh), false); // ∂Ω0 cycle by cycle, in its order
      for(auto h : halfedges(m_src.mesh))
        for(auto g = h; is_border(g, m_src.mesh) && !taken[static_cast<std::size_t>(g)]; g = next(g, m_src.mesh)) {
          taken[static_cast<std::size_t>(g)] = true;
          m_outer_border.push_back(target(g, m_src.mesh));
        }
    }
    for(auto e : edges(m_src.mesh)) {
      const auto h = halfedge(e, m_src.mesh);
      bool in_band = false; // an edge of a region face, not only of filled faces
      for(auto g : {h, opposite(h, m_src.mesh)})
        if(!is_border(g, m_src.mesh) && !m_src.is_filled(face(g, m_src.mesh))) in_band = true;
      if(!in_band) continue;
      m_band_edges.emplace_back(static_cast<std::size_t>(source(h, m_src.mesh)), static_cast<std::size_t>(target(h, m_src.mesh)));
      m_band_length += std::sqrt(CGAL::to_double(CGAL::squared_distance(m_src.mesh.point(source(h, m_src.mesh)),
                                                                      m_src.mesh.point(target(h, m_src.mesh)))));
    }
    if(!(m_band_length > 0.))
      throw Invalid_input(Error_code::DEGENERATE_INPUT, "the band's edges have zero length; select faces of positive area");
    // the faces of Ω1's chart `fill_margin_rings` rings from its border, or fewer rings if the
    // chart's origin (where the feature's centre goes) is in none (a breadth-first search)
    {
      const auto& cm = m_tgt.mesh;
      std::vector<int> depth(num_vertices(cm), -1);
      std::vector<typename Target_chart::vertex_descriptor> queue;
      for(auto h : halfedges(cm))
        if(is_border(h, cm) && depth[static_cast<std::size_t>(target(h, cm))] < 0) {
          depth[static_cast<std::size_t>(target(h, cm))] = 0;
          queue.push_back(target(h, cm));
        }
      for(std::size_t i = 0; i < queue.size(); ++i)
        for(auto w : vertices_around_target(halfedge(queue[i], cm), cm))
          if(depth[static_cast<std::size_t>(w)] < 0) {
            depth[static_cast<std::size_t>(w)] = depth[static_cast<std::size_t>(queue[i])] + 1;
            queue.push_back(w);
          }
      m_inner_face.assign(num_faces(cm), true);
      for(m_fill_margin = fill_margin_rings; m_fill_margin > 0; --m_fill_margin) {
        for(auto f : faces(cm)) {
          bool in = true;
          for(auto w : m_tgt.face_vertices(f)) in = in && depth[static_cast<std::size_t>(w)] >= m_fill_margin;
          m_inner_face[static_cast<std::size_t>(f)] = in;
        }
        Chart_face_2 origin = boost::graph_traits<Chart_mesh_2>::null_face();
        if(inner({0., 0.}, origin)) break;
      }
      if(m_fill_margin == 0) m_inner_face.assign(num_faces(cm), true);
    }
    m_source_axis_degrees = m_src.principal_axis_degrees();
    m_target_axis_degrees = m_tgt.principal_axis_degrees();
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
  decltype(CGAL::get_initialized_vertex_index_map(std::declval<const SourceMesh&>())) m_source_vim;
  Source_chart m_src;
  std::vector<std::size_t> m_chart_vertex; // by `m_source_vim`: a band vertex's source chart vertex
  Target_chart m_tgt;
  std::unordered_map<Source_vertex, Source_point_2> m_source_chart_map;
  std::unordered_map<Target_vertex, Target_point_2> m_target_chart_map;
  std::vector<std::array<Source_vertex, 3> > m_filled_triangles;
  UV3_map m_uv3;
  AABB_tree m_tree;
  double m_inside_tolerance = 0.;
  std::vector<Source_face> m_roi, m_feature;
  Band<SourceMesh> m_band;
  std::vector<typename Source_chart::vertex_descriptor> m_outer_border; // ∂Ω0 in the source chart, along its cycles
  std::vector<std::pair<std::size_t, std::size_t> > m_band_edges;       // chart vertex indices
  double m_band_length = 0.;                                            // their 3D length
  double m_source_axis_degrees = 0., m_target_axis_degrees = 0.;        // see search_alignment()
  std::vector<bool> m_inner_face;                                       // by chart face, see fill_margin_rings
  // the source chart's vertices breadth-first, each with its parent (the vertex count for a root)
  std::vector<std::pair<std::size_t, std::size_t> > m_walk_order;
  CGAL::Orientation m_chart_orientation = CGAL::POSITIVE;              // of the target chart's faces
  int m_fill_margin = 0;
  Timings m_timings;
};

/// \ingroup PkgPoissonMeshMergingRef
/// computes, for every vertex of the band `Ω0 \ Ωf` of `source`, its corresponding point on the
/// region `Ω1` of `target` (step 2 of the paper): the hole `∂Ωf` of the band is filled by a
/// minimal-area triangulation (so `Ωf`, of any topology, never enters the chart), band ∪ filled
/// and `Ω1` are parameterized by LSCM (`Surface_mesh_parameterization::LSCM_parameterizer_3`,
/// other pins retried if a chart is not one-to-one), both charts are put in the canonical frame
/// of the user manual, the source chart is mapped into the target chart by the alignment
/// `x -> SCALE R(ANGLE) x + (TX, TY)`, and each band vertex is located in the target chart (walks
/// from located neighbours, an AABB tree where they stop) and evaluated on the target by
/// barycentric interpolation. The inputs are not modified.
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
///     \cgalParamDescription{where the source chart goes on the target chart, each part given or
///       automatic, `PMM::parameters::parameterization_alignment(a)`}
///     \cgalParamType{`Chart_alignment`}
///     \cgalParamDefault{`Chart_alignment()`, automatic: see `Correspondence::search_alignment()`}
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
