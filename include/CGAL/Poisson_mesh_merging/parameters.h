// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// Named parameters of the package. CGAL 5.5's list of named parameters is closed, so the
// package's own options are tags in `Poisson_mesh_merging::internal_np` and functions in
// `Poisson_mesh_merging::parameters` that return `CGAL::Named_function_parameters`, either alone
// or appended to an existing pack (as Surface_mesh_approximation did). CGAL's own options
// (`vertex_point_map`, `number_of_iterations`, `visitor`, ...) are read from the same pack.

#ifndef CGAL_POISSON_MESH_MERGING_PARAMETERS_H
#define CGAL_POISSON_MESH_MERGING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// How the cheapest enclosing loop is searched (named parameter `loop_search`).
enum class Loop_search
{
  /// globally optimal: the cut is a shortest path under the loop cost itself (default)
  EXACT,
  /// the paper's algorithm: the cut is a shortest path by edge length; not always optimal
  PAPER
};

/// \ingroup PkgPoissonMeshMergingRef
/// Which merging boundary `merge_meshes()` uses (named parameter `boundary`).
enum class Boundary_choice
{
  OPTIMAL,    ///< the optimal boundary of `compute_optimal_boundary()` (default)
  UNOPTIMIZED ///< the user's border of the region of interest, `∂Ω0`
};

/// \ingroup PkgPoissonMeshMergingRef
/// The deformer used to paste the source region (named parameter `deformation`).
enum class Deformation
{
  DUAL_LAPLACIAN, ///< dual Laplacian editing (Au et al. 2006), as in the paper (default)
  ARAP            ///< CGAL's `Surface_mesh_deformation` (SR-ARAP) on the residual of the similarity
};

/// \ingroup PkgPoissonMeshMergingRef
/// What the deformation of `merge_meshes()` keeps continuous across the seam (named parameter
/// `seam_continuity`).
enum class Seam_continuity
{
  /// the positions only, as in the paper: the border vertices land on their target points
  POSITION,
  /// the positions and the tangent plane (default): the region's border faces see, across the
  /// seam, the target surface just beyond it (named parameter `border_neighbors` of
  /// `deform_dual_laplacian()`), so that the pasted region leaves the seam in the target's tangent
  /// plane and the feature turns with it. Alone (a feature as soft as the rest of the region) it
  /// bends the feature where the region must turn sharply; `merge_meshes()` keeps the feature
  /// stiff (`feature_stiffness`) and fairs the band (`Seam_fairing`), see the manual
  TANGENT
};

/// \ingroup PkgPoissonMeshMergingRef
/// What `merge_meshes()` (and `fair_seam()`) fairs after stitching (named parameter
/// `seam_fairing`): the pasted region's vertices that are not the feature's (the band), the
/// seam's strip and maybe the seam and the target region next to it are moved to the smoothest
/// surface that meets the target and the feature with their tangent planes
/// (`Polygon_mesh_processing::fair()`).
enum class Seam_fairing
{
  NONE,        ///< no fairing: the deformation's region, as in the paper
  REGION_SIDE, ///< the band and the strip; the seam stays on its target points
  /// the band, the strip, the seam itself and the target region's vertices next to them (default):
  /// no crease is left at the seam
  ACROSS_SEAM
};

/// \ingroup PkgPoissonMeshMergingRef
/// How `stitch_into_target()` triangulates the target side of the seam (named parameter
/// `seam_triangulation`).
enum class Seam_triangulation
{
  /// the target faces the loop crosses, and the target vertices closer to it than half their
  /// shortest edge, are replaced by a quality (Delaunay refined, 20.7 degree) triangulation of the
  /// strip between the loop and the kept faces; the seam has no vertex on target edges (default)
  REMESHED,
  /// the loop is embedded exactly in the target: every target edge it crosses is split, the
  /// pieces are coplanar with their target faces (needles where it crosses at shallow angles)
  EMBEDDED
};

/// \ingroup PkgPoissonMeshMergingRef
/// Where the source chart goes on the target chart: the 2D similarity
/// `x -> c * R(angle_degrees) * x + (tx, ty)` from source chart to target chart coordinates
/// (named parameter `parameterization_alignment`), each part given or automatic.
///
/// The charts are in the canonical frames of the user manual (each scaled to its region's 3D
/// area, the source's origin at the feature's centre, the target's at Ω1's centre). The size is
/// given in 3D terms: `scale` is the length of the band's image on the target per length of the
/// band (`Σ |q_a - q_b| / Σ |a - b|` over the band's edges, `q` the corresponding points), so
/// that 2 doubles the pasted feature whatever the charts' distortion; `Correspondence` finds the
/// chart scale `c` that gives it. Automatic parts are found by
/// `Correspondence::search_alignment()`: the translation puts the feature's centre on Ω1's
/// centre, the scale makes `Ω0` fill `Ω1`, the angle is searched.
struct Chart_alignment
{
  /// the translation, in target chart coordinates (target length units, from Ω1's centre)
  double tx = 0., ty = 0.;
  /// the rotation from the source's canonical frame to the target's, in degrees
  double angle_degrees = 0.;
  /// the 3D scale (target length per source length over the band), see above
  double scale = 1.;
  /// the chart similarity's scale `c`; 0 to derive it from `scale`. A resolved alignment has it,
  /// so that merging again with it is exact; `identity()` and `chart_similarity()` set it.
  double chart_scale = 0.;
  /// which parts are found automatically (`tx`, `ty` together)
  bool automatic_translation = true, automatic_angle = true, automatic_scale = true;

  /// `true` if any part is automatic
  bool is_automatic() const { return automatic_translation || automatic_angle || automatic_scale; }
  /// `true` if the 3D `scale` was given (not automatic, not a chart scale): the merge then also
  /// deforms the region at that scale, so that the feature has exactly the size asked for
  bool has_given_size() const { return !automatic_scale && !(chart_scale > 0.); }

  /// everything automatic (the default)
  static Chart_alignment automatic() { return Chart_alignment(); }
  /// the source's own size (3D scale 1); rotation and translation automatic
  static Chart_alignment keep_size()
  {
    Chart_alignment a;
    a.scale = 1.;
    a.automatic_scale = false;
    return a;
  }
  /// all parts given, `scale` in 3D terms
  static Chart_alignment fixed(double tx, double ty, double angle_degrees, double scale)
  {
    Chart_alignment a;
    a.tx = tx; a.ty = ty; a.angle_degrees = angle_degrees; a.scale = scale;
    a.automatic_translation = a.automatic_angle = a.automatic_scale = false;
    return a;
  }
  /// the chart similarity itself, `chart_scale` the scale `c` (low level: exact, no search)
  static Chart_alignment chart_similarity(double tx, double ty, double angle_degrees, double chart_scale)
  {
    Chart_alignment a = fixed(tx, ty, angle_degrees, chart_scale); // `scale`: measured when resolved
    a.chart_scale = chart_scale;
    return a;
  }
  /// the identity of the charts, `chart_similarity(0, 0, 0, 1)`
  static Chart_alignment identity() { return chart_similarity(0., 0., 0., 1.); }
};

/// \ingroup PkgPoissonMeshMergingRef
/// One angle tried by the automatic rotation search (`Correspondence::search_alignment()`).
struct Alignment_trial
{
  double angle_degrees = 0.;
  /// the chart scale `c` and the 3D scale (see `Chart_alignment`) at this angle
  double chart_scale = 0., scale = 0.;
  /// the energy of the optimal boundary at this angle (`Optimal_boundary::energy`, the paper's
  /// alternation), divided by the scale of its similarity (so that angles of different scales
  /// compare); infinite when the band does not fit in Ω1 at this angle
  double energy = 0.;
  bool fits = false;
};

namespace internal_np {
using namespace CGAL::internal_np;
enum loop_search_t { loop_search };
enum parameterization_alignment_t { parameterization_alignment };
enum deformation_t { deformation };
enum boundary_t { boundary };
enum scale_t { scale };
enum snap_tolerance_t { snap_tolerance };
enum heat_map_maximum_t { heat_map_maximum };
enum convergence_threshold_t { convergence_threshold };
enum feature_proximity_t { feature_proximity };
enum clip_loop_ears_t { clip_loop_ears };
enum seam_triangulation_t { seam_triangulation };
enum relax_seam_t { relax_seam };
enum border_neighbors_t { border_neighbors };
enum seam_continuity_t { seam_continuity };
enum face_weight_map_t { face_weight_map };
enum elimination_order_map_t { elimination_order_map };
enum feature_stiffness_t { feature_stiffness };
enum seam_fairing_t { seam_fairing };
enum number_of_threads_t { number_of_threads };
enum progress_t { progress };
} // namespace internal_np

namespace parameters {

// Inside `CGAL::Poisson_mesh_merging`, `parameters` and `internal_np` name the package's
// namespaces: they also show all of CGAL's, so that `parameters::vertex_point_map(...)`,
// `parameters::default_values()` and `parameters::choose_parameter(...)` work there as
// everywhere in CGAL.
using namespace CGAL::parameters;

#define CGAL_PMM_ADD_NAMED_PARAMETER(NAME)                                                       \
  template <typename K>                                                                          \
  CGAL::Named_function_parameters<K, internal_np::NAME##_t> NAME(const K& k)                     \
  {                                                                                              \
    return CGAL::Named_function_parameters<K, internal_np::NAME##_t>(k);                         \
  }                                                                                              \
  template <typename K, typename T, typename Tag, typename Base>                                 \
  CGAL::Named_function_parameters<K, internal_np::NAME##_t,                                      \
                                  CGAL::Named_function_parameters<T, Tag, Base> >                \
  NAME(const K& k, const CGAL::Named_function_parameters<T, Tag, Base>& np)                      \
  {                                                                                              \
    return CGAL::Named_function_parameters<K, internal_np::NAME##_t,                             \
                                           CGAL::Named_function_parameters<T, Tag, Base> >(k, np); \
  }

/// `loop_search(Loop_search)` [, appended to `np`]
CGAL_PMM_ADD_NAMED_PARAMETER(loop_search)
/// `parameterization_alignment(Chart_alignment)`
CGAL_PMM_ADD_NAMED_PARAMETER(parameterization_alignment)
/// `deformation(Deformation)`
CGAL_PMM_ADD_NAMED_PARAMETER(deformation)
/// `boundary(Boundary_choice)`
CGAL_PMM_ADD_NAMED_PARAMETER(boundary)
/// `scale(double)`: a fixed scale for `fit_similarity_transformation()`
CGAL_PMM_ADD_NAMED_PARAMETER(scale)
/// `snap_tolerance(double)`: relative snapping distance of `stitch_into_target()` (default 0.1)
CGAL_PMM_ADD_NAMED_PARAMETER(snap_tolerance)
/// `heat_map_maximum(double)`: the value shown in red by `write_distortion_ply()`
CGAL_PMM_ADD_NAMED_PARAMETER(heat_map_maximum)
/// `convergence_threshold(double)`: an iteration stops when its step is at most this fraction of the region's size
CGAL_PMM_ADD_NAMED_PARAMETER(convergence_threshold)
/// `feature_proximity(double)`: how much more the optimal loop's deviations cost near the feature (an exponent >= 0)
CGAL_PMM_ADD_NAMED_PARAMETER(feature_proximity)
/// `clip_loop_ears(bool)`: whether `compute_optimal_boundary()` shortens the loop across its ears
CGAL_PMM_ADD_NAMED_PARAMETER(clip_loop_ears)
/// `seam_triangulation(Seam_triangulation)`: how `stitch_into_target()` meshes the target side of the seam
CGAL_PMM_ADD_NAMED_PARAMETER(seam_triangulation)
/// `relax_seam(bool)`: whether `stitch_into_target()` repairs the region's triangles at the seam
CGAL_PMM_ADD_NAMED_PARAMETER(relax_seam)
/// `border_neighbors(range)`: for border edges of a region to deform, fixed points of the surface beyond them
CGAL_PMM_ADD_NAMED_PARAMETER(border_neighbors)
/// `seam_continuity(Seam_continuity)`: what `merge_meshes()` keeps continuous across the seam
CGAL_PMM_ADD_NAMED_PARAMETER(seam_continuity)
/// `face_weight_map(pmap)`: a weight per face of a region to deform (its stiffness)
CGAL_PMM_ADD_NAMED_PARAMETER(face_weight_map)
/// `elimination_order_map(pmap)`: the order in which a region's free vertices are eliminated (a rank per vertex)
CGAL_PMM_ADD_NAMED_PARAMETER(elimination_order_map)
/// `feature_stiffness(double)`: the weight of the feature's faces in `merge_meshes()`'s deformation
CGAL_PMM_ADD_NAMED_PARAMETER(feature_stiffness)
/// `seam_fairing(Seam_fairing)`: what `merge_meshes()` fairs across the seam after stitching
CGAL_PMM_ADD_NAMED_PARAMETER(seam_fairing)
/// `number_of_threads(unsigned)`: how many threads `merge_meshes()` may use (0, the default: all cores)
CGAL_PMM_ADD_NAMED_PARAMETER(number_of_threads)
/// `progress(f)`: `merge_meshes()` calls `f(step, done, total)` as its long steps advance
CGAL_PMM_ADD_NAMED_PARAMETER(progress)

#undef CGAL_PMM_ADD_NAMED_PARAMETER

} // namespace parameters
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_PARAMETERS_H
