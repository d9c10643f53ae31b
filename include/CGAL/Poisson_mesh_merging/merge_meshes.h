// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The whole merge: correspondence -> optimal (or unoptimized) boundary -> deformation ->
// stitching, as a one-shot function and as a class that keeps the charts between merges.

#ifndef CGAL_POISSON_MESH_MERGING_MERGE_MESHES_H
#define CGAL_POISSON_MESH_MERGING_MERGE_MESHES_H

#include <CGAL/Poisson_mesh_merging/correspondence.h>
#include <CGAL/Poisson_mesh_merging/distortion.h>
#include <CGAL/Poisson_mesh_merging/dual_laplacian_deformation.h>
#include <CGAL/Poisson_mesh_merging/optimal_boundary.h>
#include <CGAL/Poisson_mesh_merging/seam_fairing.h>
#include <CGAL/Poisson_mesh_merging/seam_quality.h>
#include <CGAL/Poisson_mesh_merging/stitch.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>
#include <CGAL/Poisson_mesh_merging/internal/parallel.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/property_map.h>
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <initializer_list>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// Wall-clock times of the stages of a merge, in milliseconds. `charts` is the one-time cost of
/// the two LSCM charts (done when the `Mesh_merger` is built, shared by all its merges);
/// `correspondence` the location of the band vertices for this merge's alignment.
struct Merge_timings
{
  double charts = 0., correspondence = 0., boundary = 0., deformation = 0., stitching = 0.,
         fairing = 0., distortion = 0., seam = 0.;
  double total() const
  {
    return charts + correspondence + boundary + deformation + stitching + fairing + distortion + seam;
  }
  /// adds the stages' times of another merge but `charts` (built once)
  Merge_timings& operator+=(const Merge_timings& o)
  {
    correspondence += o.correspondence; boundary += o.boundary; deformation += o.deformation;
    stitching += o.stitching; fairing += o.fairing; distortion += o.distortion; seam += o.seam;
    return *this;
  }
};

/// \ingroup PkgPoissonMeshMergingRef
/// The result of a merge.
template <typename SourceMesh, typename Kernel>
struct Merge_result
{
  using vertex_descriptor = typename boost::graph_traits<SourceMesh>::vertex_descriptor;
  using Point_3 = typename Kernel::Point_3;

  /// the merging boundary `∂Ω`, the similarity `T`, the energies (see `Optimal_boundary`); with
  /// `Boundary_choice::UNOPTIMIZED`, `∂Ω0` and the `T` fitted on it
  Optimal_boundary<SourceMesh, Kernel> boundary;
  /// the alignment of the charts that was used, every part resolved
  /// (`Correspondence::search_alignment()`; `alignment.scale` is the band's 3D scale)
  Chart_alignment alignment;
  /// the angles the automatic rotation tried (empty when the angle was given)
  std::vector<Alignment_trial> alignment_trials;
  /// the scale the region was deformed at, the size of the pasted feature relative to the
  /// source's: the given 3D scale (`Chart_alignment::has_given_size()`), else the scale of the
  /// chosen loop's own fit, `boundary.loop_transform`
  double feature_scale = 1.;
  /// one boundary tried by the automatic `feature_proximity`
  struct Boundary_candidate
  {
    bool unoptimized;                ///< `∂Ω0` itself (the user's boundary)
    double feature_proximity;        ///< the exponent of its loop search (0 for `∂Ω0`)
    double energy;                   ///< the paper's energy of the loop
    std::size_t loop_size;           ///< the number of vertices of the loop
    /// the weight of the feature's faces in its deformation (`feature_stiffness`, or less if the
    /// deformation did not converge with it)
    double feature_stiffness;
    double feature_mean_conformal;   ///< the feature's mean `σ1/σ2` after the deformation
    /// the self-intersections of its stitched output (`Seam_statistics`), -1 if it was not
    /// stitched (a less distorted candidate was fine)
    std::ptrdiff_t self_intersections = -1;
    /// the largest dihedral angle across its seam in degrees, -1 if it was not stitched
    double max_seam_dihedral = -1.;
  };
  /// every boundary tried (each with a loop not tried before), and the index of the one kept
  std::vector<Boundary_candidate> boundary_candidates;
  std::size_t chosen_candidate = 0;
  /// the parameterizations of the two charts (see `Correspondence_result`)
  std::string source_parameterization, target_parameterization;
  /// the deformation's iterations and residuals
  Deformation_result deformation;
  /// where every target and source vertex went in the output (see `Stitch_result`)
  Stitch_result stitch;
  /// what the fairing across the seam moved (`fair_seam()`)
  Seam_fairing_result fairing;
  /// the seam's dihedral angles, smallest angle and self-intersections (`measure_seam()`)
  Seam_statistics seam;
  /// the distortion of the pasted region `Ω` and of the feature `Ωf`, relative to
  /// `feature_scale`, the one the deformation scales the Laplacian coordinates by
  Distortion_statistics region_distortion, feature_distortion;
  /// the position of every vertex of `Ω` in the output: the deformation's, but for the region
  /// vertices next to the seam that the seam relaxation moved (`Stitch_result::region_relaxation`) and those of the
  /// band that the fairing moved; the loop vertices are at their target points unless the fairing
  /// moved the seam (`Seam_fairing::ACROSS_SEAM`)
  std::unordered_map<vertex_descriptor, Point_3> deformed_positions;
  Merge_timings timings_ms;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The defaults of the named parameters of `Mesh_merger::merge()` and `merge_meshes()` that are
/// their own; the others are those of the step that reads them (`Enclosing_loop_defaults`,
/// `Optimal_boundary_defaults`, `Deformation_defaults`, `Stitch_defaults`).
struct Merge_defaults
{
  /// `boundary`
  static constexpr Boundary_choice boundary = Boundary_choice::OPTIMAL;
  /// `feature_proximity`: negative, automatic (`Mesh_merger::automatic_feature_proximities()`)
  static constexpr double feature_proximity = -1.;
  /// `feature_stiffness`: the feature's faces weigh 100 times the band's in the deformation
  static constexpr double feature_stiffness = 100.;
  /// `seam_continuity`
  static constexpr Seam_continuity seam_continuity = Seam_continuity::TANGENT;
  /// `seam_fairing`
  static constexpr Seam_fairing seam_fairing = Seam_fairing::ACROSS_SEAM;
  /// `number_of_threads`: 0, all cores
  static constexpr unsigned number_of_threads = 0;
};

/// \ingroup PkgPoissonMeshMergingRef
/// Merges the feature of a source mesh into a target mesh, keeping what does not depend on the
/// alignment (both canonical LSCM charts and the AABB tree of the target chart) so that a caller
/// can change the alignment, the boundary choice or the deformer and merge again cheaply.
///
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph` (triangle meshes) with internal
///         vertex points
template <typename SourceMesh, typename TargetMesh>
class Mesh_merger
{
  using Corr = Correspondence<SourceMesh, TargetMesh>;

public:
  using Kernel = typename Corr::Source_traits;
  using Result = Merge_result<SourceMesh, Kernel>;
  using source_face = typename boost::graph_traits<SourceMesh>::face_descriptor;
  using target_face = typename boost::graph_traits<TargetMesh>::face_descriptor;
  using source_vertex = typename boost::graph_traits<SourceMesh>::vertex_descriptor;

  /// builds the charts, their LSCM pin choices solved on up to `threads` threads (0: all cores;
  /// the charts do not depend on it); throws `Invalid_input` as the constructor of `Correspondence`
  template <typename FaceRange1, typename FaceRange2, typename FaceRange3>
  Mesh_merger(const SourceMesh& source, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
              const TargetMesh& target, const FaceRange3& target_roi_faces, unsigned threads = 0)
    : m_source(source), m_target(target),
      m_roi(std::begin(roi_faces), std::end(roi_faces)),
      m_feature(std::begin(feature_faces), std::end(feature_faces)),
      m_target_roi(std::begin(target_roi_faces), std::end(target_roi_faces)),
      m_build_start(std::chrono::steady_clock::now()),
      m_correspondence(source, m_roi, m_feature, target, m_target_roi, threads),
      m_chart_ms(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                           m_build_start).count()),
      m_target_tree(m_target_roi.begin(), m_target_roi.end(), target)
  {
    m_target_tree.accelerate_distance_queries();
  }

  Mesh_merger(const Mesh_merger&) = delete;
  Mesh_merger& operator=(const Mesh_merger&) = delete;

  /// the fold (dihedral angle across a seam edge, in degrees) beyond which the automatic choice
  /// tries the next candidate
  static constexpr double max_seam_fold_degrees = 120.;

  /// the exponents tried by `feature_proximity = -1` (automatic): the paper's optimum (0) and
  /// loops kept further and further from the feature; `∂Ω0` is tried after them
  static std::vector<double> automatic_feature_proximities() { return {0., 0.5, 1., 2., 4., 8.}; }

  /// the correspondence object (charts, location)
  const Corr& correspondence() const { return m_correspondence; }

  /// merges the feature into `out`: the band is located on the target at the alignment (the
  /// rotation searched if automatic), the merging boundary is computed, the region inside it is
  /// deformed with its border on the target points, stitched in place of the part of `Ω1` inside
  /// them and its seam faired.
  ///
  /// With the automatic `feature_proximity` (the default) the boundary is computed for each
  /// exponent of `automatic_feature_proximities()`; each distinct loop and then `∂Ω0` itself are
  /// deformed, and they are stitched in the order of their feature's distortion, mean `σ1/σ2` (the
  /// first one on a tie), until one gives an output that is fine: no self-intersection
  /// (`measure_seam()`, not counting those the source already has) and no seam edge folded beyond
  /// `max_seam_fold_degrees`. If none is, the same loops are tried again in the same order with
  /// the feature's stiffness divided by 10, then by 100 (not below 1), and the first fine one is
  /// kept; if none of those either, the first pass's with the fewest self-intersections, then the
  /// smallest fold. A candidate whose loop the stitching cannot trace inside `Ω1` is skipped.
  /// When no candidate is fine and the angle was automatic, the merge is redone at the best angles
  /// of up to `other_angles` other basins of the rotation sweep, a sweep step apart, and the better
  /// output is kept. `Merge_result::boundary_candidates` lists the candidates. The optimal loops
  /// are shortened across their ears (`clip_loop_ears` of `compute_optimal_boundary()`); `∂Ω0` is
  /// used as it is.
  ///
  /// The paper's own merge is `seam_continuity(Seam_continuity::POSITION)`,
  /// `feature_stiffness(1)`, `seam_fairing(Seam_fairing::NONE)`.
  ///
  /// \tparam OutputMesh a model of `MutableFaceGraph` with an internal `vertex_point` property
  /// \tparam NamedParameters a sequence of named parameters
  ///
  /// \param out receives the merged mesh (its content is replaced on success, untouched on failure)
  /// \param np an optional sequence of named parameters among the ones listed below (the
  ///        package's own in `CGAL::Poisson_mesh_merging::parameters`)
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{parameterization_alignment}
  ///     \cgalParamDescription{where the source chart goes on the target chart, each part given or
  ///       automatic (see `Correspondence::search_alignment()`); a given 3D scale is also the scale
  ///       the region is deformed at}
  ///     \cgalParamType{`Chart_alignment`}
  ///     \cgalParamDefault{`Chart_alignment()`: everything automatic}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{boundary}
  ///     \cgalParamDescription{the optimal merging boundary, or `∂Ω0` as the user gave it}
  ///     \cgalParamType{`Boundary_choice`}
  ///     \cgalParamDefault{`Boundary_choice::OPTIMAL`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{loop_search}
  ///     \cgalParamDescription{the search of the cheapest enclosing loop, see `compute_optimal_boundary()`}
  ///     \cgalParamType{`Loop_search`}
  ///     \cgalParamDefault{`Loop_search::EXACT`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_iterations}
  ///     \cgalParamDescription{the largest number of loop searches of the boundary alternation}
  ///     \cgalParamType{an integer, at least 0}
  ///     \cgalParamDefault{50}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{feature_proximity}
  ///     \cgalParamDescription{the exponent `α` of `compute_optimal_boundary()`, at most
  ///       `max_feature_proximity`; negative: the automatic choice described above}
  ///     \cgalParamType{double}
  ///     \cgalParamDefault{-1 (automatic)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{deformation}
  ///     \cgalParamDescription{the deformer of the region inside the boundary}
  ///     \cgalParamType{`Deformation`}
  ///     \cgalParamDefault{`Deformation::DUAL_LAPLACIAN`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{seam_continuity}
  ///     \cgalParamDescription{what the deformation keeps continuous across the seam: the positions,
  ///       or the positions and the target's tangent plane (`border_neighbors` of
  ///       `deform_region()`)}
  ///     \cgalParamType{`Seam_continuity`}
  ///     \cgalParamDefault{`Seam_continuity::TANGENT`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{feature_stiffness}
  ///     \cgalParamDescription{the weight of the feature's faces in the dual Laplacian's least
  ///       squares (`face_weight_map` of `deform_region()`): larger keeps the feature's shape
  ///       and leaves the bending to the rest of the region, 1 weighs all faces alike as the paper
  ///       does. While the iteration does not converge and its last step stays above
  ///       `crumpled_step`, the deformation is redone with the weight divided by 10, down to 1
  ///       (`Boundary_candidate::feature_stiffness` says which was kept)}
  ///     \cgalParamType{double in (0, 1e6]}
  ///     \cgalParamDefault{100}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{seam_fairing}
  ///     \cgalParamDescription{what `fair_seam()` fairs after stitching, the feature's vertices fixed}
  ///     \cgalParamType{`Seam_fairing`}
  ///     \cgalParamDefault{`Seam_fairing::ACROSS_SEAM`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{seam_triangulation}
  ///     \cgalParamDescription{the target side of the seam, see `stitch_into_target()`; the feature's
  ///       vertices are constrained, so that with the remeshed seam each feature face is an output
  ///       face (the exact embedding splits the feature faces whose loop edges cross target edges)}
  ///     \cgalParamType{`Seam_triangulation`}
  ///     \cgalParamDefault{`Seam_triangulation::REMESHED`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{snap_tolerance}
  ///     \cgalParamDescription{the relative snapping distance of `Seam_triangulation::EMBEDDED`, see
  ///       `stitch_into_target()`}
  ///     \cgalParamType{double, at least 0}
  ///     \cgalParamDefault{0.1}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{relax_seam}
  ///     \cgalParamDescription{whether the region's triangles at the seam are repaired, see
  ///       `stitch_into_target()`}
  ///     \cgalParamType{bool}
  ///     \cgalParamDefault{`true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads}
  ///     \cgalParamDescription{how many threads the rotation search's angles and the candidates'
  ///       boundaries and deformations run on (0: all cores); the result does not depend on it}
  ///     \cgalParamType{unsigned int}
  ///     \cgalParamDefault{0}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{visitor}
  ///     \cgalParamDescription{called as `visitor(iteration, energy)` after each loop search of the
  ///       boundary alternations; from several threads, one call at a time}
  ///     \cgalParamDefault{no call}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{progress}
  ///     \cgalParamDescription{called as `f(step, done, total)` (`const char*`, `std::size_t`,
  ///       `std::size_t`), one call at a time, as the rotation search, the boundaries, the
  ///       deformations and the stitching advance}
  ///     \cgalParamDefault{no call}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \returns the alignment, the boundary and its candidates, the deformation, the stitching maps,
  ///          the seam's figures, the distortion and the timings (`Merge_result`)
  ///
  /// \throws Invalid_input `INVALID_PARAMETER` for a named parameter out of its range,
  ///         `OUTSIDE_TARGET_REGION` when the band does not fit in `Ω1`, and the errors of the
  ///         steps (`Correspondence::locate()`, `compute_optimal_boundary()`,
  ///         `stitch_into_target()`); nothing is written to `out` then.
  template <typename OutputMesh, typename NamedParameters = parameters::Default_named_parameters>
  Result merge(OutputMesh& out, const NamedParameters& np = parameters::default_values()) const
  {
    const Chart_alignment alignment = parameters::choose_parameter(
      parameters::get_parameter(np, internal_np::parameterization_alignment), Chart_alignment());
    Result result = merge_with(out, np, alignment);
    if(is_fine(result.seam) || !alignment.automatic_angle) return result;
    // no candidate is fine at the angle of the lowest energy: the best angles of up to
    // `other_angles` other basins of the sweep (a sweep step from every angle merged), the
    // better output kept
    std::vector<Alignment_trial> others;
    for(const Alignment_trial& t : result.alignment_trials)
      if(t.fits) others.push_back(t);
    std::stable_sort(others.begin(), others.end(),
                     [](const Alignment_trial& a, const Alignment_trial& b) { return a.energy < b.energy; });
    std::vector<double> merged{result.alignment.angle_degrees};
    for(const Alignment_trial& t : others) {
      if(merged.size() > other_angles || is_fine(result.seam)) break;
      bool near = false;
      for(double a : merged)
        near = near || std::abs(std::remainder(t.angle_degrees - a, 360.)) < Corr::sweep_step_degrees - 1e-9;
      if(near) continue;
      merged.push_back(t.angle_degrees);
      Chart_alignment al = alignment;
      al.automatic_angle = false;
      al.angle_degrees = t.angle_degrees;
      OutputMesh other;
      Result r;
      try {
        r = merge_with(other, np, al);
      } catch(const Invalid_input&) {
        continue;
      }
      if(is_better(r.seam, result.seam)) {
        r.alignment.automatic_angle = true;
        r.alignment_trials = std::move(result.alignment_trials);
        std::swap(r, result);
        out = std::move(other);
      }
      result.timings_ms += r.timings_ms;
    }
    return result;
  }

  /// how many other angles of the sweep `merge()` tries when no candidate is fine
  static constexpr std::size_t other_angles = 2;

  /// the last step (relative to the region's size, `Deformation_result::last_step`) above which a
  /// dual Laplacian iteration that did not converge is taken for a crumpled region and redone with
  /// a softer feature. Iterations that creep to their fixed point end their 50 steps between 1e-5
  /// and 1e-3 (a softer feature then only distorts the feature more); crumpled ones between 0.1
  /// and 1
  static constexpr double crumpled_step = 1e-2;

private:
  // whether two closed loops are the same cycle of vertices (the searches may start them at
  // different vertices; both run the same way round, the region on the left)
  template <typename Vertex>
  static bool same_loop(const std::vector<Vertex>& a, const std::vector<Vertex>& b)
  {
    if(a.size() != b.size()) return false;
    if(a.empty()) return true;
    const auto start = std::find(b.begin(), b.end(), a.front());
    if(start == b.end()) return false;
    const std::size_t k = std::size_t(start - b.begin());
    for(std::size_t i = 0; i < a.size(); ++i)
      if(a[i] != b[(k + i) % b.size()]) return false;
    return true;
  }

  static bool is_fine(const Seam_statistics& st)
  {
    return st.number_of_self_intersections == 0 && st.max_dihedral <= max_seam_fold_degrees;
  }
  static bool is_better(const Seam_statistics& a, const Seam_statistics& b)
  {
    return a.number_of_self_intersections != b.number_of_self_intersections
             ? a.number_of_self_intersections < b.number_of_self_intersections
             : a.max_dihedral < b.max_dihedral;
  }

  // `merge()` at the alignment `alignment` (the one of `np` is not read)
  template <typename OutputMesh, typename NamedParameters>
  Result merge_with(OutputMesh& out, const NamedParameters& np, const Chart_alignment& alignment) const
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    // called by the candidates' boundary searches, on several threads
    const auto given_visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor),
                                                internal::No_progress_visitor());
    const internal::Serialized<std::remove_const_t<decltype(given_visitor)> > visitor(given_visitor);
    const Progress progress(std::function<void(const char*, std::size_t, std::size_t)>(
      choose_parameter(get_parameter(np, internal_np::progress), internal::No_progress())));
    const Merge_options options = merge_options(np);

    Result result;
    // 1. correspondence of every band vertex
    const Clock::time_point t = Clock::now();
    const typename Corr::Result corr = m_correspondence.locate(
      alignment, options.threads,
      [&](std::size_t done, std::size_t total) { progress("rotation search", done, total); });
    Merge_state run(options, alignment, progress, corr);
    take_correspondence(run, result);
    result.timings_ms.charts = m_chart_ms;
    result.timings_ms.correspondence = ms_since(t);

    // 2.-4. for each candidate: the boundary, the deformation of Ω with the loop pinned on its
    // target points (Laplacian scaled by s), the distortion of the pasted region and of the
    // feature relative to s (all before stitching, which writes only to a local mesh, so that
    // `out` is untouched on failure)
    take_feature(run);
    Stitching<OutputMesh> st;
    st.candidates = deformed_candidates(run, visitor, result);

    // 5. the candidates from the least distorted feature on (the first on a tie), stitched and
    // faired until one neither intersects itself nor folds at the seam; if all do, the one with
    // the fewest self-intersections, then the smallest fold
    stitch_candidates(run, st, result);
    if(!st.have_best) throw *st.stitch_error;
    take_chosen(st.candidates[result.chosen_candidate], result);
    out = std::move(st.best_out);
    return result;
  }

  using Clock = std::chrono::steady_clock;
  static double ms_since(Clock::time_point t)
  {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  }
  // the progress visitor, called from several threads one call at a time
  using Progress = internal::Serialized<std::function<void(const char*, std::size_t, std::size_t)> >;

  // the named parameters of `merge()` but the alignment and the visitors
  struct Merge_options
  {
    Boundary_choice choice;
    Loop_search mode;
    long long iterations;
    Deformation deformer;
    unsigned threads;
    Seam_triangulation seam;
    double snap_tolerance;
    bool relax_seam;
    Seam_continuity continuity;
    Seam_fairing fairing;
    double proximity;      // negative: automatic
    double feature_weight; // checked by `take_feature()`, after the correspondence
  };

  // reads the options of `np`; throws for a `feature_proximity` out of range
  template <typename NamedParameters>
  static Merge_options merge_options(const NamedParameters& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    Merge_options o;
    o.choice = choose_parameter(get_parameter(np, internal_np::boundary), Merge_defaults::boundary);
    o.mode = choose_parameter(get_parameter(np, internal_np::loop_search), Enclosing_loop_defaults::loop_search);
    o.iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                    static_cast<long long>(Optimal_boundary_defaults::number_of_iterations));
    o.deformer = choose_parameter(get_parameter(np, internal_np::deformation), Deformation_defaults::deformation);
    o.threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), Merge_defaults::number_of_threads);
    o.seam = choose_parameter(get_parameter(np, internal_np::seam_triangulation), Stitch_defaults::seam_triangulation);
    o.snap_tolerance = choose_parameter(get_parameter(np, internal_np::snap_tolerance), Stitch_defaults::snap_tolerance);
    o.relax_seam = choose_parameter(get_parameter(np, internal_np::relax_seam), Stitch_defaults::relax_seam);
    o.continuity = choose_parameter(get_parameter(np, internal_np::seam_continuity), Merge_defaults::seam_continuity);
    o.fairing = choose_parameter(get_parameter(np, internal_np::seam_fairing), Merge_defaults::seam_fairing);
    o.proximity = choose_parameter(get_parameter(np, internal_np::feature_proximity), Merge_defaults::feature_proximity);
    if(!(o.proximity <= max_feature_proximity)) // NaN or too large; negative: automatic
      throw Invalid_input(Error_code::INVALID_PARAMETER, "feature_proximity must be at most " +
                          internal::number_to_string(max_feature_proximity) + " (negative: automatic)");
    o.feature_weight = choose_parameter(get_parameter(np, internal_np::feature_stiffness), Merge_defaults::feature_stiffness);
    return o;
  }

  // what the steps of a merge at one alignment share: the options, the correspondence, the
  // target point `q` and the chart point of every band vertex, the feature's faces and vertices
  struct Merge_state
  {
    Merge_state(const Merge_options& o, const Chart_alignment& a, const Progress& p,
                const typename Corr::Result& c)
      : options(o), alignment(a), progress(p), corr(c)
    {}
    const Merge_options& options;
    const Chart_alignment& alignment;
    const Progress& progress;
    const typename Corr::Result& corr;
    std::unordered_map<source_vertex, typename Corr::Target_point_3> q;
    std::unordered_map<source_vertex, typename Corr::Target_point_2> chart_point;
    internal::Descriptor_set<source_face> feature_set;
    std::unordered_set<source_vertex> feature_vertices; // constrained in the stitching
    // the candidates' deformations' shared elimination order (`elimination_order_map`), empty:
    // each ordered by AMD
    std::unordered_map<source_vertex, std::size_t> elimination_order;
  };

  // 1. the correspondence's alignment and charts into `result`, its points into `run`
  static void take_correspondence(Merge_state& run, Result& result)
  {
    const typename Corr::Result& corr = run.corr;
    result.alignment = corr.alignment;
    result.alignment_trials = corr.alignment_trials;
    result.source_parameterization = corr.source_parameterization;
    result.target_parameterization = corr.target_parameterization;
    for(const auto& e : corr.vertices) {
      run.q.emplace(e.source_vertex, e.point);
      run.chart_point.emplace(e.source_vertex, e.chart_point);
    }
  }

  // the feature's faces and vertices into `run`; throws for a `feature_stiffness` out of range
  void take_feature(Merge_state& run) const
  {
    run.feature_set = internal::Descriptor_set<source_face>(m_feature);
    for(source_face f : m_feature)
      for(source_vertex v : vertices_around_face(halfedge(f, m_source), m_source)) run.feature_vertices.insert(v);
    const double feature_weight = run.options.feature_weight;
    if(!(feature_weight > 0. && feature_weight <= 1e6)) // NaN too
      throw Invalid_input(Error_code::INVALID_PARAMETER, "feature_stiffness must be in (0, 1e6], not " +
                          std::to_string(feature_weight));
  }

  // one boundary to compute: `∂Ω0` itself, or an optimal loop at a feature proximity
  struct Boundary_trial { bool unoptimized; double proximity; };

  // the boundaries the options ask for: `∂Ω0`, one proximity, or every automatic one and `∂Ω0`
  static std::vector<Boundary_trial> boundary_trials(const Merge_options& o)
  {
    std::vector<Boundary_trial> trials;
    if(o.choice == Boundary_choice::UNOPTIMIZED) trials.push_back({true, 0.});
    else if(o.proximity >= 0.) trials.push_back({false, o.proximity});
    else {
      for(double a : automatic_feature_proximities()) trials.push_back({false, a});
      trials.push_back({true, 0.});
    }
    return trials;
  }

  // adds `wall`, the wall time of jobs run side by side, to the `stages` of `timings`, split in
  // proportion to those stages' times summed over the jobs (`job_ms`); all to the first stage if
  // they took none
  static void add_wall_time(double wall, const std::vector<Merge_timings>& job_ms,
                            std::initializer_list<double Merge_timings::*> stages, Merge_timings& timings)
  {
    Merge_timings sum;
    for(const Merge_timings& m : job_ms) sum += m;
    double total = 0.;
    for(double Merge_timings::*stage : stages) total += sum.*stage;
    for(double Merge_timings::*stage : stages)
      timings.*stage += total > 0. ? wall * (sum.*stage) / total : (stage == *stages.begin() ? wall : 0.);
  }

  // reports a finished job to `progress` (also when it throws)
  struct Job_done
  {
    const Progress& report;
    const char* step;
    std::atomic<std::size_t>& n;
    std::size_t total;
    ~Job_done() { report(step, ++n, total); }
  };

  // 2.-4. the candidates' boundaries, then the deformations of those whose loop was not found
  // before, each on up to `threads` threads; the results are then read in the trials' order, as a
  // sequential loop would (a candidate whose region cannot be deformed is skipped, but the first
  // one, the paper's optimum, must succeed). Each phase's wall time is split between the
  // stages in proportion to their times summed over the jobs.
  template <typename Visitor>
  std::vector<Result> deformed_candidates(Merge_state& run, const Visitor& visitor, Result& result) const
  {
    const std::vector<Boundary_trial> trials = boundary_trials(run.options);
    const std::size_t n_trials = trials.size();
    std::vector<Result> tried(n_trials);
    const std::vector<std::exception_ptr> boundary_errors =
      compute_boundaries(run, trials, visitor, tried, result.timings_ms);
    const std::vector<std::size_t> to_deform = new_loops(tried, boundary_errors);
    std::vector<double> stiffness(n_trials, run.options.feature_weight);
    const std::vector<std::exception_ptr> deform_errors =
      deform_new_loops(run, to_deform, tried, stiffness, result.timings_ms);
    std::vector<Result> candidates;
    for(std::size_t i = 0, k = 0; i < n_trials; ++i) {
      if(boundary_errors[i]) std::rethrow_exception(boundary_errors[i]);
      if(k == to_deform.size() || to_deform[k] != i) continue; // a loop found before
      if(const std::exception_ptr e = deform_errors[k++]) {
        try {
          std::rethrow_exception(e);
        } catch(const internal::Region_not_deformable&) {
          if(i == 0) throw;
          continue;
        }
      }
      result.boundary_candidates.push_back({trials[i].unoptimized, trials[i].proximity, tried[i].boundary.energy,
                                            tried[i].boundary.vertices.size(), stiffness[i],
                                            tried[i].feature_distortion.mean_conformal, -1, -1.});
      candidates.push_back(std::move(tried[i]));
    }
    return candidates;
  }

  // the region size (faces of Ω0) from which the candidates' deformations share one elimination
  // order (`internal::dual_laplacian_elimination_order()`): below, their systems are factored by
  // CHOLMOD's simplicial LDLT, where AMD's order of each is as good and a METIS run would cost more
  static constexpr std::size_t shared_elimination_order_from_faces = 20000;

  // the boundary of every trial into `tried`, on up to `threads` threads; returns each job's
  // exception (null if none). Meanwhile, for a large enough Ω0 deformed by the dual Laplacian,
  // the shared elimination order of the candidates' systems into `run` (the first job: the
  // longest one; left empty if it fails)
  template <typename Visitor>
  std::vector<std::exception_ptr> compute_boundaries(Merge_state& run, const std::vector<Boundary_trial>& trials,
                                                     const Visitor& visitor, std::vector<Result>& tried,
                                                     Merge_timings& timings) const
  {
    const Merge_options& o = run.options;
    std::atomic<std::size_t> done(0);
    const Clock::time_point t = Clock::now();
    std::vector<std::exception_ptr> errors(trials.size());
    try { // the band's loop searcher, built once for all the trials
      const auto searcher = internal::band_loop_searcher(m_source, m_correspondence.band());
      // the searcher's edges' positions across the band, for the trials that weigh the feature
      // proximity: the same for all of them (two Dijkstras over the band, once)
      const bool weighs_proximity = std::any_of(trials.begin(), trials.end(), [](const Boundary_trial& trial) {
        return !trial.unoptimized && trial.proximity > 0.;
      });
      const std::vector<double> positions =
        weighs_proximity ? internal::band_edge_positions(m_source, m_correspondence.band(), searcher, [&](source_vertex v) {
                             return get(CGAL::vertex_point, m_source, v);
                           })
                         : std::vector<double>();
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
      const std::size_t order_jobs =
        o.deformer == Deformation::DUAL_LAPLACIAN && m_roi.size() >= shared_elimination_order_from_faces ? 1 : 0;
#else
      const std::size_t order_jobs = 0;
#endif
      const std::vector<std::exception_ptr> job_errors =
        internal::run_jobs(order_jobs + trials.size(), o.threads, [&](std::size_t j) {
          if(j < order_jobs) {
            run.elimination_order = internal::dual_laplacian_elimination_order(m_source, m_roi);
            return;
          }
          const std::size_t i = j - order_jobs;
          const Job_done count{run.progress, "boundaries", done, trials.size()};
          tried[i].boundary = internal::compute_optimal_boundary_of_band(
            m_source, m_correspondence.band(), m_roi, m_feature, boost::make_assoc_property_map(run.q),
            parameters::loop_search(o.mode, parameters::feature_proximity(trials[i].proximity, parameters::clip_loop_ears(true,
              CGAL::parameters::number_of_iterations(trials[i].unoptimized ? 0 : o.iterations).visitor(visitor)))),
            &searcher, true, positions.empty() ? nullptr : &positions);
        });
      errors.assign(job_errors.begin() + std::ptrdiff_t(order_jobs), job_errors.end());
    } catch(...) { // the band has no searcher: every trial fails with that error
      for(std::exception_ptr& e : errors) e = std::current_exception();
    }
    timings.boundary += ms_since(t);
    return errors;
  }

  // the trials whose loop is new, up to the first whose boundary failed (rethrown later, in order)
  static std::vector<std::size_t> new_loops(const std::vector<Result>& tried,
                                            const std::vector<std::exception_ptr>& boundary_errors)
  {
    std::vector<std::size_t> to_deform;
    for(std::size_t i = 0; i < tried.size(); ++i) {
      if(boundary_errors[i]) break;
      bool seen = false;
      for(std::size_t j : to_deform) seen = seen || same_loop(tried[j].boundary.vertices, tried[i].boundary.vertices);
      if(!seen) to_deform.push_back(i);
    }
    return to_deform;
  }

  // deforms the trials `to_deform` (`deform()`, the stiffness kept into `stiffness`) on up to
  // `threads` threads, the wall time split between deformation and distortion; returns each
  // job's exception (null if none). The jobs start from the largest region down (so that the
  // last one to start is a small one: ∂Ω0's region, the largest, is the last trial).
  std::vector<std::exception_ptr> deform_new_loops(const Merge_state& run, const std::vector<std::size_t>& to_deform,
                                                   std::vector<Result>& tried, std::vector<double>& stiffness,
                                                   Merge_timings& timings) const
  {
    std::vector<std::size_t> by_size(to_deform.size());
    for(std::size_t k = 0; k < by_size.size(); ++k) by_size[k] = k;
    std::stable_sort(by_size.begin(), by_size.end(), [&](std::size_t a, std::size_t b) {
      return tried[to_deform[a]].boundary.enclosed_faces.size() > tried[to_deform[b]].boundary.enclosed_faces.size();
    });
    std::vector<Merge_timings> job_ms(to_deform.size());
    std::atomic<std::size_t> done(0);
    const Clock::time_point t = Clock::now();
    std::vector<std::exception_ptr> errors(to_deform.size());
    const std::vector<std::exception_ptr> job_errors =
      internal::run_jobs(to_deform.size(), run.options.threads, [&](std::size_t j) {
        const std::size_t k = by_size[j];
        const Job_done count{run.progress, "deformations", done, to_deform.size()};
        stiffness[to_deform[k]] = deform(run, tried[to_deform[k]], run.options.feature_weight, job_ms[k]);
      });
    for(std::size_t j = 0; j < by_size.size(); ++j) errors[by_size[j]] = job_errors[j];
    add_wall_time(ms_since(t), job_ms, {&Merge_timings::deformation, &Merge_timings::distortion}, timings);
    return errors;
  }

  // the deformation of a candidate's region with the loop pinned on its target points and the
  // feature's faces weighted `w0`, timed with the distortion measures into `timings`. A stiff
  // feature can keep the dual Laplacian iteration from converging (a region that must turn on a
  // thin band, where it may crumple): while it does not converge and its last step is above
  // `crumpled_step` (an iteration that only creeps to its fixed point is as good), it is redone
  // with the stiffness divided by 10, down to 1, and the one that distorts the feature least is
  // kept. Returns the stiffness kept. It writes only to `candidate` and `timings`: candidates are
  // deformed on several threads.
  double deform(const Merge_state& run, Result& candidate, double w0, Merge_timings& timings) const
  {
    const Deformation deformer = run.options.deformer;
    std::vector<std::pair<source_vertex, typename Corr::Target_point_3> > constraints;
    for(source_vertex v : candidate.boundary.vertices) constraints.emplace_back(v, run.q.at(v));
    // the size asked for, else the scale of the pinned loop's own fit (`transform` is fitted
    // on `fitted_on`, the loop before the alternation's last step; for ∂Ω0 they are the same)
    const double s = run.alignment.has_given_size() ? run.alignment.scale : candidate.boundary.loop_transform.scale();
    candidate.feature_scale = s;
    const auto neighbors = run.options.continuity == Seam_continuity::TANGENT
                             ? border_neighbors(candidate.boundary, run.q, s)
                             : decltype(border_neighbors(candidate.boundary, run.q, s))();
    double kept = w0;
    std::unordered_map<source_vertex, typename Kernel::Point_3> positions;
    for(double w = w0;; w = (std::max)(1., w / 10.)) {
      positions.clear();
      Clock::time_point start = Clock::now();
      const auto np = parameters::scale(s, parameters::deformation(deformer, parameters::border_neighbors(neighbors,
        parameters::face_weight_map(boost::make_function_property_map<source_face>(
          [&](source_face f) { return run.feature_set.contains(f) ? w : 1.; })))));
      const Deformation_result deformation =
        run.elimination_order.empty()
          ? deform_region(m_source, candidate.boundary.enclosed_faces, constraints,
                          boost::make_assoc_property_map(positions), np)
          : deform_region(m_source, candidate.boundary.enclosed_faces, constraints,
                          boost::make_assoc_property_map(positions),
                          parameters::elimination_order_map(
                            boost::const_associative_property_map<std::unordered_map<source_vertex, std::size_t> >(
                              run.elimination_order), np));
      timings.deformation += ms_since(start);
      start = Clock::now();
      const Distortion_statistics feature =
        measure_distortion(m_source, m_feature, boost::make_assoc_property_map(positions), s);
      timings.distortion += ms_since(start);
      if(w == w0 || feature.mean_conformal < candidate.feature_distortion.mean_conformal) {
        kept = w;
        candidate.deformation = deformation;
        candidate.deformed_positions.swap(positions);
        candidate.feature_distortion = feature;
      }
      if(deformation.converged || deformation.last_step <= crumpled_step ||
         deformer != Deformation::DUAL_LAPLACIAN || w <= 1.)
        break;
    }
    const Clock::time_point start = Clock::now();
    candidate.region_distortion = measure_distortion(m_source, candidate.boundary.enclosed_faces,
                                                     boost::make_assoc_property_map(candidate.deformed_positions), s);
    timings.distortion += ms_since(start);
    return kept;
  }

  // the stitching of the candidates: the candidates, the order they are tried in, the output of
  // the one kept so far; a candidate whose loop the stitching cannot trace inside Ω1 (a loop next
  // to `∂Ω1`) is skipped; if every candidate is, the first such error is thrown
  template <typename OutputMesh>
  struct Stitching
  {
    std::vector<Result> candidates;
    std::vector<std::size_t> order;
    OutputMesh best_out;
    bool have_best = false;
    std::unique_ptr<Invalid_input> stitch_error;
    std::atomic<std::size_t> stitched{0}; // candidates begun (on several threads), for the progress
  };

  // 5. the candidates stitched in the order of their feature's distortion until one is fine, then
  // with softer features. With several threads, the next candidates in that order are stitched,
  // faired and measured at the same time as the current one (each into its own mesh), then taken
  // in order as the sequential loop would: the outcome is the same, the work on candidates after
  // the first fine one is thrown away.
  template <typename OutputMesh>
  void stitch_candidates(const Merge_state& run, Stitching<OutputMesh>& st, Result& result) const
  {
    st.order.resize(st.candidates.size());
    for(std::size_t i = 0; i < st.order.size(); ++i) st.order[i] = i;
    std::stable_sort(st.order.begin(), st.order.end(), [&](std::size_t a, std::size_t b) {
      return st.candidates[a].feature_distortion.mean_conformal < st.candidates[b].feature_distortion.mean_conformal;
    });
    const std::size_t batch = internal::resolve_threads(run.options.threads);
    bool fine = false;
    for(std::size_t first = 0; !fine && first < st.order.size(); first += batch)
      fine = stitch_in_order(run, st, std::vector<std::size_t>(st.order.begin() + first,
                                                               st.order.begin() + (std::min)(first + batch, st.order.size())),
                             false, result);
    if(!fine) try_softer_features(run, st, result);
  }

  // none fine: the same loops again with the feature softer (its stiffness divided by 10, down
  // to 1), in the same order, appended to the candidates, until one is fine; if none is, the
  // choice among the first ones stands
  template <typename OutputMesh>
  void try_softer_features(const Merge_state& run, Stitching<OutputMesh>& st, Result& result) const
  {
    const Merge_options& o = run.options;
    bool fine = false;
    for(double w = o.feature_weight / 10.; !fine && o.deformer == Deformation::DUAL_LAPLACIAN && w * 10. > 1.;
        w = w / 10.) {
      for(std::size_t i : st.order) {
        if(fine || !(result.boundary_candidates[i].feature_stiffness > (std::max)(1., w))) continue;
        Result softer;
        softer.boundary = st.candidates[i].boundary;
        const double used = deform(run, softer, (std::max)(1., w), result.timings_ms);
        typename Result::Boundary_candidate entry = result.boundary_candidates[i];
        entry.feature_stiffness = used;
        entry.feature_mean_conformal = softer.feature_distortion.mean_conformal;
        entry.self_intersections = -1;
        entry.max_seam_dihedral = -1.;
        result.boundary_candidates.push_back(entry);
        st.candidates.push_back(std::move(softer));
        fine = stitch_in_order(run, st, {st.candidates.size() - 1}, true, result);
      }
    }
  }

  // thrown by a stitching job that is no longer needed (`Stitch_cancel`)
  struct Stitch_cancelled {};
  // lets a job of `stitch_in_order()` stop between its steps once a candidate before it in its
  // batch is fine (its result would not be read); `check()` throws `Stitch_cancelled` then
  struct Stitch_cancel
  {
    const std::atomic<std::size_t>* first_fine = nullptr; // the batch's first fine job known
    std::size_t job = 0;
    void check() const
    {
      if(first_fine && first_fine->load() < job) throw Stitch_cancelled();
    }
  };

  // stitches, fairs and measures the candidates `indices` (`stitch_and_measure()`) on up to
  // `threads` threads, each into its own mesh, then takes them in that order (`take_stitched()`)
  // until one is fine; true if one is. A job stops early once one before it is fine. The wall
  // time is split between the stages in proportion to their times summed over the jobs.
  template <typename OutputMesh>
  bool stitch_in_order(const Merge_state& run, Stitching<OutputMesh>& st, const std::vector<std::size_t>& indices,
                       bool only_fine, Result& result) const
  {
    std::vector<OutputMesh> local(indices.size());
    std::vector<Merge_timings> job_ms(indices.size());
    std::atomic<std::size_t> first_fine(indices.size());
    const Clock::time_point t = Clock::now();
    const std::vector<std::exception_ptr> errors =
      internal::run_jobs(indices.size(), run.options.threads, [&](std::size_t k) {
        stitch_and_measure(run, st, indices[k], local[k], job_ms[k], Stitch_cancel{&first_fine, k});
        if(!is_fine(st.candidates[indices[k]].seam)) return;
        for(std::size_t known = first_fine.load(); k < known && !first_fine.compare_exchange_weak(known, k);) {}
      });
    add_wall_time(ms_since(t), job_ms, {&Merge_timings::stitching, &Merge_timings::fairing, &Merge_timings::seam},
                  result.timings_ms);
    for(std::size_t k = 0; k < indices.size(); ++k)
      if(take_stitched(st, indices[k], only_fine, errors[k], local[k], result)) return true;
    return false;
  }

  // stitches, fairs and measures candidate i into `local` (`fair_and_measure_seam()`); it writes
  // only to candidate i, `local` and `timings`: candidates are stitched on several threads
  template <typename OutputMesh>
  void stitch_and_measure(const Merge_state& run, Stitching<OutputMesh>& st, std::size_t i, OutputMesh& local,
                          Merge_timings& timings, const Stitch_cancel& cancel) const
  {
    const Merge_options& o = run.options;
    cancel.check();
    run.progress("stitching", ++st.stitched, st.candidates.size());
    Result& c = st.candidates[i];
    const Clock::time_point t = Clock::now();
    try {
      stitch_candidate(c, run.corr, run.chart_point, run.feature_vertices, local, o.seam, o.snap_tolerance,
                       o.relax_seam);
    } catch(...) {
      timings.stitching += ms_since(t);
      throw;
    }
    timings.stitching += ms_since(t);
    fair_and_measure_seam(run, c, local, timings, cancel);
  }

  // takes the outcome of `stitch_and_measure()` for candidate i (`error`: its exception, if any):
  // keeps it if it is fine or, unless `only_fine`, the best so far; true if fine. A candidate
  // whose loop cannot be traced inside Ω1 is skipped (its error kept for when none is left); any
  // other error is rethrown.
  template <typename OutputMesh>
  bool take_stitched(Stitching<OutputMesh>& st, std::size_t i, bool only_fine, const std::exception_ptr& error,
                     OutputMesh& local, Result& result) const
  {
    if(error) {
      try {
        std::rethrow_exception(error);
      } catch(const Invalid_input& e) {
        if(e.code() != Error_code::OUTSIDE_TARGET_REGION) throw;
        if(!st.stitch_error) st.stitch_error.reset(new Invalid_input(e));
        return false;
      }
    }
    const Result& c = st.candidates[i];
    result.boundary_candidates[i].self_intersections = std::ptrdiff_t(c.seam.number_of_self_intersections);
    result.boundary_candidates[i].max_seam_dihedral = c.seam.max_dihedral;
    const bool fine = is_fine(c.seam);
    if(fine || (!only_fine && (!st.have_best || is_better(c.seam, st.candidates[result.chosen_candidate].seam)))) {
      result.chosen_candidate = i;
      st.best_out = std::move(local);
      st.have_best = true;
    }
    return fine;
  }

  // fairs the seam of candidate `c` stitched into `local` and measures it into `c.seam`: faired
  // with the source's cotangent weights; if that output is not fine, again from the unfaired
  // points with the output's own weights, and the better of the two is kept (only the points
  // change: they are saved, not the mesh)
  template <typename OutputMesh>
  void fair_and_measure_seam(const Merge_state& run, Result& c, OutputMesh& local, Merge_timings& timings,
                             const Stitch_cancel& cancel) const
  {
    const Seam_fairing fairing = run.options.fairing;
    const auto vpm = get(CGAL::vertex_point, local);
    using Out_point = typename boost::property_traits<decltype(vpm)>::value_type;
    auto points = [&] {
      std::vector<Out_point> p;
      for(auto v : vertices(local)) p.push_back(get(vpm, v));
      return p;
    };
    auto set_points = [&](const std::vector<Out_point>& p) {
      std::size_t k = 0;
      for(auto v : vertices(local)) put(vpm, v, p[k++]);
    };
    auto fair_and_measure = [&](Seam_fairing_weights w) {
      cancel.check();
      Clock::time_point t = Clock::now();
      fair_candidate(c, run.feature_vertices, local, fairing, w);
      timings.fairing += ms_since(t);
      cancel.check();
      t = Clock::now();
      Seam_statistics st = measure_seam(local, c.stitch, m_source, m_target, m_target_roi);
      timings.seam += ms_since(t);
      return st;
    };
    if(fairing == Seam_fairing::NONE) {
      cancel.check();
      const Clock::time_point t = Clock::now();
      c.seam = measure_seam(local, c.stitch, m_source, m_target, m_target_roi);
      timings.seam += ms_since(t);
      return;
    }
    const std::vector<Out_point> unfaired = points();
    c.seam = fair_and_measure(Seam_fairing_weights::SOURCE);
    if(is_fine(c.seam)) return;
    const std::vector<Out_point> first = points();
    const Seam_fairing_result first_fairing = c.fairing;
    set_points(unfaired);
    Seam_statistics st = fair_and_measure(Seam_fairing_weights::OUTPUT);
    if(is_better(st, c.seam)) {
      c.seam = std::move(st);
    } else { // the first is kept: its points, fairing and positions
      set_points(first);
      c.fairing = first_fairing;
      take_region_positions(c, local);
    }
  }

  // the chosen candidate's boundary, deformation, stitching and figures into `result`
  static void take_chosen(Result& chosen, Result& result)
  {
    result.boundary = std::move(chosen.boundary);
    result.deformation = chosen.deformation;
    result.deformed_positions = std::move(chosen.deformed_positions);
    result.region_distortion = chosen.region_distortion;
    result.feature_distortion = chosen.feature_distortion;
    result.feature_scale = chosen.feature_scale;
    result.stitch = std::move(chosen.stitch);
    result.fairing = chosen.fairing;
    result.seam = std::move(chosen.seam);
  }

  using Target_kernel = typename Corr::Target_traits;
  using Target_tree = AABB_tree<AABB_traits<Target_kernel, AABB_face_graph_triangle_primitive<TargetMesh> > >;
  using source_halfedge = typename boost::graph_traits<SourceMesh>::halfedge_descriptor;

  /// For `Seam_continuity::TANGENT`: beyond each loop edge of the region, the point of the target
  /// where the region's face would go on, flat, across the seam: from the edge's target points,
  /// at the distance (times `s`) of the face's centroid from the edge in the source, along the
  /// target's tangent plane away from the region, then on the target (closest point of `Ω1`).
  template <typename PointMap>
  std::vector<std::pair<source_halfedge, typename Kernel::Point_3> >
  border_neighbors(const Optimal_boundary<SourceMesh, Kernel>& b, const PointMap& q, double s) const
  {
    using Vector = typename Target_kernel::Vector_3;
    using TPoint = typename Target_kernel::Point_3;
    const internal::Descriptor_set<source_face> region(b.enclosed_faces);
    const auto vpm = get(CGAL::vertex_point, m_source);
    std::vector<std::pair<source_halfedge, typename Kernel::Point_3> > out;
    for(source_halfedge h : b.halfedges) {
      if(!region.contains(face(h, m_source))) h = opposite(h, m_source); // the region on its left
      const auto& pa = get(vpm, source(h, m_source));
      const auto& pb = get(vpm, target(h, m_source));
      const auto& pc = get(vpm, target(next(h, m_source), m_source));
      const auto c = CGAL::centroid(pa, pb, pc);
      const auto e = pb - pa;
      const double l2 = CGAL::to_double(e.squared_length());
      const double lambda = l2 > 0. ? CGAL::to_double((c - pa) * e) / l2 : 0.5;
      const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(c, pa + lambda * e)));
      const TPoint qa = q.at(source(h, m_source)), qb = q.at(target(h, m_source));
      const TPoint m = qa + lambda * (qb - qa);
      const auto hit = m_target_tree.closest_point_and_primitive(m);
      const Vector n = Polygon_mesh_processing::compute_face_normal(hit.second, m_target);
      Vector t = CGAL::cross_product(qb - qa, n);
      const double tl = std::sqrt(CGAL::to_double(t.squared_length()));
      if(!(tl > 0.)) continue; // a degenerate seam edge: its slot stays the midpoint
      t = t / tl;
      const TPoint beyond = m_target_tree.closest_point(m + (s * d) * t);
      out.emplace_back(h, typename Kernel::Point_3(CGAL::to_double(beyond.x()), CGAL::to_double(beyond.y()),
                                                   CGAL::to_double(beyond.z())));
    }
    return out;
  }

  /// stitches candidate `c` into `out` (remeshed or embedded seam, the feature's vertices
  /// constrained) and, where the seam relaxation moved region vertices, takes their positions
  /// from `out` and measures the region's distortion again
  template <typename Correspondence_result, typename ChartPoints, typename OutputMesh>
  void stitch_candidate(Result& c, const Correspondence_result& corr, const ChartPoints& chart_point,
                        const std::unordered_set<source_vertex>& feature_vertices, OutputMesh& out,
                        Seam_triangulation seam, double snap_tolerance, bool relax_seam) const
  {
    std::vector<typename Corr::Target_point_2> loop_chart;
    for(source_vertex v : c.boundary.vertices) loop_chart.push_back(chart_point.at(v));
    c.stitch = stitch_into_target(
      m_source, c.boundary.enclosed_faces, boost::make_assoc_property_map(c.deformed_positions),
      c.boundary.vertices, loop_chart, m_target, m_target_roi, boost::make_assoc_property_map(corr.target_chart), out,
      parameters::seam_triangulation(seam, parameters::snap_tolerance(snap_tolerance, parameters::relax_seam(
        relax_seam, CGAL::parameters::vertex_is_constrained_map(CGAL::make_boolean_property_map(feature_vertices))))));
    if(c.stitch.region_relaxation.number_of_moved_vertices > 0) take_region_positions(c, out);
  }

  /// fairs candidate `c`'s seam in `out` (`fair_seam()`, the feature's vertices fixed) and takes
  /// the region's new positions
  template <typename OutputMesh>
  void fair_candidate(Result& c, const std::unordered_set<source_vertex>& feature_vertices, OutputMesh& out,
                      Seam_fairing fairing, Seam_fairing_weights weights) const
  {
    c.fairing = fair_seam(out, c.stitch, m_source, m_target, m_target_roi,
                          [&](source_vertex v) { return feature_vertices.count(v) != 0; }, fairing,
                          c.feature_scale, weights);
    take_region_positions(c, out); // also when nothing moved: `out` may have other points than the last taken
  }

  /// copies the output positions of the region's vertices into `c.deformed_positions` and
  /// measures the region's distortion again
  template <typename OutputMesh>
  void take_region_positions(Result& c, const OutputMesh& out) const
  {
    using out_vertex = typename boost::graph_traits<OutputMesh>::vertex_descriptor;
    const std::vector<out_vertex> out_vertices(vertices(out).begin(), vertices(out).end());
    const auto out_points = get(CGAL::vertex_point, out);
    std::size_t i = 0;
    for(source_vertex v : vertices(m_source)) {
      const std::ptrdiff_t o = c.stitch.source_to_output[i++];
      auto it = c.deformed_positions.find(v);
      if(o < 0 || it == c.deformed_positions.end()) continue;
      const auto& p = get(out_points, out_vertices[static_cast<std::size_t>(o)]);
      it->second = typename Result::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
    c.region_distortion = measure_distortion(m_source, c.boundary.enclosed_faces,
                                             boost::make_assoc_property_map(c.deformed_positions),
                                             c.feature_scale);
  }

  const SourceMesh& m_source;
  const TargetMesh& m_target;
  std::vector<source_face> m_roi, m_feature;
  std::vector<target_face> m_target_roi;
  std::chrono::steady_clock::time_point m_build_start;
  Corr m_correspondence;
  double m_chart_ms;
  Target_tree m_target_tree; // the faces of Ω1, for the points beyond the seam
};

/// \ingroup PkgPoissonMeshMergingRef
/// merges the feature `Ωf` of `source` into `target`: correspondence (`compute_correspondence()`),
/// optimal boundary (`compute_optimal_boundary()`, or `∂Ω0` with
/// `boundary = Boundary_choice::UNOPTIMIZED`), deformation of the region inside the boundary
/// (`deform_region()`), stitching (`stitch_into_target()`) and the fairing of the seam
/// (`fair_seam()`), writing one mesh to `out`: `Mesh_merger(source, roi_faces, feature_faces,
/// target, target_roi_faces).merge(out, np)`.
///
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph` (triangle meshes) with internal
///         vertex points
/// \tparam FaceRange1, FaceRange2, FaceRange3 ranges of face descriptors of the source (the first
///         two) and of the target
/// \tparam OutputMesh a model of `MutableFaceGraph` with an internal `vertex_point` property
/// \tparam NamedParameters a sequence of named parameters
///
/// \param source the source mesh
/// \param roi_faces `Ω0`, a topological disk of `source`
/// \param feature_faces `Ωf ⊂ Ω0`, not touching `∂Ω0`
/// \param target the target mesh
/// \param target_roi_faces `Ω1`, a topological disk of `target`
/// \param out the output mesh (replaced on success, untouched on failure)
/// \param np the named parameters of `Mesh_merger::merge()`
/// \returns the boundary, energies, deformation, stitching maps, distortion and timings
/// \throws Invalid_input from any stage; nothing is written to `out` then
/// \sa `Mesh_merger` to merge again with another alignment without recomputing the charts
template <typename SourceMesh, typename FaceRange1, typename FaceRange2, typename TargetMesh,
          typename FaceRange3, typename OutputMesh,
          typename NamedParameters = parameters::Default_named_parameters>
typename Mesh_merger<SourceMesh, TargetMesh>::Result
merge_meshes(const SourceMesh& source, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
             const TargetMesh& target, const FaceRange3& target_roi_faces, OutputMesh& out,
             const NamedParameters& np = parameters::default_values())
{
  Mesh_merger<SourceMesh, TargetMesh> merger(source, roi_faces, feature_faces, target,
                                             target_roi_faces);
  return merger.merge(out, np);
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_MERGE_MESHES_H
