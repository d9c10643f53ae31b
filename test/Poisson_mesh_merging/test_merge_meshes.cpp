// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// End-to-end tests of merge_meshes(): a bumpy sphere onto a larger sphere, and real CGAL meshes.
// The output must be valid, closed, oriented, with the target's Euler characteristic; the target
// outside the removed part unchanged; every vertex of the pasted region present; no face at the
// seam thinner than the inputs' regions; and the feature less distorted with the optimal boundary
// than with ∂Ω0.

#define BOOST_TEST_MODULE merge_meshes
#include <boost/test/unit_test.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Poisson_mesh_merging/merge_meshes.h>

#include "pmm_test_geometry.h"
#include "pmm_test_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace PMM = CGAL::Poisson_mesh_merging;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

using Merger = PMM::Mesh_merger<Mesh, Mesh>;

double diagonal(const Mesh& m)
{
  CGAL::Bbox_3 b;
  for(auto v : vertices(m)) b += m.point(v).bbox();
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

std::vector<Mesh::Face_index> disk(const Mesh& m, std::size_t center, double radius)
{
  std::vector<Mesh::Face_index> out;
  PMM::select_geodesic_disk(m, Mesh::Vertex_index(Mesh::size_type(center)), radius,
                            std::back_inserter(out));
  return out;
}

using pmm_test::euler;
using pmm_test::min_angle_deg;

/// the output faces that are in neither input (the seam's), as sorted vertex triples
template <typename FaceRange>
std::set<std::array<std::ptrdiff_t, 3> > input_faces(const Mesh& m, const FaceRange& fs,
                                                     const std::vector<std::ptrdiff_t>& to_output)
{
  std::set<std::array<std::ptrdiff_t, 3> > r;
  for(auto f : fs) {
    const auto t = pmm_test::face_triple(m, f, [&](Mesh::Vertex_index v) { return to_output[std::size_t(v)]; });
    if(t[0] >= 0) r.insert(t);
  }
  return r;
}

// what check_merge() returns: the feature's mean conformal distortion, and that of the
// automatic choice's ∂Ω0 candidate (NaN if not tried or its loop was another candidate's)
struct Merge_check
{
  double feature_mean_conformal;
  double unoptimized_candidate = std::numeric_limits<double>::quiet_NaN();
  double angle = 0.; // the alignment's angle (another sweep angle when none was fine at the first)
};

// the automatic choice's rule: kept is the least distorted candidate (the first on a tie) whose
// output neither intersects itself nor folds at the seam beyond max_seam_fold_degrees; each one
// less distorted was stitched and is not; if none is fine, the same loops are tried again with a
// softer feature (appended, each a copy of an earlier loop with a lower feature_stiffness) and
// the first fine one is kept; if none is fine either, the first ones' with the fewest
// intersections, then the smallest fold
/// the number of boundary candidates of the first pass: those before the first copy of an earlier
/// loop (a softer feature)
template <typename Candidates>
std::size_t first_pass_size(const Candidates& c)
{
  for(std::size_t i = 0; i < c.size(); ++i)
    for(std::size_t j = 0; j < i; ++j)
      if(c[i].energy == c[j].energy && c[i].loop_size == c[j].loop_size && c[i].unoptimized == c[j].unoptimized &&
         c[i].feature_proximity == c[j].feature_proximity) {
        BOOST_CHECK(c[i].feature_stiffness < c[j].feature_stiffness);
        return i;
      }
  return c.size();
}

template <typename Result>
void check_choice(const Result& r)
{
  const auto& c = r.boundary_candidates;
  const auto& kept = c[r.chosen_candidate];
  const double fold = Merger::max_seam_fold_degrees;
  BOOST_CHECK_EQUAL(kept.self_intersections, std::ptrdiff_t(r.seam.number_of_self_intersections));
  BOOST_CHECK_EQUAL(kept.max_seam_dihedral, r.seam.max_dihedral);
  BOOST_CHECK_EQUAL(kept.feature_mean_conformal, r.feature_distortion.mean_conformal);
  const std::size_t n = first_pass_size(c);
  // each loop is deformed once: two candidates of the first pass with the same loop length, the
  // same stiffness and the same feature distortion are one loop found twice (e.g. started at
  // another vertex)
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < i; ++j)
      BOOST_CHECK_MESSAGE(!(c[i].loop_size == c[j].loop_size && c[i].feature_stiffness == c[j].feature_stiffness &&
                            c[i].feature_mean_conformal == c[j].feature_mean_conformal),
                          "candidates " << j << " and " << i << " are the same deformed loop");
  auto fine = [&](std::size_t i) { return c[i].self_intersections == 0 && c[i].max_seam_dihedral <= fold; };
  const std::size_t first_pass_kept = r.chosen_candidate < n ? r.chosen_candidate : n;
  auto before = [&](std::size_t i) { // less distorted than the kept one, in the first pass
    const auto& k = c[first_pass_kept < n ? first_pass_kept : 0];
    return i < n && (c[i].feature_mean_conformal < k.feature_mean_conformal ||
                     (c[i].feature_mean_conformal == k.feature_mean_conformal && i < first_pass_kept));
  };
  if(r.chosen_candidate < n && fine(r.chosen_candidate)) { // the less distorted ones stitched, not fine; the others not stitched
    BOOST_CHECK_EQUAL(n, c.size());
    for(std::size_t i = 0; i < n; ++i) {
      if(before(i)) BOOST_CHECK(c[i].self_intersections >= 0 && !fine(i));
      else if(i != r.chosen_candidate) BOOST_CHECK(c[i].self_intersections < 0 && c[i].max_seam_dihedral < 0.);
    }
    return;
  }
  for(std::size_t i = 0; i < n; ++i) BOOST_CHECK(c[i].self_intersections >= 0 && !fine(i)); // the first pass failed
  if(r.chosen_candidate >= n) { // a softer one is fine, and the softer ones tried before it are not
    BOOST_CHECK(fine(r.chosen_candidate));
    for(std::size_t i = n; i < r.chosen_candidate; ++i) BOOST_CHECK(!fine(i));
    for(std::size_t i = r.chosen_candidate + 1; i < c.size(); ++i) BOOST_CHECK(c[i].self_intersections < 0);
  } else { // none fine: the first pass's fewest intersections, then the smallest fold
    for(std::size_t i = n; i < c.size(); ++i) BOOST_CHECK(c[i].self_intersections >= 0 && !fine(i));
    for(std::size_t i = 0; i < n; ++i)
      BOOST_CHECK(c[i].self_intersections > kept.self_intersections ||
                  (c[i].self_intersections == kept.self_intersections && c[i].max_seam_dihedral >= kept.max_seam_dihedral));
  }
}

/// the paper's merge: the positions only across the seam, every face weighted alike, no fairing
auto paper_parameters(PMM::Seam_continuity continuity = PMM::Seam_continuity::POSITION, double stiffness = 1.)
{
  return PMM::parameters::seam_continuity(continuity, PMM::parameters::feature_stiffness(stiffness,
           PMM::parameters::seam_fairing(PMM::Seam_fairing::NONE)));
}

// every check of the issue, for a merge with the named parameters `np` (and `choice`)
template <typename NamedParameters = PMM::parameters::Default_named_parameters>
Merge_check check_merge(const Mesh& source, const std::vector<Mesh::Face_index>& roi,
                        const std::vector<Mesh::Face_index>& feature, const Mesh& target,
                        const std::vector<Mesh::Face_index>& target_roi, PMM::Boundary_choice choice,
                        std::string* parameterizations = nullptr,
                        const NamedParameters& np = PMM::parameters::default_values())
{
  Mesh out;
  auto r = PMM::merge_meshes(source, roi, feature, target, target_roi, out,
                             PMM::parameters::boundary(choice, np));
  BOOST_TEST_MESSAGE((choice == PMM::Boundary_choice::OPTIMAL ? "optimal" : "unoptimized")
                     << ": loop " << r.boundary.vertices.size() << ", energy " << r.boundary.energy
                     << ", feature conformal mean " << r.feature_distortion.mean_conformal << " max "
                     << r.feature_distortion.max_conformal << ", region " << r.region_distortion.mean_conformal
                     << ", output " << num_vertices(out) << " vertices");
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(out));
  BOOST_CHECK(CGAL::is_closed(out) == CGAL::is_closed(target));
  BOOST_CHECK_EQUAL(euler(out), euler(target));
  if(CGAL::is_closed(out)) BOOST_CHECK(PMP::is_outward_oriented(out));
  // the target outside Ω1 is unchanged; inside, only the fairing moves target vertices
  std::set<Mesh::Vertex_index> omega1_vertices;
  for(auto f : target_roi)
    for(auto v : vertices_around_face(halfedge(f, target), target)) omega1_vertices.insert(v);
  std::size_t kept = 0, moved = 0;
  for(auto v : vertices(target)) {
    const std::ptrdiff_t o = r.stitch.target_to_output[std::size_t(v)];
    if(!omega1_vertices.count(v)) BOOST_REQUIRE(o >= 0);
    if(o >= 0) {
      const bool same = out.point(Mesh::Vertex_index(Mesh::size_type(o))) == target.point(v);
      if(!omega1_vertices.count(v)) BOOST_CHECK(same);
      moved += !same;
      ++kept;
    }
  }
  BOOST_CHECK(kept >= num_vertices(target) - omega1_vertices.size());
  BOOST_CHECK(moved <= r.fairing.number_of_faired_target_vertices);
  // every vertex of the pasted region, in particular the whole feature, is in the output
  std::set<Mesh::Vertex_index> loop(r.boundary.vertices.begin(), r.boundary.vertices.end());
  for(auto f : r.boundary.enclosed_faces)
    for(auto v : vertices_around_face(halfedge(f, source), source)) {
      const std::ptrdiff_t o = r.stitch.source_to_output[std::size_t(v)];
      BOOST_REQUIRE(o >= 0);
      if(!loop.count(v))
        BOOST_CHECK(out.point(Mesh::Vertex_index(Mesh::size_type(o))) == r.deformed_positions.at(v));
    }
  BOOST_CHECK(r.feature_distortion.number_of_faces > 0);
  // the whole feature is there: each of its faces is an output face (the seam relaxation never
  // changes them, and the remeshed seam does not split their loop edges where the loop runs along
  // the feature's border)
  {
    const auto out_faces = pmm_test::face_triples(out);
    std::size_t missing = 0, on_loop = 0;
    const std::set<Mesh::Vertex_index> loop_vertices(r.boundary.vertices.begin(), r.boundary.vertices.end());
    for(auto f : feature) {
      const auto t = pmm_test::face_triple(source, f, [&](Mesh::Vertex_index v) { return r.stitch.source_to_output[std::size_t(v)]; });
      missing += out_faces.count(t) == 0;
      int l = 0;
      for(auto v : vertices_around_face(halfedge(f, source), source)) l += int(loop_vertices.count(v));
      on_loop += l >= 2;
    }
    BOOST_CHECK_EQUAL(missing, 0u);
    if(on_loop > 0) BOOST_TEST_MESSAGE(on_loop << " feature faces with two vertices on the loop, all whole");
  }
  // the deformation's scale (loop_transform) is the Horn fit on the pinned loop itself, here on the
  // loop's points in the output (for ∂Ω0: the reported T's), unless the fairing moved the seam
  if(r.fairing.max_seam_displacement == 0.) {
    std::vector<K::Point_3> p, q;
    for(auto v : r.boundary.vertices) {
      p.push_back(source.point(v));
      q.push_back(out.point(Mesh::Vertex_index(Mesh::size_type(r.stitch.source_to_output[std::size_t(v)]))));
    }
    BOOST_CHECK_CLOSE_FRACTION(r.boundary.loop_transform.scale(), PMM::fit_similarity_transformation(p, q).scale(), 1e-9);
    if(choice == PMM::Boundary_choice::UNOPTIMIZED)
      BOOST_CHECK_CLOSE_FRACTION(r.boundary.loop_transform.scale(), r.boundary.transform.scale(), 1e-12);
  }
  // no face at the seam (in neither input) thinner than the thinnest face of Ω0 and Ω1
  {
    std::set<std::array<std::ptrdiff_t, 3> > old = input_faces(source, r.boundary.enclosed_faces, r.stitch.source_to_output);
    const auto old_target = input_faces(target, faces(target), r.stitch.target_to_output);
    old.insert(old_target.begin(), old_target.end());
    double inputs = 180, seam = 180;
    for(auto f : roi) inputs = (std::min)(inputs, min_angle_deg(source, f));
    for(auto f : target_roi) inputs = (std::min)(inputs, min_angle_deg(target, f));
    // the region side: faces with a region vertex off the seam, or a Steiner vertex of a split
    // region face (output order: target copy and seam, region vertices, region Steiner vertices)
    std::ptrdiff_t first_region = std::ptrdiff_t(num_vertices(out));
    for(auto f : r.boundary.enclosed_faces)
      for(auto v : vertices_around_face(halfedge(f, source), source))
        if(!loop.count(v)) first_region = (std::min)(first_region, r.stitch.source_to_output[std::size_t(v)]);
    std::size_t n_new = 0, n_new_region = 0, below_target_side = 0, below_region_side = 0;
    for(auto f : faces(out)) {
      std::array<std::ptrdiff_t, 3> t;
      int k = 0;
      for(auto v : vertices_around_face(halfedge(f, out), out)) t[k++] = std::ptrdiff_t(v);
      std::sort(t.begin(), t.end());
      if(old.count(t)) continue;
      ++n_new;
      n_new_region += t[2] >= first_region;
      const double a = min_angle_deg(out, f);
      seam = (std::min)(seam, a);
      if(a < inputs) ++(t[2] >= first_region ? below_region_side : below_target_side);
    }
    BOOST_TEST_MESSAGE("seam: " << n_new << " new faces (" << n_new_region << " on the region side, "
                       << r.stitch.number_of_split_source_edges << " split source edges), min angle "
                       << seam << " degrees (inputs' regions "
                       << inputs << "), below: " << below_target_side << " on the target side, "
                       << below_region_side << " on the region side");
    BOOST_CHECK(n_new > 0u);
    // the remeshed strip is Delaunay refined and flipped for 3D angles; a split region face keeps
    // the source's corner angles and can halve its apex angle (cow onto camel: one face of 3.2
    // degrees where the inputs have 4.4), so that side's count is bounded by its new faces only;
    // the fairing moves the strip off the target (cow onto camel: one face of 2.2 degrees)
    if(!r.fairing.faired) BOOST_CHECK_EQUAL(below_target_side, 0u);
    // the region side's new faces (and so its faces below the inputs' angle) are pieces of split
    // region faces or faces of region flips: none without either, the region's faces are zipped
    // whole otherwise; and a source border edge that received seam points makes pieces with a
    // Steiner vertex (the first row: one on each of its seam segments, two at least)
    if(r.stitch.number_of_split_source_edges == 0 && r.stitch.region_relaxation.number_of_flips == 0) {
      BOOST_CHECK_EQUAL(n_new_region, 0u);
      BOOST_CHECK_EQUAL(below_region_side, 0u);
    }
    BOOST_CHECK(n_new_region >= r.stitch.number_of_split_source_edges);
  }
  // the automatic choice: the paper's optimum (exponent 0) first, the user's ∂Ω0 last unless its
  // loop was tried already, every loop once; the boundary kept is the first candidate whose
  // feature is the least distorted
  if(choice == PMM::Boundary_choice::OPTIMAL) {
    const auto& c = r.boundary_candidates;
    BOOST_REQUIRE(!c.empty());
    BOOST_REQUIRE(r.chosen_candidate < c.size());
    BOOST_CHECK(!c.front().unoptimized && c.front().feature_proximity == 0.);
    for(std::size_t i = 0; i + 1 < first_pass_size(c); ++i) BOOST_CHECK(!c[i].unoptimized);
    const auto& kept = c[r.chosen_candidate];
    BOOST_CHECK(kept.energy == r.boundary.energy);
    BOOST_CHECK(kept.loop_size == r.boundary.vertices.size());
    // an optimal loop has no ear: no band face with two consecutive loop edges
    const std::set<Mesh::Face_index> in_feature(feature.begin(), feature.end());
    const auto& hs = r.boundary.halfedges;
    for(std::size_t i = 0; !kept.unoptimized && i < hs.size(); ++i) {
      const auto f = face(hs[i], source);
      BOOST_CHECK(in_feature.count(f) || f != face(hs[(i + 1) % hs.size()], source));
    }
    BOOST_CHECK(kept.feature_mean_conformal == r.feature_distortion.mean_conformal);
    check_choice(r);
    BOOST_TEST_MESSAGE("kept candidate " << r.chosen_candidate << " of " << c.size() << ": "
                       << (kept.unoptimized ? "the unoptimized boundary" : "feature proximity ")
                       << (kept.unoptimized ? 0. : kept.feature_proximity));
    for(const auto& k : c)
      BOOST_TEST_MESSAGE("  candidate: proximity " << k.feature_proximity << (k.unoptimized ? " (unoptimized)" : "")
                         << ", stiffness " << k.feature_stiffness << ", feature " << k.feature_mean_conformal
                         << ", self-intersections " << k.self_intersections << ", max fold " << k.max_seam_dihedral);
  } else {
    BOOST_CHECK(first_pass_size(r.boundary_candidates) == 1u);
    for(const auto& c : r.boundary_candidates) BOOST_CHECK(c.unoptimized);
  }
  if(parameterizations) *parameterizations = r.source_parameterization + " | " + r.target_parameterization;
  Merge_check result{r.feature_distortion.mean_conformal};
  result.angle = r.alignment.angle_degrees;
  for(const auto& c : r.boundary_candidates)
    if(c.unoptimized && choice == PMM::Boundary_choice::OPTIMAL) result.unoptimized_candidate = c.feature_mean_conformal;
  return result;
}

// the paper's claim, with the paper's merge: the optimal boundary lowers the feature's
// distortion, and the automatic choice's ∂Ω0 candidate is exactly the unoptimized merge; then
// the default merge passes every check and distorts the feature at most `default_margin` (5%)
// more than the paper's
void check_optimal_beats_unoptimized(const Mesh& source, const std::vector<Mesh::Face_index>& roi,
                                     const std::vector<Mesh::Face_index>& feature, const Mesh& target,
                                     const std::vector<Mesh::Face_index>& target_roi,
                                     std::string* parameterizations = nullptr, double default_margin = 1.05)
{
  const Merge_check opt = check_merge(source, roi, feature, target, target_roi, PMM::Boundary_choice::OPTIMAL,
                                      parameterizations, paper_parameters());
  const Merge_check uno = check_merge(source, roi, feature, target, target_roi, PMM::Boundary_choice::UNOPTIMIZED,
                                      nullptr, paper_parameters());
  BOOST_CHECK(opt.feature_mean_conformal < uno.feature_mean_conformal);
  if(!std::isnan(opt.unoptimized_candidate) && opt.angle == uno.angle) // the same alignment
    BOOST_CHECK_EQUAL(opt.unoptimized_candidate, uno.feature_mean_conformal);
  const Merge_check by_default = check_merge(source, roi, feature, target, target_roi, PMM::Boundary_choice::OPTIMAL);
  BOOST_TEST_MESSAGE("feature by default " << by_default.feature_mean_conformal << ", the paper's merge "
                     << opt.feature_mean_conformal);
  BOOST_CHECK(by_default.feature_mean_conformal <= default_margin * opt.feature_mean_conformal);
}

Mesh bumpy_sphere()
{
  Mesh m = pmm_test::make_uv_sphere<Mesh>(1., 40, 60);
  for(auto v : vertices(m)) {
    const K::Point_3 p = m.point(v);
    const double z = p.z(), bump = z > 0.93 ? 0.6 * std::pow((z - 0.93) / 0.07, 2) : 0.;
    m.point(v) = K::Point_3(p.x() * (1 + bump), p.y() * (1 + bump), p.z() * (1 + bump));
  }
  return m;
}

} // namespace

BOOST_AUTO_TEST_CASE(bumpy_sphere_onto_larger_sphere)
{
  const Mesh source = bumpy_sphere();
  const Mesh target = pmm_test::make_uv_sphere<Mesh>(2., 50, 70);
  const auto roi = disk(source, 0, 0.9), feature = disk(source, 0, 0.45);
  const auto target_roi = disk(target, 1 + 25 * 70, 2.2); // a vertex on the equator
  // the bump, scaled to fill Ω1 (2.5 times), must bend to the larger sphere: the default's stiff
  // feature and tangent seam distort it 1.157 against the paper's merge 1.054
  check_optimal_beats_unoptimized(source, roi, feature, target, target_roi, nullptr, 1.10);
}

// Bad parameters: a specific error, and the output mesh untouched.
BOOST_AUTO_TEST_CASE(bad_parameters_leave_the_output_untouched)
{
  const Mesh source = bumpy_sphere();
  const Mesh target = pmm_test::make_uv_sphere<Mesh>(2., 50, 70);
  const auto roi = disk(source, 0, 0.9), feature = disk(source, 0, 0.45);
  const auto target_roi = disk(target, 1 + 25 * 70, 2.2);
  Merger merger(source, roi, feature, target, target_roi);
  Mesh out = pmm_test::make_uv_sphere<Mesh>(1., 4, 5);
  const std::size_t nv = num_vertices(out), nf = num_faces(out);
  auto invalid = [](const PMM::Invalid_input& e) { return e.code() == PMM::Error_code::INVALID_PARAMETER; };
  for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    BOOST_CHECK_EXCEPTION(merger.merge(out, PMM::parameters::feature_proximity(bad)), PMM::Invalid_input, invalid);
  BOOST_CHECK_EXCEPTION(merger.merge(out, CGAL::parameters::number_of_iterations(-1)), PMM::Invalid_input, invalid);
  for(double bad : {0., -2., 1e7, std::numeric_limits<double>::quiet_NaN()})
    BOOST_CHECK_EXCEPTION(merger.merge(out, PMM::parameters::feature_stiffness(bad)), PMM::Invalid_input, invalid);
  BOOST_CHECK_EQUAL(num_vertices(out), nv);
  BOOST_CHECK_EQUAL(num_faces(out), nf);
  // a fixed exponent: one candidate, that exponent
  const auto r = merger.merge(out, PMM::parameters::feature_proximity(2.));
  BOOST_REQUIRE_EQUAL(r.boundary_candidates.size(), 1u);
  BOOST_CHECK(!r.boundary_candidates.front().unoptimized && r.boundary_candidates.front().feature_proximity == 2.);
  BOOST_CHECK(CGAL::is_closed(out));
}

// Real pairs of CGAL meshes (radii as fractions of the bounding-box diagonals).
/// two CGAL meshes and geodesic disks around given vertices, radii as fractions of the meshes'
/// bounding-box diagonals: the feature (rf) and Ω0 (r0) on the source, Ω1 (r1) on the target
struct Real_pair
{
  Mesh source, target;
  std::vector<Mesh::Face_index> roi, feature, target_roi;
  Real_pair(const char* source_name, std::size_t sc, double rf, double r0, const char* target_name, std::size_t tc,
            double r1)
    : source(pmm_test::read_cgal_mesh<Mesh>(source_name)), target(pmm_test::read_cgal_mesh<Mesh>(target_name))
  {
    const double ds = diagonal(source), dt = diagonal(target);
    roi = disk(source, sc, r0 * ds);
    feature = disk(source, sc, rf * ds);
    target_roi = disk(target, tc, r1 * dt);
  }
};

void real_pair(const char* source_name, std::size_t sc, double rf, double r0, const char* target_name,
               std::size_t tc, double r1)
{
  BOOST_TEST_MESSAGE(source_name << " onto " << target_name);
  const Real_pair p(source_name, sc, rf, r0, target_name, tc, r1);
  check_optimal_beats_unoptimized(p.source, p.roi, p.feature, p.target, p.target_roi);
}

BOOST_AUTO_TEST_CASE(devil_horn_onto_sphere966) { real_pair("mannequin-devil.off", 11829, 0.1, 0.2, "sphere966.off", 848, 0.45); }
BOOST_AUTO_TEST_CASE(devil_other_horn_onto_sphere966) { real_pair("mannequin-devil.off", 12457, 0.1, 0.18, "sphere966.off", 848, 0.45); }
BOOST_AUTO_TEST_CASE(lion_nose_onto_bear) { real_pair("lion-head.off", 6353, 0.08, 0.16, "bear.off", 59, 0.25); }

// The demo's case with the user's boundary ∂Ω0 forced and no fairing: with the feature 100 times
// stiffer, the band of the devil's head (which intersects itself next to it) folds into itself;
// the same loop with a softer feature is tried and kept, free of new self-intersections
BOOST_AUTO_TEST_CASE(a_softer_feature_when_the_stiff_one_folds)
{
  const Real_pair p("mannequin-devil.off", 11829, 0.1, 0.2, "sphere966.off", 848, 0.45); // the demo's
  Mesh out;
  const auto r = PMM::merge_meshes(p.source, p.roi, p.feature, p.target, p.target_roi, out,
                                   PMM::parameters::boundary(PMM::Boundary_choice::UNOPTIMIZED,
                                     PMM::parameters::seam_fairing(PMM::Seam_fairing::NONE)));
  const auto& c = r.boundary_candidates;
  BOOST_TEST_MESSAGE(c.size() << " candidates; the first (stiffness " << c.front().feature_stiffness << "): "
                     << c.front().self_intersections << " intersecting pairs; kept " << r.chosen_candidate
                     << " (stiffness " << c[r.chosen_candidate].feature_stiffness << ", feature "
                     << r.feature_distortion.mean_conformal << ")");
  BOOST_REQUIRE(c.size() >= 2u);
  BOOST_CHECK(c.front().self_intersections > 0);
  BOOST_CHECK(r.chosen_candidate > 0u);
  BOOST_CHECK(c[r.chosen_candidate].feature_stiffness < c.front().feature_stiffness);
  BOOST_CHECK_EQUAL(r.seam.number_of_self_intersections, 0u);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(out) && CGAL::is_closed(out));
  check_choice(r);
}

// The seam relaxation where the deformation makes caps at the seam (the wrinkled mane of the lion
// pasted on the smooth bunny: the chart shortens the wrinkles, so loop points land closer together
// than their source edges). With it, against the same merge without it: the same boundary and
// feature (same output positions of the feature's vertices), something repaired, and the
// region's triangles at the seam no thinner, with fewer of them below the inputs' smallest angle.
BOOST_AUTO_TEST_CASE(seam_relaxation_on_a_wrinkled_band)
{
  const Real_pair p("lion-head.off", 6353, 0.1, 0.2, "bunny00.off", 6350, 0.3);
  const Mesh &source = p.source, &target = p.target;
  const auto &roi = p.roi, &feature = p.feature, &target_roi = p.target_roi;
  double inputs = 180;
  for(auto f : roi) inputs = (std::min)(inputs, min_angle_deg(source, f));
  for(auto f : target_roi) inputs = (std::min)(inputs, min_angle_deg(target, f));
  Merger merger(source, roi, feature, target, target_roi);
  struct Seam_side { double min_angle = 180; std::size_t below_inputs = 0; };
  auto region_side_at_seam = [&](const Mesh& out, const auto& r) {
    std::set<std::size_t> seam(r.stitch.seam.begin(), r.stitch.seam.end());
    std::set<Mesh::Vertex_index> loop(r.boundary.vertices.begin(), r.boundary.vertices.end());
    std::ptrdiff_t first_region = std::ptrdiff_t(num_vertices(out));
    for(auto v : vertices(source))
      if(r.stitch.source_to_output[std::size_t(v)] >= 0 && !loop.count(v))
        first_region = (std::min)(first_region, r.stitch.source_to_output[std::size_t(v)]);
    Seam_side s;
    for(auto f : faces(out)) {
      bool on_seam = false, region = false;
      for(auto v : vertices_around_face(halfedge(f, out), out)) {
        on_seam = on_seam || seam.count(std::size_t(v));
        region = region || std::ptrdiff_t(v) >= first_region;
      }
      if(!on_seam || !region) continue;
      const double a = min_angle_deg(out, f);
      s.min_angle = (std::min)(s.min_angle, a);
      if(a < inputs) ++s.below_inputs;
    }
    return s;
  };
  Mesh relaxed, plain;
  // without the fairing, which would move the region's side of the seam in both; at a given
  // angle (no rotation search, no retry at other angles: the case is the seam's)
  // and the loop the automatic choice keeps there (exponent 0.5), alone: the choice would stitch
  // and measure up to seven
  PMM::Chart_alignment angle0;
  angle0.automatic_angle = false;
  const auto r1 = merger.merge(relaxed, PMM::parameters::parameterization_alignment(angle0,
                                          PMM::parameters::feature_proximity(0.5, paper_parameters())));
  const auto r0 = merger.merge(plain, PMM::parameters::relax_seam(false, PMM::parameters::parameterization_alignment(
                                        angle0, PMM::parameters::feature_proximity(0.5, paper_parameters()))));
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(relaxed) && CGAL::is_closed(relaxed));
  BOOST_CHECK_EQUAL(euler(relaxed), euler(target));
  BOOST_CHECK(r0.stitch.region_relaxation.number_of_moved_vertices == 0u && r0.stitch.region_relaxation.number_of_flips == 0u);
  BOOST_CHECK(r1.stitch.region_relaxation.number_of_moved_vertices > 0u);
  BOOST_REQUIRE((r1.boundary.vertices == r0.boundary.vertices));
  BOOST_CHECK_EQUAL(r1.feature_distortion.mean_conformal, r0.feature_distortion.mean_conformal);
  std::set<Mesh::Vertex_index> feature_vertices;
  for(auto f : feature)
    for(auto v : vertices_around_face(halfedge(f, source), source)) feature_vertices.insert(v);
  for(auto v : feature_vertices) {
    const std::size_t o1 = std::size_t(r1.stitch.source_to_output[std::size_t(v)]);
    const std::size_t o0 = std::size_t(r0.stitch.source_to_output[std::size_t(v)]);
    BOOST_CHECK(relaxed.point(Mesh::Vertex_index(Mesh::size_type(o1))) == plain.point(Mesh::Vertex_index(Mesh::size_type(o0))));
  }
  const Seam_side with = region_side_at_seam(relaxed, r1), without = region_side_at_seam(plain, r0);
  BOOST_TEST_MESSAGE("region side at the seam: smallest angle " << without.min_angle << " -> " << with.min_angle
                     << " degrees, below the inputs' " << inputs << ": " << without.below_inputs << " -> "
                     << with.below_inputs << " (" << r1.stitch.region_relaxation.number_of_moved_vertices << " vertices moved, "
                     << r1.stitch.region_relaxation.number_of_flips << " flips); region mean sigma1/sigma2 "
                     << r0.region_distortion.mean_conformal << " -> " << r1.region_distortion.mean_conformal);
  BOOST_CHECK(with.min_angle >= without.min_angle);
  BOOST_CHECK(with.below_inputs < without.below_inputs);
}

// Steep, strongly curved regions (cow onto camel, radii in mesh units): LSCM folds the source
// chart (80 flipped faces with the default pins), the fallback parameterization is taken, and the
// merge is valid and still lowers the feature's distortion.
BOOST_AUTO_TEST_CASE(steep_regions_use_a_parameterization_fallback)
{
  const Mesh source = pmm_test::read_cgal_mesh<Mesh>("cow.off");
  const Mesh target = pmm_test::read_cgal_mesh<Mesh>("camel.off");
  const auto roi = disk(source, 2002, 0.15), feature = disk(source, 2002, 0.06);
  const auto target_roi = disk(target, 8386, 0.21);
  std::string used;
  check_optimal_beats_unoptimized(source, roi, feature, target, target_roi, &used);
  BOOST_TEST_MESSAGE("parameterizations: " << used);
  BOOST_CHECK(used.compare(0, 7, "LSCM | ") != 0); // the source chart is not plain LSCM
}

// ---------------------------------------------------------------------------------------------
// The seam's figures (measure_seam) and the choice that avoids self-intersections

namespace {

/// the median dihedral angle (degrees) of the interior edges of a face set, computed here
double median_dihedral(const Mesh& m, const std::vector<Mesh::Face_index>& fs)
{
  const std::set<Mesh::Face_index> in(fs.begin(), fs.end());
  std::vector<double> a;
  for(auto e : edges(m)) {
    const auto h = halfedge(e, m);
    if(is_border_edge(h, m) || !in.count(face(h, m)) || !in.count(face(opposite(h, m), m))) continue;
    const K::Vector_3 n = PMP::compute_face_normal(face(h, m), m), o = PMP::compute_face_normal(face(opposite(h, m), m), m);
    a.push_back(std::acos((std::max)(-1., (std::min)(1., CGAL::to_double(n * o)))) * 180. / CGAL_PI);
  }
  std::sort(a.begin(), a.end());
  return a.empty() ? 0. : a[(a.size() + 1) / 2 - 1];
}

struct Cap_pair
{
  Mesh source = pmm_test::make_uv_sphere<Mesh>(1., 40, 60);
  Mesh target;
  std::vector<Mesh::Face_index> roi, feature, target_roi;
  explicit Cap_pair(double target_radius) : target(pmm_test::make_uv_sphere<Mesh>(target_radius, 36, 54))
  {
    roi = disk(source, 0, 0.7);
    feature = disk(source, 0, 0.35);
    target_roi = disk(target, 0, 1.1 * target_radius);
  }
};

} // namespace

BOOST_AUTO_TEST_CASE(seam_of_a_cap_on_a_sphere_of_the_same_radius)
{
  // the cap fits the target exactly: the seam is as smooth as the spheres themselves
  const Cap_pair c(1.);
  Mesh out;
  const auto r = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out);
  const PMM::Seam_statistics& s = r.seam;
  BOOST_TEST_MESSAGE("cap on the same sphere: seam median " << s.median_dihedral << ", p90 " << s.p90_dihedral
                     << ", max " << s.max_dihedral << ", pasted " << s.pasted_region_median_dihedral << ", target "
                     << s.target_region_median_dihedral << ", smallest angle " << s.smallest_angle);
  BOOST_CHECK_EQUAL(s.number_of_seam_edges, r.stitch.seam.size());
  BOOST_CHECK_CLOSE_FRACTION(s.target_region_median_dihedral, median_dihedral(c.target, c.target_roi), 1e-9);
  const double ref = (std::max)(s.pasted_region_median_dihedral, s.target_region_median_dihedral);
  BOOST_CHECK(ref > 1. && ref < 10.); // a 36 x 54 sphere: about 5 to 7 degrees between neighbours
  BOOST_CHECK(s.median_dihedral <= 2. * ref + 2.);
  BOOST_CHECK(s.median_dihedral <= s.p90_dihedral && s.p90_dihedral <= s.max_dihedral);
  BOOST_CHECK(s.max_dihedral < 30.);
  BOOST_CHECK(s.smallest_angle > 0. && s.smallest_angle <= 60.);
  BOOST_CHECK_EQUAL(s.number_of_self_intersections, 0u);
}

BOOST_AUTO_TEST_CASE(self_intersections_are_counted_exactly)
{
  // the merge of the cap, then a vertex of the feature pushed through the target to the other
  // side of the sphere: the pairs that measure_seam() reports must be exactly the intersecting
  // pairs (brute force, exact predicates) of a new face with any face sharing no vertex with it
  const Cap_pair c(1.);
  Mesh out;
  const auto r = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out);
  BOOST_REQUIRE_EQUAL(r.seam.number_of_self_intersections, 0u);
  const Mesh::Vertex_index pole(Mesh::size_type(r.stitch.source_to_output[0])); // the cap's top
  out.point(pole) = K::Point_3(0.05, -0.02, -1.3);
  const PMM::Seam_statistics s = PMM::measure_seam(out, r.stitch, c.source, c.target, c.target_roi);
  BOOST_TEST_MESSAGE(s.number_of_self_intersections << " intersecting pairs after the move");
  BOOST_CHECK(s.number_of_self_intersections > 0u);
  // brute force
  auto tri = [&](Mesh::Face_index f) {
    std::vector<K::Point_3> p;
    for(auto v : vertices_around_face(halfedge(f, out), out)) p.push_back(out.point(v));
    return K::Triangle_3(p[0], p[1], p[2]);
  };
  auto share = [&](Mesh::Face_index f, Mesh::Face_index g) {
    for(auto v : vertices_around_face(halfedge(f, out), out))
      for(auto w : vertices_around_face(halfedge(g, out), out))
        if(v == w) return true;
    return false;
  };
  // the new faces: not a target face (through target_to_output)
  std::set<std::array<std::ptrdiff_t, 3> > target_faces;
  for(auto f : faces(c.target)) {
    const auto t = pmm_test::face_triple(c.target, f, [&](Mesh::Vertex_index v) { return r.stitch.target_to_output[std::size_t(v)]; });
    if(t[0] >= 0) target_faces.insert(t);
  }
  const auto id = [](Mesh::Vertex_index v) { return std::ptrdiff_t(v); };
  std::set<std::pair<std::size_t, std::size_t> > brute;
  for(auto f : faces(out)) {
    if(target_faces.count(pmm_test::face_triple(out, f, id))) continue;
    for(auto g : faces(out))
      if(g != f && !share(f, g) && CGAL::do_intersect(tri(f), tri(g)))
        brute.emplace((std::min)(std::size_t(f), std::size_t(g)), (std::max)(std::size_t(f), std::size_t(g)));
  }
  std::size_t reported_apart = 0;
  for(const auto& p : s.self_intersecting_faces) {
    const Mesh::Face_index f(Mesh::size_type(p.first)), g(Mesh::size_type(p.second));
    if(share(f, g)) continue;
    ++reported_apart;
    BOOST_CHECK(brute.count({(std::min)(p.first, p.second), (std::max)(p.first, p.second)}));
  }
  if(s.number_of_self_intersections <= s.self_intersecting_faces.size()) // the whole list is there
    BOOST_CHECK_EQUAL(reported_apart, brute.size());
  BOOST_CHECK(!brute.empty());
}

BOOST_AUTO_TEST_CASE(tangent_continuity_lowers_the_crease)
{
  // a cap of a unit sphere onto a sphere of radius 2, without fairing: with the positions only,
  // the pasted cap keeps its curvature and meets the flatter target at a crease; seeing the
  // target's surface across the seam (Seam_continuity::TANGENT) lowers it
  const Cap_pair c(2.);
  Mesh out_position, out_tangent;
  const auto p = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_position, paper_parameters());
  const auto t = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_tangent,
                                   paper_parameters(PMM::Seam_continuity::TANGENT));
  BOOST_TEST_MESSAGE("cap onto a sphere twice its radius: seam median " << p.seam.median_dihedral << " (max "
                     << p.seam.max_dihedral << ") with the positions, " << t.seam.median_dihedral << " (max "
                     << t.seam.max_dihedral << ") with the tangent plane; feature " << p.feature_distortion.mean_conformal
                     << " and " << t.feature_distortion.mean_conformal);
  BOOST_CHECK(!p.fairing.faired && !t.fairing.faired);
  BOOST_CHECK(t.seam.median_dihedral < 0.7 * p.seam.median_dihedral);
  BOOST_CHECK(t.seam.max_dihedral < p.seam.max_dihedral);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(out_tangent) && CGAL::is_closed(out_tangent));
}

BOOST_AUTO_TEST_CASE(a_stiff_feature_keeps_its_shape)
{
  // the cap onto a sphere of twice its radius with the tangent plane kept: the region must bend;
  // with the feature's faces weighted 100 times the band takes the bending, not the feature
  const Cap_pair c(2.);
  Mesh out_soft, out_stiff;
  const auto soft = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_soft,
                                      paper_parameters(PMM::Seam_continuity::TANGENT, 1.));
  const auto stiff = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_stiff,
                                       paper_parameters(PMM::Seam_continuity::TANGENT, 100.));
  BOOST_TEST_MESSAGE("cap, tangent: feature mean sigma1/sigma2 " << soft.feature_distortion.mean_conformal
                     << " with stiffness 1, " << stiff.feature_distortion.mean_conformal << " with 100; seam median "
                     << soft.seam.median_dihedral << " and " << stiff.seam.median_dihedral);
  BOOST_CHECK(soft.feature_distortion.mean_conformal > 1.002); // the case bends the feature
  BOOST_CHECK(stiff.feature_distortion.mean_conformal - 1. < 0.5 * (soft.feature_distortion.mean_conformal - 1.));
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(out_stiff) && CGAL::is_closed(out_stiff));
}

BOOST_AUTO_TEST_CASE(fairing_blends_the_seam)
{
  // the cap onto a sphere of twice its radius, as merge_meshes() does by default (tangent plane,
  // stiff feature) with the three fairings: the feature and the target do not move, the seam
  // moves only across it, and the crease is gone: no seam angle beyond twice the regions' own
  const Cap_pair c(2.);
  Mesh out_none, out_region, out_across;
  const auto none = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_none,
                                      PMM::parameters::seam_fairing(PMM::Seam_fairing::NONE));
  const auto region = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_region,
                                        PMM::parameters::seam_fairing(PMM::Seam_fairing::REGION_SIDE));
  const auto across = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_across);
  BOOST_TEST_MESSAGE("cap onto a sphere twice its radius: seam median / max " << none.seam.median_dihedral << " / "
                     << none.seam.max_dihedral << " unfaired, " << region.seam.median_dihedral << " / "
                     << region.seam.max_dihedral << " faired on the region's side, " << across.seam.median_dihedral
                     << " / " << across.seam.max_dihedral << " across (" << across.fairing.number_of_faired_vertices
                     << " vertices, the seam moved by up to " << across.fairing.max_seam_displacement << " edges)");
  BOOST_REQUIRE(region.fairing.faired && across.fairing.faired && !none.fairing.faired);
  BOOST_REQUIRE_EQUAL(none.chosen_candidate, across.chosen_candidate);
  BOOST_REQUIRE_EQUAL(none.chosen_candidate, region.chosen_candidate);
  auto point = [](const Mesh& m, std::ptrdiff_t o) { return m.point(Mesh::Vertex_index(Mesh::size_type(o))); };
  // the same output vertices, the feature's where they were, the target's too but for those of
  // Ω1 next to the seam across it
  BOOST_REQUIRE_EQUAL(num_vertices(out_none), num_vertices(out_across));
  std::set<Mesh::Vertex_index> omega1;
  for(auto f : c.target_roi)
    for(auto v : vertices_around_face(halfedge(f, c.target), c.target)) omega1.insert(v);
  std::size_t target_moved = 0;
  for(auto v : vertices(c.target)) {
    const std::ptrdiff_t o = across.stitch.target_to_output[std::size_t(v)];
    if(o < 0) continue;
    BOOST_CHECK(point(out_region, o) == point(out_none, o));
    if(!omega1.count(v)) BOOST_CHECK(point(out_across, o) == point(out_none, o));
    target_moved += point(out_across, o) != point(out_none, o);
  }
  BOOST_CHECK(target_moved > 0u);
  BOOST_CHECK_EQUAL(target_moved, across.fairing.number_of_faired_target_vertices);
  BOOST_CHECK_EQUAL(region.fairing.number_of_faired_target_vertices, 0u);
  std::set<Mesh::Vertex_index> feature_vertices;
  for(auto f : c.feature)
    for(auto v : vertices_around_face(halfedge(f, c.source), c.source)) feature_vertices.insert(v);
  std::size_t moved = 0;
  for(auto v : vertices(c.source)) {
    const std::ptrdiff_t o = across.stitch.source_to_output[std::size_t(v)];
    if(o < 0) continue;
    if(feature_vertices.count(v)) BOOST_CHECK(point(out_across, o) == point(out_none, o));
    else moved += point(out_across, o) != point(out_none, o);
  }
  BOOST_CHECK(moved > 0u);
  // the seam: fixed on the region's side, moved by the reported displacement across
  double length = 0., largest = 0.;
  const auto& seam = across.stitch.seam;
  for(std::size_t i = 0; i < seam.size(); ++i) {
    BOOST_CHECK(point(out_region, std::ptrdiff_t(seam[i])) == point(out_none, std::ptrdiff_t(seam[i])));
    length += std::sqrt(CGAL::squared_distance(point(out_none, std::ptrdiff_t(seam[i])),
                                               point(out_none, std::ptrdiff_t(seam[(i + 1) % seam.size()]))));
    largest = (std::max)(largest, std::sqrt(CGAL::squared_distance(point(out_none, std::ptrdiff_t(seam[i])),
                                                                    point(out_across, std::ptrdiff_t(seam[i])))));
  }
  BOOST_CHECK_EQUAL(region.fairing.max_seam_displacement, 0.);
  BOOST_CHECK_CLOSE_FRACTION(across.fairing.max_seam_displacement, largest / (length / double(seam.size())), 1e-9);
  // smoother than unfaired, and no crease beyond the spheres' own
  const double ref = (std::max)(across.seam.pasted_region_median_dihedral, across.seam.target_region_median_dihedral);
  BOOST_CHECK(across.seam.median_dihedral < none.seam.median_dihedral);
  BOOST_CHECK(region.seam.median_dihedral < none.seam.median_dihedral);
  BOOST_CHECK(across.seam.median_dihedral <= 2. * ref + 2.);
  BOOST_CHECK(across.seam.max_dihedral < 30.);
  BOOST_CHECK_EQUAL(across.seam.number_of_self_intersections, 0u);
  // the feature's distortion is the deformation's (the fairing does not touch it)
  BOOST_CHECK_EQUAL(across.feature_distortion.mean_conformal, none.feature_distortion.mean_conformal);
  for(const Mesh* m : {&out_region, &out_across}) BOOST_CHECK(CGAL::is_valid_polygon_mesh(*m) && CGAL::is_closed(*m));
}

// The fairing's own solver (internal/bilaplacian_fairing.h: the symmetric system) against CGAL's
// Polygon_mesh_processing::fair() (its unsymmetric rows, LU): the same points to 1e-8 of the
// mesh's size, with CGAL's default cotangent weights and with uniform ones, on a disk of free
// vertices of a wavy sphere and of CGAL's elephant; a repeated free vertex is refused, as fair()
// refuses it.
BOOST_AUTO_TEST_CASE(bilaplacian_fairing_equals_cgal_fair)
{
  std::vector<std::pair<std::string, Mesh> > meshes;
  meshes.emplace_back("wavy sphere", pmm_test::make_open_wavy_sphere<Mesh>(1., 30, 40, 0.15));
  meshes.emplace_back("elephant.off", pmm_test::read_cgal_mesh<Mesh>("elephant.off"));
  for(const auto& named : meshes) {
    const Mesh& m = named.second;
    CGAL::Bbox_3 box;
    for(auto v : vertices(m)) box += m.point(v).bbox();
    const double size = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                  CGAL::square(box.zmax() - box.zmin()));
    // the free vertices: those within 0.25 of the size of the first vertex, moved off the surface
    // by a bump first so that the fairing has something to do
    const K::Point_3 centre = m.point(*vertices(m).begin());
    std::vector<Mesh::Vertex_index> free;
    Mesh bumped = m;
    for(auto v : vertices(m))
      if(!is_border(v, m) && std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(v), centre))) < 0.25 * size) {
        free.push_back(v);
        bumped.point(v) = m.point(v) + K::Vector_3(0., 0., 0.05 * size * std::sin(double(free.size())));
      }
    BOOST_REQUIRE(free.size() > 50u);
    auto compare = [&](const char* name, auto weights_of) {
      Mesh ours = bumped, cgal = bumped;
      BOOST_REQUIRE(PMM::internal::fair_bilaplacian(ours, free, weights_of(ours)));
      BOOST_REQUIRE(CGAL::Polygon_mesh_processing::fair(
        cgal, free, CGAL::parameters::weight_calculator(weights_of(cgal)).fairing_continuity(1)));
      double worst = 0., moved = 0.;
      for(auto v : free) {
        worst = (std::max)(worst, std::sqrt(CGAL::to_double(CGAL::squared_distance(ours.point(v), cgal.point(v)))));
        moved = (std::max)(moved, std::sqrt(CGAL::to_double(CGAL::squared_distance(ours.point(v), bumped.point(v)))));
      }
      BOOST_TEST_MESSAGE(named.first << ", " << free.size() << " free vertices, " << name << " weights: moved up to "
                         << moved / size << ", differs from fair() by " << worst / size << " of the size");
      BOOST_TEST(moved > 1e-3 * size);
      BOOST_TEST(worst <= 1e-8 * size);
    };
    compare("cotangent", [](const Mesh& mm) {
      return CGAL::Weights::Secure_cotangent_weight_with_voronoi_area<Mesh, decltype(get(CGAL::vertex_point, mm))>(
        mm, get(CGAL::vertex_point, mm));
    });
    compare("uniform", [](const Mesh&) { return PMM::internal::Uniform_fairing_weights<Mesh>(); });
    std::vector<Mesh::Vertex_index> twice = free;
    twice.push_back(free.front());
    Mesh untouched = bumped;
    BOOST_TEST(!PMM::internal::fair_bilaplacian(untouched, twice, PMM::internal::Uniform_fairing_weights<Mesh>()));
    std::size_t moved = 0;
    for(auto v : vertices(bumped)) moved += untouched.point(v) != bumped.point(v);
    BOOST_TEST(moved == 0u);
  }
}

BOOST_AUTO_TEST_CASE(fairing_a_flat_merge_keeps_it_flat)
{
  // a disk of a jittered flat grid onto a flat grid: the bi-Laplacian of a planar configuration is
  // planar, so the faired vertices stay in the plane (z = 0); inside it, no face may turn over
  // (every normal still up) and no faired vertex may leave the target region's disk
  const Mesh source = pmm_test::make_flat_grid<Mesh>(24, 24, 1., 1., 0.2, 3);
  const Mesh target = pmm_test::make_flat_grid<Mesh>(30, 30, 1.5, 1.5, 0.2, 5);
  auto near = [](const Mesh& m, double x, double y) {
    std::size_t best = 0;
    double d = 1e300;
    for(auto v : vertices(m)) {
      const double e = CGAL::squared_distance(m.point(v), K::Point_3(x, y, 0.));
      if(e < d) { d = e; best = std::size_t(v); }
    }
    return best;
  };
  const std::size_t sc = near(source, 0.5, 0.5), tc = near(target, 0.75, 0.75);
  const auto roi = disk(source, sc, 0.35), feature = disk(source, sc, 0.15), target_roi = disk(target, tc, 0.6);
  Mesh out;
  const auto r = PMM::merge_meshes(source, roi, feature, target, target_roi, out,
                                   PMM::parameters::boundary(PMM::Boundary_choice::UNOPTIMIZED)); // a wide band
  BOOST_REQUIRE(r.fairing.faired);
  BOOST_CHECK(r.fairing.weights != PMM::Seam_fairing_weights::UNIFORM);
  BOOST_CHECK(r.fairing.number_of_faired_vertices > 30u);
  double largest = 0.;
  for(auto v : vertices(out)) largest = (std::max)(largest, std::abs(out.point(v).z()));
  BOOST_TEST_MESSAGE("flat merge: " << r.fairing.number_of_faired_vertices << " faired vertices, largest |z| " << largest);
  BOOST_CHECK(largest < 1e-9);
  std::size_t turned = 0;
  for(auto f : faces(out)) turned += PMP::compute_face_normal(f, out).z() <= 0.;
  BOOST_CHECK_EQUAL(turned, 0u);
  const K::Point_3 centre = target.point(Mesh::Vertex_index(Mesh::size_type(tc)));
  double farthest = 0., farthest_target = 0.;
  for(auto v : vertices(out)) farthest = (std::max)(farthest, CGAL::squared_distance(out.point(v), centre));
  for(auto v : vertices(target)) farthest_target = (std::max)(farthest_target, CGAL::squared_distance(target.point(v), centre));
  BOOST_CHECK(farthest <= farthest_target); // the target's own corners: nothing thrown out
  BOOST_CHECK(r.seam.max_dihedral < 1e-4);
}

BOOST_AUTO_TEST_CASE(self_intersections_of_the_source_are_inherited)
{
  // a vertex of the cap's third ring (at x = 0.23) pulled across the pole to x = -0.3, just
  // outside the sphere: its faces cross the cap, the source intersects itself inside the feature
  // and the merge keeps that (the feature is stiff); measure_seam() counts those pairs apart, as
  // inherited, and only those: the clean cap has none
  Cap_pair c(1.);
  Mesh out_clean;
  const auto clean = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out_clean);
  BOOST_CHECK_EQUAL(clean.seam.number_of_inherited_self_intersections, 0u);
  c.source.point(Mesh::Vertex_index(1 + 2 * 60)) = K::Point_3(-0.3, 0., 0.975);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index> > in_source;
  PMP::self_intersections(c.feature, c.source, std::back_inserter(in_source));
  BOOST_REQUIRE(!in_source.empty());
  Mesh out;
  const auto r = PMM::merge_meshes(c.source, c.roi, c.feature, c.target, c.target_roi, out);
  BOOST_TEST_MESSAGE(in_source.size() << " intersecting pairs in the source's feature; in the output "
                     << r.seam.number_of_inherited_self_intersections << " inherited, "
                     << r.seam.number_of_self_intersections << " new");
  BOOST_CHECK(r.seam.number_of_inherited_self_intersections > 0u);
  BOOST_CHECK(r.seam.number_of_inherited_self_intersections <= in_source.size());
  BOOST_CHECK_EQUAL(r.seam.number_of_self_intersections, 0u);
  // the same count, computed apart over the whole region (measure_seam() searches the source only
  // around the pairs it classifies): the output's intersecting pairs of two faces that are source
  // faces of the region, one with a vertex on a source face that intersects the region
  std::vector<Mesh::Vertex_index> from_source(num_vertices(out), Mesh::null_vertex());
  std::size_t i = 0;
  for(auto v : vertices(c.source)) {
    const std::ptrdiff_t o = r.stitch.source_to_output[i++];
    if(o >= 0) from_source[std::size_t(o)] = v;
  }
  auto source_face = [&](Mesh::Face_index f) {
    std::vector<Mesh::Vertex_index> t;
    for(auto v : vertices_around_face(out.halfedge(f), out)) t.push_back(from_source[std::size_t(v)]);
    if(std::count(t.begin(), t.end(), Mesh::null_vertex()) != 0) return Mesh::null_face();
    for(auto h : halfedges_around_target(c.source.halfedge(t[0]), c.source)) // h ends at t[0]
      if(!c.source.is_border(h) && c.source.source(h) == t[2] && c.source.target(c.source.next(h)) == t[1])
        return c.source.face(h);
    return Mesh::null_face();
  };
  std::vector<Mesh::Face_index> region; // the source faces that are output faces
  for(auto f : faces(out))
    if(source_face(f) != Mesh::null_face()) region.push_back(source_face(f));
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index> > in_region, in_output;
  PMP::self_intersections(region, c.source, std::back_inserter(in_region));
  std::set<Mesh::Vertex_index> near;
  for(const auto& p : in_region)
    for(auto g : {p.first, p.second})
      for(auto v : vertices_around_face(c.source.halfedge(g), c.source)) near.insert(v);
  PMP::self_intersections(faces(out), out, std::back_inserter(in_output));
  std::size_t inherited = 0;
  for(const auto& p : in_output) {
    const Mesh::Face_index a = source_face(p.first), b = source_face(p.second);
    if(a == Mesh::null_face() || b == Mesh::null_face()) continue;
    bool at = false;
    for(auto g : {a, b})
      for(auto v : vertices_around_face(c.source.halfedge(g), c.source)) at = at || near.count(v) != 0;
    inherited += at;
  }
  BOOST_CHECK_EQUAL(r.seam.number_of_inherited_self_intersections, inherited);
}

BOOST_AUTO_TEST_CASE(a_pair_next_to_a_self_intersection_of_the_source_is_inherited)
{
  // measure_seam() on an output that is its source with other positions (every face pasted, no
  // seam), built so that an output pair is inherited only through a neighbour: in the source, the
  // faces around p (a cone from p's ring at x in [1, 3] to p moved to x = 8.2, just above the
  // plane) cross a tent raised at x = 8, far from the output pair; in the output the tent is flat
  // again, the faces around w, next to p's ring, cross a tent at (1, 2), and those around w2 a
  // tent at (5, 8), far from both. The pairs whose w face has a vertex of p's ring (on a source
  // face that intersects the source) are inherited, the others new; a search of the source around
  // the pairs' own faces only would miss the tent at x = 8, whose boxes meet only the cone's.
  Mesh sm = pmm_test::make_flat_grid<Mesh>(12, 10, 12., 10.);
  auto id = [](int i, int j) { return Mesh::Vertex_index(Mesh::size_type(j * 13 + i)); };
  const Mesh::Vertex_index p = id(2, 5), u = id(8, 5), t = id(1, 2), w = id(0, 5), t2 = id(5, 8), w2 = id(5, 10);
  sm.point(p) = K::Point_3(8.2, 5.1, 0.3);
  sm.point(u) = K::Point_3(8., 5., 1.);
  auto around = [](const Mesh& m, Mesh::Vertex_index v, Mesh::Face_index f) {
    for(auto g : faces_around_target(m.halfedge(v), m))
      if(g == f) return true;
    return false;
  };
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index> > in_source;
  PMP::self_intersections(faces(sm), sm, std::back_inserter(in_source));
  BOOST_REQUIRE(!in_source.empty());
  for(const auto& q : in_source) // each a face of the cone against a face of the tent
    BOOST_REQUIRE((around(sm, p, q.first) && around(sm, u, q.second)) || (around(sm, u, q.first) && around(sm, p, q.second)));
  Mesh out = sm;
  out.point(u) = K::Point_3(8., 5., 0.);
  out.point(t) = K::Point_3(1., 2., 1.);
  out.point(w) = K::Point_3(1.2, 2.1, 0.3);
  out.point(t2) = K::Point_3(5., 8., 1.);
  out.point(w2) = K::Point_3(5.2, 8.1, 0.3);
  std::set<Mesh::Vertex_index> near; // the vertices of the source faces that intersect the source
  for(const auto& q : in_source)
    for(auto g : {q.first, q.second})
      for(auto v : vertices_around_face(sm.halfedge(g), sm)) near.insert(v);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index> > in_output;
  PMP::self_intersections(faces(out), out, std::back_inserter(in_output));
  std::size_t inherited = 0;
  for(const auto& q : in_output) {
    BOOST_REQUIRE(!around(out, u, q.first) && !around(out, u, q.second)); // the source's own pairs are gone
    bool at = false;
    for(auto g : {q.first, q.second})
      for(auto v : vertices_around_face(out.halfedge(g), out)) at = at || near.count(v) != 0;
    inherited += at;
  }
  BOOST_TEST_MESSAGE(in_source.size() << " pairs in the source, " << in_output.size() << " in the output, "
                     << inherited << " of them next to the source's");
  BOOST_REQUIRE(inherited > 0u);
  BOOST_REQUIRE(inherited < in_output.size());
  PMM::Stitch_result stitch;
  for(std::size_t i = 0; i < num_vertices(sm); ++i) stitch.source_to_output.push_back(std::ptrdiff_t(i));
  const Mesh no_target;
  const PMM::Seam_statistics st = PMM::measure_seam(out, stitch, sm, no_target, std::vector<Mesh::Face_index>());
  BOOST_CHECK_EQUAL(st.number_of_inherited_self_intersections, inherited);
  BOOST_CHECK_EQUAL(st.number_of_self_intersections, in_output.size() - inherited);
}

BOOST_AUTO_TEST_CASE(the_automatic_choice_avoids_self_intersections)
{
  // the bunny's ear onto a small sphere, merged as the paper does (no fairing, positions only,
  // soft feature): the least distorted candidates fold the region through the target; the kept
  // one must be the least distorted clean candidate. By default, the first candidate is clean.
  const Mesh source = pmm_test::read_cgal_mesh<Mesh>("bunny00.off");
  const Mesh target = pmm_test::read_cgal_mesh<Mesh>("sphere.off");
  const auto roi = disk(source, 17440, 0.2), feature = disk(source, 17440, 0.12);
  const auto target_roi = disk(target, 0, 0.6);
  Mesh out, out_default;
  // at a given angle: the rotation search and its retries at other angles are not the case here
  PMM::Chart_alignment angle0;
  angle0.automatic_angle = false;
  const auto r = PMM::merge_meshes(source, roi, feature, target, target_roi, out,
                                   PMM::parameters::parameterization_alignment(angle0, paper_parameters()));
  std::size_t intersecting = 0;
  for(const auto& c : r.boundary_candidates) intersecting += c.self_intersections > 0;
  BOOST_TEST_MESSAGE(intersecting << " of " << r.boundary_candidates.size() << " candidates intersect; kept "
                     << r.chosen_candidate << " with " << r.seam.number_of_self_intersections);
  BOOST_CHECK(intersecting > 0u); // the case exercises the choice
  BOOST_CHECK_EQUAL(r.seam.number_of_self_intersections, 0u);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(out) && CGAL::is_closed(out));
  check_choice(r);
  const auto d = PMM::merge_meshes(source, roi, feature, target, target_roi, out_default,
                                   PMM::parameters::parameterization_alignment(angle0));
  BOOST_TEST_MESSAGE("by default: seam median " << d.seam.median_dihedral << ", max " << d.seam.max_dihedral
                     << ", feature " << d.feature_distortion.mean_conformal << " (paper's "
                     << r.feature_distortion.mean_conformal << ")");
  BOOST_CHECK_EQUAL(d.seam.number_of_self_intersections, 0u);
  BOOST_CHECK(d.seam.max_dihedral <= Merger::max_seam_fold_degrees);
  BOOST_CHECK(d.seam.median_dihedral < r.seam.median_dihedral);
  BOOST_CHECK(d.feature_distortion.mean_conformal < r.feature_distortion.mean_conformal);
  check_choice(d);
}

namespace {

// `m` moved by the similarity x -> s R x + t, R the rotation by `degrees` about `axis`
Mesh moved(const Mesh& m, double s, double degrees, const K::Vector_3& axis, const K::Vector_3& t)
{
  const K::Vector_3 u = axis / std::sqrt(axis.squared_length());
  const double a = degrees * CGAL_PI / 180., c = std::cos(a), sn = std::sin(a);
  Mesh out = m; // same indices: the face selections apply to it
  for(auto v : vertices(out)) {
    const K::Vector_3 p = m.point(v) - CGAL::ORIGIN;
    const K::Vector_3 r = c * p + sn * CGAL::cross_product(u, p) + (1 - c) * (u * p) * u; // Rodrigues
    out.point(v) = CGAL::ORIGIN + s * r + t;
  }
  return out;
}

double region_radius(const Mesh& m, const std::vector<Mesh::Face_index>& faces)
{
  return std::sqrt(PMP::area(faces, m) / CGAL_PI);
}

// the output point of every feature vertex
std::vector<K::Point_3> feature_points(const Mesh& source, const std::vector<Mesh::Face_index>& feature,
                                       const PMM::Mesh_merger<Mesh, Mesh>::Result& r, const Mesh& out)
{
  std::set<Mesh::Vertex_index> vs;
  for(auto f : feature)
    for(auto v : vertices_around_face(halfedge(f, source), source)) vs.insert(v);
  std::vector<K::Point_3> p;
  for(auto v : vs) p.push_back(out.point(Mesh::Vertex_index(Mesh::size_type(r.stitch.source_to_output[std::size_t(v)]))));
  return p;
}

} // namespace

// The automatic placement depends only on the shapes of the regions: the source mesh moved by
// similarities (scale 4, 0.25 and 0.1, rotations about skew axes, translations) merges into the
// same mesh, within 1e-6 of Ω1's radius (round-off: the charts are solved again), with the
// feature's scale divided by the source's. The demo's pair.
BOOST_AUTO_TEST_CASE(automatic_placement_is_invariant_under_similarities_of_the_source)
{
  const Real_pair p("mannequin-devil.off", 11829, 0.1, 0.2, "sphere966.off", 848, 0.45);
  Mesh out0; // the paper's optimal loop only: the automatic choice of loops is the same for all
  const auto r0 = PMM::merge_meshes(p.source, p.roi, p.feature, p.target, p.target_roi, out0,
                                    PMM::parameters::feature_proximity(0.));
  const std::vector<K::Point_3> f0 = feature_points(p.source, p.feature, r0, out0);
  const double radius = region_radius(p.target, p.target_roi);
  BOOST_TEST_MESSAGE("unmoved: angle " << r0.alignment.angle_degrees << ", band scale " << r0.alignment.scale
                     << ", feature scale " << r0.feature_scale << ", Omega1 radius " << radius);
  struct Move { double s, degrees; K::Vector_3 axis, t; };
  for(const Move& m : {Move{4., 73., K::Vector_3(1, 2, 3), K::Vector_3(10, -5, 2)},
                       Move{0.25, -141., K::Vector_3(-2, 1, 0.5), K::Vector_3(-3, 7, 1)},
                       Move{0.1, 29., K::Vector_3(0.3, -1, 0.2), K::Vector_3(0.5, 0.5, -8)}}) {
    const Mesh source = moved(p.source, m.s, m.degrees, m.axis, m.t);
    Mesh out;
    const auto r = PMM::merge_meshes(source, p.roi, p.feature, p.target, p.target_roi, out,
                                     PMM::parameters::feature_proximity(0.));
    const std::vector<K::Point_3> f = feature_points(source, p.feature, r, out);
    double err = 0.;
    for(std::size_t i = 0; i < f.size(); ++i) err = (std::max)(err, std::sqrt(CGAL::squared_distance(f[i], f0[i])));
    BOOST_TEST_MESSAGE("scale " << m.s << ", " << m.degrees << " degrees: feature scale " << r.feature_scale
                       << ", largest feature vertex displacement " << err / radius << " Omega1 radii, output "
                       << num_vertices(out) << " vertices (" << num_vertices(out0) << ")");
    BOOST_TEST(err < 1e-6 * radius);
    BOOST_TEST(num_vertices(out) == num_vertices(out0));
    BOOST_TEST(std::abs(r.feature_scale * m.s - r0.feature_scale) < 1e-6 * r0.feature_scale);
    BOOST_TEST(std::abs(r.alignment.scale * m.s - r0.alignment.scale) < 1e-6 * r0.alignment.scale);
  }
}

// A source ten times smaller than the demo's: `keep_size()` pastes its feature at its own size
// (the feature's extent in the output is the source's within 2%), the automatic scale as large
// as without the move; both outputs closed, valid, without self-intersections.
BOOST_AUTO_TEST_CASE(a_source_ten_times_smaller_merges_with_auto_and_keep)
{
  const Real_pair p("mannequin-devil.off", 11829, 0.1, 0.2, "sphere966.off", 848, 0.45);
  const Mesh source = moved(p.source, 0.1, 0., K::Vector_3(0, 0, 1), K::Vector_3(0, 0, 0));
  auto extent = [](const std::vector<K::Point_3>& pts) {
    double d = 0.;
    for(const auto& a : pts)
      for(const auto& b : pts) d = (std::max)(d, CGAL::to_double(CGAL::squared_distance(a, b)));
    return std::sqrt(d);
  };
  std::vector<K::Point_3> feature_source;
  {
    std::set<Mesh::Vertex_index> vs;
    for(auto f : p.feature)
      for(auto v : vertices_around_face(halfedge(f, source), source)) vs.insert(v);
    for(auto v : vs) feature_source.push_back(source.point(v));
  }
  for(const auto& al : {PMM::Chart_alignment::keep_size(), PMM::Chart_alignment::automatic()}) {
    Mesh out;
    const auto r = PMM::merge_meshes(source, p.roi, p.feature, p.target, p.target_roi, out,
                                     PMM::parameters::parameterization_alignment(al));
    const double ratio = extent(feature_points(source, p.feature, r, out)) / extent(feature_source);
    BOOST_TEST_MESSAGE((al.automatic_scale ? "auto" : "keep") << ": feature scale " << r.feature_scale
                       << ", feature extent ratio " << ratio << ", angle " << r.alignment.angle_degrees);
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(out) && CGAL::is_closed(out));
    BOOST_CHECK_EQUAL(r.seam.number_of_self_intersections, 0u);
    if(!al.automatic_scale) {
      BOOST_TEST(r.feature_scale == 1.);
      BOOST_TEST(std::abs(ratio - 1.) < 0.02);
    } else {
      BOOST_TEST(r.feature_scale > 5.); // filling Ω1: ten times the source's own size, about
      BOOST_TEST(std::abs(ratio - r.feature_scale) < 0.05 * r.feature_scale);
    }
  }
}

// The rotation search's angles and the automatic choice's boundaries and deformations run on
// several threads: the result is the sequential run's, bit for bit (3 threads on any machine:
// more jobs run at once than the candidates' order would allow sequentially).
BOOST_AUTO_TEST_CASE(the_parallel_merge_is_the_sequential_one)
{
  const Real_pair p("lion-head.off", 6353, 0.08, 0.16, "bear.off", 59, 0.25);
  Mesh out1, out3;
  const auto r1 = PMM::merge_meshes(p.source, p.roi, p.feature, p.target, p.target_roi, out1,
                                    PMM::parameters::number_of_threads(1u));
  const auto r3 = PMM::merge_meshes(p.source, p.roi, p.feature, p.target, p.target_roi, out3,
                                    PMM::parameters::number_of_threads(3u));
  BOOST_TEST(r1.alignment.angle_degrees == r3.alignment.angle_degrees);
  BOOST_TEST_REQUIRE(r1.alignment_trials.size() == r3.alignment_trials.size());
  for(std::size_t i = 0; i < r1.alignment_trials.size(); ++i) {
    BOOST_TEST(r1.alignment_trials[i].angle_degrees == r3.alignment_trials[i].angle_degrees);
    BOOST_TEST(r1.alignment_trials[i].energy == r3.alignment_trials[i].energy);
  }
  BOOST_TEST_REQUIRE(r1.boundary_candidates.size() == r3.boundary_candidates.size());
  BOOST_TEST(r1.boundary_candidates.size() > 2u);
  for(std::size_t i = 0; i < r1.boundary_candidates.size(); ++i) {
    BOOST_TEST(r1.boundary_candidates[i].energy == r3.boundary_candidates[i].energy);
    BOOST_TEST(r1.boundary_candidates[i].loop_size == r3.boundary_candidates[i].loop_size);
    BOOST_TEST(r1.boundary_candidates[i].feature_mean_conformal == r3.boundary_candidates[i].feature_mean_conformal);
  }
  BOOST_TEST(r1.chosen_candidate == r3.chosen_candidate);
  BOOST_TEST_REQUIRE(num_vertices(out1) == num_vertices(out3));
  std::size_t different = 0;
  for(auto v : vertices(out1)) different += out1.point(v) != out3.point(v);
  BOOST_TEST(different == 0u);
}
